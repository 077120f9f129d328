// The peer models (C1)-(C4) of peer_cases.h built with rubsim's ModelBuilder API and advanced by
// rubsim::step: Moreau-Jean theta (Options::theta), prox Gauss-Seidel stopping on the fclib
// measure (ProxOptions::tol_fclib = Settings::tolerance), every other option at its default
// (activation with the free velocity, gap stabilisation, position correction (S9)).
#include <Eigen/Geometry>
#include <Eigen/SparseLU>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "bench/siconos/peer_cases.h"
#include "bench/siconos/shaft_export.h"
#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/step.h"
#include "rotor/model/rig_models.h"
#include "rotor/model/rotor_element.h"
#include "rotor/shaft.h"

namespace rubsim::peer {

namespace {

constexpr double kG = 9.81;  // [m/s^2]

Options options_from(const Settings& s) {
  Options o;
  o.dt = s.dt;
  o.t_end = s.t_end;
  o.theta = s.theta;
  o.gamma = s.gamma;
  o.integrator = IntegratorKind::kMoreauJeanTheta;
  o.output_interval = 0.0;
  o.prox.method = ProxMethod::kGaussSeidel;
  o.prox.tol_fclib = s.tolerance;
  o.prox.max_iterations = s.max_iterations;
  return o;
}

// Runs round(t_end / dt) steps; the state of interest is (q(ix), q(iy)), (u(ix), u(iy)).
Trajectory run(const Model& model, const Record& r, int ix, int iy) {
  const Options& o = model.options;
  const long n = std::lround(o.t_end / o.dt);
  Data data = make_data(model);
  Trajectory tr;
  tr.engine = "rubsim";
  tr.dt = o.dt;
  auto sample = [&]() {
    tr.t.push_back(data.t);
    tr.x.push_back(data.q(ix));
    tr.y.push_back(data.q(iy));
    tr.vx.push_back(data.u(ix));
    tr.vy.push_back(data.u(iy));
    double La_N = 0.0, La_T = 0.0;
    for (std::size_t c = 0; c < model.contacts.size(); ++c) {
      const int row = model.contact_row[c];
      La_N += data.La(row);
      if (model.contact_rows[c] > 1) La_T += data.La(row + 1);
    }
    tr.La_N.push_back(La_N);
    tr.La_T.push_back(La_T);
  };
  if (r.every > 0) {
    const std::size_t size = static_cast<std::size_t>(n / r.every + 2);
    for (auto* v : {&tr.t, &tr.x, &tr.y, &tr.vx, &tr.vy, &tr.La_N, &tr.La_T}) v->reserve(size);
    sample();
  }
  double force_sum = 0.0;
  long force_count = 0;
  const auto wall0 = std::chrono::steady_clock::now();
  const double cpu0 = process_cpu_seconds();
  for (long k = 1; k <= n; ++k) {
    step(model, data);
    if (data.t > r.t_force) {
      double La_N = 0.0;
      for (std::size_t c = 0; c < model.contacts.size(); ++c) La_N += data.La(model.contact_row[c]);
      force_sum += La_N / o.dt;
      ++force_count;
    }
    if (r.every > 0 && k % r.every == 0) sample();
  }
  tr.cpu_seconds = process_cpu_seconds() - cpu0;
  tr.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  tr.solver_iterations = data.run_stats.solver_iterations;
  tr.unconverged_steps = data.run_stats.nonconverged_steps;
  tr.max_penetration = data.run_stats.max_penetration;
  tr.force_mean = force_count ? force_sum / static_cast<double>(force_count) : 0.0;
  return tr;
}

// (C4) the uniform shaft of bench/bench_rotor.cpp: steel 1 m x 20 mm, n elements, eta = 1e-5 s,
// bearings 1e7 N/m, 200 N s/m at both ends, drive coupling 5000 N m/rad, 2 N m s/rad at node 0,
// an 80 mm disk (30 mm thick) at the middle node.
rotor::Rotor uniform_shaft(int n) {
  rotor::RotorDefinition def;
  rotor::ShaftSection sec;
  sec.length = 1.0;
  sec.outer_diameter = 0.02;
  sec.eta = 1e-5;
  sec.n_elements = n;
  def.sections = {sec};
  def.disks = {rotor::disk_from_geometry(n / 2, 0.08, 0.02, 0.03, 7850.0)};
  rotor::Bearing drive = rotor::isotropic_bearing(0, 1e7, 200.0);
  drive.k_phi = 5000.0;
  drive.d_phi = 2.0;
  def.bearings = {drive, rotor::isotropic_bearing(n, 1e7, 200.0)};
  return rotor::build_rotor(def);
}

struct ShaftModel {
  Model model;
  int body = -1, disk_frame = -1;
  double push = 0.0;
};

ShaftModel shaft_model(const ShaftCase& s) {
  const rotor::Rotor rot = uniform_shaft(s.n_elements);
  const int node = s.n_elements / 2;
  const int ux = rotor::dof_index(node, rotor::NodeDof::kUx);
  // Push: the radial force that deflects the free shaft by push_clearances clearances.
  Eigen::SparseMatrix<double> K = rot.matrices.K;
  K.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(rot.n_dofs);
  unit(ux) = 1.0;
  ShaftModel sm;
  sm.push = s.push_clearances * s.delta / lu.solve(unit)(ux);
  ModelBuilder b;
  b.options() = options_from(s.settings);
  rotor::RotorElementOptions eo;
  eo.frame_nodes = {node};
  const rotor::RotorHandle h =
      rotor::add_rotor(b, "shaft", rot, rotor::constant_speed(s.Omega), eo);
  sm.body = h.body;
  sm.disk_frame = rotor::node_frame(h, node);
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d(0, 0, rot.z[static_cast<size_t>(node)]));
  add_ring_contact(b, "rub", sm.disk_frame, ring, s.R, s.R + s.delta, FrictionKind::kPlanar, s.mu,
                   0.0);
  TimeFunction ramp;
  ramp.kind = TimeFunctionKind::kRamp;
  ramp.T = s.push_ramp;
  add_force(b, "push", sm.disk_frame, Eigen::Vector3d(sm.push, 0, 0), Eigen::Vector3d::Zero(),
            ramp);
  sm.model = b.build();
  return sm;
}

}  // namespace

