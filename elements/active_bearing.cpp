// The linkage of the active auxiliary bearing: layout (AB8), kinematics (AB9, AB10), the builder
// and the linearised model (AB11) (docs/active-bearing.md).
#include "elements/active_bearing.h"

#include <Eigen/Dense>
#include <cmath>
#include <memory>

#include "base/format.h"
#include "elements/elements.h"
#include "engine/element.h"

namespace rubsim {

namespace {

constexpr double kPi = 3.14159265358979323846;


Eigen::Matrix2d rot(double phi) {
  Eigen::Matrix2d R;
  R << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi);
  return R;
}

Eigen::Vector2d unit(double phi) { return Eigen::Vector2d(std::cos(phi), std::sin(phi)); }

double angle(const Eigen::Vector2d& v) { return std::atan2(v.y(), v.x()); }

// phi + 2 pi k nearest to `near`.
double nearest(double phi, double near) { return near + std::remainder(phi - near, 2.0 * kPi); }

std::string who(const ActiveBearingParameters& p) { return "active bearing '" + p.name + "'"; }

void positive(double v, const ActiveBearingParameters& p, const std::string& quantity,
              const std::string& unit_name) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw ModelError(who(p) + ": " + quantity + " must be > 0 " + unit_name + ", got " + num(v) +
                     " " + unit_name);
}

void non_negative(double v, const ActiveBearingParameters& p, const std::string& quantity,
                  const std::string& unit_name) {
  if (!(v >= 0.0) || !std::isfinite(v))
    throw ModelError(who(p) + ": " + quantity + " must be >= 0 " + unit_name + ", got " + num(v) +
                     " " + unit_name);
}

// Position of a frame on a planar body (or ground) at q.
Eigen::Vector2d frame_position(const Model& model, const Eigen::VectorXd& q, int frame) {
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  if (f.body < 0) return f.r.head<2>();
  const Body& b = model.bodies[static_cast<size_t>(f.body)];
  return q.segment<2>(b.q_offset) + rot(q(b.q_offset + 2)) * f.r.head<2>();
}

// World direction of a frame's x axis on a planar body (or ground) at q.
Eigen::Vector2d frame_axis(const Model& model, const Eigen::VectorXd& q, int frame) {
  const Frame& f = model.frames[static_cast<size_t>(frame)];
  const Eigen::Vector2d local = f.R.col(0).head<2>();
  if (f.body < 0) return local;
  const Body& b = model.bodies[static_cast<size_t>(f.body)];
  return rot(q(b.q_offset + 2)) * local;
}

// Body poses in a fixed order (stator60, armature60, stator61, armature61, ring).
std::array<Eigen::Vector3d, 5> poses(const LinkagePose& pose) {
  return {{pose.stator60, pose.armature60, pose.stator61, pose.armature61, pose.ring}};
}

// d(poses)/dx by central differences (15 x 2), for the initial velocities.
Eigen::Matrix<double, 15, 2> pose_jacobian(const ActiveBearingParameters& p,
                                           const Eigen::Vector2d& x) {
  constexpr double h = 1e-7;
  Eigen::Matrix<double, 15, 2> Jp;
  for (int k = 0; k < 2; ++k) {
    const auto plus = poses(linkage_pose(p, x + h * Eigen::Vector2d::Unit(k)));
    const auto minus = poses(linkage_pose(p, x - h * Eigen::Vector2d::Unit(k)));
    for (int b = 0; b < 5; ++b)
      Jp.block<3, 1>(3 * b, k) =
          (plus[static_cast<size_t>(b)] - minus[static_cast<size_t>(b)]) / (2.0 * h);
  }
  return Jp;
}

}  // namespace

