// (S5) the Delassus system  gd_{k+1} = G La + b  over all m rows (inactive contacts skipped).
//
//   G = W^T Mhat^-1 W                                                   (never an explicit inverse)
//     sparse path: G_ij = sum over bodies shared by rows i, j of  W_i[b]^T C_b W_j[b]
//                  with C_b = (Mhat_b^-1)[touched, touched] from factor solves (S3)
//     dense path:  V = Mhat^-1 W (one solve per column), G = W^T V          (reference)
//   active contact:  g_N + gamma dt_pred min(gd_N,free, 0) <= g_tol  (dt_pred: what is left of the
//                    step after the evaluation point: dt, dt/2 midpoint)
//   b_i = W_i^T u_free + w_i                                           every row
//       + e min(gd_N-, 0)                                              normal rows, Newton [T 5.11]
//       + kappa g_0 / dt    if g_0 < 0                                 normal rows, gap stabilisation
//       + g_0 / dt          if g_0 >= 0 and gd_N- >= 0                 normal rows, closing allowance
//     g_0: gap at the step start (g at the evaluation point minus the part of the step already
//     taken, g_0 = g_N - dt_done gd_N-). The allowance lets a contact that is not approaching at
//     the step start close within the step but not beyond, so no impulse acts across a gap that
//     is still open at the step end (no work done at a distance: energy cannot grow).
//       + kappa g_B / dt                                               joint rows, when (S9) is off
#include <algorithm>

#include "engine/stages.h"

namespace rubsim {

namespace {

double row_dot(const ConstraintRow& row, const Eigen::VectorXd& u) {
  double s = 0.0;
  for (int k = 0; k < row.ndof; ++k) s += row.W[k] * u(row.dof[k]);
  return s;
}

}  // namespace

void assemble_delassus(const Model& model, Data& data) {
  const Options& o = model.options;
  ContactProblem& P = data.problem;
  double* G = P.G.valuePtr();
  std::fill(G, G + P.G.nonZeros(), 0.0);
  if (o.delassus == DelassusMethod::kSparse) {
    for (const DelassusEntry& e : data.delassus) {
      const ConstraintRow& ri = data.rows[static_cast<size_t>(e.i)];
      const ConstraintRow& rj = data.rows[static_cast<size_t>(e.j)];
      const BodyBlock& block = data.blocks[static_cast<size_t>(e.body)];
      double s = 0.0;
      for (int a = e.begin_i; a < e.end_i; ++a)
        for (int c = e.begin_j; c < e.end_j; ++c)
          s += ri.W[a] * block.C(ri.touched[a], rj.touched[c]) * rj.W[c];
      G[e.nnz_index] += s;
    }
  } else {
    Eigen::MatrixXd& W = data.W_dense;
    W.setZero();
    for (int r = 0; r < model.n_rows; ++r) {
      const ConstraintRow& row = data.rows[static_cast<size_t>(r)];
      for (int k = 0; k < row.ndof; ++k) W(row.dof[k], r) += row.W[k];
    }
    for (int r = 0; r < model.n_rows; ++r) {
      data.scratch_nu = W.col(r);
      solve_mhat(model, data, data.scratch_nu, data.scratch_nu);
      data.V_dense.col(r) = data.scratch_nu;
    }
    for (const DelassusEntry& e : data.delassus)
      if (e.first) G[e.nnz_index] = W.col(e.i).dot(data.V_dense.col(e.j));
  }

  // b and the block activity.
  const double kappa = o.gap_stabilisation;
  for (int r = 0; r < model.n_rows; ++r)
    P.b(r) = row_dot(data.rows[static_cast<size_t>(r)], data.u_free) + data.rows[static_cast<size_t>(r)].w;
  if (!o.position_correction)
    for (size_t j = 0; j < model.joints.size(); ++j)
      for (int k = 0; k < model.joint_rows[j]; ++k) {
        const int r = model.joint_row[j] + k;
        P.b(r) += kappa * data.rows[static_cast<size_t>(r)].g / o.dt;
      }
  const size_t nj = model.joints.size();
  const double dt_pred =
      o.gamma * (o.integrator == IntegratorKind::kMoreauMidpoint ? 0.5 * o.dt : o.dt);
  const double dt_done = o.integrator == IntegratorKind::kMoreauJeanTheta ? 0.0
                         : o.integrator == IntegratorKind::kMoreauMidpoint ? 0.5 * o.dt
                                                                           : o.dt;
  int active = 0;
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& contact = model.contacts[c];
    const int r = model.contact_row[c];
    ContactBlock& block = P.blocks[nj + c];
    const double g_N = data.rows[static_cast<size_t>(r)].g;
    block.active = g_N + dt_pred * std::min(P.b(r), 0.0) <= o.g_tol;  // b(r) is gd_N,free here
    data.active[c] = block.active ? 1 : 0;
    if (!block.active) continue;
    ++active;
    const double gd_minus = data.gd_begin(r);
    const double g_0 = g_N - dt_done * gd_minus;
    P.b(r) += contact.e * std::min(gd_minus, 0.0);
    if (g_0 < 0.0)
      P.b(r) += kappa * g_0 / o.dt;
    else if (gd_minus >= 0.0)
      P.b(r) += g_0 / o.dt;
  }
  data.step_stats.active_contacts = active;
}

}  // namespace rubsim
