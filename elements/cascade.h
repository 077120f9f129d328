// The cascade controller of the active auxiliary bearing [T 2.3, Fig. 2.6] as a sampled
// rubsim::Controller (engine/control.h), at its own period T_c (5 kHz on the rig [T 3.4]).
// One sample, in order (docs/controller.md):
//
//   1. actuator coordinates q: measured (actuator probes), or from the ring probes through the
//      bearing model's inverse kinematics (BM2); q' by (C12)
//   2. optionally the synchronous component r_1x of the rotor centre (C26) (orbit_filter), which
//      then replaces the measured rotor centre in the trajectory;
//      activation and target trajectory (C15)-(C22) [T 2.5]: ring target r_a,d, r'_a,d, r''_a,d
//      (the yield of (C21a) from the last sample's contact-force estimate and the loop's
//      static compliance J K_q^-1 J^T);
//      or a prescribed target (the tracking runs of [T 2.6.1])
//   3. (C23) actuator target q_d = r^-1(r_a,d), q'_d = J^-1 r'_a,d, q''_d = J^-1 r''_a,d,
//      each |q_d| clamped to the stroke (reported)
//   4. actuator forces: feedback linearisation (C8)-(C11) [T 2.92-2.98] (optionally minus the
//      last contact-force estimate, (C8a); optionally with other poles in contact, (C9a)) or the PID (C13) [T 2.82, Table 2.3] with the
//      integral part held in contact
//   5. currents (C14) [T 3.3]: i = F / k_i,lin + i_c(F, x), clamped to i_max (reported)
//   6. contact-force estimate (C24), (C25) [T 4.1] from the load washers and q
//
// Inputs (the sensors, in this order, given to ModelBuilder::add_controller): see CascadeInput.
// Outputs (the signals the actuator elements read): the current commands i60, i61 [A].
// The controller's model of the plant is a control::BearingModel (controller/bearing_model.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "controller/actuator_control.h"
#include "controller/bearing_model.h"
#include "controller/contact_force_estimate.h"
#include "controller/pid.h"
#include "controller/synchronous_filter.h"
#include "controller/trajectory.h"
#include "engine/control.h"

