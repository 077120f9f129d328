// Test plants for the cascade controller (elements/cascade.h), built with ModelBuilder:
//   - the linkage stand-in: a 2-DOF linear body q = (x60, x61) with the M, D, C of a
//     control::BearingModel, ring centre r_M = J q (read by custom sensors);
//   - ideal actuators: generalised forces F_j = k_i,lin i_j on DOF j, i_j the current signals the
//     controller writes; their output is the load-washer reading;
//   - optionally a known force F(t) on the ring centre (entering as J^T F), a scripted rotor
//     centre r_r(t), or a Jeffcott rotor (2-DOF linear body) inside the ring with a
//     circle-in-circle contact (then J must be the identity: the ring is a node frame at q).
// All sensors in the order of control::CascadeInput, with optional seeded noise.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>

#include "controller/bearing_model.h"
#include "engine/model.h"

namespace rubsim::test {

/// Ideal current-driven actuators on DOFs 0, 1 of `body`: F_j = k_i signal_j [N]; output F60, F61.
class IdealActuators : public ForceElement {
 public:
  IdealActuators(int body, double k_i, int signal60, int signal61)
      : body_(body), k_i_(k_i), signals_{{signal60, signal61}} {}
  std::string name() const override { return "actuators"; }
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override;
  std::vector<std::string> output_labels() const override { return {"F60 [N]", "F61 [N]"}; }
  void output(const Model& model, const Data& data, double* values) const override;

 private:
  int body_;
  double k_i_;
  std::array<int, 2> signals_;
};

/// A known force F(t) [N] on the ring centre of the linkage `body`: generalised force J^T F.
class RingLoad : public ForceElement {
 public:
  RingLoad(int body, const Eigen::Matrix2d& J, std::function<Eigen::Vector2d(double)> F)
      : body_(body), J_(J), F_(std::move(F)) {}
  std::string name() const override { return "ring load"; }
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override;
  std::vector<std::string> output_labels() const override { return {"F_y [N]", "F_z [N]"}; }
  void output(const Model& model, const Data& data, double* values) const override;
  Eigen::Vector2d force(double t) const { return F_(t); }

 private:
  int body_;
  Eigen::Matrix2d J_;
  std::function<Eigen::Vector2d(double)> F_;
};

/// A Jeffcott rotor at the bearing plane: m r'' + d r' + k r = unbalance, with the unbalance
/// force f(t) F_u (cos Omega t, sin Omega t), f ramped from 0 to 1 over [t_on, t_on + T_ramp] and
/// back to 0 over [t_off, t_off + T_ramp] (a load that arises and goes).
struct JeffcottRotor {
  double m = 2.0;          ///< [kg]
  double k = 2e5;          ///< [N/m]: 50 Hz
  double d = 63.0;         ///< [N s/m]: 5 % damping
  double F_u = 60.0;       ///< unbalance force [N]
  double t_on = 0.02;      ///< [s]
  double t_off = 1e9;      ///< [s]
  double T_ramp = 0.03;    ///< [s]
  double R_disk = 0.02;    ///< disk radius [m] (the ring's is R_disk + delta0)
  double delta0 = 0.3e-3;  ///< clearance [m]
};

struct BearingPlantOptions {
  control::BearingModel plant;   ///< the plant's M, D, C, J, k_i_lin (the controller has its own)
  double dt = 5e-5;              ///< engine step [s]
  double t_end = 0.2;            ///< [s]
  double output_interval = 0.0;  ///< [s] (0: no output rows)
  double T_c = 2e-4;             ///< controller period [s]
  bool delay = false;            ///< computation delay of one period
  Eigen::Vector2d q0 = Eigen::Vector2d::Zero();        ///< initial actuator coordinates [m]
  std::function<Eigen::Vector2d(double)> ring_load;    ///< known ring force [N]; empty: none
  std::function<Eigen::Vector2d(double)> rotor_orbit;  ///< scripted rotor centre [m]; empty: 0
  bool jeffcott = false;  ///< a Jeffcott rotor in the ring instead (J = I)
  JeffcottRotor rotor;
  double Omega = 0.0;    ///< shaft speed [rad/s]: the encoder reading, the unbalance's speed
  double noise_q = 0.0;  ///< std of the displacement probes [m]
  double noise_F = 0.0;  ///< std of the load washers [N]
  double latency = 0.0;  ///< latency of the displacement probes [s] (a multiple of dt)
  /// Model::description: the root attribute `rubsim model` of the output file
  std::string description;
};

struct BearingPlant {
  Model model;
  int linkage = -1;    ///< body index of the linkage stand-in
  int rotor = -1;      ///< body index of the Jeffcott rotor (-1: none)
  int contact = -1;    ///< rotor-ring contact (-1: none)
  int actuators = -1;  ///< force element index of IdealActuators
  int ring_load = -1;  ///< force element index of RingLoad (-1: none)
};

/// The plant with `controller` added at period T_c on the sensors of control::CascadeInput.
BearingPlant make_bearing_plant(const BearingPlantOptions& options,
                                std::shared_ptr<const Controller> controller);

/// A bearing model with asymmetric matrices like [T]'s linkage (actuator 61 carries the ring and
/// the higher load): M, D, C, J chosen for the tests (docs/controller.md section 5).
control::BearingModel asymmetric_bearing_model();

}  // namespace rubsim::test
