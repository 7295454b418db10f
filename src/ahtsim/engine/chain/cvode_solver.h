#pragma once
// Thin glue to SUNDIALS CVODE (Debian libsundials-dev 6.4): variable-order BDF with Newton
// iteration and a dense direct linear solver, for a system ẏ = f(t, y) given by an
// OdeSystem. No physics here. One CvodeSolver per run (CVODE's memory is its state).
//
// Error control: CVODE's weighted RMS norm with rtol = accuracy and atol = accuracy on
// every component (the chain state is angles in rad and rates in rad/s), the same
// relative-accuracy meaning as Simbody's setAccuracy().
//
// Second-order systems (q̇ = v, v̇ = a(t, q, v)): the Jacobian is J = [[0, I], [A_q, A_v]],
// with its upper half exact and A_q, A_v from the system (acceleration_jacobian(); by
// default forward differences of a, 2n evaluations, as CVODE's own difference quotient
// would spend), and the Newton matrix I − γJ is solved by its Schur complement
// S = I − γA_v − γ²A_q (an n × n LU instead of a 2n × 2n one):
//     S x_v = b_v + γ A_q b_q,   x_q = b_q + γ x_v.
// A system may give the blocks in mass-matrix form instead (mass_matrix_jacobian()): M(q)
// and R_q = M A_q, R_v = M A_v, when it has M and the residual's derivatives at hand but
// M⁻¹ only by a solve per column. The Schur complement is then factored as
// M S = M − γR_v − γ²R_q, and (M S) x_v = M b_v + γ R_q b_q: the same Newton step, with
// one n × n product more per solve and no M⁻¹ at all.
// The Newton system is formed by a CVODE linear-system function (CVodeSetLinSysFn), so
// CVODE never copies or scales a 2n × 2n matrix; it still decides when A_q and A_v are
// re-evaluated and when only γ changed.
#include <memory>
#include <string>

namespace ahtsim {
struct SolverStats;
}

namespace ahtsim::chain {

class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int dimension() const = 0;
  /// ẏ = f(t, y); return 0 on success, > 0 for a recoverable failure (CVODE retries with a
  /// smaller step), < 0 to abort.
  virtual int rhs(double t, const double* y, double* ydot) = 0;
  /// True when y = (q, v) with q̇ = v (a second-order system of dimension 2n). The solver
  /// then uses the structured Newton matrix below instead of a dense 2n × 2n one.
  virtual bool is_second_order() const { return false; }
  /// Second-order systems: A_q = ∂a/∂q and A_v = ∂a/∂v (a the lower half of f) at (t, y),
  /// column-major n × n with leading dimension `ld`; f = f(t, y). `y_work` and `f_work`
  /// are scratch vectors of dimension(). The default is forward differences of rhs()
  /// with CVODE's increments; a system may override it with something cheaper.
  virtual int acceleration_jacobian(double t, const double* y, const double* f, double* A_q, double* A_v, int ld,
                                    double* y_work, double* f_work);
  /// True when the system gives its Jacobian blocks in mass-matrix form
  /// (mass_matrix_jacobian) rather than acceleration_jacobian.
  virtual bool jacobian_in_mass_matrix_form() const { return false; }
  /// Second-order systems in mass-matrix form: M(q) (symmetric positive definite) and
  /// R_q = M ∂a/∂q, R_v = M ∂a/∂v at (t, y), column-major n × n with leading dimension `ld`;
  /// f = f(t, y). Return codes as rhs().
  virtual int mass_matrix_jacobian(double /*t*/, const double* /*y*/, const double* /*f*/, double* /*M*/, double* /*R_q*/,
                                   double* /*R_v*/, int /*ld*/) {
    return -1;
  }
  /// The most steps CVODE may take with one Jacobian (CVodeSetJacEvalFrequency); 0 for
  /// CVODE's default (51). A system whose Jacobian is cheap may ask for fresher ones.
  virtual long jacobian_reuse_steps() const { return 0; }
};

struct CvodeStats {
  long steps = 0, rhs_evaluations = 0, jacobian_evaluations = 0, jacobian_rhs_evaluations = 0;
  long error_test_failures = 0, nonlinear_convergence_failures = 0;
};

/// Adds a run's CVODE counts to its reported statistics (run_result.h): steps attempted
/// include the failed ones, realizations the Jacobian's evaluations of f.
void add_cvode_stats(const CvodeStats& cvode, SolverStats& stats);

class CvodeSolver {
 public:
  CvodeSolver(OdeSystem& system, double accuracy, long max_steps_per_call);
  ~CvodeSolver();
  CvodeSolver(const CvodeSolver&) = delete;
  CvodeSolver& operator=(const CvodeSolver&) = delete;

  /// (Re)starts the integration at (t0, y0), never integrating past t_stop.
  void start(double t0, const double* y0, double t_stop);
  /// One internal step toward t_stop; returns the new time. Throws ahtsim::Error on failure.
  double step();
  /// The solution at t within the last step (CVODE's interpolant), into y.
  void interpolate(double t, double* y) const;
  /// CVODE's interpolated derivative ẏ at t within the last step, into ydot. At a step end
  /// it equals f(t, y) to within the Newton iteration's tolerance (not exactly).
  void derivative(double t, double* ydot) const;
  /// The solution at the current time.
  const double* state() const;
  double time() const { return t_; }
  /// Statistics accumulated over every start().
  CvodeStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  double t_ = 0.0;
};

}  // namespace ahtsim::chain
