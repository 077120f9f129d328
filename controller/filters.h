// Discrete first-order low-pass filter, the smoothing of every filtered difference in controller/
// (docs/controller.md):
//
//   (C25) y_k = y_{k-1} + c (x_k - y_{k-1}),   c = 1 - exp(-T_c / tau)   (tau = 0: c = 1)
//
// the exact sampling of tau y' + y = x for x held over a period. A chain of n sections has the
// transfer function H(z) = (c / (z - (1 - c)))^n. Plain numbers, no state of its own.
#pragma once

#include <cmath>

namespace rubsim::control {

constexpr double kPi = 3.14159265358979323846;

/// c of (C25) for period T_c > 0 [s] and time constant tau >= 0 [s].
inline double low_pass_coefficient(double T_c, double tau) {
  return tau > 0.0 ? 1.0 - std::exp(-T_c / tau) : 1.0;
}

/// Time constant [s] of a first-order section with corner frequency f_c [Hz] (0: no filter).
inline double time_constant(double f_c) { return f_c > 0.0 ? 1.0 / (2.0 * kPi * f_c) : 0.0; }

/// One step of (C25) on a scalar or an Eigen vector; returns the new y.
template <class T>
T low_pass(double c, const T& x, T& y) {
  y = y + c * (x - y);
  return y;
}

}  // namespace rubsim::control
