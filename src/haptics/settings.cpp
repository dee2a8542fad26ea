#include "haptics/settings.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/yaml.hpp"

namespace pcavr::haptics {

void validate(const HapticsSettings& s, const std::string& where) {
  const auto& w = s.guidance.pff_region_weights;
  if (w.size() != 3) throw InputError(where + ": guidance.pff_region_weights: expected 3 numbers (inner, middle, outer)");
  for (double x : w)
    if (!std::isfinite(x) || x < 0) throw InputError(where + ": guidance.pff_region_weights: expected finite numbers >= 0");
}

namespace {

HapticsSettings settings_from(const YamlNode& doc) {
  HapticsSettings s;
  config::load_into(doc, s);
  validate(s, doc.file());
  return s;
}

}  // namespace

HapticsSettings load_haptics_settings(const std::string& yaml_path) { return settings_from(YamlNode::load_file(yaml_path)); }

HapticsSettings parse_haptics_settings(const std::string& text, const std::string& name) {
  return settings_from(YamlNode::parse(text, name));
}

}  // namespace pcavr::haptics
