#include "ahtsim/engine/chain/cvode_solver.h"

#include <dlfcn.h>

#include <cfloat>
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "ahtsim/engine/chain/cvode_vector_ops.h"
#include "ahtsim/engine/run_result.h"
#include "ahtsim/error.h"

namespace ahtsim::chain {
namespace {

// Why CVODE is loaded with dlopen: Simbody's libSimTKmath bundles the N_Vector code of an
// old SUNDIALS (for its CPodes) and exports it under the same names (N_VNew_Serial,
// N_VLinearSum, ...) as SUNDIALS 6, and both libraries call those functions through their
// PLT. Linked normally, CVODE 6 would run Simbody's old, incompatible vector code (and
// crash: its linear solver never gets created) or, with the other link order, Simbody's
// CPodes would run CVODE 6's. Loading libsundials_cvode.so.6 (Debian libsundials-cvode6,
// which holds CVODE with its own serial vector, dense matrix and dense solver) with
// RTLD_LOCAL | RTLD_DEEPBIND keeps each library bound to its own symbols. The headers give
// the prototypes; this table is filled once and never changes.
//
// AddressSanitizer refuses RTLD_DEEPBIND (its runtime stops the process: the library would
// bypass its malloc interceptors). Under ASan CVODE is loaded instead into a link namespace
// of its own (dlmopen(LM_ID_NEWLM)), with its own libc and libm: there it sees only its own
// N_Vector symbols, which is what DEEPBIND gives. Every object CVODE allocates is freed by
// CVODE (N_VDestroy, SUNMatDestroy, CVodeFree, ...) and every buffer ahtsim hands it
// (N_VMake_Serial) stays ahtsim's, so the two mallocs never meet; CVODE's own code is not
// instrumented in either case (Debian's library).
#if defined(__SANITIZE_ADDRESS__)
#define AHTSIM_CVODE_OWN_NAMESPACE 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AHTSIM_CVODE_OWN_NAMESPACE 1
#endif
#endif
struct CvodeApi {
#define AHTSIM_CVODE_FUNCTIONS(X)                                                              \
  X(SUNContext_Create) X(SUNContext_Free) X(N_VNew_Serial) X(N_VMake_Serial) X(N_VDestroy)      \
  X(N_VGetArrayPointer) X(N_VSetArrayPointer) X(SUNDenseMatrix) X(SUNMatDestroy)                \
  X(SUNLinSol_Dense) X(SUNLinSolFree) X(CVodeCreate) X(CVodeInit) X(CVodeReInit)                \
  X(CVodeSetUserData) X(CVodeSStolerances) X(CVodeSetLinearSolver) X(CVodeSetMaxNumSteps)       \
  X(CVodeSetStopTime) X(CVode) X(CVodeGetDky) X(CVodeGetNumSteps) X(CVodeGetNumRhsEvals)        \
  X(CVodeGetNumJacEvals) X(CVodeGetNumLinRhsEvals) X(CVodeGetNumErrTestFails)                   \
  X(CVodeGetNumNonlinSolvConvFails) X(CVodeGetReturnFlagName) X(CVodeFree)                    \
  X(CVodeSetLinSysFn) X(SUNLinSolNewEmpty) X(SUNLinSolFreeEmpty) X(N_VEnableFusedOps_Serial)         \
  X(CVodeSetJacEvalFrequency)
#define AHTSIM_DECLARE(f) decltype(&::f) f = nullptr;
  AHTSIM_CVODE_FUNCTIONS(AHTSIM_DECLARE)
#undef AHTSIM_DECLARE
  std::string error;
};

CvodeApi load_cvode() {
  CvodeApi api;
#ifdef AHTSIM_CVODE_OWN_NAMESPACE
  void* lib = dlmopen(LM_ID_NEWLM, "libsundials_cvode.so.6", RTLD_NOW | RTLD_LOCAL);
#else
  void* lib = dlopen("libsundials_cvode.so.6", RTLD_NOW | RTLD_LOCAL | RTLD_DEEPBIND);
#endif
  if (!lib) {
    api.error = std::string("cannot load SUNDIALS CVODE (Debian package libsundials-cvode6): ") + dlerror();
    return api;
  }
#define AHTSIM_LOAD(f)                                                                 \
  api.f = reinterpret_cast<decltype(&::f)>(dlsym(lib, #f));                            \
  if (!api.f && api.error.empty()) api.error = "libsundials_cvode.so.6 lacks " #f;
  AHTSIM_CVODE_FUNCTIONS(AHTSIM_LOAD)
#undef AHTSIM_LOAD
  return api;
}

const CvodeApi& cvode() {
  static const CvodeApi api = load_cvode();  // immutable after first use (thread-safe init)
  if (!api.error.empty()) throw Error(api.error);
  return api;
}

// Every vector here is a serial N_Vector (made by N_VNew_Serial or cloned by CVODE from
// one): its data pointer is read from the content directly, without a call through the
// dlopen'ed library on every evaluation.
inline double* data(N_Vector v) { return NV_DATA_S(v); }

// Largest n of a second-order system with the structured solver: the spatial chain engine's
// capacity (kMaxSpatialDof of spatial_model.h; the planar engine needs at most 15).
constexpr int kMaxHalf = 48;

// The structured Newton system of the header comment: A_q and A_v (kept between Jacobian
// evaluations), γ, and the LU factors of S = I − γA_v − γ²A_q with partial pivoting.
// The n × n LU and its triangular solves are written out (Golub & Van Loan Alg. 3.4.1 on
// fixed-capacity storage) rather than Eigen::PartialPivLU because at n ≈ 8 Eigen's
// dynamic-size solve path costs more than the factorization itself, and CVODE solves once
// per Newton iteration (docs/performance.md). Their inner loops are axpys on contiguous
// storage (the elimination on rows of S; γA_q b_q and both substitutions on columns of γA_q,
// L and U, Golub & Van Loan Alg. 3.1.3 and 3.1.4), plain loops that GCC vectorizes at -O3
// without the per-call set-up of Eigen's dynamic-size maps.
struct NewtonSystem {
  int n = 0;
  double gamma = 0.0;
  /// Mass-matrix form (cvode_solver.h): A_q, A_v hold R_q = M A_q, R_v = M A_v, and S is
  /// the factored M S = M − γR_v − γ²R_q.
  bool mass_form = false;
  double A_q[kMaxHalf * kMaxHalf], A_v[kMaxHalf * kMaxHalf];  // column-major, leading dim. kMaxHalf
  double M[kMaxHalf * kMaxHalf];  // the mass matrix in mass-matrix form, column-major
  double S[kMaxHalf][kMaxHalf];  // LU factors, row-major (unit lower L below the diagonal, U on and above)
  double L[kMaxHalf][kMaxHalf];  // L's columns: L[j][i] = S[i][j] for i > j
  double U[kMaxHalf][kMaxHalf];  // U's columns above the diagonal: U[j][i] = S[i][j] for i < j
  double G[kMaxHalf][kMaxHalf];  // γ A_q by columns: G[j][i] = γ A_q(i, j)
  int pivot[kMaxHalf];
  double aq(int i, int j) const { return A_q[i + kMaxHalf * j]; }
  double av(int i, int j) const { return A_v[i + kMaxHalf * j]; }

  // S = I − γA_v − γ²A_q (in mass-matrix form M − γR_v − γ²R_q), factored in place.
  // Returns > 0 when S is singular (CVODE then retries with a smaller step).
  int factor(double g) {
    gamma = g;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        G[j][i] = g * aq(i, j);
        S[i][j] = (mass_form ? M[i + kMaxHalf * j] : i == j ? 1.0 : 0.0) - g * av(i, j) - g * G[j][i];
      }
    for (int k = 0; k < n; ++k) {
      int p = k;
      for (int i = k + 1; i < n; ++i)
        if (std::abs(S[i][k]) > std::abs(S[p][k])) p = i;
      pivot[k] = p;
      if (S[p][k] == 0.0) return 1;
      if (p != k)
        for (int j = 0; j < n; ++j) std::swap(S[k][j], S[p][j]);
      const double inv = 1.0 / S[k][k];
      const double* row_k = S[k];
      for (int i = k + 1; i < n; ++i) {
        const double l = S[i][k] * inv;
        S[i][k] = l;
        double* row_i = S[i];
        for (int j = k + 1; j < n; ++j) row_i[j] -= l * row_k[j];
      }
    }
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) (i < j ? U : L)[j][i] = S[i][j];
    return 0;
  }
  // x = (I − γJ)⁻¹ b for the 2n-vector b = (b_q, b_v); x and b may alias.
  void solve(const double* b, double* x) const {
    double r[kMaxHalf];
    // The products and both substitutions take four columns per pass over r (one load and
    // store of r[i] for four updates); r[i] still sees the columns' updates one at a time.
    int j = 0;
    if (mass_form) {  // r = M b_v + γ R_q b_q
      for (int i = 0; i < n; ++i) r[i] = 0.0;
      for (; j + 4 <= n; j += 4) {
        const double b0 = b[n + j], b1 = b[n + j + 1], b2 = b[n + j + 2], b3 = b[n + j + 3];
        const double *m0 = M + kMaxHalf * j, *m1 = m0 + kMaxHalf, *m2 = m1 + kMaxHalf, *m3 = m2 + kMaxHalf;
        for (int i = 0; i < n; ++i) r[i] = r[i] + b0 * m0[i] + b1 * m1[i] + b2 * m2[i] + b3 * m3[i];
      }
      for (; j < n; ++j) {
        const double bj = b[n + j];
        const double* mj = M + kMaxHalf * j;
        for (int i = 0; i < n; ++i) r[i] += bj * mj[i];
      }
      j = 0;
    } else {  // r = b_v + γ A_q b_q
      for (int i = 0; i < n; ++i) r[i] = b[n + i];
    }
    for (; j + 4 <= n; j += 4) {
      const double b0 = b[j], b1 = b[j + 1], b2 = b[j + 2], b3 = b[j + 3];
      const double *g0 = G[j], *g1 = G[j + 1], *g2 = G[j + 2], *g3 = G[j + 3];
      for (int i = 0; i < n; ++i) r[i] = r[i] + b0 * g0[i] + b1 * g1[i] + b2 * g2[i] + b3 * g3[i];
    }
    for (; j < n; ++j) {
      const double bj = b[j];
      const double* g = G[j];
      for (int i = 0; i < n; ++i) r[i] += bj * g[i];
    }
    for (int k = 0; k < n; ++k) std::swap(r[k], r[pivot[k]]);
    j = 0;  // r = L⁻¹ r, L unit lower triangular
    for (; j + 4 < n; j += 4) {
      const double *l0 = L[j], *l1 = L[j + 1], *l2 = L[j + 2], *l3 = L[j + 3];
      const double r0 = r[j];
      r[j + 1] -= r0 * l0[j + 1];
      const double r1 = r[j + 1];
      r[j + 2] = r[j + 2] - r0 * l0[j + 2] - r1 * l1[j + 2];
      const double r2 = r[j + 2];
      r[j + 3] = r[j + 3] - r0 * l0[j + 3] - r1 * l1[j + 3] - r2 * l2[j + 3];
      const double r3 = r[j + 3];
      for (int i = j + 4; i < n; ++i) r[i] = r[i] - r0 * l0[i] - r1 * l1[i] - r2 * l2[i] - r3 * l3[i];
    }
    for (; j + 1 < n; ++j) {
      const double rj = r[j];
      const double* l = L[j];
      for (int i = j + 1; i < n; ++i) r[i] -= rj * l[i];
    }
    j = n - 1;  // r = U⁻¹ r, by columns from the last
    for (; j >= 3; j -= 4) {
      const double *u0 = U[j], *u1 = U[j - 1], *u2 = U[j - 2], *u3 = U[j - 3];
      const double r0 = r[j] /= S[j][j];
      r[j - 1] -= r0 * u0[j - 1];
      const double r1 = r[j - 1] /= S[j - 1][j - 1];
      r[j - 2] = r[j - 2] - r0 * u0[j - 2] - r1 * u1[j - 2];
      const double r2 = r[j - 2] /= S[j - 2][j - 2];
      r[j - 3] = r[j - 3] - r0 * u0[j - 3] - r1 * u1[j - 3] - r2 * u2[j - 3];
      const double r3 = r[j - 3] /= S[j - 3][j - 3];
      for (int i = 0; i < j - 3; ++i) r[i] = r[i] - r0 * u0[i] - r1 * u1[i] - r2 * u2[i] - r3 * u3[i];
    }
    for (; j >= 0; --j) {
      const double rj = r[j] /= S[j][j];
      const double* u = U[j];
      for (int i = 0; i < j; ++i) r[i] -= rj * u[i];
    }
    for (int i = 0; i < n; ++i) x[i] = b[i] + gamma * r[i], x[n + i] = r[i];
  }
};

// NewtonSystem as a SUNDIALS linear solver: the matrix CVODE passes is unused (the
// linear-system function below has already factored S).
struct SchurSolver {
  static NewtonSystem& of(SUNLinearSolver S) { return *static_cast<NewtonSystem*>(S->content); }
  static SUNLinearSolver_Type type(SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; }
  static SUNLinearSolver_ID id(SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; }
  static int setup(SUNLinearSolver, SUNMatrix) { return SUNLS_SUCCESS; }
  static int solve(SUNLinearSolver S, SUNMatrix, N_Vector x, N_Vector b, realtype) {
    of(S).solve(data(b), data(x));
    return SUNLS_SUCCESS;
  }
  static int free(SUNLinearSolver S) {
    S->content = nullptr;  // the NewtonSystem belongs to the CvodeSolver
    cvode().SUNLinSolFreeEmpty(S);
    return SUNLS_SUCCESS;
  }
  static SUNLinearSolver create(NewtonSystem& system, SUNContext ctx) {
    SUNLinearSolver S = cvode().SUNLinSolNewEmpty(ctx);
    if (!S) throw Error("CVODE: SUNLinSolNewEmpty failed");
    S->content = &system;
    S->ops->gettype = &type;
    S->ops->getid = &id;
    S->ops->setup = &setup;
    S->ops->solve = &solve;
    S->ops->free = &free;
    return S;
  }
};

}  // namespace

void add_cvode_stats(const CvodeStats& s, SolverStats& st) {
  st.steps_taken += s.steps;
  st.steps_attempted += s.steps + s.error_test_failures + s.nonlinear_convergence_failures;
  st.realizations += s.rhs_evaluations + s.jacobian_rhs_evaluations;
  st.jacobian_evaluations += s.jacobian_evaluations;
  st.error_test_failures += s.error_test_failures;
  st.convergence_failures += s.nonlinear_convergence_failures;
}

int OdeSystem::acceleration_jacobian(double t, const double* y, const double* f, double* A_q, double* A_v, int ld,
                                     double* yp, double* fp) {
  const int N = dimension(), n = N / 2;
  for (int i = 0; i < N; ++i) yp[i] = y[i];
  for (int j = 0; j < N; ++j) {
    const double h = std::sqrt(DBL_EPSILON) * std::max(std::abs(y[j]), 1.0);  // CVODE's increment
    yp[j] = y[j] + h;
    const int flag = rhs(t, yp, fp);
    yp[j] = y[j];
    if (flag != 0) return flag;
    double* column = (j < n ? A_q + ld * j : A_v + ld * (j - n));
    for (int i = 0; i < n; ++i) column[i] = (fp[n + i] - f[n + i]) / h;
  }
  return 0;
}

struct CvodeSolver::Impl {
  Impl(OdeSystem& s, double a, long m) : system(s), accuracy(a), max_steps(m) {}
  OdeSystem& system;
  double accuracy;
  long max_steps;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, work = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver LS = nullptr;
  void* mem = nullptr;
  CvodeStats total;  // of finished starts
  bool structured = false;
  long structured_jacobian_rhs = 0;  // CVODE counts the evaluations (jcur), not their f calls

