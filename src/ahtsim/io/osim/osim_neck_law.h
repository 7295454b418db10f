#pragma once
// The exponential neck law of SPEC §3.2 (with its C¹ Hermite blend on [−δ, δ] and the
// linear continuation beyond |Bφ| > 40 of SPEC §13) written as one expression in q and qdot
// for an OpenSim ExpressionBasedCoordinateForce, using only what OpenSim's Lepton parser
// and muparser both accept (+ − * / parentheses, exp, min, max, step). With P = (q − θ₀):
//   T = step(P−δ) g_e(P) − step(−P−δ) g_f(−P)
//     + step(P)(1 − step(P−δ)) P(m₀ + P(a₂ + P a₃)) + (1 − step(P))(1 − step(−P−δ)) P(m₀ + P(b₂ + P b₃))
//   g(u) = k (exp(min(B u, 40)) − 1) + k B e⁴⁰ max(u − 40/B, 0),   force = −T − c·qdot
// where the cubics are the Hermite segments of SPEC §3.2 in monomial form (same cubic).
#include <optional>
#include <string>

#include "ahtsim/model/model.h"

namespace ahtsim::io::osim {

std::string exponential_law_expression(const ExponentialLaw& law);
/// The law whose exponential_law_expression() is exactly `expression`, if any.
std::optional<ExponentialLaw> recognise_exponential_law(const std::string& expression);

}  // namespace ahtsim::io::osim
