#pragma once
// Runs a contact scenario: the arm presses the MDS plate with the scripted motion, the scenario's
// events change m, b, k, the measurement model produces what a real slave side would see, and
// EWRLS, BSLS and affRLS run on the same conditioned samples. The master side renders the contact
// from each method's latest estimate.
//
// Truth (from MuJoCo itself): the tool-plate contact force (mj_contactForce), the plate joint's
// state, and the plate's m, b, k (model fields). Force errors are taken against the true force
// passed through the same low-pass as the measurements (so the filter's lag, common to every
// method, does not count as estimation error); the rendered force is compared with the raw true
// force.
#include <array>
#include <string>
#include <vector>

#include "contact/scenario.hpp"
#include "core/json.hpp"

namespace pcavr::contact {

inline constexpr int kMethods = 3;
inline constexpr std::array<const char*, kMethods> kMethodNames{"ewrls", "bsls", "affrls"};
enum Method { kEwrls = 0, kBsls = 1, kAffrls = 2 };

struct MethodSample {
  double f_pred_N = 0;    // θ̂ᵀφ on the conditioned measurement (N)
  Vec3 theta{0, 0, 0};    // [m b k]
  double f_render_N = 0;  // rendered contact force after the device clamp, in contact units (N)
  bool render_clamped = false;
};

// One 1 kHz row (conditioned signals refer to this row's time; they are one sample behind the raw).
struct Row {
  double t_s = 0;
  bool in_contact = false;   // contact detected and estimators running
  bool updated = false;      // estimators were updated on this row
  double x_true_m = 0, xd_true_m_per_s = 0, xdd_true_m_per_s2 = 0;
  double f_true_N = 0;       // exact contact force (N, pressing)
  double f_true_filt_N = 0;  // the same through the measurement low-pass
  double x_meas_m = 0;       // encoder-based displacement (raw)
  double f_meas_N = 0;       // F/T sensor (raw, noisy)
  Vec3 phi{0, 0, 0};         // conditioned [ẍ ẋ x]
  double f_filt_N = 0;       // conditioned force
  Vec3 theta_true{0, 0, 0};
  double penetration_m = 0;
  std::array<MethodSample, kMethods> m;
  double affrls_lambda = 0;
  bool affrls_detected = false;
};

struct SegmentMetrics {
  double t_start_s = 0, t_end_s = 0;   // from onset or an event, to the next event or the end
  Vec3 theta_true{0, 0, 0};
  double rms_error_N = 0, max_error_N = 0;
  double convergence_s = -1;           // until k̂ stays within 5 % of k; −1 = not within the segment
  Vec3 param_rel_error{0, 0, 0};       // mean |θ̂ − θ|/θ over the segment's second half
};

struct MethodMetrics {
  double rms_error_N = 0, max_error_N = 0;               // prediction vs filtered truth, in contact
  double render_rms_error_N = 0, render_max_error_N = 0; // rendered vs true contact force
  double render_clamped_fraction = 0;                    // rows where the device limit bit
  std::vector<SegmentMetrics> segments;
};

struct ContactRun {
  std::vector<Row> rows;
  std::array<MethodMetrics, kMethods> metrics;
  double onset_s = -1;         // detected contact onset (−1: none)
  double true_touch_s = -1;    // first row with a true contact force > 0
  double max_penetration_m = 0;
  double truth_model_rms_N = 0;   // RMS of f_true − (m ẍ + b ẋ + k x) on the true state
  long affrls_change_events = 0;
  long ewrls_guard_steps = 0;     // updates in which EWRLS's wind-up guard limited forgetting
  long affrls_guard_steps = 0;    // the same for affRLS's EWRLS core
  long bsls_held_solves = 0;      // BSLS solves skipped for a near-singular window
  long estimator_updates = 0;
  double wall_s = 0;
};

ContactRun run_contact_scenario(const ContactScenario& sc);

// metrics.json content.
Json metrics_json(const ContactScenario& sc, const ContactRun& run);
// estimates.csv content.
std::string estimates_csv(const ContactRun& run);

}  // namespace pcavr::contact
