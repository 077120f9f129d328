// The drive [T 2.2.3, Fig. 2.5]: a motor inertia J_M coupled to the shaft's torsion at one node
// by a torsional coupling c_K, d_K, driven by a speed PID on the motor torque (target
// `rubsim_rotor_element`).
//
//   (D1) J_M phi_M'' = M_M - M_K,    M_K = c_K (phi_M - phi_R) + d_K (phi_M' - phi_R')   [T 2.68]
//   (D2) the shaft node's torsion receives M_R = M_K                                      [T 2.69]
//   (D3) M_M = PID(Omega_ref - Omega_M) sampled at T_c and held (controller/pid.h (C1)-(C4),
//        limited to |M_M| <= torque_max), Omega_M = Omega(t) + phi_M'
//
// phi_M and phi_R are deviations from the nominal spin angle gamma(t) = int Omega of the rotor's
// speed profile (rotor_element.h): the drive carries the torque that deviations need (friction
// torques from contacts, load steps), while the nominal run-up follows Omega(t) kinematically, as
// the rotor's own torsion does. Replace the rig's torsion spring to ground (Bearing::k_phi,
// d_phi at the drive node) by the drive, or the shaft is held twice.
//
// The motor is one more coordinate of the rotor's linear body (with_drive), so the coupling is
// part of the body's K and D and the Moreau-Jean scheme treats it implicitly like the shaft: a
// stiff coupling on the light torsion DOF of a shaft node does not limit dt. (An explicit
// coupling force between two bodies would: sqrt(c_K / J_node) dt is far above 1 for FE nodes.)
//
// Use:   LinearRotor x = with_drive(constrained_rotor(rotor), p);
//        RotorHandle h = add_rotor(b, "rotor", rotor, x, Omega);
//        DriveHandle d = add_drive(b, h, "drive", p);
#pragma once

#include <string>

#include "controller/pid.h"
#include "engine/model_builder.h"
#include "rotor/linear_rotor.h"
#include "rotor/model/rotor_element.h"

namespace rubsim::rotor {

struct DriveParameters {
  int node = 0;              ///< rotor node the coupling acts on
  double J_M = 1e-3;         ///< motor inertia [kg m^2] (chosen: a small servo motor)
  double c_K = 5000.0;       ///< coupling stiffness [N m/rad]
  double d_K = 2.0;          ///< coupling damping [N m s/rad]
  PidGains pid{0.5, 20.0, 0.0, 5.0, 2e-4};  ///< speed PID on the motor torque: K_P [N m s/rad],
                                            ///< K_I [N m/rad], K_D [N m s^2/rad], v_max =
                                            ///< torque_max [N m], T_c [s]
  bool controlled = true;    ///< false: no controller, M_M = 0 (free two-inertia system)
};

/// What add_drive created.
struct DriveHandle {
  int motor_coordinate = -1;  ///< local coordinate of phi_M in the rotor body
  int motor_frame = -1, shaft_frame = -1;
  int torque_signal = -1;   ///< M_M [N m]
  int speed_sensor = -1;    ///< Omega_M - Omega(t) = phi_M' [rad/s]
  int coupling = -1;        ///< force element index of the coupling (output: M_K, twist)
  int controller = -1;      ///< -1 when not controlled
};

/// The coordinates of `linear` with the motor angle phi_M appended (coordinate n_x, no physical
/// rotor DOF): M += J_M, K and D += the coupling c_K, d_K between phi_M and the torsion phi of
/// parameters.node (its coordinate). Throws std::invalid_argument naming the drive if the node's
/// torsion is not a physical coordinate or a parameter is inadmissible.
LinearRotor with_drive(const LinearRotor& linear, const DriveParameters& parameters);

/// (D3) and the frames, signal and sensor for a rotor added with with_drive coordinates.
/// Throws std::invalid_argument naming the drive.
DriveHandle add_drive(ModelBuilder& b, const RotorHandle& rotor, const std::string& name,
                      const DriveParameters& parameters);

/// The coupling torque (D1), (D2) for output and sensors (its forces are in the body's K and D:
/// add_h adds nothing).
class TorsionalCoupling : public ForceElement {
 public:
  TorsionalCoupling(std::string name, int frame_motor, int frame_shaft, double c_K, double d_K);
  std::string name() const override { return name_; }
  void add_h(const Model&, const Data&, Eigen::VectorXd&) const override {}
  void validate(const Model& model) const override;
  /// No frame kinematics: it reads the frames' DOF indices and Data::u (ForceElement::frames_read).
  bool frames_read(std::vector<int>& frames) const override {
    (void)frames;
    return true;
  }
  std::vector<std::string> output_labels() const override;
  void output(const Model& model, const Data& data, double* values) const override;
  /// Twist phi_M - phi_R [rad] and its rate [rad/s] at the state of data.
  void twist(const Model& model, const Data& data, double& angle, double& rate) const;

 private:
  std::string name_;
  int frame_motor_, frame_shaft_;
  double c_K_, d_K_;
};

}  // namespace rubsim::rotor
