#include "sensor/kinect_settings.hpp"

#include "core/error.hpp"
#include "core/yaml.hpp"

namespace pcavr::sensor {

namespace {

KinectSettings settings_from(const YamlNode& doc) {
  KinectSettings s;
  config::load_into(doc, s);
  if (s.noise.min_range_m >= s.noise.max_range_m)
    throw InputError(doc.file() + ": noise.min_range_m must be below noise.max_range_m");
  return s;
}

}  // namespace

KinectSettings load_kinect_settings(const std::string& yaml_path) { return settings_from(YamlNode::load_file(yaml_path)); }

KinectSettings parse_kinect_settings(const std::string& text, const std::string& name) {
  return settings_from(YamlNode::parse(text, name));
}

}  // namespace pcavr::sensor
