#include "ahtsim/study/trial_replay.h"

#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/study/sampling.h"

namespace ahtsim::study {

ReplayedTrial replay_trial(const PreparedStudy& p, long index, double output_step_s) {
  ReplayedTrial t;
  t.index = index;
  t.inputs = sample_trial(p.distributions, p.study.seed, static_cast<uint64_t>(index));
  t.model = p.model;
  t.shake = p.base_shake;
  t.drive = p.arm_drive;
  apply_trial_sample(p, index, t.inputs, t.model, t.shake, t.drive);
  Protocol protocol = p.protocol;
  protocol.output_step_s = output_step_s;
  t.run = simulate_trial(p, t.model, t.shake, t.drive, protocol, p.study.solver);
  if (!t.run.ok) throw Error(fmt::format("trial {}: the solver failed on its replay: {}", index, t.run.failure));
  return t;
}

}  // namespace ahtsim::study
