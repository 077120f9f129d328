// (S2) smooth forces h, (S3) iteration matrix and factor, (S5) free velocity, (S7) impulses.
//
//   h = sum_bodies [m g ; -omega x I omega]  (rigid)
//       + f - (D + Omega G) u - (K + Omega K_c + Omega' N_B) q     (linear; Omega = 0 unless spinning)
//       + springs, external loads, viscous joint friction, user force elements
//   (S3) Mhat = M + theta dt D_f + theta^2 dt^2 K_f   (linear bodies; rigid bodies: Mhat = M)
//        D_f = D + Omega_f G, K_f = K + Omega_f K_c at the speed Omega_f of the factorisation,
//        refactorised when |Omega - Omega_f| > refactor_tolerance max(|Omega_f|, 1 rad/s)
//   (S5) u_free = u + Mhat^-1 dt (h - theta dt K_f u)              [Moreau-Jean, theta in [0.5, 1]]
//   (S7) u      = u_free + Mhat^-1 W La
#include <Eigen/Geometry>
#include <cmath>

#include "engine/stages.h"

namespace rubsim {

double implicit_theta(const Options& options) {
  return options.integrator == IntegratorKind::kMoreauJeanTheta ? options.theta : 0.0;
}

void compute_h(const Model& model, Data& data) {
  Eigen::VectorXd& h = data.h;
  h.setZero();
  const Eigen::Vector3d& g = model.options.gravity;
  for (const Body& b : model.bodies) {
    auto hb = h.segment(b.u_offset, b.nu);
    switch (b.kind) {
      case BodyKind::kPlanar:
        if (b.gravity) hb.head<2>() += b.m * g.head<2>();
        break;
      case BodyKind::kSpatial: {
        const Eigen::Vector3d omega = data.u.segment<3>(b.u_offset + 3);
        if (b.gravity) hb.head<3>() += b.m * g;
        hb.tail<3>() -= omega.cross(b.I * omega);  // gyroscopic, body frame
        break;
      }
      case BodyKind::kLinear: {
        const auto u = data.u.segment(b.u_offset, b.nu);
        const auto q = data.q.segment(b.q_offset, b.nq);
        hb += b.f_lin;
        if (b.gravity && b.gravity_lin.size() > 0 && !g.isZero(0.0))
          hb.noalias() += b.gravity_lin * g;  // the body's weight, consistent load
        hb.noalias() -= b.D_lin * u;
        hb.noalias() -= b.K_lin * q;
        if (b.spins) {  // (empty speed matrices skipped: they add zeros)
          const double Omega = b.spin(data.t_eval), Omega_dot = b.spin.derivative(data.t_eval);
          if (b.gyro_lin.nonZeros() > 0) hb.noalias() -= Omega * (b.gyro_lin * u);
          if (b.Kc_lin.nonZeros() > 0) hb.noalias() -= Omega * (b.Kc_lin * q);
          if (b.NB_lin.nonZeros() > 0) hb.noalias() -= Omega_dot * (b.NB_lin * q);
        }
        break;
      }
    }
  }
  for (const SpringDamper& s : model.springs) {
    const FrameState& F1 = data.frames[static_cast<size_t>(s.frame1)];
    const FrameState& F2 = data.frames[static_cast<size_t>(s.frame2)];
    const Eigen::Vector3d d = F2.r - F1.r;
    const double l = d.norm();
    if (!(l > 0.0)) continue;  // direction undefined; the force vanishes for l0 = 0
    const Eigen::Vector3d e = d / l;
    const double f = s.k * (l - s.l0) + s.d * e.dot(F2.v - F1.v);  // tension > 0
    add_frame_wrench(F1, f * e, Eigen::Vector3d::Zero(), h);
    add_frame_wrench(F2, -f * e, Eigen::Vector3d::Zero(), h);
  }
  const double t = data.t_eval;
  for (const ExternalLoad& l : model.loads) {
    const double s = l.shape(t);
    Eigen::Vector3d F = s * l.F0;
    if (l.rotating) {
      const double angle = l.Omega_F * t + l.phase_F;
      F = s * l.F0.norm() * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0);
    }
    add_frame_wrench(data.frames[static_cast<size_t>(l.frame)], F, s * l.M0, h);
  }
  for (const Joint& j : model.joints) {
    if (j.d_viscous == 0.0) continue;
    const FrameState& F1 = data.frames[static_cast<size_t>(j.frame1)];
    const FrameState& F2 = data.frames[static_cast<size_t>(j.frame2)];
    if (j.kind == JointKind::kRevolutePlanar) {
      const Eigen::Vector3d M = -j.d_viscous * (F1.omega - F2.omega).z() * Eigen::Vector3d::UnitZ();
      add_frame_wrench(F1, Eigen::Vector3d::Zero(), M, h);
      add_frame_wrench(F2, Eigen::Vector3d::Zero(), -M, h);
    } else if (j.kind == JointKind::kPrismaticPlanar) {
      const Eigen::Vector3d axis = F1.R.col(0);
      const Eigen::Vector3d v1 = F1.v + F1.omega.cross(F2.r - F1.r);
      const Eigen::Vector3d F = -j.d_viscous * axis.dot(v1 - F2.v) * axis;
      add_frame_wrench(F1, F, (F2.r - F1.r).cross(F), h);
      add_frame_wrench(F2, -F, Eigen::Vector3d::Zero(), h);
    }
  }
  for (const auto& element : model.force_elements) element->add_h(model, data, h);
}

