#include "ahtsim/engine/chain/cvode_vector_ops.h"

#include <cmath>

#include <Eigen/Core>

#include <nvector/nvector_serial.h>

namespace ahtsim::chain {
namespace {

using Map = Eigen::Map<Eigen::VectorXd>;

Map map(N_Vector v) { return Map(NV_DATA_S(v), NV_LENGTH_S(v)); }

void linear_sum(realtype a, N_Vector x, realtype b, N_Vector y, N_Vector z) { map(z) = a * map(x) + b * map(y); }
void constant(realtype c, N_Vector z) { map(z).setConstant(c); }
void product(N_Vector x, N_Vector y, N_Vector z) { map(z) = map(x).cwiseProduct(map(y)); }
void quotient(N_Vector x, N_Vector y, N_Vector z) { map(z) = map(x).cwiseQuotient(map(y)); }
void scale(realtype c, N_Vector x, N_Vector z) { map(z) = c * map(x); }
void absolute(N_Vector x, N_Vector z) { map(z) = map(x).cwiseAbs(); }
void inverse(N_Vector x, N_Vector z) { map(z) = map(x).cwiseInverse(); }
void add_constant(N_Vector x, realtype b, N_Vector z) { map(z) = map(x).array() + b; }
realtype max_norm(N_Vector x) { return NV_LENGTH_S(x) > 0 ? map(x).cwiseAbs().maxCoeff() : 0.0; }
realtype minimum(N_Vector x) { return map(x).minCoeff(); }
realtype weighted_square_sum(N_Vector x, N_Vector w) { return map(x).cwiseProduct(map(w)).squaredNorm(); }
realtype wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(weighted_square_sum(x, w) / static_cast<double>(NV_LENGTH_S(x)));
}
// z = Σ c_i x_i
int linear_combination(int k, realtype* c, N_Vector* x, N_Vector z) {
  Map out = map(z);
  if (x[0] == z) {
    if (c[0] != 1.0) out *= c[0];
  } else {
    out = c[0] * map(x[0]);
  }
  for (int i = 1; i < k; ++i) out += c[i] * map(x[i]);
  return 0;
}
// z_i = a_i x + y_i
int scale_add_multi(int k, realtype* a, N_Vector x, N_Vector* y, N_Vector* z) {
  const Map xx = map(x);
  for (int i = 0; i < k; ++i) map(z[i]) = a[i] * xx + map(y[i]);
  return 0;
}

}  // namespace

void use_eigen_vector_operations(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = &linear_sum;
  ops->nvconst = &constant;
  ops->nvprod = &product;
  ops->nvdiv = &quotient;
  ops->nvscale = &scale;
  ops->nvabs = &absolute;
  ops->nvinv = &inverse;
  ops->nvaddconst = &add_constant;
  ops->nvmaxnorm = &max_norm;
  ops->nvmaxnormlocal = &max_norm;
  ops->nvmin = &minimum;
  ops->nvminlocal = &minimum;
  ops->nvwrmsnorm = &wrms_norm;
  ops->nvwsqrsumlocal = &weighted_square_sum;
  ops->nvlinearcombination = &linear_combination;
  ops->nvscaleaddmulti = &scale_add_multi;
}

}  // namespace ahtsim::chain