void validate(const ActiveBearingParameters& p) {
  if (p.name.empty()) throw ModelError("active bearing: empty name");
  if (!p.centre.allFinite()) throw ModelError(who(p) + ": centre must be finite");
  if (!std::isfinite(p.orientation)) throw ModelError(who(p) + ": orientation must be finite");
  positive(p.b0, p, "distance b0 = |AM| = |BM|", "m");
  positive(p.c, p, "distance c = |AB|", "m");
  if (!(p.c < 2.0 * p.b0))
    throw ModelError(who(p) + ": distance c = |AB| must be < 2 b0 = " + num(2.0 * p.b0) +
                     " m (triangle A M B), got " + num(p.c) + " m");
  positive(p.CM, p, "distance CM = b0 - a0", "m");
  if (!(p.CM < p.b0))
    throw ModelError(who(p) + ": distance CM must be < b0 = " + num(p.b0) + " m (a0 > 0), got " +
                     num(p.CM) + " m");
  non_negative(p.s_B0, p, "stator centre-of-gravity distance s_B0", "m");
  positive(p.s_T0, p, "armature centre-of-gravity distance s_T0", "m");
  positive(p.m_ActB, p, "stator mass m_ActB", "kg");
  positive(p.I_ActB, p, "stator inertia I_ActB", "kg m^2");
  positive(p.m_ActT, p, "armature mass m_ActT", "kg");
  positive(p.I_ActT, p, "armature inertia I_ActT", "kg m^2");
  positive(p.m_AuxB, p, "ring mass m_AuxB", "kg");
  positive(p.I_AuxB, p, "ring inertia I_AuxB", "kg m^2");
  if (!p.s_AuxB.allFinite())
    throw ModelError(who(p) + ": ring centre of gravity s_AuxB must be finite");
  non_negative(p.c60, p, "membrane stiffness c60", "N/m");
  non_negative(p.c61, p, "membrane stiffness c61", "N/m");
  non_negative(p.d_membrane, p, "membrane damping d_membrane", "N s/m");
  non_negative(p.d_A, p, "joint friction d_A = d_B", "N m s");
  non_negative(p.d_C, p, "joint friction d_C", "N m s");
  if (!(p.e_stop >= 0.0 && p.e_stop <= 1.0))
    throw ModelError(who(p) + ": stop restitution e_stop must be in [0, 1], got " + num(p.e_stop));
  rubsim::validate(p.actuator, who(p) + ": actuator");
  for (int k = 0; k < 2; ++k) {
    const std::string a = k == 0 ? "60" : "61";
    if (!(std::abs(p.x_initial(k)) <= p.actuator.x_max))
      throw ModelError(who(p) + ": initial displacement x" + a + " must be within the stroke +-" +
                       num(p.actuator.x_max) + " m, got " + num(p.x_initial(k)) + " m");
    if (!std::isfinite(p.v_initial(k)))
      throw ModelError(who(p) + ": initial velocity x" + a + "' must be finite");
    if (!std::isfinite(p.i_initial(k)))
      throw ModelError(who(p) + ": initial current command i" + a + " must be finite");
  }
}

LinkageGeometry linkage_geometry(const ActiveBearingParameters& p) {
  validate(p);
  LinkageGeometry g;
  g.b0 = p.b0;
  g.c = p.c;
  g.a0 = p.b0 - p.CM;
  const double h = std::sqrt(p.b0 * p.b0 - 0.25 * p.c * p.c);
  const Eigen::Matrix2d R = rot(p.orientation);
  g.M0 = p.centre;
  g.A = g.M0 + R * Eigen::Vector2d(-0.5 * p.c, -h);  // (AB8)
  g.B = g.M0 + R * Eigen::Vector2d(0.5 * p.c, -h);
  g.theta60 = angle(g.M0 - g.A);
  g.theta61 = angle(g.M0 - g.B);
  g.alpha0 = 2.0 * std::asin(0.5 * p.c / p.b0);
  g.C0 = g.A + g.a0 * unit(g.theta60);
  g.c_M = rot(-g.theta61) * (g.C0 - g.M0);
  return g;
}

LinkagePose linkage_pose(const ActiveBearingParameters& p, const Eigen::Vector2d& x) {
  const LinkageGeometry g = linkage_geometry(p);
  const double L60 = g.a0 + x(0), L61 = g.b0 + x(1);
  const Eigen::Vector2d pl = Eigen::Vector2d(L61, 0.0) + g.c_M;  // C - B in actuator 61's frame
  const Eigen::Vector2d D = g.B - g.A;
  const double kappa =
      (L60 * L60 - D.squaredNorm() - pl.squaredNorm()) / (2.0 * D.norm() * pl.norm());
  if (!(std::abs(kappa) <= 1.0) || !(L60 > 0.0) || !(L61 > 0.0))
    throw ModelError(who(p) + ": the loop cannot be closed at x60 = " + num(x(0)) +
                     " m, x61 = " + num(x(1)) + " m");
  // (AB9) the two roots theta = arg D - arg p +- acos(kappa); the assembly mode of the layout
  const double base = angle(D) - angle(pl), da = std::acos(kappa);
  const double t1 = nearest(base + da, g.theta61), t2 = nearest(base - da, g.theta61);
  const double theta61 = std::abs(t1 - g.theta61) <= std::abs(t2 - g.theta61) ? t1 : t2;
  LinkagePose pose;
  const Eigen::Vector2d e61 = unit(theta61);
  pose.M = g.B + L61 * e61;
  pose.C = g.B + rot(theta61) * pl;
  const double theta60 = nearest(angle(pose.C - g.A), g.theta60);
  const Eigen::Vector2d e60 = unit(theta60);
  auto pose3 = [](const Eigen::Vector2d& r, double phi) {
    return Eigen::Vector3d(r.x(), r.y(), phi);
  };
  pose.stator60 = pose3(g.A + p.s_B0 * e60, theta60);
  pose.armature60 = pose3(g.A + (p.s_T0 + x(0)) * e60, theta60);
  pose.stator61 = pose3(g.B + p.s_B0 * e61, theta61);
  pose.armature61 = pose3(g.B + (p.s_T0 + x(1)) * e61, theta61);
  pose.ring = pose3(pose.M + rot(theta61) * p.s_AuxB, theta61);
  return pose;
}

