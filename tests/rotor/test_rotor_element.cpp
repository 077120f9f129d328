// The rotor as an engine element: Jeffcott unbalance orbit against the analytic steady state, a
// 40-element shaft stable at dt = 1e-4 s with element frequencies far above 1/dt (one
// factorisation), free vibration at the first standing eigenfrequency, the node frames and the
// spin-locked forcing, bad input.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "engine/stages.h"
#include "rotor/modal.h"
#include "tests/rotor/rotor_element_models.h"
#include "tests/rotor/rotor_models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

using cd = std::complex<double>;

// Least-squares fit x(t) = a cos(w t) + b sin(w t) + c; returns the phasor a - i b
// (x = Re(X e^{i w t})).
cd fit_phasor(const std::vector<double>& t, const std::vector<double>& x, double w) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(t.size()));
  for (std::size_t k = 0; k < t.size(); ++k) {
    const Eigen::Index i = static_cast<Eigen::Index>(k);
    A(i, 0) = std::cos(w * t[k]);
    A(i, 1) = std::sin(w * t[k]);
    A(i, 2) = 1.0;
    y(i) = x[k];
  }
  const Eigen::Vector3d p = A.colPivHouseholderQr().solve(y);
  return {p(0), -p(1)};
}

double wrap(double a) { return std::remainder(a, 2.0 * test::kPi); }

}  // namespace

TEST_CASE("rotor element: Jeffcott unbalance orbit settles to m e w^2 / (k - m w^2 + i d w)",
          "[rotor][element][jeffcott]") {
  test::Jeffcott j;
  const double zeta = 0.1;
  const double k = j.k(), m = j.m, w_n = std::sqrt(k / m);
  j.d_ext = 2.0 * zeta * std::sqrt(k * m);
  j.e = 1e-4;
  const rr::Rotor rotor = rr::build_rotor(j.definition());
  Options o;
  o.dt = 1e-4;
  o.output_interval = 0.0;
  for (double ratio : {0.5, 2.0}) {
    const double w = ratio * w_n;
    ModelBuilder b;
    b.options() = o;
    rr::RotorElementOptions eo;
    eo.fixed_dofs = j.fixed();
    const rr::RotorHandle h = rr::add_rotor(b, "jeffcott", rotor, rr::constant_speed(w), eo);
    const Model model = b.build();
    Data data = make_data(model);
    const int ux = rr::dof_index(j.n_half, rr::NodeDof::kUx);
    const int uy = rr::dof_index(j.n_half, rr::NodeDof::kUy);
    // Transient decays as exp(-zeta w_n t): e^-11 after 0.4 s; then fit 0.2 s of the orbit.
    std::vector<double> t, x, y;
    while (data.t < 0.6 - 0.5 * o.dt) {
      step(model, data);
      if (data.t > 0.4) {
        t.push_back(data.t);
        x.push_back(rr::rotor_dof(model, data, h, ux));
        y.push_back(rr::rotor_dof(model, data, h, uy));
      }
    }
    const cd X = fit_phasor(t, x, w), Y = fit_phasor(t, y, w);
    const cd expected = m * j.e * w * w / cd(k - m * w * w, j.d_ext * w);  // phase 0 disk
    const double lag = std::atan2(j.d_ext * w, k - m * w * w);
    CAPTURE(ratio, std::abs(X), std::abs(expected), std::arg(X), -lag);
    CHECK(std::abs(std::abs(X) / std::abs(expected) - 1.0) <= tol::kRotorJeffcottAmplitude);
    CHECK(std::abs(wrap(std::arg(X) + lag)) <= tol::kRotorJeffcottPhase);
    // Forward circular orbit: Y = -i X.
    CHECK(std::abs(Y - cd(0.0, -1.0) * X) <= tol::kRotorJeffcottAmplitude * std::abs(X));
    CHECK(data.run_stats.factorisations == 1);
  }
}

