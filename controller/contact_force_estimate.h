// Contact-force estimate from the measured actuator forces and motion through the controller's
// linear bearing model [T 4.1] (the rig's "online determination of the contact force": the
// contact force cannot be measured, the load washers in the actuators can). Solving (BM1) for
// the contact force on the ring and sampling it at T_c (docs/controller.md):
//
//   (C24) F_c(t_{k-1}) = J^-T [ M (q_k - 2 q_{k-1} + q_{k-2}) / T_c^2 + D (q_k - q_{k-2}) / (2 T_c)
//                              + C q_{k-1} - (F_{k-1} + F_k) / 2 ]
//
// with q the measured actuator displacements and F_k the load-washer reading at sample k (the
// force held over (t_{k-1}, t_k] under the zero-order hold). Central differences: the estimate
// refers to t_{k-1} (one period late) and is second order in T_c; for a force held over each
// period the force term is the exact counterpart of the second difference. The result is then
// smoothed by n first-order sections (C25) of corner frequency f_c, the same filter for every term,
// so the filtered estimate is H(z) applied to the true force (the sensor noise of q is amplified
// by 4/T_c^2 in the second difference and needs it).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "controller/bearing_model.h"

namespace rubsim::control {

constexpr int kMaxEstimatorSections = 4;

struct EstimatorParams {
  double cutoff = 300.0;  ///< corner frequency f_c of each filter section [Hz] (0: none)
  int sections = 2;       ///< number n of first-order sections, 0 ... kMaxEstimatorSections
};

/// Throws std::invalid_argument naming `owner` if cutoff < 0 or sections is out of range.
void validate(const EstimatorParams& params, const std::string& owner);

struct EstimatorState {
  Eigen::Vector2d q1 = Eigen::Vector2d::Zero();            ///< q_{k-1} [m]
  Eigen::Vector2d q2 = Eigen::Vector2d::Zero();            ///< q_{k-2} [m]
  Eigen::Vector2d F1 = Eigen::Vector2d::Zero();            ///< F_{k-1} [N]
  long samples = 0;                                        ///< samples taken
  std::array<Eigen::Vector2d, kMaxEstimatorSections> y{};  ///< filter sections [N]
  Eigen::Vector2d raw = Eigen::Vector2d::Zero();           ///< (C24) unfiltered, at t_{k-1} [N]
  Eigen::Vector2d F_c = Eigen::Vector2d::Zero();  ///< filtered estimate [N] (0 until valid)
  bool valid = false;                             ///< three samples seen
};

/// One sample: measured q_k [m] and actuator forces F_k [N]; updates state.raw and state.F_c
/// (the contact force on the ring, bearing-plane components). Allocation-free.
void estimate_contact_force(const BearingModel& model, const EstimatorParams& params, double T_c,
                            const Eigen::Vector2d& q, const Eigen::Vector2d& F_act,
                            EstimatorState& state);

}  // namespace rubsim::control