JeffcottCase forward_rub_case() {
  JeffcottCase s;
  s.Omega = 50.0;
  s.R = 0.05;
  s.mu = 0.2;
  s.F = 30.0;
  s.phase = 0.3;
  s.x0 = s.delta;
  s.vy0 = s.Omega * s.delta;  // on the synchronous orbit
  s.settings = {1e-4, 12.0 * 2.0 * M_PI / s.Omega};
  return s;
}

JeffcottCase backward_whirl_case() {
  JeffcottCase s;
  s.Omega = 100.0;
  s.R = 0.01;
  s.mu = 0.3;
  s.F = 0.0;
  s.x0 = s.delta;
  s.vy0 = -s.Omega * s.R;  // rolling: whirl -Omega R / delta
  s.settings = {1e-5, 6.0 * 2.0 * M_PI / s.Omega};
  return s;
}

double synchronous_rub_force(const JeffcottCase& s) {
  const double a = s.k * s.delta - s.m * s.Omega * s.Omega * s.delta, b = s.c * s.Omega * s.delta;
  // (1 + mu^2) N^2 + 2 (a + mu b) N + a^2 + b^2 - F^2 = 0, the positive root
  const double A = 1.0 + s.mu * s.mu, B = 2.0 * (a + s.mu * b), C = a * a + b * b - s.F * s.F;
  return (-B + std::sqrt(B * B - 4.0 * A * C)) / (2.0 * A);
}

double rolling_whirl_force(const JeffcottCase& s) {
  const double w = s.Omega * s.R / s.delta;
  return (s.m * w * w - s.k) * s.delta;
}

Trajectory rubsim_ball(const BallCase& s, const Record& r) {
  ModelBuilder b;
  b.options() = options_from(s.settings);
  b.set_gravity({0.0, -kG, 0.0});
  b.add_planar_body("ball", s.m, 0.4 * s.m * s.R * s.R, {0.0, s.h0 + s.R, 0.0});
  const int ground = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
  add_sphere_plane_contact(b, "ball-ground", b.find_frame("ball"), ground, s.R,
                           Eigen::Vector3d::UnitY(), FrictionKind::kNone, 0.0, s.e);
  return run(b.build(), r, 0, 1);
}