Eigen::Vector2d forward_kinematics(const ActiveBearingParameters& p, const Eigen::Vector2d& x) {
  return linkage_pose(p, x).M - p.centre;
}

Eigen::Vector2d inverse_kinematics(const ActiveBearingParameters& p, const Eigen::Vector2d& r) {
  const LinkageGeometry g = linkage_geometry(p);
  const Eigen::Vector2d M = g.M0 + r;  // (AB10)
  const double theta61 = angle(M - g.B);
  const Eigen::Vector2d C = M + rot(theta61) * g.c_M;
  return Eigen::Vector2d((C - g.A).norm() - g.a0, (M - g.B).norm() - g.b0);
}

ActiveBearing add_active_bearing(ModelBuilder& b, const ActiveBearingParameters& p) {
  const LinkageGeometry g = linkage_geometry(p);
  const LinkagePose pose = linkage_pose(p, p.x_initial);
  const Eigen::Matrix<double, 15, 2> Jp = pose_jacobian(p, p.x_initial);
  const Eigen::Matrix<double, 15, 1> u0 = Jp * p.v_initial;
  const std::string& n = p.name;
  ActiveBearing ab;
  ab.s0 = p.s_T0;
  auto body = [&](const std::string& name, double m, double J, const Eigen::Vector3d& q0, int k) {
    return b.add_planar_body(n + "/" + name, m, J, q0, u0.segment<3>(3 * k));
  };
  ab.stator60 = body("stator60", p.m_ActB, p.I_ActB, pose.stator60, 0);
  ab.armature60 = body("armature60", p.m_ActT, p.I_ActT, pose.armature60, 1);
  ab.stator61 = body("stator61", p.m_ActB, p.I_ActB, pose.stator61, 2);
  ab.armature61 = body("armature61", p.m_ActT, p.I_ActT, pose.armature61, 3);
  ab.ring = body("ring", p.m_AuxB, p.I_AuxB, pose.ring, 4);
  // Frames (body x axes along the actuator axes, so every local frame has R = I).
  auto local = [](double x, double y) { return Eigen::Vector3d(x, y, 0.0); };
  const int ground_A = b.add_frame(n + "/A", -1, local(g.A.x(), g.A.y()));
  const int ground_B = b.add_frame(n + "/B", -1, local(g.B.x(), g.B.y()));
  ab.stator_frame[0] = b.add_frame(n + "/stator60/A", ab.stator60, local(-p.s_B0, 0.0));
  ab.stator_frame[1] = b.add_frame(n + "/stator61/B", ab.stator61, local(-p.s_B0, 0.0));
  ab.armature_frame[0] = b.find_frame(n + "/armature60");
  ab.armature_frame[1] = b.find_frame(n + "/armature61");
  const int arm60_C = b.add_frame(n + "/armature60/C", ab.armature60, local(g.a0 - p.s_T0, 0.0));
  const int arm61_M = b.add_frame(n + "/armature61/M", ab.armature61, local(g.b0 - p.s_T0, 0.0));
  ab.ring_frame = b.add_frame(n + "/ring/M", ab.ring, local(-p.s_AuxB.x(), -p.s_AuxB.y()));
  const Eigen::Vector2d ring_C = g.c_M - p.s_AuxB;
  const int ring_C_frame = b.add_frame(n + "/ring/C", ab.ring, local(ring_C.x(), ring_C.y()));
  // Joints: 2 + 2 + 2 + 2 + 3 + 2 = 13 rows on 15 DOFs, 2 DOFs left (x60, x61).
  ab.joint_A = add_revolute_joint(b, n + "/joint A", ground_A, ab.stator_frame[0], p.d_A);
  ab.joint_B = add_revolute_joint(b, n + "/joint B", ground_B, ab.stator_frame[1], p.d_A);
  ab.guide[0] = add_prismatic_joint(b, n + "/guide60", ab.stator_frame[0], ab.armature_frame[0]);
  ab.guide[1] = add_prismatic_joint(b, n + "/guide61", ab.stator_frame[1], ab.armature_frame[1]);
  ab.joint_ring = add_fixed_joint(b, n + "/ring on armature61", arm61_M, ab.ring_frame, true);
  ab.joint_C = add_revolute_joint(b, n + "/joint C", arm60_C, ring_C_frame, p.d_C);
  // Membranes along the axes: l = s_T0 + x, so the spring force is c x [T Fig. 2.4].
  ab.membrane[0] = add_spring_damper(b, n + "/membrane60", ab.stator_frame[0], ab.armature_frame[0],
                                     p.c60, p.d_membrane, p.s_T0);
  ab.membrane[1] = add_spring_damper(b, n + "/membrane61", ab.stator_frame[1], ab.armature_frame[1],
                                     p.c61, p.d_membrane, p.s_T0);
  ab.current[0] = b.add_signal(n + "/current command 60 [A]", p.i_initial(0));
  ab.current[1] = b.add_signal(n + "/current command 61 [A]", p.i_initial(1));
  if (p.actuators) {
    for (int k = 0; k < 2; ++k) {
      ab.actuator[static_cast<size_t>(k)] = b.force_element_count();
      b.add_force_element(std::make_shared<Actuator>(
          n + (k == 0 ? "/actuator60" : "/actuator61"), ab.stator_frame[static_cast<size_t>(k)],
          ab.armature_frame[static_cast<size_t>(k)], ab.current[static_cast<size_t>(k)], p.s_T0,
          p.actuator));
    }
  }
  if (p.stroke_stops) {
    // Plane on the stator at x = +-x_max facing the armature's centre of gravity: g = x_max -+ x.
    const int stators[2] = {ab.stator60, ab.stator61};
    for (int k = 0; k < 2; ++k) {
      for (int side = 0; side < 2; ++side) {
        const double sign = side == 0 ? 1.0 : -1.0;
        const std::string tag = std::string(k == 0 ? "60" : "61") + (side == 0 ? "+" : "-");
        const int plane = b.add_frame(n + "/stop" + tag, stators[k],
                                      local(-p.s_B0 + p.s_T0 + sign * p.actuator.x_max, 0.0));
        Contact c;
        c.name = n + "/stop" + tag;
        c.kind = ContactKind::kSpherePlane;
        c.frame1 = ab.armature_frame[static_cast<size_t>(k)];
        c.frame2 = plane;
        c.radius1 = 0.0;
        c.normal = Eigen::Vector3d(-sign, 0.0, 0.0);
        c.friction = FrictionKind::kNone;
        c.e = p.e_stop;
        ab.stop[static_cast<size_t>(2 * k + side)] = b.add_contact(c);
      }
    }
  }
  return ab;
}

