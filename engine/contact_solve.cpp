// (S6) solve the Delassus system for La with the prox solver and the non-convergence policy;
// (S9) position-level correction of closed contacts and joints.
//
//   (S9) at q_{k+1}:  find P with  g_end + G P = y,  y_B = 0 (joints),
//                     y_N >= 0, P_N >= 0, y_N P_N = 0 (contacts active in this step)
//        q <- q + T(q) Mhat^-1 W P         (one projection step with this step's G and W)
//        P: the position multipliers [kg m], La_position in Data
#include <Eigen/Geometry>
#include <cstdio>
#include <memory>
#include <sstream>
#include <utility>

#include "contacts/fclib_io.h"
#include "engine/stages.h"

namespace rubsim {

namespace {

// When the problem's free motion b is not finite the solver is not at fault: the smooth forces
// of this step are. Names the force element whose generalised force is not finite, else the
// largest one (only on the failure path: allocates).
std::string diagnose_free_motion(const Model& model, const Data& data) {
  if (data.problem.b.allFinite()) return "";
  std::ostringstream out;
  out << "; the free motion b is not finite, so the smooth forces of this step are (not the "
         "contact solver): ";
  std::string largest;
  double largest_norm = -1.0;
  for (const auto& element : model.force_elements) {
    Eigen::VectorXd h = Eigen::VectorXd::Zero(model.nu);
    element->add_h(model, data, h);
    if (!h.allFinite()) {
      out << "force element '" << element->name() << "' gives a non-finite force";
      return out.str();
    }
    const double n = h.lpNorm<Eigen::Infinity>();
    if (n > largest_norm) {
      largest_norm = n;
      largest = element->name();
    }
  }
  out << "every force element is finite, the largest generalised force is " << largest_norm
      << " from '" << largest << "'; |u|_max = " << data.u.lpNorm<Eigen::Infinity>()
      << " (an explicit force too stiff for dt, or a state already blown up)";
  return out.str();
}

std::string describe(const Model& model, const Data& data, const SolveStats& s) {
  std::ostringstream out;
  out << "contact solver " << to_string(s.status) << " at t = " << data.t << " s after "
      << s.iterations << " iterations: residual " << s.residual << ", last change " << s.change
      << ", active contacts " << data.step_stats.active_contacts
      << diagnose_free_motion(model, data);
  return out.str();
}

// q += T(q) du for every body (quaternions by the exponential map).
void displace(const Model& model, Data& data, const Eigen::VectorXd& du) {
  for (const Body& b : model.bodies) {
    if (b.kind == BodyKind::kSpatial) {
      data.q.segment<3>(b.q_offset) += du.segment<3>(b.u_offset);
      const Eigen::Vector3d rot = du.segment<3>(b.u_offset + 3);
      Eigen::Quaterniond p(data.q(b.q_offset + 3), data.q(b.q_offset + 4), data.q(b.q_offset + 5),
                           data.q(b.q_offset + 6));
      const double angle = rot.norm();
      if (angle > 0.0) p = p * Eigen::Quaterniond(Eigen::AngleAxisd(angle, rot / angle));
      p.normalize();
      data.q.segment<4>(b.q_offset + 3) << p.w(), p.x(), p.y(), p.z();
    } else {
      data.q.segment(b.q_offset, b.nq) += du.segment(b.u_offset, b.nu);
    }
  }
}

}  // namespace

void solve_contacts(const Model& model, Data& data) {
  if (model.n_rows == 0) return;
  const Options& o = model.options;
  StepStats& st = data.step_stats;
  st.retried = false;
  // Inactive contacts: no impulse; warm start from the previous step for the others.
  for (const ContactBlock& block : data.problem.blocks)
    if (!block.active) data.La.segment(block.offset, block.size).setZero();
  st.solve = solve_prox(data.problem, o.prox, data.La, data.prox);  // (S6)
  if (st.solve.status == SolveStatus::kMaxIterations && o.policy == NonConvergencePolicy::kRetry) {
    // Retry with Alart-Curnier Newton from the prox iterate, at the prox law tolerance.
    NewtonOptions newton;
    newton.tol_fclib = 0.0;
    newton.tol_residual = o.prox.tol_residual;
    if (!data.newton) data.newton = std::make_unique<NewtonWorkspace>();
    const NewtonStats ns = solve_newton(data.problem, newton, data.La, *data.newton);
    st.solve.status = ns.status;
    st.solve.iterations += ns.iterations;
    st.solve.residual = ns.residual;
    st.retried = true;
  }
  RunStats& run = data.run_stats;
  run.solver_iterations += st.solve.iterations;
  run.max_solver_iterations = std::max(run.max_solver_iterations, st.solve.iterations);
  if (st.solve.status != SolveStatus::kConverged) {
    ++run.nonconverged_steps;
    if (!o.dump_unconverged.empty() && run.dumps < o.max_dumps) {
      // A hard problem becomes a regression test: fclib layout, replayable with
      // read_fclib_problem (allocates; only on failing steps).
      char name[32];
      std::snprintf(name, sizeof(name), "step%06ld.hdf5", run.steps + 1);
      write_fclib_local(o.dump_unconverged + name, data.problem, describe(model, data, st.solve));
      ++run.dumps;
    }
    if (o.policy == NonConvergencePolicy::kStop || st.solve.status == SolveStatus::kDiverged)
      throw SolverError(describe(model, data, st.solve));
  }
}

void correct_positions(const Model& model, Data& data) {
  StepStats& st = data.step_stats;
  constraint_positions(model, data, data.g_end);
  double violation = 0.0, penetration = 0.0;
  for (size_t j = 0; j < model.joints.size(); ++j)
    for (int k = 0; k < model.joint_rows[j]; ++k)
      violation = std::max(violation, std::abs(data.g_end(model.joint_row[j] + k)));
  for (size_t c = 0; c < model.contacts.size(); ++c)
    if (data.active[c]) penetration = std::max(penetration, -data.g_end(model.contact_row[c]));
  st.correction = SolveStats();
  const bool needed = violation > 0.0 || penetration > 0.0;
  if (model.options.position_correction && model.n_rows > 0 && needed) {
    // Swap in the position problem: same G, b = g_end, normal rows only (S9).
    const size_t nj = model.joints.size();
    size_t slot = nj;
    for (size_t c = 0; c < model.contacts.size(); ++c) {
      data.blocks_position[slot++].active = data.active[c] != 0;
      if (model.contact_rows[c] > 1) ++slot;
    }
    data.b_position = data.g_end;
    std::swap(data.problem.blocks, data.blocks_position);
    std::swap(data.problem.b, data.b_position);
    data.La_position.setZero();
    st.correction = solve_prox(data.problem, model.options.prox, data.La_position, data.prox);
    std::swap(data.problem.blocks, data.blocks_position);
    std::swap(data.problem.b, data.b_position);
    if (st.correction.status != SolveStatus::kConverged) ++data.run_stats.nonconverged_corrections;
    // du = Mhat^-1 W P
    Eigen::VectorXd& WP = data.scratch_nu;
    WP.setZero();
    for (int r = 0; r < model.n_rows; ++r) {
      const double P = data.La_position(r);
      if (P == 0.0) continue;
      const ConstraintRow& row = data.rows[static_cast<size_t>(r)];
      for (int k = 0; k < row.ndof; ++k) WP(row.dof[k]) += row.W[k] * P;
    }
    solve_mhat(model, data, WP, WP);
    displace(model, data, WP);
    constraint_positions(model, data, data.g_end);
    violation = penetration = 0.0;
    for (size_t j = 0; j < model.joints.size(); ++j)
      for (int k = 0; k < model.joint_rows[j]; ++k)
        violation = std::max(violation, std::abs(data.g_end(model.joint_row[j] + k)));
    for (size_t c = 0; c < model.contacts.size(); ++c)
      if (data.active[c]) penetration = std::max(penetration, -data.g_end(model.contact_row[c]));
  }
  st.max_joint_violation = violation;
  st.max_penetration = std::max(penetration, 0.0);
  data.run_stats.max_joint_violation = std::max(data.run_stats.max_joint_violation, violation);
  data.run_stats.max_penetration = std::max(data.run_stats.max_penetration, st.max_penetration);
}

void displace_positions(const Model& model, Data& data, const Eigen::VectorXd& du) {
  displace(model, data, du);
}

}  // namespace rubsim
