#include "teleop/expect.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"
#include "core/json.hpp"
#include "core/yaml.hpp"

namespace pcavr::teleop {

namespace {

std::string fmt(double v) {
  if (!std::isfinite(v) || v < -0.5e9) return "none";
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

std::vector<CheckLine> check_expectations(const std::string& expect_yaml, const std::map<std::string, double>& metrics,
                                          const std::string& where) {
  std::vector<CheckLine> lines;
  if (expect_yaml.empty()) return lines;
  const YamlNode root = YamlNode::parse(expect_yaml, where + " (expect)");
  if (root.is_null()) return lines;
  for (const auto& key : root.keys()) {
    const YamlNode spec = root.at(key);
    const auto it = metrics.find(key);
    if (it == metrics.end()) {
      std::string known;
      for (const auto& kv : metrics) known += (known.empty() ? "" : ", ") + kv.first;
      throw InputError(where + ": expect." + key + ": unknown metric (known: " + known + ")");
    }
    const double v = it->second;
    CheckLine line;
    line.metric = key;
    const bool is_bool = key == "reached" || key == "physics_failure";
    line.measured = is_bool ? (v > 0.5 ? "true" : "false") : fmt(v);
    // A metric that was never measured (time to target when not reached) fails every bound.
    const bool measured = std::isfinite(v) && !(key.find("time_to_target") != std::string::npos && v < 0);
    if (spec.is_map()) {
      bool ok = measured;
      std::string bound;
      for (const auto& b : spec.keys()) {
        const double x = spec.at(b).as_double();
        const double slack = 1e-9 * std::max(1.0, std::abs(x));  // rounding of clamped values
        if (b == "max") {
          ok = ok && v <= x + slack;
          bound += (bound.empty() ? "" : ", ") + std::string("<= ") + fmt(x);
        } else if (b == "min") {
          ok = ok && v >= x - slack;
          bound += (bound.empty() ? "" : ", ") + std::string(">= ") + fmt(x);
        } else {
          spec.at(b).fail("unknown bound '" + b + "' (expected min or max)");
        }
      }
      line.pass = ok;
      line.bound = bound;
    } else if (is_bool) {
      const bool want = spec.as_bool();
      line.pass = (v > 0.5) == want;
      line.bound = std::string("== ") + (want ? "true" : "false");
    } else {
      const double want = spec.as_double();
      line.pass = measured && std::abs(v - want) <= 1e-9 * std::max(1.0, std::abs(want));
      line.bound = "== " + fmt(want);
    }
    lines.push_back(line);
  }
  return lines;
}

bool ScenarioCheck::pass() const {
  if (!error.empty()) return false;
  for (const auto& l : lines)
    if (!l.pass) return false;
  return true;
}

std::string junit_xml(const std::vector<ScenarioCheck>& checks) {
  int failures = 0;
  double total = 0;
  for (const auto& c : checks) {
    failures += c.pass() ? 0 : 1;
    total += c.seconds;
  }
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  o << "<testsuites>\n  <testsuite name=\"pcavr check\" tests=\"" << checks.size() << "\" failures=\"" << failures
    << "\" errors=\"0\" time=\"" << format_double(total) << "\">\n";
  for (const auto& c : checks) {
    o << "    <testcase classname=\"pcavr.scenarios\" name=\"" << xml_escape(c.name) << "\" file=\"" << xml_escape(c.file)
      << "\" time=\"" << format_double(c.seconds) << "\">\n";
    if (!c.pass()) {
      std::string text = c.error;
      for (const auto& l : c.lines)
        if (!l.pass) text += l.metric + " = " + l.measured + ", expected " + l.bound + "\n";
      o << "      <failure message=\"expectations not met\">" << xml_escape(text) << "</failure>\n";
    }
    o << "    </testcase>\n";
  }
  o << "  </testsuite>\n</testsuites>\n";
  return o.str();
}

}  // namespace pcavr::teleop
