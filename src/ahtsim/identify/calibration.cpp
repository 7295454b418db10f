#include "ahtsim/identify/calibration.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <fmt/format.h>

#include "ahtsim/error.h"
#include "ahtsim/identify/identification_run.h"
#include "ahtsim/model/fields.h"
#include "ahtsim/model/validate.h"
#include "ahtsim/shaker/arm_motion.h"

namespace ahtsim::identify {
namespace {

constexpr const char* kShakerPrefix = "shaker.";

}  // namespace

std::string to_string(CalibrationProtocol p) { return p == CalibrationProtocol::kArcShake ? "arc" : "linear"; }

int Calibration::starts() const {
  size_t n = 1;
  for (const auto& p : parameters) n = std::max(n, p.starts.size());
  return static_cast<int>(n);
}

std::vector<double> Calibration::start(int s) const {
  std::vector<double> out;
  for (const auto& p : parameters) out.push_back(p.starts.size() == 1 ? p.starts[0] : p.starts[static_cast<size_t>(s)]);
  return out;
}

Model CalibrationObjective::model_with(const std::vector<double>& theta) const {
  Model m = model_;
  std::vector<std::pair<int, double>> assign;
  for (size_t j = 0; j < fields_.size(); ++j)
    for (int f : fields_[j]) assign.emplace_back(f, theta[j]);
  set_fields(m, assign);
  return m;
}

shaker::ShakerArm CalibrationObjective::arm_with(const std::vector<double>& theta) const {
  shaker::ShakerArm a = arm_;
  for (size_t j = 0; j < arm_field_.size(); ++j)
    if (arm_field_[j] == 1) a.base_above_grip_m = theta[j];
  return a;
}

std::vector<double> CalibrationObjective::simulated(const std::vector<double>& theta) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> out(calibration_.targets.size(), nan);
  Model model;
  try {
    model = model_with(theta);
    validate(model, calibration_.origin);  // a geometry the model rejects is an unacceptable step
  } catch (const Error&) {
    return out;
  }
  const shaker::ShakerArm arm = arm_with(theta);
  for (CalibrationProtocol p : {CalibrationProtocol::kArcShake, CalibrationProtocol::kLinearShake}) {
    bool needed = false;
    for (const auto& t : calibration_.targets) needed |= t.protocol == p;
    if (!needed) continue;
    const shaker::ShakeSinusoids& shake = p == CalibrationProtocol::kArcShake ? arm.arc_shake : arm.linear_shake;
    RunResult run;
    try {
      run = engine_->run(model, shaker::ShakerArmMotion(arm, shake), protocol_, solver_);
    } catch (const Error&) {
      continue;
    }
    if (!run.ok) continue;
    for (size_t i = 0; i < calibration_.targets.size(); ++i)
      if (calibration_.targets[i].protocol == p) out[i] = run.peaks[calibration_.targets[i].quantity].value;
  }
  return out;
}

bool CalibrationObjective::evaluate(const std::vector<double>& theta, std::vector<double>& r) const {
  const std::vector<double> y = simulated(theta);
  r.resize(y.size());
  for (size_t i = 0; i < y.size(); ++i) {
    r[i] = (y[i] - calibration_.targets[i].value) / calibration_.targets[i].sigma;
    if (!std::isfinite(r[i])) return false;
  }
  return true;
}