TEST_CASE("rotor element: 40-element shaft is bounded at dt = 1e-4 s, factorised once",
          "[rotor][element][stiff]") {
  // 12 mm rig with 15 mm elements: 40 elements, 41 nodes, 205 DOFs.
  const rr::Rotor rotor = test::rig12_rotor(0.015);
  REQUIRE(rotor.elements.size() == 40);
  const rr::LinearRotor full = rr::constrained_rotor(rotor);
  const Eigen::VectorXd f = rr::standing_frequencies(full.matrices);
  const double dt = 1e-4;
  const double f_max = f.maxCoeff() / (2.0 * test::kPi);
  INFO("highest eigenfrequency " << f_max << " Hz, 1/dt = " << 1.0 / dt << " Hz");
  CHECK(f_max * dt > 10.0);  // measured 3.5e5 Hz: 35 / dt, omega_max dt = 222  // element
                             // frequencies far above 1/dt

  Options o;
  o.dt = dt;
  o.output_interval = 0.0;
  ModelBuilder b;
  b.options() = o;
  // Every node moves against its neighbours: the highest modes carry most of the energy.
  rr::RotorElementOptions eo;
  eo.u0 = Eigen::VectorXd::Zero(rotor.n_dofs);
  for (int n = 0; n < rotor.n_nodes; ++n) {
    const double s = n % 2 ? 1.0 : -1.0;
    eo.u0(rr::dof_index(n, rr::NodeDof::kUx)) = 0.01 * s;
    eo.u0(rr::dof_index(n, rr::NodeDof::kUy)) = -0.01 * s;
    eo.u0(rr::dof_index(n, rr::NodeDof::kBetaY)) = 1.0 * s;
    eo.u0(rr::dof_index(n, rr::NodeDof::kPhi)) = 1.0 * s;
  }
  const rr::RotorHandle h =
      rr::add_rotor(b, "shaft", rotor, rr::constant_speed(rr::rpm(500.0)), eo);
  const Model model = b.build();
  Data data = make_data(model);
  evaluate_frames(model, data);
  const double E0 = kinetic_energy(model, data) + potential_energy(model, data);
  double E_max = E0, q_max = 0.0;
  for (int s = 0; s < 5000; ++s) {
    step(model, data);
    E_max = std::max(E_max, kinetic_energy(model, data) + potential_energy(model, data));
    q_max = std::max(q_max, data.q.cwiseAbs().maxCoeff());
  }
  const double E_end = kinetic_energy(model, data) + potential_energy(model, data);
  CAPTURE(E0, E_max, E_end, q_max);
  CHECK(data.q.allFinite());
  CHECK(data.u.allFinite());
  CHECK(E_max <= E0 * (1.0 + tol::kRotorStiffEnergy));
  CHECK(data.run_stats.factorisations == 1);
  (void)h;
}

TEST_CASE("rotor element: free vibration of the standing shaft at the first eigenfrequency",
          "[rotor][element][free]") {
  const rr::Rotor rotor = test::rig12_rotor();
  const rr::RigNodes nodes = rr::rig_nodes(rr::rig_12mm_shaft(), rotor);
  const std::vector<rr::Mode> modes = rr::standing_modes(rotor);
  const double w1 = rr::frequencies(modes, rr::ModeKind::kBendingX).front();
  // Initial deflection: the static line under a force at the big disk.
  Eigen::VectorXd F = Eigen::VectorXd::Zero(rotor.n_dofs);
  const int ux = rr::dof_index(nodes.big_disk, rr::NodeDof::kUx);
  F(ux) = 10.0;
  Options o;
  o.dt = 1e-4;
  o.theta = 0.5;
  o.output_interval = 0.0;
  ModelBuilder b;
  b.options() = o;
  rr::RotorElementOptions eo;
  eo.q0 = test::static_displacement(rotor, F);
  const rr::RotorHandle h = rr::add_rotor(b, "shaft", rotor, rr::constant_speed(0.0), eo);
  const Model model = b.build();
  Data data = make_data(model);
  // Zero crossings of u_x at the big disk, linearly interpolated.
  std::vector<double> crossings;
  double x_prev = rr::rotor_dof(model, data, h, ux), t_prev = data.t;
  while (data.t < 1.0) {
    step(model, data);
    const double x = rr::rotor_dof(model, data, h, ux);
    if ((x_prev < 0.0) != (x < 0.0))
      crossings.push_back(t_prev + (data.t - t_prev) * x_prev / (x_prev - x));
    x_prev = x;
    t_prev = data.t;
  }
  REQUIRE(crossings.size() > 10);
  const double w = test::kPi * static_cast<double>(crossings.size() - 1) /
                   (crossings.back() - crossings.front());
  CAPTURE(crossings.size(), w, w1);
  CHECK(std::abs(w / w1 - 1.0) <= tol::kRotorFreeVibration);
  CHECK(data.run_stats.factorisations == 1);
}

