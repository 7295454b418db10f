#pragma once
// Calibration against published outputs (SPEC §9 machinery applied to SPEC §12's numbers):
// the data are published scalar results of named protocols — the peak |ω| and |α| of the
// shaker's arc and linear reference shakes (SPEC §5.2, §11.1; thesis Fig. 6.5) — each with
// the uncertainty with which it can be read off its figure, and the free parameters are
// [assumption] ones (contact sphere radii and centres, the T2–grip offset of SPEC §5.2). The
// residual of target i is r_i = (y_i(θ) − y_i^pub) / σ_i, so F = Σ r² is the weighted
// objective of Eq. 3.2 with one "sample" per published number, and the fit, the multi-start,
// the bounds and the identifiability (Eq. 5.3, linearised intervals) are those of
// identify/fit.h and identify/identifiability.h.
//
// A parameter is a model parameter name or field path (model/fields.h), or `shaker.<key>` for
// a shaker-arm value (only `shaker.base_above_grip_m`, the T2–grip offset, is [assumption]
// among them). The problem is read by io/calibration_file.h.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ahtsim/engine/engine.h"
#include "ahtsim/identify/fit.h"
#include "ahtsim/identify/identifiability.h"
#include "ahtsim/identify/identification.h"
#include "ahtsim/identify/residual_function.h"
#include "ahtsim/model/model.h"
#include "ahtsim/shaker/arm.h"

namespace ahtsim::identify {

/// The protocols whose published results can be targets: the shaker's reference shakes.
enum class CalibrationProtocol { kArcShake, kLinearShake };
std::string to_string(CalibrationProtocol protocol);

/// One published scalar result.
struct CalibrationTarget {
  CalibrationProtocol protocol = CalibrationProtocol::kArcShake;
  PeakId quantity = PeakId::kAngularVelocity;  ///< a peak quantity (engine/outputs.h)
  double value = 0.0;                          ///< the published value, in the quantity's unit
  double sigma = 1.0;                          ///< its uncertainty (σ of the residual), same unit
  std::string source;                          ///< where it is published, and how σ was read
};

struct Calibration {
  std::string name;
  std::string origin;                 ///< the file it was read from
  std::string model;                  ///< reference model name or model file
  std::string shaker = "adult-male-50th";
  std::vector<std::pair<std::string, double>> sets;  ///< fixed changes before fitting
  std::string engine = "auto";
  double accuracy = 1e-6;             ///< integrator relative tolerance
  double duration_s = 5.0;            ///< shaking time of each protocol (SPEC §11.1)
  std::vector<CalibrationTarget> targets;
  std::vector<FreeParameter> parameters;
  FitOptions fit;
  int starts() const;
  std::vector<double> start(int s) const;
};

/// θ → the model (and shaker arm) with θ applied → one simulation per protocol the targets
/// name → r_i = (peak_i − value_i) / σ_i.
class CalibrationObjective final : public ResidualFunction {
 public:
  int parameter_count() const override { return static_cast<int>(calibration_.parameters.size()); }
  int residual_count() const override { return static_cast<int>(calibration_.targets.size()); }
  bool evaluate(const std::vector<double>& theta, std::vector<double>& residuals) const override;

  /// The simulated value of every target at θ (NaN where a run failed).
  std::vector<double> simulated(const std::vector<double>& theta) const;
  Model model_with(const std::vector<double>& theta) const;
  shaker::ShakerArm arm_with(const std::vector<double>& theta) const;
  const Calibration& calibration() const { return calibration_; }
  const std::string& engine_note() const { return engine_note_; }

  friend CalibrationObjective prepare_calibration(const Calibration& c, const Model& model, const shaker::ShakerArm& arm);

 private:
  CalibrationObjective() = default;
  Calibration calibration_;
  Model model_;                        ///< with the fixed sets applied
  shaker::ShakerArm arm_;
  std::vector<std::vector<int>> fields_;  ///< model fields per parameter (empty for shaker.*)
  std::vector<int> arm_field_;            ///< per parameter: 0 none, 1 base_above_grip_m
  std::shared_ptr<const Engine> engine_;
  std::string engine_note_;
  SolverOptions solver_;
  Protocol protocol_;
};

/// Checks everything (parameter names, targets, bounds; one run at the first start) and
/// throws ahtsim::Error naming the file and field.
CalibrationObjective prepare_calibration(const Calibration& c, const Model& model, const shaker::ShakerArm& arm);

struct CalibrationResult {
  FitResult fit;
  Identifiability identifiability;
  std::vector<double> first_values;   ///< the targets' simulated values at the first start
  std::vector<double> fitted_values;  ///< at the optimum
  std::vector<double> spread_percent; ///< per parameter, over the starts that reached the optimum
  int starts_at_optimum = 0;
};

/// Fits from every start and assesses the optimum: H = 2JᵀJ measures (Eq. 5.3) and, the
/// targets' σ being their standard deviations, the linearised covariance C = (JᵀJ)⁻¹ (s² = 1,
/// not F/(m − p): a calibration has as few targets as published numbers, often m = p), its
/// 95 % intervals θ̂ ± 1.96 √C_jj and correlations; a singular JᵀJ gives infinite intervals.
CalibrationResult calibrate(const CalibrationObjective& objective, const FitProgress& progress = nullptr);

}  // namespace ahtsim::identify