namespace rubsim::control {

/// Measurement indices of CascadeController (the order of its sensors).
struct CascadeInput {
  enum : int {
    kRotorY = 0,  ///< rotor centre y at the bearing plane [m] (eddy-current probe)
    kRotorZ,      ///< rotor centre z [m]
    kRingY,       ///< ring centre y [m] (eddy-current probe)
    kRingZ,       ///< ring centre z [m]
    kX60,         ///< actuator 60 displacement [m] (ignored with ActuatorCoordinates::kFromRing)
    kX61,         ///< actuator 61 displacement [m] (ignored with ActuatorCoordinates::kFromRing)
    kF60,         ///< actuator 60 force [N] (load washer)
    kF61,         ///< actuator 61 force [N] (load washer)
    kShaftSpeed,  ///< shaft speed Omega [rad/s] (encoder)
    kCount,
  };
};

/// Output indices of CascadeController (the signals it writes).
struct CascadeOutput {
  enum : int {
    kI60 = 0,  ///< current command of actuator 60 [A]
    kI61,      ///< current command of actuator 61 [A]
    kCount,
  };
};

enum class ActuatorLaw {
  kFeedbackLinearisation,  ///< (C8)-(C11) [T 2.4.2] (default)
  kPid,                    ///< (C13) [T 2.4.1]
};

enum class ActuatorCoordinates {
  kMeasured,  ///< q from the actuator displacement probes (default; [T Table A.3])
  kFromRing,  ///< q = r^-1(r_a) from the ring probes (BM2)
};

/// The rotor centre the trajectory (C15)-(C22) sees.
enum class OrbitFilter {
  kOff,          ///< the measured rotor centre (default)
  kSynchronous,  ///< its synchronous (1x) component at the shaft angle (C26)
};

/// PID gains of [T Table 2.3] in SI units: P 600 / 1200 N/mm, I 1000 N/(mm s), D 1.2 / 2.4 N s/mm.
std::array<PidGains, 2> pid_gains_table_2_3();

struct CascadeOptions {
  std::string name = "cascade";  ///< series controllers/<name> in the output
  double T_c = 2e-4;             ///< sample period [s]; equal to the period given to add_controller
  BearingModel model;            ///< the controller's plant model (BM1), (BM2)
  ActuatorLaw law = ActuatorLaw::kFeedbackLinearisation;
  std::array<PolePair, 2> poles{};  ///< per actuator, default -270 +- 50j [T Table 2.4]
  /// (C9a) feedback linearisation's poles while the phase is "contact" (a compliant contact loop;
  /// (C21a) then uses its stiffness); off (default): `poles` in every phase
  bool contact_gains = false;
  std::array<PolePair, 2> contact_poles{};
  GainDesign gain_design = GainDesign::kSampled;
  bool acceleration_feedforward = true;                 ///< f = 1 in (C9)
  /// (C8a) feedback linearisation also cancels the contact-force estimate (C24) of the last
  /// sample: F = (C8) - J^T F_c (a disturbance feedforward; the loop's static yield vanishes, so
  /// (C21a) acts as if off). Feedback linearisation only.
  bool disturbance_feedforward = false;
  std::array<PidGains, 2> pid = pid_gains_table_2_3();  ///< (C13); their T_c is replaced by T_c
  ActuatorCoordinates coordinates = ActuatorCoordinates::kMeasured;
  CurrentCompensation current_compensation;  ///< i_c(F, x) of (C14) [A]; empty: 0
  TrajectoryParams trajectory;
  /// (C26): with kSynchronous the activation and the target follow the 1x component of the
  /// orbit; r_N of (C15) is then the distance of the ring centre from that component's centre
  OrbitFilter orbit_filter = OrbitFilter::kOff;
  SynchronousFilterParams synchronous_filter;  ///< (C26) time constant and sections
  EstimatorParams estimator;
  /// When set, replaces step 2: the ring target at time t (the activation and phases are skipped,
  /// `active` reads 1) — the tracking runs of [T 2.6.1]. Must not allocate.
  std::function<RingTarget(double t)> prescribed_target;
};

/// The controller's state in Data (engine/control.h): every intermediate of the last sample.
struct CascadeState : ControllerState {
  TrajectoryState trajectory;
  SynchronousFilterState orbit_filter;  ///< (C26), updated only with OrbitFilter::kSynchronous
  RingTarget target;                    ///< ring target of the last sample
  std::array<PidState, 2> pid{};
  EstimatorState estimator;
  bool started = false;
  Eigen::Vector2d q = Eigen::Vector2d::Zero();         ///< actuator coordinates used [m]
  Eigen::Vector2d qd = Eigen::Vector2d::Zero();        ///< (C12) [m/s]
  Eigen::Vector2d q_d = Eigen::Vector2d::Zero();       ///< (C23) target [m]
  Eigen::Vector2d qd_d = Eigen::Vector2d::Zero();      ///< [m/s]
  Eigen::Vector2d qdd_d = Eigen::Vector2d::Zero();     ///< [m/s^2]
  Eigen::Vector2d F = Eigen::Vector2d::Zero();         ///< commanded actuator forces [N]
  Eigen::Vector2d i = Eigen::Vector2d::Zero();         ///< current commands (clamped) [A]
  std::array<bool, 2> saturated{{false, false}};       ///< current clamp acted at this sample
  std::array<bool, 2> stroke_clamped{{false, false}};  ///< |q_d| clamped to the stroke
  double Omega = 0.0;                                  ///< measured shaft speed [rad/s]
  double r_measured = 0.0;                             ///< measured |r_r| [m]
  // Counters over the run (reports).
  std::array<long, 2> saturated_samples{{0, 0}};
  long gap_clamp_samples = 0;
  long stroke_clamp_samples = 0;
  long samples = 0;
};

class CascadeController : public Controller {
 public:
  /// Throws std::invalid_argument naming the controller and the parameter.
  explicit CascadeController(CascadeOptions options);

  std::string name() const override { return o_.name; }
  std::unique_ptr<ControllerState> make_state() const override;
  void sample(double t, const double* y, int ny, double* u, int nu,
              ControllerState& state) const override;
  /// Throws ModelError unless ny = CascadeInput::kCount, nu = CascadeOutput::kCount and the period
  /// equals options().T_c.
  void validate(const Model& model, int ny, int nu, double period) const override;
  std::vector<std::string> output_labels() const override;
  void output(const ControllerState& state, double* values) const override;
  /// Activations, the last switch-on and -off times, samples at the current and stroke limits
  /// and with the target clamped to the gap.
  std::string summary(const ControllerState& state) const override;

  const CascadeOptions& options() const { return o_; }
  /// The PD gains (C10) or (C11) in use, per actuator.
  const std::array<PdGains, 2>& gains() const { return gains_; }

 private:
  CascadeOptions o_;
  std::array<PdGains, 2> gains_{};
  std::array<PdGains, 2> contact_gains_{};  ///< (C9a), when options().contact_gains
  Eigen::Matrix2d J_inv_ = Eigen::Matrix2d::Identity();
  Eigen::Matrix2d yield_compliance_ = Eigen::Matrix2d::Zero();  ///< (C21a) J K_q^-1 J^T [m/N]
};

}  // namespace rubsim::control
