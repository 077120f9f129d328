// Proximal-point (projection) operators of the set-valued contact laws, MBSim notation
// (proxCN, proxCT2D, proxCT3D). Each is the Euclidean projection onto a closed convex set:
//
//   (X1) prox_R+(x)        = max(x, 0)                               normal cone law [T 5.11]
//   (X2) prox_C(La_N)(x)   = clamp(x, -mu La_N, mu La_N)             planar Coulomb  [T 5.12]
//   (X3) prox_C(La_N)(x)   = x                if |x| <= mu La_N                      [T 5.13]
//                            mu La_N x / |x|  otherwise              spatial Coulomb disk
//   (X4) P_cone(x)         projection onto the Coulomb cone {|x_T| <= mu x_N} (fclib measure)
#pragma once

#include <Eigen/Core>

namespace rubsim {

/// (X1) projection onto [0, inf). Inline: the prox sweeps call it per row and iteration.
inline double prox_normal(double x) { return x < 0.0 ? 0.0 : x; }
/// (X2) projection onto the interval [-mu La_N, mu La_N]; La_N < 0 is treated as 0. Inline.
inline double prox_friction_2d(double x, double mu, double La_N) {
  const double R = La_N > 0.0 ? mu * La_N : 0.0;
  if (x > R) return R;
  if (x < -R) return -R;
  return x;
}
/// (X3) projection onto the disk of radius mu La_N; La_N < 0 is treated as 0.
Eigen::Vector2d prox_friction_3d(const Eigen::Vector2d& x, double mu, double La_N);
/// (X4) projection of (x_N, x_T1, x_T2) onto the second-order cone {|x_T| <= mu x_N}.
Eigen::Vector3d project_coulomb_cone(const Eigen::Vector3d& x, double mu);

}  // namespace rubsim