void factorize(const Model& model, Data& data) {
  const Options& o = model.options;
  const double theta = implicit_theta(o);
  bool any = false;
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    BodyBlock& block = data.blocks[i];
    // (S3) reuse the factor while Mhat is unchanged: constant, or a spin speed within tolerance
    double Omega = 0.0;
    if (b.spins) Omega = b.spin(data.t_eval);
    const bool stale = !block.factored || data.factor_dt != o.dt ||
                       (b.spins && std::abs(Omega - block.Omega_factor) >
                                       o.refactor_tolerance * std::max(std::abs(block.Omega_factor), 1.0));
    if (!stale) continue;
    any = true;
    block.factored = true;
    block.Omega_factor = Omega;
    if (b.kind == BodyKind::kLinear) {
      const Eigen::SparseMatrix<double> D_f = b.D_lin + Omega * b.gyro_lin;
      const Eigen::SparseMatrix<double> K_f = b.K_lin + Omega * b.Kc_lin;
      const Eigen::SparseMatrix<double> Mhat =
          b.M_lin + (theta * o.dt) * D_f + (theta * theta * o.dt * o.dt) * K_f;
      const bool symmetric = (Eigen::SparseMatrix<double>(Mhat.transpose()) - Mhat).norm() <=
                             1e-14 * Mhat.norm();
      if (block.sparse.size() != b.nu || block.sparse.symmetric() != symmetric)
        block.sparse.analyze(Mhat, symmetric, "linear body '" + b.name + "'");
      block.sparse.factorize(Mhat);
    } else if (b.kind == BodyKind::kSpatial) {
      block.llt.compute(b.I);
    }
    // Compliance at the DOFs the constraint rows act on: C = (Mhat^-1)[touched, touched].
    const int nt = static_cast<int>(block.touched.size());
    for (int k = 0; k < nt; ++k) {
      block.rhs.setZero();
      block.rhs(block.touched[static_cast<size_t>(k)]) = 1.0;
      if (b.kind == BodyKind::kLinear) {
        block.sparse.solve(block.rhs.data(), block.sol.data());
      } else if (b.kind == BodyKind::kPlanar) {
        block.sol << block.rhs(0) / b.m, block.rhs(1) / b.m, block.rhs(2) / b.I(2, 2);
      } else {
        block.sol.head<3>() = block.rhs.head<3>() / b.m;
        block.sol.tail<3>() = block.llt.solve(block.rhs.tail<3>());
      }
      for (int l = 0; l < nt; ++l) block.C(l, k) = block.sol(block.touched[static_cast<size_t>(l)]);
    }
  }
  if (!any) return;
  data.factor_valid = true;
  data.factor_dt = o.dt;
  ++data.run_stats.factorisations;
}

