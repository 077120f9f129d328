// Oracles of the constraint rows (S2, S4), engine/kinematics.cpp: for every joint kind and every
// contact kind with every friction kind, on planar, spatial and linear bodies, the row's
// gd = W u + w against central differences along the motion q(eps) = q (+) eps u:
//   joint rows and normal rows:  d/deps g(q(eps)) at 0
//   tangent rows:                d/deps t . (p1(eps) - p2(eps)), p1, p2 material points
// The displacement is written here (planar and linear: q + eps u; spatial: r + eps v and the
// quaternion p (x) exp(eps omega_B / 2)), not taken from the engine. And the fixed joints
// (kFixedPlanar, kFixedSpatial) built and run: the body is held, the reaction balances the load.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "contacts/geometry.h"
#include "engine/data.h"
#include "engine/element.h"
#include "engine/model_builder.h"
#include "engine/step.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

using Vec = Eigen::Vector3d;

Eigen::Matrix3d rot_z(double phi) { return Eigen::AngleAxisd(phi, Vec::UnitZ()).toRotationMatrix(); }

Eigen::Quaterniond random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond p(n(rng), n(rng), n(rng), n(rng));
  return p.normalized();
}

/// q (+) eps u for every body.
Eigen::VectorXd displaced(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& u,
                          double eps) {
  Eigen::VectorXd out = q;
  for (const Body& b : model.bodies) {
    if (b.kind != BodyKind::kSpatial) {
      out.segment(b.q_offset, b.nq) += eps * u.segment(b.u_offset, b.nu);
      continue;
    }
    out.segment<3>(b.q_offset) += eps * u.segment<3>(b.u_offset);
    const Vec omega = u.segment<3>(b.u_offset + 3);
    const Eigen::Quaterniond p(q(b.q_offset + 3), q(b.q_offset + 4), q(b.q_offset + 5),
                               q(b.q_offset + 6));
    const Eigen::Quaterniond turn(Eigen::AngleAxisd(eps * omega.norm(), omega.normalized()));
    const Eigen::Quaterniond p_eps = p * turn;
    out.segment<4>(b.q_offset + 3) << p_eps.w(), p_eps.x(), p_eps.y(), p_eps.z();
  }
  return out;
}

/// The contact points and directions of contact c at Data's frames, from the kernels of
/// contacts/geometry.h (the Contact's documented geometry, engine/model.h).
ContactGeometry geometry_of(const Contact& c, const Data& data) {
  const FrameState& F1 = data.frames[static_cast<size_t>(c.frame1)];
  const FrameState& F2 = data.frames[static_cast<size_t>(c.frame2)];
  const Vec axis = F2.R.col(2);
  ContactGeometry geo;
  switch (c.kind) {
    case ContactKind::kSpherePlane: geo = sphere_plane(F1.r, c.radius1, F2.r, F2.R * c.normal); break;
    case ContactKind::kCircleInCircle:
      geo = circle_in_circle(F1.r, c.radius1, F2.r, c.radius2, axis, F2.R.col(0));
      break;
    case ContactKind::kSphereSphere:
      geo = sphere_sphere(F1.r, c.radius1, F2.r, c.radius2, F2.R.col(1));
      break;
  }
  if (c.friction == FrictionKind::kPlanar ||
      (c.friction == FrictionKind::kSpatial && c.kind == ContactKind::kCircleInCircle))
    planar_tangents(axis, geo);
  else if (c.friction == FrictionKind::kSpatial)
    spatial_tangents(geo);
  return geo;
}

struct RowCheck {
  std::string what;
  double gd = 0.0;  ///< W u + w
  double fd = 0.0;  ///< central difference
};

