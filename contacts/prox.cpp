// Projections (X1)-(X4) of prox.h. Each propagates NaN instead of hiding it: a NaN argument gives
// a NaN result, so that the solver's finiteness check sees it.
#include "contacts/prox.h"

#include <cmath>

namespace rubsim {

// (X1), (X2): inline in prox.h.

// (X3)
Eigen::Vector2d prox_friction_3d(const Eigen::Vector2d& x, double mu, double La_N) {
  const double R = La_N > 0.0 ? mu * La_N : 0.0;
  const double norm = x.norm();
  if (norm <= R) return x;
  return (R / norm) * x;
}

// (X4) inside the cone: x; inside the polar cone {mu |x_T| <= -x_N}: 0; otherwise the nearest
// point of the boundary ray through x_T / |x_T|, with normal part (x_N + mu |x_T|) / (1 + mu^2).
Eigen::Vector3d project_coulomb_cone(const Eigen::Vector3d& x, double mu) {
  const double x_N = x[0];
  const double t = std::hypot(x[1], x[2]);
  if (x_N >= 0.0 && t <= mu * x_N) return x;
  if (mu * t <= -x_N) return Eigen::Vector3d::Zero();
  const double p_N = (x_N + mu * t) / (1.0 + mu * mu);
  const double s = mu * p_N / t;
  return Eigen::Vector3d(p_N, s * x[1], s * x[2]);
}

}  // namespace rubsim
