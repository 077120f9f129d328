// The step pipeline (design section 3): every integrator runs the same stages; the integrator
// decides where the laws are evaluated (S1) and how positions move (S8). Read this file first.
#include "engine/step.h"

#include <algorithm>

#include "engine/stages.h"

namespace rubsim {

void step(const Model& model, Data& data) {
  // (S10) before the first step: the controllers' first sample at t0
  if (!data.control_started) start_control(model, data);
  // (S1) positions and time at which h, W and the laws are evaluated
  predict_positions(model, data);
  // (S2) kinematics and smooth forces; theta scheme: rigid bodies at q_h (S1a)
  const bool at_q_h = forces_at_predicted_positions(model);
  if (at_q_h) predict_force_positions(model, data);
  evaluate_frames(model, data, model.step_frames);  // the frames something reads
  compute_h(model, data);
  if (at_q_h) restore_positions(model, data);  // back to q_k, the rows' frames again
  // (S2) constraint rows and the active set (S4: W, w)
  evaluate_constraints(model, data);
  // (S3) iteration matrix, factorised once and reused while unchanged
  factorize(model, data);
  // (S5) free velocity and the Delassus system gd+ = G La + b
  free_velocity(model, data);
  assemble_delassus(model, data);
  // (S6) set-valued laws by prox iteration
  solve_contacts(model, data);
  // (S7) velocity update with the impulses
  apply_impulses(model, data);
  // (S8) positions and time
  update_positions(model, data);
  // (S9) position-level correction of closed contacts and joints (also refreshes the frames)
  correct_positions(model, data);
  ++data.run_stats.steps;
  // (S10) sampled controllers due at t_{k+1} read their sensors and hold their outputs
  sample_controllers(model, data);
  IntervalStats& is = data.interval_stats;
  ++is.steps;
  is.max_iterations = std::max(is.max_iterations, data.step_stats.solve.iterations);
  is.max_residual = std::max(is.max_residual, data.step_stats.solve.residual);
  is.nonconverged += data.step_stats.solve.status == SolveStatus::kConverged ? 0 : 1;
  is.max_penetration = std::max(is.max_penetration, data.step_stats.max_penetration);
  is.time += model.options.dt;  // (S11a)
  is.La += data.La;
  for (size_t c = 0; c < is.active.size(); ++c) is.active[c] |= data.active[c];
}

}  // namespace rubsim