/// Every row of the model at state (q, u): gd = W u + w and its central difference, step h.
std::vector<RowCheck> check_rows(const Model& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& u, double h = 1e-6) {
  Data data = make_data(model);
  data.q = q;
  data.u = u;
  evaluate_frames(model, data);
  evaluate_constraints(model, data);
  const std::vector<ConstraintRow> rows = data.rows;
  std::vector<ContactGeometry> geo;
  std::vector<Vec> s1, s2;  // contact points in frame coordinates (material points)
  for (const Contact& c : model.contacts) {
    geo.push_back(geometry_of(c, data));
    const FrameState& F1 = data.frames[static_cast<size_t>(c.frame1)];
    const FrameState& F2 = data.frames[static_cast<size_t>(c.frame2)];
    s1.push_back(F1.R.transpose() * (geo.back().p1 - F1.r));
    s2.push_back(F2.R.transpose() * (geo.back().p2 - F2.r));
  }
  // g of every row, and the tangential displacement t . (p1 - p2) of the material points
  auto values = [&](double eps) {
    data.q = displaced(model, q, u, eps);
    evaluate_frames(model, data);
    evaluate_constraints(model, data);
    Eigen::VectorXd v(model.n_rows);
    for (int r = 0; r < model.n_rows; ++r) v(r) = data.rows[static_cast<size_t>(r)].g;
    for (size_t c = 0; c < model.contacts.size(); ++c) {
      const Contact& k = model.contacts[c];
      const FrameState& F1 = data.frames[static_cast<size_t>(k.frame1)];
      const FrameState& F2 = data.frames[static_cast<size_t>(k.frame2)];
      const Vec d = (F1.r + F1.R * s1[c]) - (F2.r + F2.R * s2[c]);
      const Vec dirs[2] = {geo[c].t1, geo[c].t2};
      for (int t = 1; t < model.contact_rows[c]; ++t) v(model.contact_row[c] + t) = dirs[t - 1].dot(d);
    }
    return v;
  };
  const Eigen::VectorXd fd = (values(h) - values(-h)) / (2.0 * h);
  std::vector<RowCheck> out;
  for (size_t j = 0; j < model.joints.size(); ++j)
    for (int k = 0; k < model.joint_rows[j]; ++k)
      out.push_back({model.joints[j].name + " row " + std::to_string(k), 0.0,
                     fd(model.joint_row[j] + k)});
  for (size_t c = 0; c < model.contacts.size(); ++c)
    for (int k = 0; k < model.contact_rows[c]; ++k)
      out.push_back({model.contacts[c].name + (k == 0 ? " normal" : " tangent " + std::to_string(k)),
                     0.0, fd(model.contact_row[c] + k)});
  for (int r = 0; r < model.n_rows; ++r) {
    const ConstraintRow& row = rows[static_cast<size_t>(r)];
    double gd = row.w;
    for (int k = 0; k < row.ndof; ++k) gd += row.W[static_cast<size_t>(k)] * u(row.dof[static_cast<size_t>(k)]);
    out[static_cast<size_t>(r)].gd = gd;
  }
  return out;
}

void add_joint(ModelBuilder& b, const std::string& name, JointKind kind, int f1, int f2) {
  Joint j;
  j.name = name;
  j.kind = kind;
  j.frame1 = f1;
  j.frame2 = f2;
  b.add_joint(j);
}

void add_contact(ModelBuilder& b, const std::string& name, ContactKind kind, int f1, int f2,
                 double r1, double r2, FrictionKind friction, const Vec& normal = Vec::UnitY()) {
  Contact c;
  c.name = name;
  c.kind = kind;
  c.frame1 = f1;
  c.frame2 = f2;
  c.radius1 = r1;
  c.radius2 = r2;
  c.friction = friction;
  c.mu = 0.3;
  c.normal = normal;
  b.add_contact(c);
}

