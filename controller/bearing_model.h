// The controller's model of the active auxiliary bearing (design section 7): what the cascade
// controller [T 2.3] knows of its plant, in plain numbers. It is filled from the same element
// definitions the simulation uses (elements/active_bearing.h: bearing_model()), so plant and
// controller model cannot silently disagree; perturb_bearing_model() detunes it on purpose for
// robustness studies.
//
// Coordinates: actuator displacements q = (x60, x61) [m] [T 2.58], zero at the concentric
// position; ring centre r_M = (y, z) [m] in the bearing plane relative to the concentric position
// (the engine's world x, y). Linearised at q = 0 [T 2.67]:
//   (BM1) M q'' + D q' + C q = F_act + J^T F_c,     F_act = (F60, F61) [N],  F_c contact force on the ring [N]
//   (BM2) r_M = r(q) (forward kinematics),  q = r^-1(r_M) (inverse kinematics),  J = dr/dq at q = 0
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <functional>

namespace rubsim::control {

struct BearingModel {
  Eigen::Matrix2d M = Eigen::Matrix2d::Identity();  ///< linearised mass matrix [kg]
  Eigen::Matrix2d D = Eigen::Matrix2d::Zero();      ///< linearised damping [N s/m]
  Eigen::Matrix2d C = Eigen::Matrix2d::Zero();      ///< linearised stiffness [N/m] (membranes,
                                                    ///< actuators' negative stiffness k_x excluded
                                                    ///< unless stated by the builder)
  Eigen::Matrix2d J = Eigen::Matrix2d::Identity();  ///< dr_M/dq at the concentric position [-]
  /// (BM2) ring centre from actuator coordinates and back; empty: the linear map J.
  std::function<Eigen::Vector2d(const Eigen::Vector2d&)> forward, inverse;
  double k_i_lin = 190.0;   ///< linear current gain of the actuators [N/A] [T 3.3]
  double i_max = 5.0;       ///< current limit [A]
  double stroke = 1e-3;     ///< stroke limit |x| [m]

  Eigen::Vector2d ring_centre(const Eigen::Vector2d& q) const { return forward ? forward(q) : Eigen::Vector2d(J * q); }
  Eigen::Vector2d actuator_coordinates(const Eigen::Vector2d& r) const {
    return inverse ? inverse(r) : Eigen::Vector2d(J.partialPivLu().solve(r));
  }
};

/// Relative errors of the controller's model against the plant (robustness studies).
struct BearingModelPerturbation {
  double mass = 0.0;       ///< M -> (1 + mass) M
  double damping = 0.0;    ///< D -> (1 + damping) D
  double stiffness = 0.0;  ///< C -> (1 + stiffness) C
  double gain = 0.0;       ///< k_i_lin -> (1 + gain) k_i_lin
};

inline BearingModel perturb_bearing_model(BearingModel m, const BearingModelPerturbation& p) {
  m.M *= 1.0 + p.mass;
  m.D *= 1.0 + p.damping;
  m.C *= 1.0 + p.stiffness;
  m.k_i_lin *= 1.0 + p.gain;
  return m;
}

}  // namespace rubsim::control