TEST_CASE("rotor element: node frames follow the node DOFs and spin with Omega",
          "[rotor][element][frames]") {
  const rr::Rotor rotor = test::rig12_rotor();
  const double Omega = rr::rpm(500.0);
  ModelBuilder b;
  b.options().output_interval = 0.0;
  rr::RotorElementOptions eo;
  eo.fixed_dofs = rr::pinned_dofs(0);
  const rr::RotorHandle h = rr::add_rotor(b, "shaft", rotor, rr::constant_speed(Omega), eo);
  const Model model = b.build();
  REQUIRE(h.node_frame.size() == static_cast<size_t>(rotor.n_nodes));
  Data data = make_data(model);
  const int node = 5;
  const int frame = model.find_frame("shaft/node5");
  REQUIRE(frame == h.node_frame[node]);
  const Body& body = model.bodies[static_cast<size_t>(h.body)];
  CHECK(body.nu == rotor.n_dofs - 2);
  for (int k = 0; k < body.nu; ++k) data.q(k) = 1e-5 * (k + 1);
  data.u.setConstant(0.0);
  const int c_phi = h.linear.coordinate_of[rr::dof_index(node, rr::NodeDof::kPhi)];
  data.u(c_phi) = 2.0;
  evaluate_frames(model, data);
  const FrameState& F = data.frames[static_cast<size_t>(frame)];
  CHECK(F.r.x() == Approx(rr::rotor_dof(model, data, h, rr::dof_index(node, rr::NodeDof::kUx))));
  CHECK(F.r.y() == Approx(rr::rotor_dof(model, data, h, rr::dof_index(node, rr::NodeDof::kUy))));
  CHECK(F.r.z() == Approx(rotor.z[node]));
  // omega_z = phi' + Omega (spinning frame; the tilt of the frame is small)
  CHECK(F.omega.z() == Approx(2.0 + Omega).epsilon(1e-3));
  // The pinned node 0 has no translation DOFs in the body but still has a frame.
  const FrameState& F0 = data.frames[static_cast<size_t>(h.node_frame[0])];
  CHECK(F0.r.x() == 0.0);
  CHECK(F0.ndof == 3);
  // Only the listed nodes get frames when asked.
  ModelBuilder b2;
  rr::RotorElementOptions some;
  some.frame_nodes = {2, 7};
  const rr::RotorHandle h2 = rr::add_rotor(b2, "s", rotor, rr::constant_speed(Omega), some);
  const Model m2 = b2.build();
  CHECK(m2.frames.size() == 2);
  CHECK(h2.node_frame[7] == m2.find_frame("s/node7"));
  CHECK(h2.node_frame[3] == -1);
}

TEST_CASE("rotor element: bad input is refused naming the rotor", "[rotor][element][input]") {
  const rr::Rotor rotor = test::rig12_rotor();
  ModelBuilder b;
  rr::RotorElementOptions eo;
  eo.fixed_dofs = {rotor.n_dofs};
  CHECK_THROWS_WITH(rr::add_rotor(b, "shaft", rotor, rr::constant_speed(1.0), eo),
                    Catch::Contains("rotor 'shaft'") && Catch::Contains("does not exist"));
  eo.fixed_dofs.clear();
  eo.q0 = Eigen::VectorXd::Zero(3);
  CHECK_THROWS_WITH(rr::add_rotor(b, "shaft", rotor, rr::constant_speed(1.0), eo),
                    Catch::Contains("rotor 'shaft'") && Catch::Contains("initial state"));
  eo.q0.resize(0);
  eo.frame_nodes = {rotor.n_nodes};
  CHECK_THROWS_WITH(rr::add_rotor(b, "shaft", rotor, rr::constant_speed(1.0), eo),
                    Catch::Contains("rotor 'shaft'") && Catch::Contains("frame node"));
  eo.frame_nodes.clear();
  rr::CraigBamptonOptions cb;
  cb.boundary_nodes = {3};
  const rr::RotorHandle h =
      rr::add_rotor(b, "cb", rotor, rr::craig_bampton(rotor, cb), rr::constant_speed(1.0));
  CHECK_THROWS_WITH(rr::node_frame(h, 4),
                    Catch::Contains("rotor 'cb'") && Catch::Contains("no frame"));
  CHECK(rr::node_frame(h, 3) >= 0);
  CHECK_THROWS_WITH(rr::add_unbalance(b, h, "u", 99, 1e-4, 0.0),
                    Catch::Contains("rotor 'cb'") && Catch::Contains("node 99"));
  CHECK_THROWS_WITH(rr::add_synchronous_load(b, h, "l", 3, -1.0, 0.0),
                    Catch::Contains("synchronous load 'l'"));
}