/// Two planar bodies and ground: every planar joint kind and every contact kind with planar
/// friction (and without), between the two bodies and to ground.
Model planar_rows_model() {
  ModelBuilder b;
  const int p1 = b.add_planar_body("p1", 1.0, 0.01, {0.1, 0.2, 0.3});
  const int p2 = b.add_planar_body("p2", 2.0, 0.02, {-0.2, 0.1, -0.7});
  const int a1 = b.add_frame("p1-a", p1, {0.05, -0.02, 0.0}, rot_z(0.4));
  const int a2 = b.add_frame("p2-a", p2, {-0.03, 0.04, 0.0}, rot_z(-0.2));
  const int g = b.add_frame("ground-a", -1, {0.3, -0.1, 0.0}, rot_z(0.9));
  add_joint(b, "revolute", JointKind::kRevolutePlanar, a1, a2);
  add_joint(b, "prismatic", JointKind::kPrismaticPlanar, a1, a2);
  add_joint(b, "prismatic-ground", JointKind::kPrismaticPlanar, g, a2);
  add_joint(b, "fixed-planar", JointKind::kFixedPlanar, a2, a1);
  add_joint(b, "fixed-planar-ground", JointKind::kFixedPlanar, a1, g);
  add_contact(b, "point-plane", ContactKind::kSpherePlane, a1, a2, 0.0, 0.0, FrictionKind::kPlanar,
              Vec(0.6, 0.8, 0.0));
  add_contact(b, "sphere-plane-ground", ContactKind::kSpherePlane, a2, g, 0.02, 0.0,
              FrictionKind::kPlanar);
  add_contact(b, "circle-in-circle", ContactKind::kCircleInCircle, a1, a2, 0.04, 0.05,
              FrictionKind::kPlanar);
  add_contact(b, "circle-in-circle-frictionless", ContactKind::kCircleInCircle, a2, g, 0.04, 0.05,
              FrictionKind::kNone);
  add_contact(b, "sphere-sphere", ContactKind::kSphereSphere, a2, a1, 0.1, 0.2, FrictionKind::kPlanar);
  return b.build();
}

/// Two spatial bodies, a linear body (a node with translations x, y, z and small rotations about
/// x and y) and ground: spherical and fixed spatial joints, every contact kind with spatial and
/// planar friction. The fixed joints start with coincident frame orientations (their rotation
/// rows' g = 0), where d/dt of the small-angle measure is the relative angular velocity.
Model spatial_rows_model(std::mt19937& rng) {
  ModelBuilder b;
  const Eigen::Quaterniond R1 = random_rotation(rng), R2 = random_rotation(rng);
  const int s1 = b.add_spatial_body("s1", 1.0, Eigen::Vector3d(1e-3, 2e-3, 3e-3).asDiagonal(),
                                    {0.1, 0.2, -0.1}, R1);
  const int s2 = b.add_spatial_body("s2", 2.0, Eigen::Vector3d(2e-3, 2e-3, 1e-3).asDiagonal(),
                                    {-0.2, 0.05, 0.3}, R2);
  const int n = 6;
  Eigen::SparseMatrix<double> I(n, n);
  I.setIdentity();
  const int lin = b.add_linear_body("lin", I, 0.1 * I, 100.0 * I, Eigen::VectorXd::Zero(n),
                                    Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n));
  const int node = b.add_node_frame("lin-node", lin, {0.02, -0.03, 0.1}, {{0, 1, 2}}, {{3, 4, -1}});
  const Eigen::Matrix3d Ra = rot_z(0.3) * Eigen::AngleAxisd(0.5, Vec::UnitX()).toRotationMatrix();
  const int a1 = b.add_frame("s1-a", s1, {0.03, -0.02, 0.05}, Ra);
  // s2's frame with the world orientation of s1-a (R2 Rb = R1 Ra), and a ground frame with it
  const int a2 = b.add_frame("s2-a", s2, {-0.04, 0.01, 0.02},
                             R2.toRotationMatrix().transpose() * R1.toRotationMatrix() * Ra);
  const int g = b.add_frame("ground-a", -1, {0.1, -0.3, 0.2}, R1.toRotationMatrix() * Ra);
  const int a1_plain = b.add_frame("s1-b", s1, {-0.02, 0.04, 0.01});
  add_joint(b, "spherical", JointKind::kSpherical, a1, a2);
  add_joint(b, "spherical-linear", JointKind::kSpherical, node, a1_plain);
  add_joint(b, "fixed-spatial", JointKind::kFixedSpatial, a1, a2);
  add_joint(b, "fixed-spatial-ground", JointKind::kFixedSpatial, a2, g);
  add_contact(b, "sphere-plane", ContactKind::kSpherePlane, a1_plain, a2, 0.02, 0.0,
              FrictionKind::kSpatial, Vec(0.0, 0.6, 0.8));
  add_contact(b, "sphere-plane-planar", ContactKind::kSpherePlane, a1, g, 0.0, 0.0,
              FrictionKind::kPlanar, Vec(0.0, 1.0, 0.0));
  add_contact(b, "sphere-sphere", ContactKind::kSphereSphere, a1, a2, 0.1, 0.15, FrictionKind::kSpatial);
  add_contact(b, "sphere-sphere-linear", ContactKind::kSphereSphere, node, a2, 0.05, 0.1,
              FrictionKind::kSpatial);
  add_contact(b, "ring-on-spatial", ContactKind::kCircleInCircle, node, a1, 0.04, 0.05,
              FrictionKind::kSpatial);
  add_contact(b, "ring-on-spatial-planar", ContactKind::kCircleInCircle, a2, a1_plain, 0.04, 0.05,
              FrictionKind::kPlanar);
  return b.build();
}

}  // namespace

