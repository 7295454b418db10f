#include "ahtsim/tools/fit_animation.h"

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/report/animation_page.h"
#include "ahtsim/report/html_page.h"
#include "ahtsim/tools/identify_tool.h"

namespace ahtsim::tools {

std::string fit_animations_html(const identify::Identification& id, const identify::IdentificationResult& r) {
  if (id.objective == identify::ObjectiveKind::kMarkerDistance || r.fit.starts.empty()) return "";
  const identify::SimulationObjective objective = prepare_objective(id);
  std::string h = "<h2>Motion at the first start and at the optimum</h2>\n<p>The torso follows the measured base motion (" +
                  report::escape_html(r.base_motion) +
                  "); the neck and head are simulated with each parameter set. The measured channels are in the charts above.</p>\n"
                  "<script>" + report::animation_script() + "</script>\n";
  const struct {
    const char* id;
    const char* what;
    std::vector<double> theta;
  } runs[] = {{"first", "first start", r.fit.starts[0].start}, {"optimum", "optimum", r.fit.best_start().fitted}};
  for (const auto& run : runs) {
    const Model model = objective.model_with(run.theta);
    const identify::SimulatedChannels sim = objective.simulate(run.theta);
    if (!sim.run.ok) throw Error(id.origin + ": the simulation at the " + run.what + " failed again for its animation: " + sim.run.failure);
    std::string values;
    for (size_t k = 0; k < run.theta.size() && k < r.parameters.size(); ++k)
      values += fmt::format("{}{} = {:.6g}", values.empty() ? "" : ", ", r.parameters[k], run.theta[k]);
    report::AnimationInput in;
    in.model = &model;
    in.series = &sim.run.series;
    in.events = report::animation_events(sim.run);
    in.max_frames = 1500;
    in.caption = fmt::format("At the {}: {}.", run.what, values);
    h += "<h3>" + report::escape_html(std::string("At the ") + run.what) + "</h3>\n" + report::animation_html(run.id, in);
  }
  return h;
}

}  // namespace ahtsim::tools
