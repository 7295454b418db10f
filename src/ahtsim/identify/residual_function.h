#pragma once
// The vector-valued function a least-squares fit minimises: θ (p parameters) → r (m
// residuals), objective F = Σ r_i² (SPEC §9's objectives are all of this form; see
// identify/simulation_objective.h). Each evaluation of the simulation objective is a full
// forward simulation, so implementations must be safe to call from several threads at once.
#include <string>
#include <vector>

namespace ahtsim::identify {

class ResidualFunction {
 public:
  virtual ~ResidualFunction() = default;
  virtual int parameter_count() const = 0;
  virtual int residual_count() const = 0;
  /// Fills `residuals` (size residual_count()). Returns false when θ cannot be evaluated
  /// (the integrator failed); the solver then treats the step as unacceptable.
  /// Thread-safe: const, no shared mutable state.
  virtual bool evaluate(const std::vector<double>& theta, std::vector<double>& residuals) const = 0;
};

}  // namespace ahtsim::identify
