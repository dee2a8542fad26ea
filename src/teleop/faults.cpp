#include "teleop/faults.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace pcavr::teleop {

namespace {

struct Param {
  const char* name;
  double fallback, min, max;
  bool integer;
};

// Each kind's parameters: defaults and admissible ranges (SI units, as the names say).
std::vector<Param> params_of(FaultKind k) {
  switch (k) {
    case FaultKind::kCameraLate: return {{"delay_frames", 3, 1, 30, true}};
    case FaultKind::kDepthNan: return {{"fraction", 0.2, 1e-6, 1.0, false}};
    case FaultKind::kDepthOutOfRange: return {{"fraction", 0.2, 1e-6, 1.0, false}, {"value_m", 20.0, -100.0, 100.0, false}};
    case FaultKind::kJointTorqueLimit: return {{"joint", 4, 1, 7, true}, {"scale", 0.2, 0.0, 1.0, false}};
    case FaultKind::kArmStall: return {{"brake_torque_Nm", 1000.0, 1.0, 1e5, false}};
    case FaultKind::kPhysicsInstability: return {{"force_N", 1e12, 1.0, 1e20, false}};
    default: return {};
  }
}

}  // namespace

bool is_camera_fault(FaultKind k) {
  switch (k) {
    case FaultKind::kCameraDrop:
    case FaultKind::kCameraFreeze:
    case FaultKind::kCameraLate:
    case FaultKind::kCameraInvalid:
    case FaultKind::kDepthNan:
    case FaultKind::kDepthOutOfRange:
    case FaultKind::kMarkerLost: return true;
    default: return false;
  }
}

FaultsModel parse_faults(const YamlNode& node, bool live_camera) {
  FaultsModel m;
  if (node.is_null()) return m;
  if (!node.is_sequence()) node.fail("expected a list of faults, each {kind, start_s, duration_s, ...}");
  const auto items = node.items();
  for (std::size_t i = 0; i < items.size(); ++i) {
    const YamlNode& e = items[i];
    if (!e.is_map()) e.fail("expected a mapping {kind, start_s, duration_s, ...}");
    if (!e.has("kind")) e.fail("missing kind (one of: " + config::enum_choices<FaultKind>() + ")");
    FaultSpec f;
    f.where = e.where();
    const std::string kind = e.at("kind").as_string();
    if (!config::parse_enum(kind, f.kind)) e.at("kind").fail("'" + kind + "' is not one of: " + config::enum_choices<FaultKind>());
    const std::vector<Param> ps = params_of(f.kind);
    std::string known = "kind, start_s, duration_s";
    for (const auto& p : ps) known += std::string(", ") + p.name;
    for (const auto& key : e.keys()) {
      if (key == "kind") continue;
      const YamlNode v = e.at(key);
      if (key == "start_s" || key == "duration_s") {
        const double x = v.as_double();
        if (!std::isfinite(x) || x < 0 || (key == "duration_s" && x <= 0) || x > 3600)
          v.fail(key == "start_s" ? "expected a time in [0, 3600] s" : "expected a duration in (0, 3600] s");
        (key == "start_s" ? f.start_s : f.duration_s) = x;
        continue;
      }
      const auto p = std::find_if(ps.begin(), ps.end(), [&](const Param& q) { return key == q.name; });
      if (p == ps.end()) v.fail("unknown key '" + key + "' for a " + kind + " fault (known keys: " + known + ")");
      const double x = v.as_double();
      if (!(x >= p->min && x <= p->max) || (p->integer && x != std::floor(x)))
        v.fail("expected " + std::string(p->integer ? "an integer" : "a value") + " in [" + format_double(p->min) + ", " +
               format_double(p->max) + "]");
      f.params[key] = x;
    }
    if (!e.has("duration_s")) e.fail("missing duration_s");
    for (const auto& p : ps) f.params.emplace(p.name, p.fallback);
    if (is_camera_fault(f.kind) && !live_camera)
      e.at("kind").fail("a " + kind +
                        " fault acts on live camera frames: it needs cloud.source: kinect and cloud.static_cloud: false");
    m.faults.push_back(std::move(f));
  }
  return m;
}

void FaultRecord::max(const std::string& effect, double v) {
  auto it = effects.find(effect);
  if (it == effects.end()) effects[effect] = v;
  else it->second = std::max(it->second, v);
}

void mark_active(const FaultsModel& model, std::vector<FaultRecord>& records, double t) {
  for (std::size_t i = 0; i < model.faults.size(); ++i) {
    if (!fault_active(model.faults[i], t)) continue;
    FaultRecord& r = records[i];
    if (r.first_active_s < 0) r.first_active_s = t;
    r.last_active_s = t;
    ++r.ticks_active;
  }
}

void add_faults_json(Json& out, const FaultsModel& model, const std::vector<FaultRecord>& records, const ForceHealth& h) {
  Json list = Json::array();
  for (std::size_t i = 0; i < model.faults.size(); ++i) {
    const FaultSpec& f = model.faults[i];
    const FaultRecord& r = records[i];
    Json j = Json::object();
    j["kind"] = std::string(config::name_of(f.kind));
    j["start_s"] = f.start_s;
    j["duration_s"] = f.duration_s;
    Json params = Json::object();
    for (const auto& [k, v] : f.params) params[k] = v;
    j["params"] = params;
    j["first_active_s"] = r.first_active_s >= 0 ? Json(r.first_active_s) : Json();
    j["last_active_s"] = r.last_active_s >= 0 ? Json(r.last_active_s) : Json();
    j["ticks_active"] = r.ticks_active;
    Json effects = Json::object();
    for (const auto& [k, v] : r.effects) effects[k] = v;
    j["effects"] = effects;
    list.push_back(j);
  }
  out["faults"] = list;
  out["max_device_force_N"] = h.max_force_N;
  out["max_force_step_N"] = h.max_step_N;
  out["nonfinite_forces"] = h.nonfinite;
  out["physics_warnings"] = h.physics_warnings;
}

std::map<std::string, double> fault_metric_values(const FaultsModel& model, const std::vector<FaultRecord>& records,
                                                  const ForceHealth& h) {
  std::map<std::string, double> v{{"faults_recorded", 0.0},
                                  {"max_device_force_N", h.max_force_N},
                                  {"max_force_step_N", h.max_step_N},
                                  {"nonfinite_forces", static_cast<double>(h.nonfinite)},
                                  {"physics_warnings", static_cast<double>(h.physics_warnings)}};
  for (std::size_t i = 0; i < model.faults.size(); ++i) {
    if (records[i].ticks_active > 0) v["faults_recorded"] += 1;
    for (const auto& [k, x] : records[i].effects) {
      // Maxima stay maxima over several faults; counts add up.
      if (k.rfind("max_", 0) == 0) v[k] = std::max(v.count(k) ? v[k] : 0.0, x);
      else v[k] += x;
    }
  }
  return v;
}

}  // namespace pcavr::teleop
