// The rotor as an engine element (target `rubsim_rotor_element`): a built Rotor (shaft.h) in
// linear-body coordinates x (linear_rotor.h: full FE with eliminated DOFs, Craig-Bampton, or
// free-interface modal), plugged into the Model as a spinning linear body
//
//   (R1) M x'' + (D + Omega G) x' + (K + Omega K_c + Omega' N_B) x = T^T (f_u + f_ext)
//
// which the Moreau-Jean theta scheme integrates linear-implicitly: the engine factorises
// Mhat = M + theta dt (D + Omega G) + theta^2 dt^2 (K + Omega K_c) once per speed (S3), so the
// shaft's element frequencies do not limit dt.
//
// (R3) gravity: Options::gravity (set on the builder before add_rotor) acts on the shaft and
// disks as the consistent load T^T M R g (R: unit rigid translations of the nodes in x, y;
// Body::gravity_lin), full and reduced alike; gravity along the axis z is refused (no axial
// DOF). Output columns (Body::q_labels): "node<i> u_x [m]", u_y, beta_x, beta_y [rad],
// theta_z [rad], velocities v_x, v_y [m/s], omega_x, omega_y, omega_z [rad/s]; a modal
// coordinate "mode bending x 2 (123 Hz) eta [-]".
//
// Node frames. Every node whose DOFs are physical coordinates of x (all nodes of the full model,
// the boundary nodes of a Craig-Bampton model) gets a frame "<name>/node<i>" at (0, 0, z_i):
//   translation x, y = u_x, u_y;  small rotations about x, y, z = beta_x, beta_y, phi;
//   `spinning`: its angular velocity includes Omega(t) about its z axis, so a ring contact sees
// the rim speed R (Omega + phi') and the friction torque acts on phi. Contacts, springs, loads
// and sensors attach to these frames.
//
// Spin-locked forcing (one ForceElement per call, allocation-free add_h), spin angle
// gamma(t) = int_0^t Omega, Omega = Omega(t), Omega' = dOmega/dt of the body's spin:
//   (U1, U2) unbalance m e at phase phi_0, Phi = gamma + phi_0                         [T 2.51]
//       f_x = s(t) m e (Omega^2 cos Phi + Omega' sin Phi),  f_y = s(t) m e (Omega^2 sin Phi -
//       Omega' cos Phi)
//   (U3) synchronous load of amplitude F and order k, Phi = k gamma + phi_0 (e.g. the
//        magnetic-bearing exciter [T 4.1.1]): f = s(t) F (cos Phi, sin Phi)
// with a switching shape s(t) (TimeFunction: constant, step at t0 for a sudden unbalance, pulse).
// They act on the node's u_x, u_y through the rows of T, so interior nodes of a reduced model
// are loaded too. The disks' own unbalance (Disk::eccentricity, phase) is added by add_rotor.
// The unbalance angle neglects the torsion phi of the disk (phi << 2 pi).
//
// Other external nodal loads use the engine's ExternalLoad on a node frame (elements/elements.h):
//   constant:         add_force(b, name, frame, F0)                       F0 world [N]
//   switched on at t0: add_force(b, name, frame, F0, M0, step)           step = {kStep, a = 1, t0}
//   pulse:            add_force(..., {kPulse, a = 1, t0, T})
//   rotating at any fixed frequency Omega_F [rad/s]:
//                     add_rotating_force(b, name, frame, F, Omega_F, phase, shape)
//   torque on the torsion DOF: add_force(b, name, frame, 0, (0, 0, M_z))
// (add_rotating_force turns at Omega_F t; for a load locked to a varying spin use (U3)).
#pragma once

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "engine/model.h"
#include "engine/model_builder.h"
#include "engine/time_function.h"
#include "rotor/linear_rotor.h"
#include "rotor/shaft.h"

