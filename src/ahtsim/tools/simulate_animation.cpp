#include "ahtsim/tools/simulate_animation.h"

#include <filesystem>

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/io/atomic_file.h"
#include "ahtsim/report/html_page.h"
#include "ahtsim/version.h"

namespace ahtsim::tools {

report::AnimationInput simulate_animation_input(const SimulateRun& run) {
  const RunResult& r = run.result;
  report::AnimationInput in;
  in.model = &run.model;
  in.series = &r.series;
  // The arm is drawn where it moved the base: its sinusoids or its torques (SPEC §5.2, §14.1).
  if (run.arm && (run.shake || run.arm_drive)) {
    shaker::ArmGeometry g;
    for (int i = 0; i < 3; ++i) g.length_m[i] = run.arm->segments[i].length_m;
    g.neutral_pose_rad = run.arm->neutral_pose_rad;
    g.base_above_grip_m = run.arm->base_above_grip_m;
    in.arm = g;
  }
  in.events = report::animation_events(r);
  in.caption = fmt::format("{} — {}", run.model.name, r.base_motion);
  return in;
}

std::string format_simulate_animation(const SimulateRun& run) {
  const RunResult& r = run.result;
  using report::escape_html;
  std::string intro = fmt::format(
      "Model <b>{}</b> ({}); {}. Engine {} ({}), {} accuracy {:g}; settling {:g} s, shaking {:g} s, output step {:g} s. "
      "Peak |ω| {:.4g} rad/s at {:.4f} s, peak |α| {:.4g} rad/s² at {:.4f} s, max contact force {:.4g} N. ahtsim {}.",
      escape_html(run.model.name), escape_html(run.model_origin), escape_html(r.base_motion), escape_html(r.engine),
      escape_html(run.engine_note), escape_html(r.stats.integrator), r.stats.accuracy, run.protocol.settle_duration_s,
      run.protocol.duration_s, run.protocol.output_step_s, r.peaks[PeakId::kAngularVelocity].value,
      r.peaks[PeakId::kAngularVelocity].time_s, r.peaks[PeakId::kAngularAcceleration].value,
      r.peaks[PeakId::kAngularAcceleration].time_s, r.peaks[PeakId::kContactForce].value, kVersion);
  std::string params;
  for (const auto& p : run.model.parameters) params += fmt::format("{}{} = {:g} {}", params.empty() ? "" : ", ", p.name, p.value, p.unit);
  if (!params.empty()) intro += "<br>Parameters: " + escape_html(params) + ".";
  std::string overrides;
  for (const Override& o : run.overrides) overrides += (overrides.empty() ? "" : ", ") + o.field + " = " + fmt::format("{:g}", o.value);
  if (!overrides.empty()) intro += "<br>Given in place of the model's or shaker's: " + escape_html(overrides) + ".";
  if (!r.ok) intro += "<br><b>The run failed:</b> " + escape_html(r.failure) + " (the animation shows what was recorded).";
  return report::format_animation_page("ahtsim simulate: " + run.model.name, intro, simulate_animation_input(run));
}

std::string write_simulate_animation(const SimulateRun& run, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory (" + ec.message() + ")");
  const std::string path = dir + "/animation.html";
  io::write_file_atomically(path, format_simulate_animation(run));
  return path;
}

}  // namespace ahtsim::tools
