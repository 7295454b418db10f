#pragma once
// A generalized force given as an expression in q and qdot (OpenSim
// ExpressionBasedCoordinateForce), compiled once with muparser. OpenSim parses the same
// text with Lepton; the subset both accept is documented in model.h (ExpressionForce).
// Lepton's step(x) (1 for x ≥ 0, else 0) is defined here for muparser.
#include <memory>
#include <string>

namespace ahtsim::laws {

class CompiledExpression {
 public:
  /// Throws ahtsim::Error naming `origin`, the position and the reason when the text does
  /// not parse or uses a variable other than q and qdot.
  CompiledExpression(const std::string& expression, const std::string& origin);
  ~CompiledExpression();
  CompiledExpression(const CompiledExpression&) = delete;
  CompiledExpression& operator=(const CompiledExpression&) = delete;
  /// The expression's value (N·m or N). Not thread-safe: one instance per simulation.
  double operator()(double q, double qdot) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ahtsim::laws
