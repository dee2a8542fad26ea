#include "contact/scenario.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "core/yaml.hpp"

namespace pcavr::contact {

void ContactScenario::validate(const std::string& file) const {
  const auto fail = [&](const std::string& key, const std::string& what) { throw InputError(file + ": " + key + ": " + what); };
  const std::size_t n = motion.frequencies_hz.size();
  if (motion.amplitudes_m.size() != n || motion.phases_rad.size() != n)
    fail("motion", "frequencies_hz, amplitudes_m and phases_rad must have the same length");
  for (std::size_t i = 0; i < n; ++i) {
    if (!(motion.frequencies_hz[i] > 0 && motion.frequencies_hz[i] < 50)) fail("motion.frequencies_hz", "expected values in (0, 50) Hz");
    if (!(std::abs(motion.amplitudes_m[i]) <= 0.02)) fail("motion.amplitudes_m", "expected |a| <= 0.02 m");
    if (!std::isfinite(motion.phases_rad[i])) fail("motion.phases_rad", "expected finite numbers");
  }
  const double ratio = 1000.0 / estimators.rate_hz;
  if (std::abs(ratio - std::round(ratio)) > 1e-9) fail("estimators.rate_hz", "expected a divisor of 1000 Hz");
  estimators.ewrls.validate("estimators.ewrls");
  estimators.bsls.validate("estimators.bsls");
  estimators.affrls.validate("estimators.affrls");
  for (const auto& e : events)
    if (e.t_s > duration_s) fail("events", "event at t_s = " + std::to_string(e.t_s) + " is after duration_s");
}

ContactScenario load_contact_scenario(const std::string& path, const std::vector<std::string>& overrides) {
  YamlNode doc = YamlNode::load_file(path);
  YAML::Node root = doc.raw();  // shares doc's nodes (keeps their line marks; YAML::Clone drops them)
  for (const auto& o : overrides) apply_override(root, o);
  if (!root.IsMap()) YamlNode(root, path, "").fail("expected a mapping (a contact scenario)");
  ContactScenario sc;
  // The events list is read here; the remaining keys go through the settings field list.
  if (root["events"]) {
    const YamlNode events(root["events"], path, "events");
    if (!events.is_null()) {
      for (const auto& item : events.items()) {
        ContactEvent e;
        config::load_into(item, e);
        sc.events.push_back(e);
      }
    }
    root.remove("events");
  }
  config::load_into(YamlNode(root, path, ""), sc);
  std::stable_sort(sc.events.begin(), sc.events.end(), [](const ContactEvent& a, const ContactEvent& b) { return a.t_s < b.t_s; });
  sc.validate(path);
  return sc;
}

}  // namespace pcavr::contact