Eigen::Vector2d actuator_coordinates(const Model& model, const Data& data,
                                     const ActiveBearing& ab) {
  Eigen::Vector2d x;
  for (int k = 0; k < 2; ++k) {
    const int s = ab.stator_frame[static_cast<size_t>(k)],
              a = ab.armature_frame[static_cast<size_t>(k)];
    x(k) = frame_axis(model, data.q, s)
               .dot(frame_position(model, data.q, a) - frame_position(model, data.q, s)) -
           ab.s0;
  }
  return x;
}

Eigen::Vector2d ring_centre(const Model& model, const Data& data, const ActiveBearing& ab) {
  return frame_position(model, data.q, ab.ring_frame);
}

namespace {

// The linearisation (AB11) on an engine model of the linkage.
class Linearisation {
 public:
  Linearisation(const ActiveBearingParameters& p, const Eigen::Vector3d& gravity) : p_(p) {
    p_.actuators = false;  // k_x belongs to the actuator force, not to C_AB
    p_.stroke_stops = false;
    p_.x_initial.setZero();
    p_.v_initial.setZero();
    ModelBuilder b;
    b.set_gravity(gravity);
    b.options().output_interval = 0.0;
    ab_ = add_active_bearing(b, p_);
    model_ = b.build();
    data_ = std::make_unique<Data>(make_data(model_));
  }

  const Model& model() const { return model_; }
  const ActiveBearing& bearing() const { return ab_; }

  // Sets q to the pose at x (AB9), u = 0.
  void set_pose(const Eigen::Vector2d& x) {
    const auto P = poses(linkage_pose(p_, x));
    const int bodies[5] = {ab_.stator60, ab_.armature60, ab_.stator61, ab_.armature61, ab_.ring};
    for (int k = 0; k < 5; ++k)
      data_->q.segment<3>(model_.bodies[static_cast<size_t>(bodies[k])].q_offset) =
          P[static_cast<size_t>(k)];
    data_->u.setZero();
    data_->t_eval = data_->t;
    evaluate_frames(model_, *data_);
  }

