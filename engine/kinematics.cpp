// (S2) frame kinematics and (S2, S4) constraint rows: W (compact columns), w, g, active set.
//
//   frame on a planar body:  r_F = (x, y, 0) + R_z(phi) s,  v_F = v + omega e_z x R_z(phi) s
//   frame on a spatial body: r_F = r + R s,  v_F = v - R [s]x omega_B,  omega_F = R omega_B
//   frame on a linear body:  r_F = r_ref + q[translation dofs],  omega_F = u[rotation dofs]
//   material point p of the frame's body:  v_p = v_F + omega_F x (p - r_F)
//   row along dir between p1 (body of frame 1) and p2 (body of frame 2):
//     gd = dir . (v1(p1) - v2(p2)),   W_1 = J_T1^T dir + J_R1^T ((p1 - r_F1) x dir),  W_2 likewise
//   rotational row about dir:  gd = dir . (omega_1 - omega_2)
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "contacts/geometry.h"
#include "engine/stages.h"

namespace rubsim {

namespace {

Eigen::Matrix3d rot_z(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d S;
  S << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return S;
}

// The parts of a frame's kinematics that the model fixes, written once by make_data
// (init_frames): a ground frame entirely; on a linear body the DOFs, the unit columns of J_T and
// J_R and, without rotation DOFs, R = frame.R. Rigid-body frames: all of it by evaluate_frame.
void frame_layout(const Model& model, const Frame& frame, FrameState& F) {
  F = FrameState();
  if (frame.body < 0) {
    F.r = frame.r;
    F.R = frame.R;
    return;
  }
  const Body& b = model.bodies[static_cast<size_t>(frame.body)];
  if (b.kind != BodyKind::kLinear) return;
  int n = 0;
  for (int k = 0; k < 3; ++k) {
    if (frame.translation_dof[k] < 0) continue;
    F.dof[n] = b.u_offset + frame.translation_dof[k];
    F.J_T(k, n++) = 1.0;
  }
  bool rotates = false;
  for (int k = 0; k < 3; ++k) {
    if (frame.rotation_dof[k] < 0) continue;
    rotates = true;
    F.dof[n] = b.u_offset + frame.rotation_dof[k];
    F.J_R(k, n++) = 1.0;
  }
  F.ndof = n;
  if (!rotates) F.R = Eigen::Matrix3d::Identity() * frame.R;  // as evaluate_frame's theta = 0
}

// The state-dependent kinematics (after frame_layout). On a planar or spatial body only the first
// ndof columns of J_T, J_R are written (the others stay zero); no caller reads past ndof.
void evaluate_frame(const Model& model, const Data& data, const Frame& frame, FrameState& F) {
  if (frame.body < 0) return;  // constant: frame_layout
  F.j_T.setZero();
  F.j_R.setZero();
  const Body& b = model.bodies[static_cast<size_t>(frame.body)];
  const auto q = data.q.segment(b.q_offset, b.nq);
  switch (b.kind) {
    case BodyKind::kPlanar: {
      const Eigen::Matrix3d Rb = rot_z(q(2));
      const Eigen::Vector3d s = Rb * frame.r;
      F.r = Eigen::Vector3d(q(0), q(1), 0.0) + s;
      F.R = Rb * frame.R;
      F.ndof = 3;
      for (int k = 0; k < 3; ++k) F.dof[k] = b.u_offset + k;
      F.J_T.leftCols<3>().setZero();
      F.J_R.leftCols<3>().setZero();
      F.J_T(0, 0) = 1.0;
      F.J_T(1, 1) = 1.0;
      F.J_T(0, 2) = -s.y();
      F.J_T(1, 2) = s.x();
      F.J_R(2, 2) = 1.0;
      break;
    }
    case BodyKind::kSpatial: {
      const Eigen::Quaterniond p(q(3), q(4), q(5), q(6));
      const Eigen::Matrix3d Rb = p.toRotationMatrix();
      F.r = q.head<3>() + Rb * frame.r;
      F.R = Rb * frame.R;
      F.ndof = 6;
      for (int k = 0; k < 6; ++k) F.dof[k] = b.u_offset + k;
      F.J_T.leftCols<3>().setIdentity();
      F.J_T.rightCols<3>() = -Rb * skew(frame.r);
      F.J_R.leftCols<3>().setZero();
      F.J_R.rightCols<3>() = Rb;
      break;
    }
    case BodyKind::kLinear: {
      // Unit Jacobian columns (frame_layout): v and omega are the node's velocity DOFs plus
      // j_T, j_R, the same numbers as the sums over J's columns below.
      F.r = frame.r;
      F.v.setZero();
      F.omega.setZero();
      Eigen::Vector3d theta = Eigen::Vector3d::Zero();
      bool rotates = false;
      for (int k = 0; k < 3; ++k) {
        const int dof = frame.translation_dof[k];
        if (dof < 0) continue;
        F.r(k) += q(dof);
        F.v(k) += data.u(b.u_offset + dof);
      }
      for (int k = 0; k < 3; ++k) {
        const int dof = frame.rotation_dof[k];
        if (dof < 0) continue;
        theta(k) = q(dof);
        rotates = true;
        F.omega(k) += data.u(b.u_offset + dof);
      }
      if (rotates) {  // otherwise R = frame.R, fixed (frame_layout)
        const double angle = theta.norm();
        F.R = (angle > 0.0 ? Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix()
                           : Eigen::Matrix3d::Identity()) *
              frame.R;
      }
      if (frame.spinning) F.j_R = b.spin(data.t_eval) * F.R.col(2);  // prescribed spin, explicit
      F.v += F.j_T;
      F.omega += F.j_R;
      return;
    }
  }
  F.v.setZero();
  F.omega.setZero();
  for (int k = 0; k < F.ndof; ++k) {
    F.v += F.J_T.col(k) * data.u(F.dof[k]);
    F.omega += F.J_R.col(k) * data.u(F.dof[k]);
  }
  F.v += F.j_T;
  F.omega += F.j_R;
}

// Writes one row along `dir` (translational: between material points p1, p2; rotational: about dir).
void write_row(const FrameState& F1, const FrameState& F2, const Eigen::Vector3d& dir,
               const Eigen::Vector3d& p1, const Eigen::Vector3d& p2, bool rotational,
               ConstraintRow& row) {
  row.ndof = F1.ndof + F2.ndof;
  double w = 0.0;
  const FrameState* frames[2] = {&F1, &F2};
  const Eigen::Vector3d* points[2] = {&p1, &p2};
  int n = 0;
  for (int side = 0; side < 2; ++side) {
    const FrameState& F = *frames[side];
    // A frame that does not move (ground) adds no entries and +-0 to w: skipped, same numbers.
    if (F.ndof == 0 && F.j_T == Eigen::Vector3d::Zero() && F.j_R == Eigen::Vector3d::Zero())
      continue;
    const double sign = side == 0 ? 1.0 : -1.0;
    const Eigen::Vector3d arm = *points[side] - F.r;
    const Eigen::Vector3d lever = rotational ? Eigen::Vector3d::Zero() : Eigen::Vector3d(arm.cross(dir));
    for (int k = 0; k < F.ndof; ++k, ++n) {
      row.dof[n] = F.dof[k];
      row.W[n] = sign * (rotational ? F.J_R.col(k).dot(dir)
                                    : F.J_T.col(k).dot(dir) + F.J_R.col(k).dot(lever));
    }
    w += sign * (rotational ? dir.dot(F.j_R) : dir.dot(F.j_T + F.j_R.cross(arm)));
  }
  row.w = w;
}

double row_velocity(const ConstraintRow& row, const Eigen::VectorXd& u) {
  double gd = row.w;
  for (int k = 0; k < row.ndof; ++k) gd += row.W[k] * u(row.dof[k]);
  return gd;
}

// Joint rows of joint j; g of each row into g_out (size >= rows), W/w into rows when write_W.
void joint_rows(const Model& model, Data& data, size_t j, bool write_W, double* g_out) {
  const Joint& joint = model.joints[j];
  const FrameState& F1 = data.frames[static_cast<size_t>(joint.frame1)];
  const FrameState& F2 = data.frames[static_cast<size_t>(joint.frame2)];
  ConstraintRow* rows = &data.rows[static_cast<size_t>(model.joint_row[j])];
  const Eigen::Vector3d d = F1.r - F2.r;
  // Fixed directions: g = dir . (r_1 - r_2) between the frame origins, gd exact. A direction that
  // turns with frame 1 (prismatic) takes body 1's material point at origin 2 instead.
  auto translational = [&](int k, const Eigen::Vector3d& dir, const Eigen::Vector3d& p1) {
    g_out[k] = dir.dot(d);
    if (write_W) write_row(F1, F2, dir, p1, F2.r, false, rows[k]);
  };
  auto rotational = [&](int k, const Eigen::Vector3d& dir, double g) {
    g_out[k] = g;
    if (write_W) write_row(F1, F2, dir, F1.r, F2.r, true, rows[k]);
  };
  const Eigen::Matrix3d R12 = F1.R.transpose() * F2.R;
  const double dphi = -std::atan2(R12(1, 0), R12(0, 0));  // phi_1 - phi_2 about z
  switch (joint.kind) {
    case JointKind::kRevolutePlanar:
      translational(0, Eigen::Vector3d::UnitX(), F1.r);
      translational(1, Eigen::Vector3d::UnitY(), F1.r);
      break;
    case JointKind::kPrismaticPlanar: {
      const Eigen::Vector3d axis = F1.R.col(0);
      const Eigen::Vector3d n = Eigen::Vector3d::UnitZ().cross(axis).normalized();
      translational(0, n, F2.r);
      rotational(1, Eigen::Vector3d::UnitZ(), dphi);
      break;
    }
    case JointKind::kFixedPlanar:
      translational(0, Eigen::Vector3d::UnitX(), F1.r);
      translational(1, Eigen::Vector3d::UnitY(), F1.r);
      rotational(2, Eigen::Vector3d::UnitZ(), dphi);
      break;
    case JointKind::kSpherical:
      for (int k = 0; k < 3; ++k) translational(k, Eigen::Vector3d::Unit(k), F1.r);
      break;
    case JointKind::kFixedSpatial: {
      for (int k = 0; k < 3; ++k) translational(k, Eigen::Vector3d::Unit(k), F1.r);
      const Eigen::Matrix3d E = F1.R * F2.R.transpose();
      const Eigen::Vector3d theta(0.5 * (E(2, 1) - E(1, 2)), 0.5 * (E(0, 2) - E(2, 0)),
                                  0.5 * (E(1, 0) - E(0, 1)));
      for (int k = 0; k < 3; ++k) rotational(3 + k, Eigen::Vector3d::Unit(k), theta(k));
      break;
    }
  }
}

ContactGeometry contact_geometry(const Contact& c, const FrameState& F1, const FrameState& F2) {
  ContactGeometry geo;
  const Eigen::Vector3d axis = F2.R.col(2);
  switch (c.kind) {
    case ContactKind::kSpherePlane:
      geo = sphere_plane(F1.r, c.radius1, F2.r, F2.R * c.normal);
      break;
    case ContactKind::kCircleInCircle:
      geo = circle_in_circle(F1.r, c.radius1, F2.r, c.radius2, axis, F2.R.col(0));
      break;
    case ContactKind::kSphereSphere:
      geo = sphere_sphere(F1.r, c.radius1, F2.r, c.radius2, F2.R.col(1));
      break;
  }
  if (c.friction == FrictionKind::kPlanar) planar_tangents(axis, geo);
  if (c.friction == FrictionKind::kSpatial) {
    if (c.kind == ContactKind::kCircleInCircle)
      planar_tangents(axis, geo);  // t1 circumferential, t2 axial
    else
      spatial_tangents(geo);
  }
  return geo;
}

// g_N alone (the same number as contact_geometry's), for (S9) and the statistics.
double contact_gap(const Contact& c, const FrameState& F1, const FrameState& F2) {
  switch (c.kind) {
    case ContactKind::kSpherePlane:
      return sphere_plane_gap(F1.r, c.radius1, F2.r, F2.R * c.normal);
    case ContactKind::kCircleInCircle:
      return circle_in_circle_gap(F1.r, c.radius1, F2.r, c.radius2, F2.R.col(2));
    case ContactKind::kSphereSphere: return sphere_sphere_gap(F1.r, c.radius1, F2.r, c.radius2);
  }
  return 0.0;
}

}  // namespace

void init_frames(const Model& model, Data& data) {
  for (size_t i = 0; i < model.frames.size(); ++i)
    frame_layout(model, model.frames[i], data.frames[i]);
  evaluate_frames(model, data);
}

void evaluate_frames(const Model& model, Data& data) {
  for (size_t i = 0; i < model.frames.size(); ++i)
    evaluate_frame(model, data, model.frames[i], data.frames[i]);
}

void evaluate_frames(const Model& model, Data& data, const std::vector<int>& which) {
  for (int i : which) {
    const size_t f = static_cast<size_t>(i);
    evaluate_frame(model, data, model.frames[f], data.frames[f]);
  }
}

void evaluate_constraints(const Model& model, Data& data) {
  double g[6];
  for (size_t j = 0; j < model.joints.size(); ++j) {
    joint_rows(model, data, j, true, g);
    for (int k = 0; k < model.joint_rows[j]; ++k) {
      const size_t r = static_cast<size_t>(model.joint_row[j] + k);
      data.rows[r].g = g[k];
      data.gd_begin(static_cast<Eigen::Index>(r)) = row_velocity(data.rows[r], data.u);
    }
  }
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& contact = model.contacts[c];
    const FrameState& F1 = data.frames[static_cast<size_t>(contact.frame1)];
    const FrameState& F2 = data.frames[static_cast<size_t>(contact.frame2)];
    const ContactGeometry geo = contact_geometry(contact, F1, F2);
    const int first = model.contact_row[c];
    const Eigen::Vector3d dirs[3] = {geo.n, geo.t1, geo.t2};
    for (int k = 0; k < model.contact_rows[c]; ++k) {
      ConstraintRow& row = data.rows[static_cast<size_t>(first + k)];
      write_row(F1, F2, dirs[k], geo.p1, geo.p2, false, row);
      row.g = k == 0 ? geo.g_N : 0.0;
      data.gd_begin(first + k) = row_velocity(row, data.u);
    }
  }
}

// Position-level values at the current q (after S8) for the correction (S9) and the statistics.
void constraint_positions(const Model& model, Data& data, Eigen::VectorXd& g_end) {
  evaluate_frames(model, data, model.step_frames);
  double g[6];
  for (size_t j = 0; j < model.joints.size(); ++j) {
    joint_rows(model, data, j, false, g);
    for (int k = 0; k < model.joint_rows[j]; ++k) g_end(model.joint_row[j] + k) = g[k];
  }
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& contact = model.contacts[c];
    const int first = model.contact_row[c];
    g_end(first) = contact_gap(contact, data.frames[static_cast<size_t>(contact.frame1)],
                               data.frames[static_cast<size_t>(contact.frame2)]);
    for (int k = 1; k < model.contact_rows[c]; ++k) g_end(first + k) = 0.0;
  }
}

void add_frame_wrench(const FrameState& frame, const Eigen::Vector3d& F, const Eigen::Vector3d& M,
                      Eigen::VectorXd& h) {
  for (int k = 0; k < frame.ndof; ++k)
    h(frame.dof[k]) += frame.J_T.col(k).dot(F) + frame.J_R.col(k).dot(M);
}

}  // namespace rubsim
