// Tiny engine models with a rotor for the rotor-element tests (no mocks of physics).
#pragma once

#include <Eigen/SparseLU>
#include <string>

#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/step.h"
#include "rotor/model/rig_models.h"
#include "rotor/model/rotor_element.h"
#include "rotor/rigs.h"

namespace rubsim::test {

/// The 12 mm rig rotor with a drive coupling (default: that of the rig scenarios,
/// RigModelOptions) [N m/rad, N m s/rad].
inline rotor::Rotor rig12_rotor(double max_element_length = 0.0, double k_drive = -1.0,
                                double d_drive = -1.0) {
  rotor::RigData rig = rotor::rig_12mm_shaft();
  if (max_element_length > 0.0) rig.max_element_length = max_element_length;
  rotor::RotorDefinition def = rotor::rig_definition(rig);
  const rotor::RigModelOptions defaults;
  const rotor::Rotor plain = rotor::build_rotor(def);
  const int drive = rotor::rig_nodes(rig, plain).bearing_drive;
  for (rotor::Bearing& b : def.bearings)
    if (b.node == drive) {
      b.k_phi = k_drive >= 0.0 ? k_drive : defaults.k_drive;
      b.d_phi = d_drive >= 0.0 ? d_drive : defaults.d_drive;
    }
  return rotor::build_rotor(def);
}

/// Rotor (full FE or given coordinates) spinning at Omega [rad/s] with a fixed ring of clearance
/// `clearance` around node `disk_node` (disk radius R), friction mu, restitution e, and a force
/// F0 (world) on the disk node shaped by `push`.
struct RubModel {
  Model model;
  rotor::RotorHandle rotor;
  int disk_frame = -1, contact = -1;
};

inline RubModel rub_model(const rotor::Rotor& rotor, const rotor::LinearRotor& coordinates,
                          int disk_node, double R, double clearance, double Omega, double mu,
                          double e, const Eigen::Vector3d& F0, const TimeFunction& push,
                          const Options& options) {
  ModelBuilder b;
  b.options() = options;
  RubModel m;
  m.rotor = rotor::add_rotor(b, "rotor", rotor, coordinates, rotor::constant_speed(Omega));
  m.disk_frame = rotor::node_frame(m.rotor, disk_node);
  const int ring =
      b.add_frame("ring", -1, Eigen::Vector3d(0.0, 0.0, rotor.z[static_cast<size_t>(disk_node)]));
  m.contact = add_ring_contact(b, "rub", m.disk_frame, ring, R, R + clearance,
                               FrictionKind::kPlanar, mu, e);
  add_force(b, "push", m.disk_frame, F0, Eigen::Vector3d::Zero(), push);
  m.model = b.build();
  return m;
}

/// Static displacement K^-1 f of the full rotor (bearings and drive coupling hold every DOF).
inline Eigen::VectorXd static_displacement(const rotor::Rotor& rotor, const Eigen::VectorXd& f) {
  Eigen::SparseMatrix<double> K = rotor.matrices.K;
  K.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
  return lu.solve(f);
}

inline TimeFunction step_function(double t0) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kStep;
  f.t0 = t0;
  return f;
}

inline TimeFunction pulse_function(double t0, double T) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kPulse;
  f.t0 = t0;
  f.T = T;
  return f;
}

}  // namespace rubsim::test
