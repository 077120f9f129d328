// The tracking runs of [T 2.6.1] without contact: the cascade controller (elements/cascade.h)
// with a prescribed ring target on the linkage stand-in of bearing_plant.h, feedback
// linearisation [T Table 2.4] or the PID [T Table 2.3], without or with a rotating disturbance
// force of contact size on the ring [T Figs. 2.15, 2.19]. Shared by the Catch2 test
// "tracking of a 50 Hz circle of 0.4 mm" (test_cascade.cpp) and the tool
// controller/tools/tracking_circle.cpp, which writes the same runs to HDF5 for the figure of
// docs/validation.md.
//
//   (TR1) r_a,d(t) = R (cos w t, sin w t),  w = 2 pi 50 Hz,  R = 0.4 mm          [T Table 2.2]
//   (TR2) F_d(t) = -F_dist r_a,d(t) / R   on the ring centre (a contact force on the ring points
//         from its centre to the rotor, i.e. to -e for the ring at +e)
//   (TR3) per actuator j, over the controller's samples t_k >= t_end - T_w:
//         rms_j = sqrt(mean(e_j^2)), peak_j = max |e_j|, e_j = x_j,d - x_j (the sample's target
//         and measured actuator coordinate), F_peak,j = max |F_j| (the actuator force:
//         k_i,lin i_j of the stand-in's ideal actuators, the magnetic force (AB1) on the rig's
//         linkage), amplitude_j = max |x_j,d|
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "controller/bearing_model.h"
#include "elements/cascade.h"
#include "tests/controller/bearing_plant.h"

namespace rubsim::test {

constexpr double kCircleOmega = 2.0 * M_PI * 50.0;  ///< (TR1) 50 Hz [rad/s] [T Table 2.2]
constexpr double kCircleRadius = 0.4e-3;            ///< (TR1) 0.4 mm [m] [T Table 2.2]
constexpr double kContactSizeDisturbance = 50.0;    ///< (TR2) F_dist of the test [N]

/// (TR1): the ring target at time t [s]: position [m], velocity [m/s], acceleration [m/s^2].
control::RingTarget tracking_circle(double t);

/// The plant of a tracking run.
enum class TrackingPlant {
  kStandIn,     ///< the 2-DOF linkage stand-in with ideal actuators (bearing_plant.h), `model`
  kRigLinkage,  ///< the rig's five-body linkage with its electromagnetic actuators
                ///< (elements/active_bearing.h, default ActiveBearingParameters), the controller
                ///< on its bearing_model() and the (AB6) current map fitted to its actuators
};

/// One tracking run.
struct TrackingRun {
  TrackingPlant plant = TrackingPlant::kStandIn;
  control::ActuatorLaw law = control::ActuatorLaw::kFeedbackLinearisation;
  double F_dist = 0.0;  ///< (TR2) amplitude of the rotating disturbance [N]; 0: none
  double dt = 5e-5;     ///< engine step [s]; T_c = 2e-4 s must be a multiple
  double t_end = 0.3;   ///< [s]
  double window = 0.2;  ///< T_w of (TR3): statistics over the last `window` [s] (10 periods);
                        ///< window >= t_end: every sample, the first at t = 0 included
  /// The plant's and the controller's model (kStandIn only; kRigLinkage computes its own).
  control::BearingModel model = asymmetric_bearing_model();
  std::function<void(control::CascadeOptions&)> tweak;  ///< changes to the controller; empty: none
  /// HDF5 file (engine/output.h, docs/hdf5-layout.md) with one row per controller sample
  /// (output interval T_c), at t = 0 and after every sample; empty: no file.
  std::string output_path;
  std::string description;  ///< stored as the root attribute `rubsim model` of the file
};

/// (TR3) of one run, and the current commands of every sample.
struct TrackingStats {
  Eigen::Vector2d rms = Eigen::Vector2d::Zero();        ///< RMS of e = q_d - q per actuator [m]
  Eigen::Vector2d peak = Eigen::Vector2d::Zero();       ///< peak |e| [m]
  Eigen::Vector2d F_peak = Eigen::Vector2d::Zero();     ///< peak |F| of the actuators [N]
  Eigen::Vector2d amplitude = Eigen::Vector2d::Zero();  ///< peak |q_d| [m]
  double i_peak = 0.0;                                  ///< peak |i| over both actuators [A]
  long samples = 0;                                     ///< samples in the window
  std::vector<double> i;  ///< i60, i61 at every sample, from t = 0 [A]
};

/// Runs the circle (TR1) on the plant of `run.plant` (make_bearing_plant with `run.model` as plant
/// and controller model, or the rig's linkage) and returns (TR3). Throws std::invalid_argument naming the quantity for
/// t_end <= 0, window <= 0, F_dist < 0 or a window without a sample; ModelError from the build
/// (e.g. T_c not a multiple of dt); std::runtime_error for trouble with the output file.
TrackingStats track(const TrackingRun& run);

/// The `[tracking]` line of a run: rms and peak error per actuator [um], peak force [N].
std::string tracking_line(const std::string& what, const TrackingStats& r);

}  // namespace rubsim::test
