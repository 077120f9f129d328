// Actuator control of the cascade [T 2.4]: feedback linearisation with pole placement on the
// controller's linear bearing model (BM1), the PID alternative (controller/pid.h), and the
// current command through the actuator force map. Kernels on plain numbers (docs/controller.md).
//
// Feedback linearisation [T 2.92] on M q'' + D q' + C q = F (the model (2.80), contact neglected):
//   (C8)  F = M v + D q' + C q                      (E = M^-1, a = -M^-1 (D q' + C q) in (2.92))
//   (C9)  v = f q''_d - k1 (q' - q'_d) - k0 (q - q_d)   per actuator [T 2.93-2.95]; f = 1 with the
//         acceleration feedforward (default), f = 0 as written in [T 2.94]
//   (C10) continuous design [T 2.98]: k0 = a^2 + b^2, k1 = -2 a   for the poles s = a +- j b
//   (C10a) a real pair a +- b: k0 = a^2 - b^2 (continuous), cos(b T_c) -> cosh(b T_c) in (C11)
//   (C11) sampled design (default): k0, k1 such that the sampled loop, a double integrator under
//         a zero-order hold with v from the backward-difference velocity (C12), has the
//         characteristic polynomial (z^2 - p1 z + p0)(z - z3):
//           p1 = 2 e^(a T_c) cos(b T_c),  p0 = e^(2 a T_c),  z3 = (3 - p1 - p0) / (1 + p1 + p0),
//           k1 = 2 p0 z3 / T_c,  k0 = 2 (2 - p1 - z3 - p0 z3) / T_c^2
//         i.e. the poles exp(s T_c) of [T Table 2.4] exactly, and a fast third pole z3.
//   (C12) q'_k = (q_k - q_{k-1}) / T_c
// Current command [T 3.3, 2.79]:
//   (C14) i = F / k_i,lin + i_c(F, x),  clamped to |i| <= i_max (reported)
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>

#include "controller/bearing_model.h"

namespace rubsim::control {

/// Closed-loop pole pair of one actuator [1/s]: s = a +- j b [T Table 2.4], or, with `real`, the
/// two real poles a + b and a - b ((C10a): an overdamped loop, e.g. the compliant contact loop).
struct PolePair {
  double a = -270.0;  ///< real part [1/s], < 0
  double b = 50.0;    ///< imaginary part (real: half the poles' distance) [1/s], >= 0
  bool real = false;  ///< the pair is a + b, a - b (needs a + b < 0)
};

enum class GainDesign {
  kSampled,     ///< (C11): the sampled loop has the poles exp(s T_c) (default)
  kContinuous,  ///< (C10) [T 2.98]: the continuous loop has the poles s
};

/// PD gains of (C9) for one actuator.
struct PdGains {
  double k0 = 0.0;  ///< [1/s^2]
  double k1 = 0.0;  ///< [1/s]
};

/// (C10) or (C11) for the pole pair and period T_c [s] ((C10a) for a real pair). Throws
/// std::invalid_argument if a >= 0, b < 0, a + b >= 0 for a real pair, or T_c <= 0.
PdGains pd_gains(const PolePair& poles, double T_c, GainDesign design);

/// (C8), (C9): actuator forces [N] from the measured q [m], q' [m/s] and the target q_d, q'_d,
/// q''_d; `feedforward` is f of (C9). Allocation-free.
Eigen::Vector2d feedback_linearisation(const BearingModel& model,
                                       const std::array<PdGains, 2>& gains,
                                       const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                       const Eigen::Vector2d& q_d, const Eigen::Vector2d& qd_d,
                                       const Eigen::Vector2d& qdd_d, bool feedforward);

/// The compensating current i_c(F, x) of [T 3.3] [A] from the desired force F [N] and the
/// actuator displacement x [m] (the polynomial surface of [T 2.79] is built in elements/); it
/// must not allocate.
using CurrentCompensation = std::function<double(double F, double x)>;

struct CurrentCommand {
  Eigen::Vector2d i = Eigen::Vector2d::Zero();    ///< clamped currents i60, i61 [A]
  std::array<bool, 2> saturated{{false, false}};  ///< the clamp |i| <= i_max acted
};

/// (C14) for each actuator; an empty `compensation` counts as i_c = 0.
CurrentCommand current_command(const BearingModel& model, const CurrentCompensation& compensation,
                               const Eigen::Vector2d& F, const Eigen::Vector2d& x);

}  // namespace rubsim::control