Trajectory rubsim_block(const BlockCase& s, const Record& r) {
  ModelBuilder b;
  b.options() = options_from(s.settings);
  b.set_gravity({0.0, -kG, 0.0});
  // Slope direction (down) and normal of the plane through the origin.
  const Eigen::Vector3d down(std::cos(s.alpha), -std::sin(s.alpha), 0.0);
  const Eigen::Vector3d n(std::sin(s.alpha), std::cos(s.alpha), 0.0);
  const Eigen::Vector3d centre = s.c * n;
  const int block = b.add_planar_body("block", s.m, s.m * (4 * s.a * s.a + 4 * s.c * s.c) / 12.0,
                                      {centre.x(), centre.y(), -s.alpha},
                                      {s.v0 * down.x(), s.v0 * down.y(), 0.0});
  const int plane =
      b.add_frame("plane", -1, Eigen::Vector3d::Zero(),
                  Eigen::AngleAxisd(-s.alpha, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  for (int side = 0; side < 2; ++side) {
    const std::string name = side == 0 ? "corner-left" : "corner-right";
    const int corner = b.add_frame(name, block, {side == 0 ? -s.a : s.a, -s.c, 0.0});
    add_sphere_plane_contact(b, name, corner, plane, 0.0, Eigen::Vector3d::UnitY(),
                             FrictionKind::kPlanar, s.mu, 0.0);
  }
  return run(b.build(), r, 0, 1);
}

Trajectory rubsim_jeffcott(const JeffcottCase& s, const Record& r) {
  ModelBuilder b;
  b.options() = options_from(s.settings);
  // The disk centre as a linear body x = (x, y): M = m I, D = c I, K = k I.
  Eigen::SparseMatrix<double> M(2, 2), D(2, 2), K(2, 2);
  for (int i = 0; i < 2; ++i) {
    M.insert(i, i) = s.m;
    D.insert(i, i) = s.c;
    K.insert(i, i) = s.k;
  }
  const int body = b.add_linear_body("disk", M, D, K, Eigen::Vector2d::Zero(),
                                     Eigen::Vector2d(s.x0, s.y0), Eigen::Vector2d(s.vx0, s.vy0));
  TimeFunction Omega;
  Omega.a = s.Omega;
  b.set_spin(body, Omega, {}, {}, {});
  // Spinning frame at the centre: its angular velocity is Omega e_z (rim speed R Omega).
  const int disk = b.add_node_frame("disk-centre", body, Eigen::Vector3d::Zero(), {{0, 1, -1}},
                                    {{-1, -1, -1}}, true);
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  add_ring_contact(b, "rub", disk, ring, s.R, s.R + s.delta, FrictionKind::kPlanar, s.mu, 0.0);
  if (s.F > 0.0) add_rotating_force(b, "load", disk, s.F, s.Omega, s.phase);
  return run(b.build(), r, 0, 1);
}

Trajectory rubsim_shaft(const ShaftCase& s, const Record& r) {
  const ShaftModel sm = shaft_model(s);
  const Frame& f = sm.model.frames[static_cast<size_t>(sm.disk_frame)];
  const int offset = sm.model.bodies[static_cast<size_t>(sm.body)].u_offset;
  return run(sm.model, r, offset + f.translation_dof[0], offset + f.translation_dof[1]);
}

ShaftMatrices shaft_matrices(const ShaftCase& s) {
  const ShaftModel sm = shaft_model(s);
  const Body& body = sm.model.bodies[static_cast<size_t>(sm.body)];
  const Frame& f = sm.model.frames[static_cast<size_t>(sm.disk_frame)];
  if (body.kind != BodyKind::kLinear || !body.spins || f.body != sm.body)
    throw std::runtime_error("shaft_matrices: unexpected layout of the rubsim shaft model");
  const double Omega = body.spin(0.0);
  ShaftMatrices out;
  out.M = Eigen::MatrixXd(body.M_lin);
  out.C = Eigen::MatrixXd(body.D_lin);
  out.K = Eigen::MatrixXd(body.K_lin);
  if (body.gyro_lin.size() > 0) out.C += Omega * Eigen::MatrixXd(body.gyro_lin);
  if (body.Kc_lin.size() > 0) out.K += Omega * Eigen::MatrixXd(body.Kc_lin);
  out.f = body.f_lin;
  out.ux = f.translation_dof[0];
  out.uy = f.translation_dof[1];
  out.phi = f.rotation_dof[2];
  out.push = sm.push;
  if (out.f.size() != out.M.rows()) out.f = Eigen::VectorXd::Zero(out.M.rows());
  return out;
}

}  // namespace rubsim::peer
