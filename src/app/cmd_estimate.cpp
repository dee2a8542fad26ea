// pcavr estimate: run a contact scenario and compare EWRLS, BSLS and affRLS against ground truth.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/args.hpp"
#include "app/command.hpp"
#include "contact/runner.hpp"
#include "core/error.hpp"
#include "core/files.hpp"

namespace pcavr::app {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

int run_estimate(const std::vector<std::string>& argv) {
  const Args args(argv, {{"out", true}, {"set", true, true}, {"no-plot", false}});
  if (args.positional().size() != 1) throw InputError("expected one scenario file (see pcavr estimate --help)");
  if (!args.has("out")) throw InputError("--out DIR is required (see pcavr estimate --help)");
  const std::string path = resolve_data_path(args.positional()[0]).string();
  const contact::ContactScenario sc = contact::load_contact_scenario(path, args.values("set"));
  const std::filesystem::path out = args.value("out");
  make_output_dir(out);

  const contact::ContactRun run = contact::run_contact_scenario(sc);
  write_file_atomic(out / "estimates.csv", contact::estimates_csv(run));
  write_file_atomic(out / "metrics.json", contact::metrics_json(sc, run).dump() + "\n");
  std::string resolved = config::to_yaml(sc) + "\nevents:\n";
  for (const auto& e : sc.events) {
    resolved += "  - {t_s: " + format_double(e.t_s);
    if (std::isfinite(e.mass_kg)) resolved += ", mass_kg: " + format_double(e.mass_kg);
    if (std::isfinite(e.damping_Ns_per_m)) resolved += ", damping_Ns_per_m: " + format_double(e.damping_Ns_per_m);
    if (std::isfinite(e.stiffness_N_per_m)) resolved += ", stiffness_N_per_m: " + format_double(e.stiffness_N_per_m);
    resolved += "}\n";
  }
  write_file_atomic(out / "scenario.yaml", resolved);

  std::printf("scenario        %s (%s)\n", sc.name.c_str(), path.c_str());
  std::printf("contact onset   %.3f s detected (true touch %.3f s), max penetration %.3f mm\n", run.onset_s,
              run.true_touch_s, 1e3 * run.max_penetration_m);
  std::printf("truth check     rms |f_contact - (m xdd + b xd + k x)| = %.2e N on MuJoCo's plate state\n", run.truth_model_rms_N);
  std::printf("%-8s %10s %10s %12s %12s  %s\n", "method", "rms_N", "max_N", "render_rms_N", "render_max_N",
              "per segment: [t0 s] max_N conv_s k_rel_err");
  for (int m = 0; m < contact::kMethods; ++m) {
    const auto& mm = run.metrics[m];
    std::printf("%-8s %10.3f %10.3f %12.3f %12.3f ", contact::kMethodNames[m], mm.rms_error_N, mm.max_error_N,
                mm.render_rms_error_N, mm.render_max_error_N);
    for (const auto& s : mm.segments)
      std::printf(" [%.1f] %.2f %s %.3f", s.t_start_s, s.max_error_N,
                  s.convergence_s < 0 ? "never" : format_double(std::round(s.convergence_s * 1000) / 1000).c_str(),
                  s.param_rel_error[2]);
    std::printf("\n");
  }
  std::printf("affRLS          %ld detected change%s\n", run.affrls_change_events, run.affrls_change_events == 1 ? "" : "s");
  std::printf("wind-up guards  %ld updates; guard limited forgetting in %ld (EWRLS) / %ld (affRLS); BSLS held %ld solves\n",
              run.estimator_updates, run.ewrls_guard_steps, run.affrls_guard_steps, run.bsls_held_solves);
  std::printf("wall time       %.2f s\n", run.wall_s);

  if (!args.flag("no-plot")) {
    const std::filesystem::path script = source_root() / "scripts" / "plot_estimates.py";
    const std::string cmd = "/usr/bin/python3 " + shell_quote(script.string()) + " " + shell_quote(out.string());
    if (std::system(cmd.c_str()) != 0) throw RuntimeError("plotting failed: " + cmd);
    std::printf("plot            %s\n", (out / "estimates.png").string().c_str());
  }
  return 0;
}

PCAVR_COMMAND("estimate", "identify a contact's mass-damper-spring parameters: EWRLS vs BSLS vs affRLS",
              "usage: pcavr estimate SCENARIO.yaml --out DIR [--set key.path=value]... [--no-plot]\n\n"
              "Runs a contact scenario (config/contact/contact_*.yaml): the arm presses the MDS plate of\n"
              "scenes/contact_cell.xml with a scripted press plus multi-sine, the scenario's events change\n"
              "m, b, k mid-run, and EWRLS, block-wise sliding LS and affRLS (paper 001 eq. 14-18) estimate\n"
              "[m b k] from the encoder displacement and the wrist F/T force. Writes in DIR:\n"
              "  estimates.csv   per 1 ms: truth, measurements, each method's predicted force, m b k and\n"
              "                  rendered force, affRLS's lambda\n"
              "  metrics.json    per method: RMS/max force error (N), rendered-force error, and per segment\n"
              "                  (onset and each event) convergence time (k within 5 %) and parameter errors\n"
              "  scenario.yaml   the resolved scenario\n"
              "  estimates.png   estimated forces and errors (like paper 001 Fig. 12), via\n"
              "                  /usr/bin/python3 scripts/plot_estimates.py (skipped with --no-plot)\n\n"
              "  --set K=V     override a scenario value, e.g. --set estimators.affrls.window=20\n",
              run_estimate);

}  // namespace
}  // namespace pcavr::app
