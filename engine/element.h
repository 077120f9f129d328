// What an element author needs from the engine (the public side of the step's stages):
// - the base classes of user elements: ForceElement (engine/model.h), Controller
//   (engine/control.h) and Observer (engine/observer.h, derived series written with the output), and the errors: ModelError (engine/model_builder.h) for bad parameters at
//   build time, SolverError for a run that cannot go on;
// - adding a force and torque at a frame to the generalised force h, the energies;
// - the state functions of step stage (S2), for analyses of a model at a given state (a
//   linearisation, post-processing of a result): frame kinematics, smooth forces, constraint rows.
// The stages themselves (engine/stages.h) are the engine's own.
#pragma once

#include <Eigen/Core>
#include <stdexcept>
#include <vector>

#include "engine/data.h"
#include "engine/model.h"
#include "engine/model_builder.h"

namespace rubsim {

/// Thrown when a run cannot go on: the kStop policy when the contact solver does not converge, a
/// blown-up state; what() names the element and has the statistics.
class SolverError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Adds J^T F + J_R^T M of a frame (force F [N] and torque M [N m], world) to the generalised
/// force h. No allocation.
void add_frame_wrench(const FrameState& frame, const Eigen::Vector3d& F, const Eigen::Vector3d& M,
                      Eigen::VectorXd& h);

/// Kinetic energy 1/2 u^T M u and potential energy of gravity and springs [J] at the current state
/// (after evaluate_frames). Linear bodies contribute 1/2 q^T K q - (f + gravity_lin g)^T q.
double kinetic_energy(const Model& model, const Data& data);
double potential_energy(const Model& model, const Data& data);

/// (S2) Frame kinematics (Data::frames) at Data's (q, u, t_eval), every frame. No allocation.
void evaluate_frames(const Model& model, Data& data);
/// Frame kinematics of the listed frames only (indices into Model::frames). No allocation.
void evaluate_frames(const Model& model, Data& data, const std::vector<int>& which);
/// (S2) Smooth forces Data::h at the current frames (after evaluate_frames).
void compute_h(const Model& model, Data& data);
/// (S2), (S4) Constraint rows (Data::rows: W, w, g) of joints and contacts at the current frames.
void evaluate_constraints(const Model& model, Data& data);

}  // namespace rubsim