TEST_CASE("rows: W u + w of every planar joint and contact kind is the rate of g and of the "
          "tangential slip (central differences)", "[engine][rows]") {
  const Model model = planar_rows_model();
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int sample = 0; sample < 20; ++sample) {
    Eigen::VectorXd q(model.nq), u(model.nu);
    for (int k = 0; k < model.nq; ++k) q(k) = uni(rng);
    for (int k = 0; k < model.nu; ++k) u(k) = uni(rng);
    for (const RowCheck& c : check_rows(model, q, u)) {
      INFO(c.what);
      CHECK(c.gd == Approx(c.fd).margin(tol::kRowsFd));
    }
  }
}

TEST_CASE("rows: W u + w of the spatial joints and of every contact kind on spatial and linear "
          "bodies is the rate of g and of the tangential slip (central differences)",
          "[engine][rows]") {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  for (int sample = 0; sample < 20; ++sample) {
    const Model model = spatial_rows_model(rng);
    Eigen::VectorXd q = make_data(model).q;  // the built orientations (fixed joints aligned)
    Eigen::VectorXd u(model.nu);
    for (int k = 0; k < model.nu; ++k) u(k) = uni(rng);
    const Body& lin = model.bodies[static_cast<size_t>(model.find_body("lin"))];
    // Node translations anywhere; its small rotations at 0, where omega = the rotation DOFs'
    // rates is exact (the frame's R = exp(theta) is not differentiated along theta elsewhere).
    for (int k = 0; k < 3; ++k) q(lin.q_offset + k) = 0.05 * uni(rng);
    // Move the bodies off the built positions: joints violated in translation only.
    for (const char* name : {"s1", "s2"}) {
      const Body& body = model.bodies[static_cast<size_t>(model.find_body(name))];
      for (int k = 0; k < 3; ++k) q(body.q_offset + k) += 0.1 * uni(rng);
    }
    for (const RowCheck& c : check_rows(model, q, u)) {
      INFO(c.what);
      CHECK(c.gd == Approx(c.fd).margin(tol::kRowsFd));
    }
  }
}

