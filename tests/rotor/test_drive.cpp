// The drive (rotor/model/drive.h): motor inertia, torsional coupling, speed PID [T 2.68, 2.69].
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "elements/elements.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/step.h"
#include "rotor/model/drive.h"
#include "rotor/model/rig_models.h"
#include "rotor/shaft.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

/// A 12 mm shaft of 0.3 m with a disk in the middle on two bearings, no torsion to ground.
Rotor test_rotor() {
  RotorDefinition def;
  ShaftSection s;
  s.length = 0.3;
  s.outer_diameter = 0.012;
  s.n_elements = 4;
  def.sections = {s};
  Disk d;
  d.node = 2;
  d.m = 1.0;
  d.J_p = 1e-3;
  d.J_d = 5e-4;
  def.disks = {d};
  def.bearings = {isotropic_bearing(0, 1e6, 10.0), isotropic_bearing(4, 1e6, 10.0)};
  return build_rotor(def);
}

struct DriveModel {
  Model model;
  RotorHandle rotor;
  DriveHandle drive;
};

DriveModel drive_model(const DriveParameters& p, double dt, double friction_torque = 0.0,
                       double t_friction = 0.0) {
  ModelBuilder b;
  b.options().dt = dt;
  b.options().output_interval = 0.0;
  DriveModel m;
  const Rotor r = test_rotor();
  m.rotor = add_rotor(b, "rotor", r, with_drive(constrained_rotor(r), p), constant_speed(100.0));
  m.drive = add_drive(b, m.rotor, "drive", p);
  if (friction_torque != 0.0) {
    TimeFunction step;
    step.kind = TimeFunctionKind::kStep;
    step.t0 = t_friction;
    add_force(b, "friction", node_frame(m.rotor, 2), Eigen::Vector3d::Zero(),
              Eigen::Vector3d(0, 0, -friction_torque), step);
  }
  m.model = b.build();
  return m;
}

/// Lowest non-zero torsional frequency [rad/s] of motor + rotor torsion from the matrices.
double torsion_frequency(const Rotor& r, double J_M, double c_K) {
  const int n = r.n_nodes + 1;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n), K = Eigen::MatrixXd::Zero(n, n);
  const Eigen::MatrixXd Mr(r.matrices.M), Kr(r.matrices.K);
  for (int i = 0; i < r.n_nodes; ++i)
    for (int j = 0; j < r.n_nodes; ++j) {
      M(i, j) = Mr(dof_index(i, NodeDof::kPhi), dof_index(j, NodeDof::kPhi));
      K(i, j) = Kr(dof_index(i, NodeDof::kPhi), dof_index(j, NodeDof::kPhi));
    }
  M(n - 1, n - 1) = J_M;
  K(n - 1, n - 1) += c_K;
  K(0, 0) += c_K;
  K(0, n - 1) -= c_K;
  K(n - 1, 0) -= c_K;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, M);
  return std::sqrt(eig.eigenvalues()(1));  // (0) is the free rigid rotation
}

}  // namespace

TEST_CASE("the free two-inertia drive oscillates at the frequency of motor + shaft torsion", "[rotor][drive]") {
  DriveParameters p;
  p.J_M = 1e-3;
  p.c_K = 20.0;
  p.d_K = 0.0;
  p.controlled = false;
  const Rotor r = test_rotor();
  const double omega = torsion_frequency(r, p.J_M, p.c_K);
  // Two-inertia estimate [T 2.68]: J_R = polar inertia of disk and shaft, c_K in series with the
  // shaft's torsion from node 0 to the disk.
  const double GJ = 8.08e10 * M_PI * std::pow(0.012, 4) / 32.0;
  const double J_R = 1e-3 + 7850.0 * M_PI * std::pow(0.012, 4) / 32.0 * 0.3;
  const double c_series = 1.0 / (1.0 / p.c_K + 0.15 / GJ);
  CHECK(omega == Approx(std::sqrt(c_series * (1.0 / p.J_M + 1.0 / J_R))).epsilon(0.01));

  DriveModel m = drive_model(p, 1e-5);
  Data data = make_data(m.model);
  const Body& rb = m.model.bodies[static_cast<size_t>(m.rotor.body)];
  const int motor = rb.u_offset + m.drive.motor_coordinate;
  data.u(motor) = 1.0;  // motor spinning 1 rad/s faster than the profile
  const auto& coupling = static_cast<const TorsionalCoupling&>(
      *m.model.force_elements[static_cast<size_t>(m.drive.coupling)]);
  // Angular momentum about the spin axis of the deviations: J_M phi_M' + (M_r u)_phi summed.
  // M u summed over the torsion coordinates and the motor (the body's M includes J_M).
  auto momentum = [&](const Data& d) {
    const Eigen::VectorXd p_r = rb.M_lin * d.u.segment(rb.u_offset, rb.nu);
    double L = p_r(m.drive.motor_coordinate);
    for (int i = 0; i < r.n_nodes; ++i) L += p_r(m.rotor.linear.coordinate_of[static_cast<size_t>(dof_index(i, NodeDof::kPhi))]);
    return L;
  };
  const double L0 = momentum(data);
  std::vector<double> crossings;
  double prev = 0.0, prev_t = 0.0;
  for (int k = 0; k < 30000; ++k) {
    step(m.model, data);
    double angle = 0.0, rate = 0.0;
    coupling.twist(m.model, data, angle, rate);
    if (k > 0 && prev > 0.0 && angle <= 0.0) crossings.push_back(prev_t + (data.t - prev_t) * prev / (prev - angle));
    prev = angle;
    prev_t = data.t;
  }
  REQUIRE(crossings.size() >= 5);
  const double period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  INFO("simulated " << 2 * M_PI / period << " rad/s, eigenvalue " << omega << " rad/s");
  CHECK(2 * M_PI / period == Approx(omega).epsilon(0.003));
  CHECK(momentum(data) == Approx(L0).epsilon(1e-9));
}

