#pragma once
// Faster arithmetic for CVODE's short serial vectors (the chain state has 2n ≤ 32 entries).
//
// Why: CVODE spends most of its own time (a large share of a chain run, docs/performance.md) in N_Vector
// operations on these 16-element vectors: linear sums for the Nordsieck prediction, WRMS
// norms for the error and convergence tests, scaled sums for the step completion. Debian's
// nvector_serial runs them as scalar loops behind special-case dispatch. SUNDIALS lets a
// vector carry its own operations table (its documented extension point), and CVODE's
// internal vectors are clones that copy the table; so the serial vector's data layout is
// kept and only the hot operations are replaced by Eigen's vectorised expressions on the
// same memory. Results agree with nvector_serial's to rounding (it factors some special
// cases, e.g. c(x + y) for a linear sum with a = b, and sums norms in another order); they
// are deterministic: no FMA contraction on x86-64's baseline, fixed packet order.
#include <sundials/sundials_nvector.h>

namespace ahtsim::chain {

/// Replaces the hot operations of a serial N_Vector (and of every later clone of it).
void use_eigen_vector_operations(N_Vector v);

}  // namespace ahtsim::chain
