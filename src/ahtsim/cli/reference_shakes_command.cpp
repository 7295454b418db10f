// `ahtsim reference-shakes`: the deterministic 4.5-month arc and linear shakes of thesis
// Fig. 6.5 (SPEC §12), side by side with the thesis's numbers. The main job of the quick
// start until the Monte Carlo study exists.
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "ahtsim/cli/commands.h"
#include "ahtsim/cli/print.h"
#include "ahtsim/error.h"
#include "ahtsim/injury/metric_thresholds.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::cli {
namespace {

struct ReferenceOptions {
  tools::SimulateOptions settings;
  std::string out = "ahtsim-out/reference-shakes";
};

// Published peaks of thesis Fig. 6.5 for the 4.5-month model (SPEC §12), for comparison only.
struct Published {
  const char* shake;
  tools::ShakeKind kind;
  double omega_rad_per_s, alpha_rad_per_s2;
};
constexpr Published kThesisFig65[] = {{"arc", tools::ShakeKind::kArc, 42.0, 6000.0},
                                      {"linear", tools::ShakeKind::kLinear, 27.0, 3800.0}};

void run(const ReferenceOptions& o) {
  std::vector<tools::SimulateRun> runs;
  for (const auto& pub : kThesisFig65) {
    tools::SimulateOptions s = o.settings;
    s.shake = pub.kind;
    std::cerr << fmt::format("simulating {} {} shake ...\n", s.model, pub.shake);
    runs.push_back(tools::run_simulate(s));
    if (!runs.back().result.ok) throw Error(std::string(pub.shake) + " shake: the integrator failed: " + runs.back().result.failure);
  }
  // Written only once both shakes ran: a failed or limited second shake leaves nothing behind.
  for (size_t i = 0; i < runs.size(); ++i) {
    tools::write_simulate_outputs(runs[i], o.out + "/" + kThesisFig65[i].shake);
    print_run_summary(std::cout, runs[i]);
    std::cout << "\n";
  }
  std::cout << "Reference shakes (2 Hz, mid-range amplitudes; thesis Fig. 6.5, SPEC §12):\n";
  std::cout << fmt::format("  {:<7} {:>12} {:>10} {:>14} {:>10} {:>12} {:>10}\n", "shake", "|omega| rad/s", "thesis",
                           "|alpha| rad/s2", "thesis", "contact N", "steps");
  for (size_t i = 0; i < runs.size(); ++i) {
    const RunResult& r = runs[i].result;
    std::cout << fmt::format("  {:<7} {:>12.2f} {:>10.0f} {:>14.0f} {:>10.0f} {:>12.2f} {:>10}\n", kThesisFig65[i].shake,
                             r.peaks[PeakId::kAngularVelocity].value, kThesisFig65[i].omega_rad_per_s,
                             r.peaks[PeakId::kAngularAcceleration].value, kThesisFig65[i].alpha_rad_per_s2,
                             r.peaks[PeakId::kContactForce].value, r.stats.steps_taken);
  }
  std::cout << "Injury criteria (SPEC §14.2) beside their published thresholds:\n";
  std::cout << fmt::format("  {:<24} {:>14} {:>14}   {}\n", "criterion", "arc", "linear", "published threshold");
  for (const PeakQuantity& q : peak_quantities()) {
    if (!injury::is_injury_criterion(q.id)) continue;
    const auto thr = injury::metric_threshold_of(q.id);
    std::cout << fmt::format("  {:<24} {:>14.{}f} {:>14.{}f}   {}\n", q.text_label, runs[0].result.peaks[q.id].value, q.decimals,
                             runs[1].result.peaks[q.id].value, q.decimals,
                             thr ? fmt::format("{} {:g} ({})", thr->what, thr->value, thr->source) : std::string("none in SPEC §14.2"));
  }
  std::cout << "  " << injury::metric_caveat() << "\n";
  std::cout << "Model geometry is partly assumed (SPEC §11.1), so agreement is expected in magnitude and trend.\n";
  std::cout << "Outputs: " << o.out << "/{arc,linear}/{timeseries.csv,timeseries.sto,summary.json}\n";
}

}  // namespace

void add_reference_shakes_command(CLI::App& app) {
  auto o = std::make_shared<ReferenceOptions>();
  CLI::App* c = app.add_subcommand("reference-shakes",
                                   "Run the 4.5-month arc and linear reference shakes and compare with the thesis");
  c->add_option("--model", o->settings.model, "Model")->capture_default_str();
  c->add_option("--accuracy", o->settings.solver.accuracy, "Integrator accuracy")->check(CLI::Range(1e-14, 0.1))->capture_default_str();
  c->add_option("--max-steps", o->settings.solver.max_steps, "Integrator steps allowed in each shake, settling included")
      ->check(CLI::Range(1L, 1000000000000L))->capture_default_str();
  c->add_option("--max-wall-time", o->settings.solver.max_wall_time_s, "Wall time allowed for each shake (s)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--out", o->out, "Output directory")->capture_default_str();
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
