#include "ahtsim/tools/identify_tool.h"

#include "ahtsim/io/identification_inputs.h"

namespace ahtsim::tools {

identify::SimulationObjective prepare_objective(const identify::Identification& id) {
  return identify::prepare_objective(id, io::read_identification_inputs(id));
}

identify::IdentificationResult run_identification(const identify::Identification& id,
                                                  const identify::FitProgress& progress, int threads_override) {
  const identify::SimulationObjective o = prepare_objective(id);
  identify::FitOptions s = id.fit;
  if (threads_override > 0) s.threads = threads_override;
  return identify::identify_with(o, s, progress);
}

}  // namespace ahtsim::tools