void solve_mhat(const Model& model, Data& data, const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& body = model.bodies[i];
    BodyBlock& block = data.blocks[i];
    switch (body.kind) {
      case BodyKind::kPlanar:
        x.segment<2>(body.u_offset) = b.segment<2>(body.u_offset) / body.m;
        x(body.u_offset + 2) = b(body.u_offset + 2) / body.I(2, 2);
        break;
      case BodyKind::kSpatial:
        x.segment<3>(body.u_offset) = b.segment<3>(body.u_offset) / body.m;
        x.segment<3>(body.u_offset + 3) = block.llt.solve(b.segment<3>(body.u_offset + 3));
        break;
      case BodyKind::kLinear:
        block.sparse.solve(b.data() + body.u_offset, x.data() + body.u_offset);
        break;
    }
  }
}

void free_velocity(const Model& model, Data& data) {
  const Options& o = model.options;
  const double theta = implicit_theta(o);
  Eigen::VectorXd& rhs = data.scratch_nu;
  rhs = o.dt * data.h;  // (S5)
  if (theta > 0.0) {
    for (size_t i = 0; i < model.bodies.size(); ++i) {
      const Body& b = model.bodies[i];
      if (b.kind != BodyKind::kLinear) continue;
      const auto u = data.u.segment(b.u_offset, b.nu);
      auto r = rhs.segment(b.u_offset, b.nu);
      r.noalias() -= (theta * o.dt * o.dt) * (b.K_lin * u);
      if (b.spins && b.Kc_lin.nonZeros() > 0)
        r.noalias() -= (theta * o.dt * o.dt * data.blocks[i].Omega_factor) * (b.Kc_lin * u);
    }
  }
  solve_mhat(model, data, rhs, data.u_free);
  data.u_free += data.u;
}

void apply_impulses(const Model& model, Data& data) {
  Eigen::VectorXd& WLa = data.scratch_nu;
  WLa.setZero();
  for (int r = 0; r < model.n_rows; ++r) {
    const ConstraintRow& row = data.rows[static_cast<size_t>(r)];
    const double La = data.La(r);
    if (La == 0.0) continue;
    for (int k = 0; k < row.ndof; ++k) WLa(row.dof[k]) += row.W[k] * La;
  }
  solve_mhat(model, data, WLa, data.u);  // (S7) u = u_free + Mhat^-1 W La
  data.u += data.u_free;
}

double kinetic_energy(const Model& model, const Data& data) {
  double T = 0.0;
  for (const Body& b : model.bodies) {
    const auto u = data.u.segment(b.u_offset, b.nu);
    switch (b.kind) {
      case BodyKind::kPlanar: T += 0.5 * (b.m * u.head<2>().squaredNorm() + b.I(2, 2) * u(2) * u(2)); break;
      case BodyKind::kSpatial:
        T += 0.5 * (b.m * u.head<3>().squaredNorm() + u.tail<3>().dot(b.I * u.tail<3>()));
        break;
      case BodyKind::kLinear: T += 0.5 * u.dot(b.M_lin * u); break;
    }
  }
  return T;
}

double potential_energy(const Model& model, const Data& data) {
  double V = 0.0;
  const Eigen::Vector3d& g = model.options.gravity;
  for (const Body& b : model.bodies) {
    if (b.kind == BodyKind::kLinear) {
      const auto q = data.q.segment(b.q_offset, b.nq);
      V += 0.5 * q.dot(b.K_lin * q) - b.f_lin.dot(q);
      if (b.gravity && b.gravity_lin.size() > 0) V -= (b.gravity_lin * g).dot(q);
    } else if (b.gravity) {
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      r.head(b.kind == BodyKind::kPlanar ? 2 : 3) =
          data.q.segment(b.q_offset, b.kind == BodyKind::kPlanar ? 2 : 3);
      V -= b.m * g.dot(r);
    }
  }
  for (const SpringDamper& s : model.springs) {
    const double l = (data.frames[static_cast<size_t>(s.frame2)].r -
                      data.frames[static_cast<size_t>(s.frame1)].r).norm();
    V += 0.5 * s.k * (l - s.l0) * (l - s.l0);
  }
  return V;
}

}  // namespace rubsim