  NewtonSystem newton;

  // CVODE's linear-system function for a second-order system: re-evaluates A_q, A_v when
  // CVODE says the old ones may not be reused (jok false), then factors S for this γ.
  static int linear_system(realtype t, N_Vector yv, N_Vector fy, SUNMatrix, booleantype jok, booleantype* jcur,
                           realtype gamma, void* user, N_Vector tmp1, N_Vector tmp2, N_Vector) {
    auto* self = static_cast<Impl*>(user);
    NewtonSystem& ns = self->newton;
    *jcur = SUNFALSE;
    if (!jok) {
      self->structured_jacobian_rhs += self->system.dimension();
      const int flag = ns.mass_form ? self->system.mass_matrix_jacobian(t, data(yv), data(fy), ns.M, ns.A_q, ns.A_v, kMaxHalf)
                                    : self->system.acceleration_jacobian(t, data(yv), data(fy), ns.A_q, ns.A_v, kMaxHalf,
                                                                         data(tmp1), data(tmp2));
      if (flag != 0) return flag;
      *jcur = SUNTRUE;
    }
    return ns.factor(gamma);
  }

  static int rhs(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    return self->system.rhs(t, data(y), data(ydot));
  }
  CvodeStats current() const {
    CvodeStats s;
    if (!mem) return s;
    long v;
    cvode().CVodeGetNumSteps(mem, &v), s.steps = v;
    cvode().CVodeGetNumRhsEvals(mem, &v), s.rhs_evaluations = v;
    cvode().CVodeGetNumJacEvals(mem, &v), s.jacobian_evaluations = v;
    cvode().CVodeGetNumLinRhsEvals(mem, &v), s.jacobian_rhs_evaluations = v;
    cvode().CVodeGetNumErrTestFails(mem, &v), s.error_test_failures = v;
    cvode().CVodeGetNumNonlinSolvConvFails(mem, &v), s.nonlinear_convergence_failures = v;
    return s;
  }
  void check(int flag, const char* what) const {
    if (flag < 0) throw Error(std::string("CVODE ") + what + " failed: " + cvode().CVodeGetReturnFlagName(flag));
  }
};

CvodeSolver::CvodeSolver(OdeSystem& system, double accuracy, long max_steps)
    : impl_(new Impl(system, accuracy, max_steps)) {
  const int n = system.dimension();
  if (cvode().SUNContext_Create(nullptr, &impl_->ctx) != 0) throw Error("CVODE: cannot create a SUNDIALS context");
  impl_->y = cvode().N_VNew_Serial(n, impl_->ctx);
  cvode().N_VEnableFusedOps_Serial(impl_->y, SUNTRUE);  // fewer passes over short vectors
  use_eigen_vector_operations(impl_->y);                  // cvode_vector_ops.h: inherited by CVODE's clones
  impl_->work = cvode().N_VMake_Serial(n, cvode().N_VGetArrayPointer(impl_->y), impl_->ctx);  // re-pointed by interpolate()
  const bool structured = system.is_second_order() && n % 2 == 0 && n / 2 <= kMaxHalf;
  impl_->structured = structured;
  impl_->newton.n = n / 2;
  impl_->newton.mass_form = structured && system.jacobian_in_mass_matrix_form();
  // The structured solver never reads CVODE's matrix: give it a 1 × 1 placeholder.
  impl_->A = structured ? cvode().SUNDenseMatrix(1, 1, impl_->ctx) : cvode().SUNDenseMatrix(n, n, impl_->ctx);
  impl_->LS = structured ? SchurSolver::create(impl_->newton, impl_->ctx) : cvode().SUNLinSol_Dense(impl_->y, impl_->A, impl_->ctx);
}

CvodeSolver::~CvodeSolver() {
  if (impl_->mem) cvode().CVodeFree(&impl_->mem);
  cvode().SUNLinSolFree(impl_->LS);
  cvode().SUNMatDestroy(impl_->A);
  cvode().N_VDestroy(impl_->work);
  cvode().N_VDestroy(impl_->y);
  cvode().SUNContext_Free(&impl_->ctx);
}

void CvodeSolver::start(double t0, const double* y0, double t_stop) {
  Impl& m = *impl_;
  double* y = cvode().N_VGetArrayPointer(m.y);
  for (int i = 0; i < m.system.dimension(); ++i) y[i] = y0[i];
  if (m.mem) {
    const CvodeStats s = m.current();
    m.total.steps += s.steps, m.total.rhs_evaluations += s.rhs_evaluations;
    m.total.jacobian_evaluations += s.jacobian_evaluations, m.total.jacobian_rhs_evaluations += s.jacobian_rhs_evaluations;
    m.total.error_test_failures += s.error_test_failures, m.total.nonlinear_convergence_failures += s.nonlinear_convergence_failures;
    m.check(cvode().CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
  } else {
    m.mem = cvode().CVodeCreate(CV_BDF, m.ctx);
    if (!m.mem) throw Error("CVODE: CVodeCreate failed");
    m.check(cvode().CVodeInit(m.mem, &Impl::rhs, t0, m.y), "CVodeInit");
    m.check(cvode().CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
    m.check(cvode().CVodeSStolerances(m.mem, m.accuracy, m.accuracy), "CVodeSStolerances");
    m.check(cvode().CVodeSetLinearSolver(m.mem, m.LS, m.A), "CVodeSetLinearSolver");
    if (m.structured) m.check(cvode().CVodeSetLinSysFn(m.mem, &Impl::linear_system), "CVodeSetLinSysFn");
    m.check(cvode().CVodeSetMaxNumSteps(m.mem, m.max_steps), "CVodeSetMaxNumSteps");
    if (const long msbj = m.system.jacobian_reuse_steps(); msbj > 0)
      m.check(cvode().CVodeSetJacEvalFrequency(m.mem, msbj), "CVodeSetJacEvalFrequency");
  }
  m.check(cvode().CVodeSetStopTime(m.mem, t_stop), "CVodeSetStopTime");
  t_ = t0;
}

double CvodeSolver::step() {
  Impl& m = *impl_;
  realtype t = t_;
  const int flag = cvode().CVode(m.mem, t_ + 1.0e6, m.y, &t, CV_ONE_STEP);
  if (flag < 0)
    throw Error("CVODE failed at t = " + std::to_string(t) + " s: " + cvode().CVodeGetReturnFlagName(flag));
  t_ = t;
  return t_;
}

void CvodeSolver::interpolate(double t, double* out) const {
  cvode().N_VSetArrayPointer(out, impl_->work);  // no allocation per call
  impl_->check(cvode().CVodeGetDky(impl_->mem, t, 0, impl_->work), "CVodeGetDky");
}

void CvodeSolver::derivative(double t, double* out) const {
  cvode().N_VSetArrayPointer(out, impl_->work);
  impl_->check(cvode().CVodeGetDky(impl_->mem, t, 1, impl_->work), "CVodeGetDky");
}

const double* CvodeSolver::state() const { return data(impl_->y); }

CvodeStats CvodeSolver::stats() const {
  CvodeStats s = impl_->current(), t = impl_->total;
  if (impl_->structured) t.jacobian_rhs_evaluations += impl_->structured_jacobian_rhs;  // not counted by CVODE
  s.steps += t.steps, s.rhs_evaluations += t.rhs_evaluations, s.jacobian_evaluations += t.jacobian_evaluations;
  s.jacobian_rhs_evaluations += t.jacobian_rhs_evaluations, s.error_test_failures += t.error_test_failures;
  s.nonlinear_convergence_failures += t.nonlinear_convergence_failures;
  return s;
}

}  // namespace ahtsim::chain