TEST_CASE("rotor element: spin-locked forcing follows gamma = int Omega [T 2.51], node loads",
          "[rotor][element][forcing]") {
  // Run-up ramp 0 -> 1000 rpm in 2 s; evaluated at t = 1.3 s on a model at rest (h = forces).
  rr::RotorDefinition def = rr::rig_definition(rr::rig_12mm_shaft());
  const rr::Rotor plain = rr::build_rotor(def);
  const rr::RigNodes nodes = rr::rig_nodes(rr::rig_12mm_shaft(), plain);
  for (rr::Disk& d : def.disks)
    if (d.node == nodes.big_disk) {
      d.eccentricity = 2e-4;
      d.phase = 0.3;
    }
  const rr::Rotor rotor = rr::build_rotor(def);
  TimeFunction ramp;
  ramp.kind = TimeFunctionKind::kRamp;
  ramp.a = rr::rpm(1000.0);
  ramp.T = 2.0;
  const double t = 1.3;
  const double gamma = ramp.integral(t), Omega = ramp(t), Omega_dot = ramp.derivative(t);
  REQUIRE(gamma == Approx(0.5 * ramp.a * t * t / ramp.T));
  for (int cb : {0, 1}) {
    CAPTURE(cb);
    ModelBuilder b;
    b.options().output_interval = 0.0;
    rr::CraigBamptonOptions cbo;
    cbo.boundary_nodes = {nodes.magnetic_bearing_disk};
    const rr::LinearRotor coordinates =
        cb ? rr::craig_bampton(rotor, cbo) : rr::constrained_rotor(rotor);
    const rr::RotorHandle h = rr::add_rotor(b, "r", rotor, coordinates, ramp);
    // (U3) order 1 and order 0 (fixed direction) loads, and an engine ExternalLoad.
    rr::add_synchronous_load(b, h, "sync", nodes.magnetic_bearing_disk, 10.0, 0.1, 1.0);
    rr::add_synchronous_load(b, h, "fixed", nodes.magnetic_bearing_disk, 5.0, 0.5 * test::kPi, 0.0);
    const double Omega_F = 30.0;
    add_rotating_force(b, "rotating", rr::node_frame(h, nodes.magnetic_bearing_disk), 7.0, Omega_F,
                       0.2);
    const Model model = b.build();
    Data data = make_data(model);
    data.t_eval = t;
    evaluate_frames(model, data);
    compute_h(model, data);
    // Expected physical force, mapped by T^T.
    Eigen::VectorXd f = rr::unbalance_force(rotor, gamma, Omega, Omega_dot);
    const int mx = rr::dof_index(nodes.magnetic_bearing_disk, rr::NodeDof::kUx);
    f(mx) += 10.0 * std::cos(gamma + 0.1) + 7.0 * std::cos(Omega_F * t + 0.2);
    f(mx + 1) += 10.0 * std::sin(gamma + 0.1) + 5.0 + 7.0 * std::sin(Omega_F * t + 0.2);
    const Eigen::VectorXd h_expected = coordinates.T.transpose() * f;
    CHECK((data.h - h_expected).cwiseAbs().maxCoeff() <=
          tol::kRotorRoundOff * h_expected.cwiseAbs().maxCoeff());
  }
}