namespace rubsim::rotor {

/// Options of add_rotor.
struct RotorElementOptions {
  std::vector<int> fixed_dofs;   ///< (full model only) DOFs held at zero, eliminated
  Eigen::VectorXd q0;            ///< initial physical displacements, size n_dofs (empty: 0)
                                 ///< [m, rad]; projected M-orthogonally onto x (to_coordinates)
  Eigen::VectorXd u0;            ///< initial physical velocities, size n_dofs (empty: 0)
  bool disk_unbalance = true;    ///< add (U1, U2) for the disks with m e > 0
  TimeFunction unbalance_shape;  ///< s(t) of the disks' unbalance (default: constant 1)
  std::vector<int> frame_nodes;  ///< nodes that get a frame; empty: every physical node (the
                                 ///< engine evaluates every frame in every step: long shafts
                                 ///< run faster with only the frames they use)
};

/// What add_rotor created.
struct RotorHandle {
  std::string name;
  int body = -1;                ///< index of the linear body in the Model
  std::vector<int> node_frame;  ///< per rotor node: frame index, -1 if the node is not physical
  LinearRotor linear;           ///< the coordinates x (q = T x)
};

/// The physical displacements u_x, u_y [m] of nodes that are not coordinates of a reduced rotor
/// (the disks' interior nodes of a Craig-Bampton model), q = T x row by row: the observer series
/// observers/<rotor>/nodes (columns "node<i> u_x [m]", "node<i> u_y [m]"). add_rotor adds it for
/// every disk node that is not physical in x.
class RotorNodesObserver final : public Observer {
 public:
  struct Node {
    int node = -1;
    std::vector<std::pair<int, double>> wx, wy;  ///< rows of T: (local coordinate, weight)
  };
  RotorNodesObserver(std::string rotor, int body, std::vector<Node> nodes)
      : rotor_(std::move(rotor)), body_(body), nodes_(std::move(nodes)) {}
  std::string name() const override { return rotor_ + "/nodes"; }
  std::vector<ObserverSeries> series(const Model& model) const override;
  std::unique_ptr<ObserverState> make_state(const Model& model) const override;
  void observe(const Model& model, const Data& data, ObserverState& state,
               ObserverRows& rows) const override;

 private:
  std::string rotor_;
  int body_ = -1;
  std::vector<Node> nodes_;
};

/// A spin-locked force element: (U1, U2) unbalances and (U3) synchronous loads on the nodes of a
/// rotor body. add_h allocates nothing.
class RotorSpinForce : public ForceElement {
 public:
  /// One force term: unbalance (amplitude m e [kg m]) or synchronous load (amplitude F [N]).
  struct Term {
    bool unbalance = true;
    double amplitude = 0.0;                      ///< m e [kg m] (unbalance) or F [N] (load)
    double phase = 0.0;                          ///< phi_0 [rad]
    double order = 1.0;                          ///< k (load only): Phi = k gamma + phi_0
    std::vector<std::pair<int, double>> wx, wy;  ///< body-local coordinate and weight T(u_x, .)
  };
  RotorSpinForce(std::string name, int body, std::vector<Term> terms, TimeFunction shape);
  std::string name() const override { return name_; }
  /// No frame: the loads act through the body's coordinates (ForceElement::frames_read).
  bool frames_read(std::vector<int>& frames) const override {
    (void)frames;
    return true;
  }
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override;
  /// Force (f_x, f_y) [N] of term k at time t for the spin of `body` (for checks and output).
  Eigen::Vector2d force(const Model& model, std::size_t k, double t) const;

 private:
  std::string name_;
  int body_;
  std::vector<Term> terms_;
  TimeFunction shape_;
};

/// Adds the full FE rotor (L1, options.fixed_dofs eliminated) spinning at Omega(t) [rad/s], its
/// node frames and the disks' unbalance. Throws std::invalid_argument (bad DOF, state size) naming
/// the rotor; the engine validates the rest at build().
RotorHandle add_rotor(ModelBuilder& b, const std::string& name, const Rotor& rotor,
                      const TimeFunction& Omega, const RotorElementOptions& options = {});

/// Adds the rotor in given coordinates (craig_bampton, modal_rotor, constrained_rotor);
/// options.fixed_dofs must be empty (they are part of `linear`).
RotorHandle add_rotor(ModelBuilder& b, const std::string& name, const Rotor& rotor,
                      const LinearRotor& linear, const TimeFunction& Omega,
                      const RotorElementOptions& options = {});

/// Frame of a node; throws std::invalid_argument if the node has none (interior of a reduced
/// model: make it a boundary node).
int node_frame(const RotorHandle& rotor, int node);

/// (U1, U2) an additional unbalance m e [kg m] at phase [rad] on `node`, switched by shape.
void add_unbalance(ModelBuilder& b, const RotorHandle& rotor, const std::string& name, int node,
                   double m_e, double phase, const TimeFunction& shape = {});

/// (U3) a load of amplitude F [N] rotating with order * gamma + phase on `node`, switched by shape.
void add_synchronous_load(ModelBuilder& b, const RotorHandle& rotor, const std::string& name,
                          int node, double F, double phase, double order = 1.0,
                          const TimeFunction& shape = {});

/// Physical displacements q = T x of the rotor at the state of data (size n_dofs).
Eigen::VectorXd rotor_displacements(const Model& model, const Data& data, const RotorHandle& rotor);
/// One physical DOF of the rotor (e.g. dof_index(node, NodeDof::kUx)) at the state of data.
double rotor_dof(const Model& model, const Data& data, const RotorHandle& rotor, int dof);

}  // namespace rubsim::rotor