TEST_CASE("fixed planar joint: the body is held and the reaction balances gravity, the load and "
          "its moment about the joint", "[engine][rows][joints]") {
  ModelBuilder b;
  Options& o = b.options();
  o.dt = 1e-3;
  o.output_interval = 0.0;
  o.prox.tol_La = o.prox.tol_residual = 1e-14;
  const double m = 2.0, g = 9.81;
  b.set_gravity({0.0, -g, 0.0});
  const Eigen::Vector3d c0(0.3, 0.2, 0.5);  // COM x, y and angle
  const int body = b.add_planar_body("block", m, 0.05, c0);
  const Vec s(0.1, -0.05, 0.0);  // joint point in the body frame
  const Vec r_joint = Vec(c0.x(), c0.y(), 0.0) + rot_z(c0.z()) * s;
  const int f1 = b.add_frame("block-joint", body, s, rot_z(0.2));
  const int f2 = b.add_frame("wall", -1, r_joint, rot_z(c0.z() + 0.2));
  add_joint(b, "weld", JointKind::kFixedPlanar, f1, f2);
  ExternalLoad load;
  load.name = "push";
  load.frame = b.find_frame("block");
  load.F0 = Vec(3.0, -1.0, 0.0);
  load.M0 = Vec(0.0, 0.0, 0.7);
  b.add_load(load);
  const Model model = b.build();
  Data data = make_data(model);
  for (int k = 0; k < 1000; ++k) step(model, data);
  CHECK((data.q - Eigen::Vector3d(c0)).cwiseAbs().maxCoeff() <= tol::kJointDrift);
  CHECK(data.u.cwiseAbs().maxCoeff() <= tol::kJointDrift);
  // Reaction on the block at the joint point: force -(m g + F), moment -(M + (c - r_j) x (m g + F))
  const Vec applied = m * Vec(0.0, -g, 0.0) + load.F0;
  const Vec moment = load.M0 + (Vec(c0.x(), c0.y(), 0.0) - r_joint).cross(applied);
  const int row = model.joint_row[0];
  CHECK(data.La(row) / model.options.dt == Approx(-applied.x()).epsilon(tol::kFixedJointReaction));
  CHECK(data.La(row + 1) / model.options.dt == Approx(-applied.y()).epsilon(tol::kFixedJointReaction));
  CHECK(data.La(row + 2) / model.options.dt == Approx(-moment.z()).epsilon(tol::kFixedJointReaction));
}

TEST_CASE("fixed spatial joint: the body is held and the reaction balances gravity, the load and "
          "its moment about the joint", "[engine][rows][joints]") {
  std::mt19937 rng(23);
  ModelBuilder b;
  Options& o = b.options();
  o.dt = 1e-3;
  o.output_interval = 0.0;
  o.prox.tol_La = o.prox.tol_residual = 1e-14;
  const double m = 1.5, g = 9.81;
  b.set_gravity({0.0, 0.0, -g});
  const Eigen::Quaterniond R0 = random_rotation(rng);
  const Vec c0(0.1, -0.2, 0.4);
  const int body = b.add_spatial_body("bracket", m, Vec(2e-3, 3e-3, 4e-3).asDiagonal(), c0, R0);
  const Vec s(0.05, 0.02, -0.08);  // joint point in the body frame
  const Vec r_joint = c0 + R0 * s;
  const int f1 = b.add_frame("bracket-joint", body, s, R0.toRotationMatrix().transpose());
  const int f2 = b.add_frame("wall", -1, r_joint);
  add_joint(b, "weld", JointKind::kFixedSpatial, f1, f2);
  ExternalLoad load;
  load.name = "push";
  load.frame = b.find_frame("bracket");
  load.F0 = Vec(2.0, -1.0, 0.5);
  load.M0 = Vec(0.3, -0.2, 0.4);
  b.add_load(load);
  const Model model = b.build();
  Data data = make_data(model);
  const Eigen::VectorXd q0 = data.q;
  for (int k = 0; k < 1000; ++k) step(model, data);
  CHECK((data.q - q0).cwiseAbs().maxCoeff() <= tol::kJointDrift);
  CHECK(data.u.cwiseAbs().maxCoeff() <= tol::kJointDrift);
  // Reaction at the joint point (world axes): force -(m g + F), moment -(M + (c - r_j) x (m g + F))
  const Vec applied = m * Vec(0.0, 0.0, -g) + load.F0;
  const Vec moment = load.M0 + (c0 - r_joint).cross(applied);
  const int row = model.joint_row[0];
  for (int k = 0; k < 3; ++k) {
    CHECK(data.La(row + k) / model.options.dt == Approx(-applied(k)).epsilon(tol::kFixedJointReaction));
    CHECK(data.La(row + 3 + k) / model.options.dt == Approx(-moment(k)).epsilon(tol::kFixedJointReaction));
  }
}
