// The stages of one time step (design section 3), the engine's own header (not installed). Each
// stage is a free function over (const Model&, Data&); engine/step.cpp calls them in order. The
// state functions of (S2) that elements and analyses call (evaluate_frames, compute_h,
// evaluate_constraints) and the element-author functions are in engine/element.h.
//
//   (S1)  predict_positions      positions and time where the laws are evaluated
//   (S1a) predict_force_positions, restore_positions
//                                theta scheme: rigid bodies to q_h = q_k + theta dt T(q_k) u_k for
//                                their explicit forces, then back to q_k (the rows' frames again)
//   (S2)  evaluate_frames        frame kinematics at (q, u, t_eval); the step: Model::step_frames
//         compute_h              smooth forces h(q, u, t_eval)
//         evaluate_constraints   rows of W, w, g for joints and contacts
//   (S3)  factorize              per-body iteration matrix Mhat, refactorised only when it changes
//   (S5)  free_velocity          u_free = u + Mhat^-1 dt (h - theta dt K u)
//         assemble_delassus      the active set (predicted gap with gd_free), G = W^T Mhat^-1 W
//                                (sparse or dense path), b = W^T u_free + w + ...
//   (S6)  solve_contacts         prox iteration for La, with the non-convergence policy
//   (S7)  apply_impulses         u = u_free + Mhat^-1 W La
//   (S8)  update_positions       q_{k+1}, t_{k+1}
//   (S9)  correct_positions      projection of closed contacts and joints onto g >= 0, g_B = 0
//   (S10) sample_controllers     sensors recorded; controllers due at t_{k+1} sample and hold
//         start_control          the first sample at t0 (called once, before the first step)
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/data.h"
#include "engine/element.h"
#include "engine/model.h"

namespace rubsim {

void predict_positions(const Model& model, Data& data);     // (S1)
void predict_force_positions(const Model& model, Data& data);  // (S1a)
void restore_positions(const Model& model, Data& data);     // (S1a) q = q_k, rows' frames
/// make_data: the parts of Data::frames that the model fixes (ground frames; DOFs, Jacobians and
/// the orientation without rotation DOFs of frames on linear bodies), then evaluate_frames.
void init_frames(const Model& model, Data& data);
void factorize(const Model& model, Data& data);             // (S3)
void free_velocity(const Model& model, Data& data);         // (S5)
void assemble_delassus(const Model& model, Data& data);     // (S5)
void solve_contacts(const Model& model, Data& data);        // (S6)
void apply_impulses(const Model& model, Data& data);        // (S7)
void update_positions(const Model& model, Data& data);      // (S8)
void correct_positions(const Model& model, Data& data);     // (S9)
void sample_controllers(const Model& model, Data& data);    // (S10)
void start_control(const Model& model, Data& data);         // (S10) at t0

/// x = Mhat^-1 b for the whole system, block by block (after factorize). b and x of size nu,
/// may alias. No allocation.
void solve_mhat(const Model& model, Data& data, const Eigen::VectorXd& b, Eigen::VectorXd& x);

/// Position-level values g of all rows at the current q (Model::step_frames re-evaluated), for
/// (S9) and the statistics; tangent rows get 0. Contacts: the gap kernels (contacts/geometry.h),
/// the same g_N as evaluate_constraints' rows.
void constraint_positions(const Model& model, Data& data, Eigen::VectorXd& g_end);

/// q += T(q) du for every body (spatial bodies: exponential map of the body-frame rotation).
void displace_positions(const Model& model, Data& data, const Eigen::VectorXd& du);

/// (S1a) applies: Moreau-Jean with Options::explicit_forces_at = kPredicted on a model with
/// position-dependent forces on rigid bodies (Model::rigid_position_forces).
bool forces_at_predicted_positions(const Model& model);

/// Implicitness of the current integrator: theta for Moreau-Jean, 0 for the explicit schemes.
double implicit_theta(const Options& options);

}  // namespace rubsim
