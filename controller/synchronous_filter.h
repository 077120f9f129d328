// Synchronous (order-tracking) filter of the measured rotor centre (docs/controller.md, (C26)):
// the 1x component of the orbit at the shaft angle, for the activation and target trajectory
// (C15)-(C22) of the cascade when the orbit carries other components (the drive's 3rd speed
// harmonic of the 40 mm rig [T 4.1.1], a backward whirl) that a synchronous tracker behind the
// actuator loop cannot follow. Complex notation in the bearing plane, r = y + j z:
//
//   (C26) theta_k = theta_{k-1} + T_c (Omega_{k-1} + Omega_k) / 2  (shaft angle, measured Omega)
//         d_k = r_r,k e^(-j theta_k)                                   (demodulation)
//         D_k = H[d]_k: n sections of (C25) with tau                   (low pass, rotating frame)
//         r_1x,k = D_k e^(j theta_k),   r'_1x = e^(j theta) (j Omega D + D'),
//         D' = (D^(n-1) - D^(n)) / tau  (the last section's input and output)
//
// In the stationary frame H is a band pass about +Omega of half-width 1/tau: a component of
// order m (m = -1: backward 1x) is left at |h(j (m - 1) Omega)|, h(s) = 1 / (1 + s tau)^n; a
// change of the 1x amplitude settles as the step response of h (n = 1: 95 % after 3 tau).
// Plain numbers, allocation-free. The sections start at 0 (the rotor at rest): an orbit present
// at the first sample enters through the step response of h, it does not pass at once (which
// would switch the cascade on for any orbit above r_limit at the start).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

namespace rubsim::control {

struct SynchronousFilterParams {
  static constexpr int kMaxSections = 4;
  double tau = 0.02;  ///< time constant of each section [s] (a few revolutions)
  int sections = 1;   ///< n, 1 ... kMaxSections
};

/// Throws std::invalid_argument naming `owner` and the parameter if it is not admissible.
void validate(const SynchronousFilterParams& params, const std::string& owner);

struct SynchronousFilterState {
  bool started = false;
  double theta = 0.0;  ///< shaft angle, wrapped to [-pi, pi] [rad] (0 at the first sample)
  double Omega = 0.0;  ///< shaft speed of the last sample [rad/s]
  /// D^(1) ... D^(n) of (C26) (y: real part, z: imaginary part) [m]
  std::array<Eigen::Vector2d, SynchronousFilterParams::kMaxSections> D{};
  Eigen::Vector2d r_1x = Eigen::Vector2d::Zero();      ///< synchronous component [m]
  Eigen::Vector2d r_1x_dot = Eigen::Vector2d::Zero();  ///< its rate [m/s]
};

/// One sample of (C26) with period T_c [s]: the rotor centre r_r [m] and the shaft speed Omega
/// [rad/s]; returns state.r_1x. Allocation-free.
const Eigen::Vector2d& synchronous_filter_update(const SynchronousFilterParams& params, double T_c,
                                                 const Eigen::Vector2d& r_r, double Omega,
                                                 SynchronousFilterState& state);

}  // namespace rubsim::control
