#pragma once
// The master-slave link as a scenario sets it (`link:` block): a network channel in each
// direction with the same delay, jitter, loss and send rate, the camera frames' own
// bandwidth-limited path, and how the delayed force-feedback loop is kept passive. The defaults
// are the ideal link: every message arrives in the tick it was sent, nothing is lost.
#include "core/config.hpp"

namespace pcavr::teleop {

// Packet loss: none, independent (Bernoulli, p) or bursty (Gilbert-Elliott: a two-state Markov
// chain, good <-> bad, with a loss probability in each state).
enum class LossModel { kNone, kIndependent, kGilbertElliott };
inline constexpr config::EnumNames<LossModel, 3> kLossModelNames{
    {{LossModel::kNone, "none"}, {LossModel::kIndependent, "independent"}, {LossModel::kGilbertElliott, "gilbert_elliott"}}};
constexpr const auto& enum_names(LossModel) { return kLossModelNames; }

struct LossSettings {
  LossModel model = LossModel::kNone;
  double p = 0.0;             // independent: probability a packet is lost
  double p_good_to_bad = 0.01;  // Gilbert-Elliott: per packet, good -> bad
  double p_bad_to_good = 0.3;   // per packet, bad -> good (mean burst 1/p packets)
  double loss_good = 0.0;       // loss probability in the good state
  double loss_bad = 1.0;        // loss probability in the bad state

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("model", model, "none | independent | gilbert_elliott");
    v("p", p, "independent: loss probability per packet", Range{0.0, 1.0});
    v("p_good_to_bad", p_good_to_bad, "Gilbert-Elliott: good -> bad per packet", Range{0.0, 1.0});
    v("p_bad_to_good", p_bad_to_good, "Gilbert-Elliott: bad -> good per packet", Range{0.0, 1.0});
    v("loss_good", loss_good, "Gilbert-Elliott: loss probability in the good state", Range{0.0, 1.0});
    v("loss_bad", loss_bad, "Gilbert-Elliott: loss probability in the bad state", Range{0.0, 1.0});
  }
};

// One direction's channel (both directions use the same settings, each its own random stream).
struct ChannelSettings {
  double delay_s = 0.0;      // one-way delay (half the round trip)
  double jitter_s = 0.0;     // sd of a normal delay variation (the delay never goes below zero)
  double rate_hz = 1000.0;   // send rate (the haptic tick's 1 kHz: every tick)
  LossSettings loss;

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("delay_s", delay_s, "one-way delay (s)", Range{0.0, 5.0});
    v("jitter_s", jitter_s, "sd of the delay variation (s)", Range{0.0, 1.0});
    v("rate_hz", rate_hz, "messages per second (at most the haptic rate)", Range{1.0, 1000.0});
    v("loss", loss, "packet loss");
  }
};

// Camera frames from the slave site to the master: on top of the channel's delay and loss, a
// frame of `frame_bytes` takes bytes / bandwidth to send; one offered while the previous is still
// being sent is dropped (the newest frame matters, a queue would only age).
struct FrameLinkSettings {
  double bandwidth_Mbit_s = 0.0;  // 0: unlimited
  double frame_bytes = 640.0 * 480.0 * 5.0;  // RGB-D: 16-bit depth + 8-bit RGB per pixel

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("bandwidth_Mbit_s", bandwidth_Mbit_s, "frame bandwidth (Mbit/s; 0: unlimited)", Range{0.0, 1e5});
    v("frame_bytes", frame_bytes, "bytes per camera frame", Range{1.0, 1e9});
  }
};

// How the force that comes back across the link is kept passive: not at all, the time-domain
// passivity approach (Ryu, Kwon & Hannaford 2004; Ryu, Artigas & Preusche 2010 for the delayed
// two-port), or wave variables (Niemeyer & Slotine 1991).
enum class Passivity { kNone, kTdpa, kWave };
inline constexpr config::EnumNames<Passivity, 3> kPassivityNames{
    {{Passivity::kNone, "none"}, {Passivity::kTdpa, "tdpa"}, {Passivity::kWave, "wave"}}};
constexpr const auto& enum_names(Passivity) { return kPassivityNames; }

struct LinkSettings {
  ChannelSettings channel;
  FrameLinkSettings frames;
  Passivity passivity = Passivity::kNone;
  double wave_impedance_Ns_per_m = 50.0;  // b of the wave transform (slave units)
  double drift_return_m_per_s = 0.0;      // TDPA: speed at which the slave's yield is taken back (0: never)

  template <class V>
  void visit(V& v) {
    using config::Range;
    v("channel", channel, "each direction's network channel");
    v("frames", frames, "camera frames' bandwidth");
    v("passivity", passivity, "none | tdpa | wave");
    v("wave_impedance_Ns_per_m", wave_impedance_Ns_per_m, "wave variables: characteristic impedance b (N s/m)",
      Range{1e-3, 1e5});
    v("drift_return_m_per_s", drift_return_m_per_s, "TDPA: speed of the drift compensation, paid from the energy surplus (m/s)",
      Range{0.0, 1.0});
  }
};

}  // namespace pcavr::teleop
