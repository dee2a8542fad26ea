#include "core/config.hpp"

#include "core/json.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pcavr::config {

std::string BodyOrPoint::str() const {
  if (!point_m) return body;
  std::string s = "[";  // appended, not "[" + ...: GCC 12 warns falsely (-Wrestrict) on a literal + string
  s += format_double(point_m->x()) + ", " + format_double(point_m->y()) + ", " + format_double(point_m->z()) + "]";
  return s;
}

void Loader::finish() const {
  if (node_.is_null()) return;
  for (const auto& key : node_.keys()) {
    if (std::find(seen_.begin(), seen_.end(), key) != seen_.end()) continue;
    std::ostringstream known;
    for (std::size_t i = 0; i < seen_.size(); ++i) known << (i ? ", " : "") << seen_[i];
    node_.at(key).fail("unknown key '" + key + "' (known keys: " + known.str() + ")");
  }
}

void Loader::check_range(const YamlNode& n, double value, Range range) {
  if (std::isfinite(value) && value >= range.lo && value <= range.hi) return;
  std::ostringstream msg;
  msg << "value " << value << " out of range, expected [" << range.lo << ", " << range.hi << "]";
  n.fail(msg.str());
}

void Loader::check_choice(const YamlNode& n, const std::string& value, Choices choices) {
  std::ostringstream allowed;
  bool first = true;
  for (auto c : choices.values) {
    if (c == value) return;
    allowed << (first ? "" : ", ") << c;
    first = false;
  }
  n.fail("'" + value + "' is not one of: " + allowed.str());
}

namespace {

std::string emit_value(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

}  // namespace

void Loader::read_assignments(const YamlNode& n, const std::string& prefix, std::vector<std::string>& out) {
  if (n.is_null()) return;
  if (!n.is_map()) n.fail("expected a mapping of keys to values");
  for (const auto& k : n.keys()) {
    const YamlNode child = n.at(k);
    if (child.is_map()) read_assignments(child, prefix + k + ".", out);
    else out.push_back(prefix + k + "=" + emit_value(child.raw()));
  }
}

void Loader::read_yaml_text(const YamlNode& n, std::string& out) {
  if (!n.is_map()) n.fail("expected a mapping");
  YAML::Emitter e;
  e << n.raw();
  out = e.c_str();
}

}  // namespace pcavr::config
