// (S1) where the laws are evaluated and (S8) the position update, per integrator.
//
//   Moreau-Jean theta:  (S1) evaluate W, g and the laws at q_k, t_k + theta dt
//                       (S1a) explicit forces of rigid bodies at q_h = q_k + theta dt T(q_k) u_k
//                             (Options::explicit_forces_at = kPredicted; linear bodies at q_k)
//                       (S8) q_{k+1} = q_k + dt T(q_k) ((1 - theta) u_k + theta u_{k+1})
//   Moreau midpoint:    (S1) q_M = q_k + dt/2 T(q_k) u_k, evaluate at q_M, t_k + dt/2
//                       (S8) q_{k+1} = q_M + dt/2 T(q_M) u_{k+1}
//   half-explicit:      (S1) q_{k+1} = q_k + dt T(q_k) u_k, evaluate at q_{k+1}, t_k + dt
//                       (S8) positions already updated
// Spatial bodies move on SO(3) by the exponential map of the body-frame rotation increment.
#include "engine/stages.h"

namespace rubsim {

void predict_positions(const Model& model, Data& data) {
  const Options& o = model.options;
  data.q_begin = data.q;
  data.u_begin = data.u;
  switch (o.integrator) {
    case IntegratorKind::kMoreauJeanTheta:
      data.t_eval = data.t + o.theta * o.dt;
      break;
    case IntegratorKind::kMoreauMidpoint:
      data.scratch_nu = (0.5 * o.dt) * data.u;
      displace_positions(model, data, data.scratch_nu);
      data.t_eval = data.t + 0.5 * o.dt;
      break;
    case IntegratorKind::kHalfExplicit:
      data.scratch_nu = o.dt * data.u;
      displace_positions(model, data, data.scratch_nu);
      data.t_eval = data.t + o.dt;
      break;
  }
}

bool forces_at_predicted_positions(const Model& model) {
  const Options& o = model.options;
  return o.integrator == IntegratorKind::kMoreauJeanTheta &&
         o.explicit_forces_at == ExplicitForcesAt::kPredicted && model.rigid_position_forces;
}

void predict_force_positions(const Model& model, Data& data) {
  const double c = model.options.theta * model.options.dt;
  Eigen::VectorXd& du = data.scratch_nu;
  for (const Body& b : model.bodies) {
    auto d = du.segment(b.u_offset, b.nu);
    if (b.kind == BodyKind::kLinear)
      d.setZero();
    else
      d = c * data.u.segment(b.u_offset, b.nu);  // (S1a)
  }
  displace_positions(model, data, du);
  for (const Body& b : model.bodies)  // linear bodies exactly at q_k (q + 0 turns -0.0 into +0.0)
    if (b.kind == BodyKind::kLinear)
      data.q.segment(b.q_offset, b.nq) = data.q_begin.segment(b.q_offset, b.nq);
}

void restore_positions(const Model& model, Data& data) {
  data.q = data.q_begin;
  evaluate_frames(model, data, model.rigid_row_frames);  // the other frames are the same at q_k
}

void update_positions(const Model& model, Data& data) {
  const Options& o = model.options;
  switch (o.integrator) {
    case IntegratorKind::kMoreauJeanTheta:
      data.scratch_nu = (o.dt * (1.0 - o.theta)) * data.u_begin + (o.dt * o.theta) * data.u;
      displace_positions(model, data, data.scratch_nu);
      break;
    case IntegratorKind::kMoreauMidpoint:
      data.scratch_nu = (0.5 * o.dt) * data.u;
      displace_positions(model, data, data.scratch_nu);
      break;
    case IntegratorKind::kHalfExplicit:
      break;
  }
  data.t += o.dt;
}

}  // namespace rubsim