CalibrationObjective prepare_calibration(const Calibration& c, const Model& model, const shaker::ShakerArm& arm) {
  CalibrationObjective o;
  o.calibration_ = c;
  o.model_ = model;
  o.arm_ = arm;
  if (c.targets.empty()) throw Error(c.origin + ": targets: give at least one [[targets]] entry");
  if (c.parameters.empty()) throw Error(c.origin + ": parameters: give at least one [[parameters]] entry");
  for (size_t i = 0; i < c.targets.size(); ++i) {
    const auto& t = c.targets[i];
    if (!(t.sigma > 0) || !std::isfinite(t.sigma))
      throw Error(fmt::format("{}: targets[{}].sigma = {:g}: must be a positive finite number", c.origin, i, t.sigma));
    if (!std::isfinite(t.value)) throw Error(fmt::format("{}: targets[{}].value: not a finite number", c.origin, i));
  }
  for (const auto& [name, value] : c.sets) {
    try {
      set_value(o.model_, name, value);
    } catch (const Error& e) {
      throw Error(c.origin + ": set." + name + ": " + e.what());
    }
  }
  const int starts = c.starts();
  for (size_t j = 0; j < c.parameters.size(); ++j) {
    const FreeParameter& p = c.parameters[j];
    const std::string where = fmt::format("{}: parameters[{}] ({})", c.origin, j, p.name);
    if (!(p.lower < p.upper)) throw Error(fmt::format("{}: lower = {:g} must be below upper = {:g}", where, p.lower, p.upper));
    if (p.starts.empty() || (p.starts.size() != 1 && static_cast<int>(p.starts.size()) != starts))
      throw Error(fmt::format("{}: starts: give one value or {} (as many as the longest list)", where, starts));
    for (double s : p.starts)
      if (!(s >= p.lower && s <= p.upper)) throw Error(fmt::format("{}: start {:g} lies outside [{:g}, {:g}]", where, s, p.lower, p.upper));
    if (p.name.rfind(kShakerPrefix, 0) == 0) {
      if (p.name != "shaker.base_above_grip_m")
        throw Error(where + ": the only shaker parameter a calibration can free is shaker.base_above_grip_m (the T2–grip offset, "
                    "SPEC §5.2 [assumption])");
      o.fields_.emplace_back();
      o.arm_field_.push_back(1);
      continue;
    }
    try {
      o.fields_.push_back(field_indices(o.model_, p.name));
    } catch (const Error& e) {
      throw Error(where + ": " + e.what());
    }
    o.arm_field_.push_back(0);
  }
  EngineChoice choice = choose_engine(c.engine, o.model_, IntegratorKind::kCpodes, c.origin + ": [solver] engine =");
  o.engine_ = std::move(choice.engine);
  o.engine_note_ = choice.note;
  o.solver_.accuracy = c.accuracy;
  o.solver_.validate();
  o.protocol_ = Protocol::for_model(o.model_, c.duration_s);
  o.protocol_.output_step_s = c.duration_s;  // peaks only: they are taken at every integrator step
  o.protocol_.validate();
  const std::vector<double> first = o.simulated(c.start(0));
  for (size_t i = 0; i < first.size(); ++i)
    if (!std::isfinite(first[i]))
      throw Error(fmt::format("{}: the {} shake at the first start failed (targets[{}])", c.origin, to_string(c.targets[i].protocol), i));
  return o;
}

CalibrationResult calibrate(const CalibrationObjective& o, const FitProgress& progress) {
  const Calibration& c = o.calibration();
  std::vector<std::vector<double>> starts;
  for (int s = 0; s < c.starts(); ++s) starts.push_back(c.start(s));
  std::vector<double> lower, upper;
  for (const auto& p : c.parameters) lower.push_back(p.lower), upper.push_back(p.upper);
  CalibrationResult out;
  out.fit = fit_least_squares(o, starts, lower, upper, c.fit, progress);
  const std::vector<double>& best = out.fit.best_start().fitted;
  // The targets' σ are their standard deviations, so the covariance is C = (JᵀJ)⁻¹ (s² = 1,
  // computed here). The identifiability routine (Eq. 5.3 measures) needs m > p: zero rows
  // leave JᵀJ, and so H and its measures, unchanged.
  const long m = out.fit.jacobian.rows(), p = out.fit.jacobian.cols();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(std::max(m, p + 1), p);
  J.topRows(m) = out.fit.jacobian;
  std::vector<double> r = out.fit.residuals;
  r.resize(static_cast<size_t>(J.rows()), 0.0);
  out.identifiability = assess_identifiability(J, r, best);
  Identifiability& id = out.identifiability;
  const Eigen::MatrixXd JtJ = out.fit.jacobian.transpose() * out.fit.jacobian;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(JtJ);
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::MatrixXd C = Eigen::MatrixXd::Constant(p, p, std::numeric_limits<double>::quiet_NaN());
  if (lu.isInvertible()) C = lu.inverse();
  for (long j = 0; j < p; ++j) {
    const double se = lu.isInvertible() && C(j, j) >= 0 ? std::sqrt(C(j, j)) : inf;
    id.standard_errors[j] = se;
    id.ci95_lower[j] = best[j] - 1.96 * se;
    id.ci95_upper[j] = best[j] + 1.96 * se;
    for (long k = 0; k < p; ++k) id.correlation(j, k) = C(j, k) / std::sqrt(C(j, j) * C(k, k));
  }
  id.residual_variance = 1.0;
  out.first_values = o.simulated(starts[0]);
  out.fitted_values = o.simulated(best);
  for (const ParameterSpread& sp : spread_over_starts(out.fit)) out.spread_percent.push_back(sp.spread_percent);
  for (const auto& st : out.fit.starts) out.starts_at_optimum += reached_optimum(out.fit, st) ? 1 : 0;
  return out;
}

}  // namespace ahtsim::identify