  // N (nu x 2): body velocities for unit actuator rates, from [W_B^T; E] N = [0; I].
  Eigen::MatrixXd velocity_map() {
    const int nu = model_.nu;
    evaluate_constraints(model_, *data_);
    int m = 0;
    for (int r : model_.joint_rows) m += r;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(m + 2, nu);
    for (int r = 0; r < m; ++r) {
      const ConstraintRow& row = data_->rows[static_cast<size_t>(r)];
      for (int k = 0; k < row.ndof; ++k) A(r, row.dof[k]) += row.W[k];
    }
    // E: actuator rates dx/du by central differences of actuator_coordinates (planar: q' = u).
    const Eigen::VectorXd q0 = data_->q;
    constexpr double h = 1e-7;
    for (int j = 0; j < nu; ++j) {
      data_->q = q0;
      data_->q(j) += h;
      const Eigen::Vector2d xp = actuator_coordinates(model_, *data_, ab_);
      data_->q(j) -= 2.0 * h;
      const Eigen::Vector2d xm = actuator_coordinates(model_, *data_, ab_);
      A.block<2, 1>(m, j) = (xp - xm) / (2.0 * h);
    }
    data_->q = q0;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(m + 2, 2);
    rhs.bottomRows<2>().setIdentity();
    return A.fullPivLu().solve(rhs);
  }

  Eigen::MatrixXd mass() const {
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(model_.nu, model_.nu);
    for (const Body& b : model_.bodies) {
      M(b.u_offset, b.u_offset) = M(b.u_offset + 1, b.u_offset + 1) = b.m;
      M(b.u_offset + 2, b.u_offset + 2) = b.I(2, 2);
    }
    return M;
  }

  Eigen::VectorXd h_at(const Eigen::VectorXd& u) {
    data_->u = u;
    evaluate_frames(model_, *data_);
    compute_h(model_, *data_);
    return data_->h;
  }

  // Reduced generalised force Q(x) = N(x)^T h(q(x), 0).
  Eigen::Vector2d reduced_force(const Eigen::Vector2d& x) {
    set_pose(x);
    const Eigen::MatrixXd N = velocity_map();
    return N.transpose() * h_at(Eigen::VectorXd::Zero(model_.nu));
  }

  FrameState ring_frame_state() const { return data_->frames[static_cast<size_t>(ab_.ring_frame)]; }

 private:
  ActiveBearingParameters p_;
  ActiveBearing ab_;
  Model model_;
  std::unique_ptr<Data> data_;
};

}  // namespace

control::BearingModel bearing_model(const ActiveBearingParameters& p,
                                    const Eigen::Vector3d& gravity) {
  Linearisation lin(p, gravity);
  const int nu = lin.model().nu;
  control::BearingModel bm;
  // (AB11) at the concentric position
  lin.set_pose(Eigen::Vector2d::Zero());
  const Eigen::MatrixXd N = lin.velocity_map();
  bm.M = N.transpose() * lin.mass() * N;
  const Eigen::VectorXd h0 = lin.h_at(Eigen::VectorXd::Zero(nu));
  for (int k = 0; k < 2; ++k) {
    const Eigen::VectorXd hk = lin.h_at(N.col(k));  // h is linear in u at fixed q (viscous terms)
    bm.D.col(k) = -(N.transpose() * (hk - h0));
  }
  lin.h_at(Eigen::VectorXd::Zero(nu));
  const FrameState ring = lin.ring_frame_state();
  Eigen::MatrixXd JT = Eigen::MatrixXd::Zero(2, nu);
  for (int k = 0; k < ring.ndof; ++k)
    JT.col(ring.dof[static_cast<size_t>(k)]) += ring.J_T.col(k).head<2>();
  bm.J = JT * N;
  constexpr double dx = 1e-6;
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d e = Eigen::Vector2d::Unit(k);
    bm.C.col(k) = -(lin.reduced_force(dx * e) - lin.reduced_force(-dx * e)) / (2.0 * dx);
  }
  ActiveBearingParameters q = p;
  bm.forward = [q](const Eigen::Vector2d& x) { return forward_kinematics(q, x); };
  bm.inverse = [q](const Eigen::Vector2d& r) { return inverse_kinematics(q, r); };
  bm.k_i_lin = p.actuator.k_i_lin;
  bm.i_max = p.actuator.i_max;
  bm.stroke = p.actuator.x_max;
  return bm;
}

}  // namespace rubsim
