// `ahtsim simulate`: one forward simulation; writes DIR/timeseries.csv, .sto, summary.json.
#include <algorithm>
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "ahtsim/cli/commands.h"
#include "ahtsim/cli/numeric_options.h"
#include "ahtsim/cli/print.h"
#include "ahtsim/engine/engine.h"
#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/io/shaker_file.h"
#include "ahtsim/tools/simulate_animation.h"
#include "ahtsim/tools/simulate_tool.h"

namespace ahtsim::cli {
namespace {

struct SimulateCommandOptions {
  tools::SimulateOptions settings;
  std::string shake = "arc";
  std::string integrator = "cpodes";
  std::optional<std::string> amplitudes;
  std::string base_extend = "none";
  std::vector<std::string> base_columns;
  std::vector<std::string> sets;
  std::string out = "ahtsim-out";
  bool html = false;  ///< also DIR/animation.html (tools/simulate_animation.h)
};

std::pair<std::string, double> parse_set(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw Error("--set " + text + ": expected name=value");
  const std::string name = text.substr(0, eq), value = text.substr(eq + 1);
  const std::optional<double> v = parse_finite(value);
  if (!v) throw Error("--set " + text + ": value '" + value + "' is not a number (a finite one is needed)");
  return {name, *v};
}

// Exactly three finite numbers separated by commas; anything else (empty, a fourth value,
// trailing text) is refused rather than dropped.
std::array<double, 3> parse_amplitudes(const std::string& text) {
  std::vector<std::string> items;
  size_t start = 0;
  for (;;) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (items.size() != 3)
    throw Error(fmt::format("--amplitudes \"{}\": expected exactly three numbers SH,EL,WR (rad), got {} value{}", text,
                            items.size(), items.size() == 1 ? "" : "s"));
  std::array<double, 3> a{};
  for (int i = 0; i < 3; ++i) {
    const std::optional<double> v = parse_finite(items[i]);
    if (!v) throw Error(fmt::format("--amplitudes \"{}\": '{}' is not a finite number (rad)", text, items[i]));
    a[i] = *v;
  }
  return a;
}

// What the run moves the base with, for the progress line.
std::string base_description(const SimulateCommandOptions& o) {
  if (o.settings.still_base) return "still, base held still";
  if (!o.settings.base_csv.empty()) return "measured base motion " + o.settings.base_csv;
  if (!o.settings.base_motion.empty()) return "measured base motion " + o.settings.base_motion;
  // A shaker file with [torque_drive] moves the arm by torques (SPEC §14.1), not by a shake.
  if (io::load_shaker(o.settings.shaker).torque_drive)
    return "torque-driven shaker " + o.settings.shaker + ": its [torque_drive] torques";
  std::string d = "prescribed shake: shaker " + o.settings.shaker + ", " + o.shake + " reference shake";
  if (o.settings.frequency_hz) d += fmt::format(", {:g} Hz", *o.settings.frequency_hz);
  if (o.settings.amplitudes_rad)
    d += fmt::format(", amplitudes {:g}, {:g}, {:g} rad", (*o.settings.amplitudes_rad)[0], (*o.settings.amplitudes_rad)[1],
                     (*o.settings.amplitudes_rad)[2]);
  if (o.settings.phase_rad) d += fmt::format(", phase {:g} rad", *o.settings.phase_rad);
  return d;
}

void run(SimulateCommandOptions& o) {
  o.settings.shake = o.shake == "linear" ? tools::ShakeKind::kLinear : tools::ShakeKind::kArc;
  o.settings.solver.integrator = o.integrator == "rkm" ? IntegratorKind::kRungeKuttaMerson : IntegratorKind::kCpodes;
  if (o.amplitudes) o.settings.amplitudes_rad = parse_amplitudes(*o.amplitudes);
  o.settings.hold_base_after_end = o.base_extend == "hold";
  if (!o.base_columns.empty()) {
    if (o.base_columns.size() == 6) {
      std::array<std::string, 6> c;
      std::copy(o.base_columns.begin(), o.base_columns.end(), c.begin());
      o.settings.spatial_base_columns = c;
    } else if (o.base_columns.size() == 3) {
      o.settings.base_columns = std::array<std::string, 3>{o.base_columns[0], o.base_columns[1], o.base_columns[2]};
    } else {
      throw Error("--base-columns: expected three column names X,Y,PITCH or six TX,TY,TZ,RX,RY,RZ (got " +
                  std::to_string(o.base_columns.size()) + ")");
    }
  }
  for (const auto& s : o.sets) o.settings.sets.push_back(parse_set(s));
  const std::string protocol = base_description(o);
  std::cerr << "simulating " << o.settings.model << " (" << protocol << ") ...\n";
  if (o.settings.solver.integrator == IntegratorKind::kRungeKuttaMerson && o.settings.engine != "chain" &&
      o.settings.engine != "spatial")
    std::cerr << "note: --integrator rkm runs on the Simbody engine (the chain engine integrates with CVODE BDF only); "
                 "this takes seconds rather than milliseconds\n";
  // A run longer than a second shows how far it has got, on either engine.
  const double duration_s = o.settings.duration_s.value_or(5.0);
  bool progress_shown = false;
  o.settings.solver.progress = [&](double time_s, long steps) {
    progress_shown = true;  // settling runs at negative times, up to t = 0 (SPEC §11.1)
    std::cerr << fmt::format("\r  {} t = {:.3f} s of {:g} s, {} steps   ", time_s < 0 ? "settling," : "shaking,", time_s,
                             duration_s, steps)
              << std::flush;
  };
  const tools::SimulateRun run = tools::run_simulate(o.settings);
  if (progress_shown) std::cerr << "\n";
  if (!run.result.ok) throw Error(tools::simulate_failure_message(run, o.sets));
  // The page is made before anything is written, so a failure leaves no half set of outputs.
  const std::string page = o.html ? tools::format_simulate_animation(run) : std::string();
  auto files = tools::write_simulate_outputs(run, o.out);
  if (o.html) {
    files.push_back(o.out + "/animation.html");
    io::write_file_atomically(files.back(), page);
  }
  print_run_summary(std::cout, run);
  for (const auto& f : files) std::cout << "wrote " << f << "\n";
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateCommandOptions>();
  CLI::App* c = app.add_subcommand("simulate", "Simulate one shake (or a measured base motion) and write its outputs");
  c->footer(
      "Examples:\n"
      "  ahtsim simulate --model infant-4.5mo --shake arc --out out/arc\n"
      "  ahtsim simulate --shake linear --frequency 3 --set damping=0.3 --accuracy 1e-7\n"
      "  ahtsim simulate --model my-model.toml --amplitudes 0.26,0.39,0.22 --phase 1.57\n"
      "  ahtsim simulate --base-motion torso_ik.mot --base-columns torso_tx,torso_ty,torso_rz\n"
      "  ahtsim simulate --model double_pendulum.osim --still --head rod2 --duration 2\n"
      "  ahtsim simulate --shaker examples/shakers/torque-harmonic-4.5mo.toml --out out/torque\n"
      "Outputs: DIR/timeseries.csv, DIR/timeseries.sto (OpenSim), DIR/summary.json");
  c->add_option("--model", o->settings.model, "Reference model name (see `ahtsim model list`) or model file")->capture_default_str();
  c->add_option("--shaker", o->settings.shaker, "Shipped shaker name or shaker file (one with [torque_drive] drives the arm by joint torques, SPEC 14.1)")->capture_default_str();
  c->add_option("--shake", o->shake, "Reference shake of the shaker: arc (phase 0) or linear (phase pi)")
      ->check(CLI::IsMember({"arc", "linear"}))->capture_default_str();
  c->add_option("--frequency", o->settings.frequency_hz, "Shaking frequency (Hz), overrides the shake's")->check(CLI::PositiveNumber);
  c->add_option("--amplitudes", o->amplitudes, "Shoulder, elbow, wrist amplitudes SH,EL,WR (rad)");
  c->add_option("--phase", o->settings.phase_rad, "Phase of elbow and wrist relative to the shoulder (rad)");
  c->add_option("--base-csv", o->settings.base_csv, "Measured base pose CSV (time, x, y, pitch) instead of the shaker arm")->check(CLI::ExistingFile);
  c->add_option("--base-motion", o->settings.base_motion,
                "Measured base motion: .csv (time, x, y, pitch) or OpenSim .mot/.sto (e.g. from `ahtsim ik`)")
      ->check(CLI::ExistingFile);
  c->add_option("--base-columns", o->base_columns,
                "Columns of a .mot/.sto base motion for x, y, pitch (default: the ones ending _tx, _ty, _rz); "
                "six names TX,TY,TZ,RX,RY,RZ make it a 6-DOF torso trajectory")
      ->delimiter(',');
  c->add_flag("--base-spatial", o->settings.spatial_base_motion,
              "The --base-motion .mot/.sto is a 6-DOF torso trajectory: columns ending _tx, _ty, _tz, _rx, _ry, _rz "
              "(translations, then body-fixed X-Y-Z angles; SPEC 5.1), prescribed in full on the Simbody engine");
  c->add_option("--base-cutoff", o->settings.base_cutoff_hz,
                "Smoothing-spline cutoff for --base-csv / --base-motion (Hz; SPEC §5.1). The default is an [assumption]: "
                "above manual shaking and its first harmonic (1-5 Hz, thesis Ch. 6), below marker noise; "
                "summary.json's base_motion records the value used")
      ->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--base-extend", o->base_extend,
                "After a measured base motion ends: none (the run must not outlast it) or hold (hold the last pose)")
      ->check(CLI::IsMember({"none", "hold"}))->capture_default_str();
  c->add_flag("--still", o->settings.still_base, "Hold the base at rest instead of shaking it (free motion under gravity)");
  c->add_option("--head", o->settings.head_body, "Body whose kinematics are the outputs (default: the model's head; .osim: last body)");
  c->add_option("--base", o->settings.base_body, "OpenSim models: the body to prescribe, attached to ground (default: ground)");
  c->add_option("--set", o->sets, "Set a model parameter or field: name=value (repeatable)");
  c->add_option("--duration", o->settings.duration_s, fmt::format("Shaking time after settling (s, at most {:g}); default 5", kMaxRunDuration_s))
      ->check(CLI::PositiveNumber);
  c->add_option("--output-step", o->settings.output_step_s, "Output grid step (s)")->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--accuracy", o->settings.solver.accuracy, "Integrator accuracy (relative tolerance)")->check(CLI::Range(1e-14, 0.1))->capture_default_str();
  c->add_option("--integrator", o->integrator, "cpodes (implicit BDF, default) or rkm (Runge-Kutta-Merson)")
      ->check(CLI::IsMember({"cpodes", "rkm"}))->capture_default_str();
  c->add_option("--max-steps", o->settings.solver.max_steps, "Integrator steps allowed in the run, settling included")
      ->check(CLI::Range(1L, 1000000000000L))->capture_default_str();
  c->add_option("--max-wall-time", o->settings.solver.max_wall_time_s, "Wall time allowed for the run (s)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  c->add_option("--engine", o->settings.engine,
                 "auto (a chain engine where the model and base qualify, else Simbody), chain (the planar chain engine, "
                 "or the spatial one for a 3-D model or an off-axis base), spatial (the spatial chain engine, for a 3-D "
                 "or a planar model), or simbody")
      ->check(CLI::IsMember(engine_names()))->capture_default_str();
  c->add_option("--strength", o->settings.strength_factor, "Shaker strength factor for the torque verdict (thesis Appendix E)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  c->add_flag("--neck-load-kinetics", o->settings.kinetics_with_neck_load,
              "Shaker torques with the torso rigid plus the actual neck and head load (impacts included)");
  c->add_option("--out", o->out, "Output directory")->capture_default_str();
  c->add_flag("--html", o->html, "Also write DIR/animation.html: the run's sagittal skeleton animated beside its omega and alpha traces (offline page)");
  c->callback([o] { run(*o); });
}

}  // namespace ahtsim::cli