TEST_CASE("the speed PI holds the speed against a friction torque step, which the coupling carries", "[rotor][drive]") {
  DriveParameters p;  // defaults: rig coupling, PI at 5 kHz
  p.c_K = 500.0;
  p.d_K = 0.5;
  const double M_f = 0.2;  // [N m]
  DriveModel m = drive_model(p, 1e-4, M_f, 0.05);
  Data data = make_data(m.model);
  const auto& coupling = *m.model.force_elements[static_cast<size_t>(m.drive.coupling)];
  const int motor = m.model.bodies[static_cast<size_t>(m.rotor.body)].u_offset + m.drive.motor_coordinate;
  double worst = 0.0;
  double out[3];
  for (int k = 0; k < 20000; ++k) {  // 2 s
    step(m.model, data);
    worst = std::min(worst, data.u(motor));
  }
  coupling.output(m.model, data, out);
  INFO("largest speed dip " << worst << " rad/s, final deviation " << data.u(motor));
  CHECK(worst < -1e-3);                                        // the step was felt
  CHECK(std::abs(data.u(motor)) < 0.01 * std::abs(worst));  // and integrated away
  CHECK(out[0] == Approx(M_f).epsilon(0.01));                  // M_R = M_f [T 2.69]
  CHECK(data.signals(m.drive.torque_signal) == Approx(M_f).epsilon(0.01));  // M_M = M_f
  // Without the controller the rotor is decelerated by the friction torque without bound:
  // (J_M + J_R) d(phi')/dt = -M_f.
  p.controlled = false;
  DriveModel f = drive_model(p, 1e-4, M_f, 0.05);
  Data free = make_data(f.model);
  for (int k = 0; k < 20000; ++k) step(f.model, free);
  const double J_R = 1e-3 + 7850.0 * M_PI * std::pow(0.012, 4) / 32.0 * 0.3;
  const int fm = f.model.bodies[static_cast<size_t>(f.rotor.body)].u_offset + f.drive.motor_coordinate;
  CHECK(free.u(fm) == Approx(-M_f * 1.95 / (p.J_M + J_R)).epsilon(0.02));
}

TEST_CASE("a stiff coupling is implicit: stable at a step far above its period", "[rotor][drive]") {
  DriveParameters p;
  p.c_K = 5e5;  // sqrt(c_K / J_M) = 2.2e4 rad/s, omega dt = 2.2 at dt = 1e-4
  p.controlled = false;
  DriveModel m = drive_model(p, 1e-4, 0.2, 0.0);
  Data data = make_data(m.model);
  for (int k = 0; k < 5000; ++k) step(m.model, data);
  REQUIRE(data.u.allFinite());
  double out[3];
  m.model.force_elements[static_cast<size_t>(m.drive.coupling)]->output(m.model, data, out);
  CHECK(std::abs(out[1]) < 1e-5);  // twist stays tiny: M_K / c_K ~ 0.2 N m * J_M / J / c_K
}

TEST_CASE("bad drive parameters are refused naming the drive and the quantity", "[rotor][drive]") {
  DriveParameters p;
  p.J_M = -1.0;
  CHECK_THROWS_WITH(drive_model(p, 1e-4), Catch::Contains("drive at node 0") && Catch::Contains("J_M"));
  p.J_M = 1e-3;
  p.pid.T_c = 0.0;
  CHECK_THROWS_WITH(drive_model(p, 1e-4), Catch::Contains("drive 'drive'"));
  // Without with_drive coordinates there is no motor to attach.
  ModelBuilder b;
  const Rotor r = test_rotor();
  const RotorHandle h = add_rotor(b, "rotor", r, constant_speed(10.0));
  CHECK_THROWS_WITH(add_drive(b, h, "drive", DriveParameters{}), Catch::Contains("with_drive"));
}
