// Data: everything that changes during a run (design section 2). Sized once from the Model by
// make_data(); nothing in it is resized inside a step.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <vector>

#include "contacts/contact_problem.h"
#include "contacts/newton_solver.h"
#include "contacts/prox_solver.h"
#include "engine/factor.h"
#include "engine/model.h"

namespace rubsim {

/// Kinematics of one frame at the current state, with the Jacobians on at most 6 body DOFs:
///   v = J_T u[dof] + j_T,  omega = J_R u[dof] + j_R     (world components)
/// Only the first ndof columns of J_T, J_R are meaningful (the others are zero). What the model
/// fixes is written once by make_data (init_frames): all of a ground frame; ndof, dof, J_T, J_R
/// and, without rotation DOFs, R of a frame on a linear body.
struct FrameState {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();      ///< position [m]
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< orientation (columns: frame axes)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();      ///< velocity [m/s]
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< angular velocity [rad/s]
  int ndof = 0;                                     ///< DOFs the frame moves with (0: ground)
  std::array<int, 6> dof{};                         ///< their global u indices
  Eigen::Matrix<double, 3, 6> J_T = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Matrix<double, 3, 6> J_R = Eigen::Matrix<double, 3, 6>::Zero();
  Eigen::Vector3d j_T = Eigen::Vector3d::Zero();    ///< explicit time dependence [m/s]
  Eigen::Vector3d j_R = Eigen::Vector3d::Zero();    ///< explicit time dependence [rad/s]
};

/// One constraint row: a column of W in compact form (at most 12 DOFs: two frames).
///   gd = sum_k W[k] u[dof[k]] + w
struct ConstraintRow {
  int ndof = 0;
  std::array<int, 12> dof{};
  std::array<double, 12> W{};
  std::array<int, 12> touched{};  ///< per entry: index into the body block's `touched` list
  std::array<int, 2> body{{-1, -1}};  ///< bodies of frame 1 and frame 2 (-1: ground)
  int split = 0;      ///< entries [0, split) belong to frame 1, [split, ndof) to frame 2
  double w = 0.0;     ///< explicit time dependence of gd [m/s or rad/s]
  double g = 0.0;     ///< position-level value: gap (normal rows), violation (joint rows), else 0
};

/// Per-body iteration matrix and its factorisation (S3). Rigid bodies: M = diag(m, m, J) (planar)
/// or diag(m I_3, I) (spatial, LLT of I); linear bodies: sparse Mhat = M + theta dt D + theta^2 dt^2 K (CHOLMOD or UMFPACK).
struct BodyBlock {
  Eigen::LLT<Eigen::Matrix3d> llt;  ///< spatial bodies: LLT of the body-frame inertia I
  SparseFactor sparse;                                  ///< linear bodies
  std::vector<int> touched;       ///< local DOFs that constraint rows act on (sorted)
  Eigen::MatrixXd C;              ///< compliance (Mhat^-1)[touched, touched] [1/kg]
  Eigen::VectorXd rhs, sol;       ///< workspace for one solve, size nu
  double Omega_factor = 0.0;      ///< spin speed Mhat was factorised at [rad/s] (spinning bodies)
  bool factored = false;          ///< holds a factor of Mhat
};

/// Entry of the fixed sparsity pattern of G: rows i, j share body `body`.
struct DelassusEntry {
  int i = 0, j = 0;           ///< constraint rows
  int body = 0;               ///< the shared body
  int begin_i = 0, end_i = 0; ///< entries of row i on that body
  int begin_j = 0, end_j = 0; ///< entries of row j on that body
  int nnz_index = 0;          ///< index into problem.G.valuePtr()
  bool first = true;          ///< first entry of the pair (i, j) (dense path writes once)
};

/// Statistics of one step, written to the output.
struct StepStats {
  SolveStats solve;                 ///< the velocity-level solve (S6)
  SolveStats correction;            ///< the position correction solve (S9)
  int active_contacts = 0;
  double max_penetration = 0.0;     ///< max(-g_N) over active contacts at the step end [m]
  double max_joint_violation = 0.0; ///< max |g_B| at the step end [m or rad]
  bool retried = false;
};

/// Figures since the last output row: the worst solver figures (the solver series reports them
/// per row, so no step's trouble is hidden between rows) and the impulses summed over the steps
/// (S11a), so that a row's average force la = sum La / sum dt keeps every impulse between rows
/// and does not depend on dt (an impact's La / dt of one step would grow as 1 / dt).
struct IntervalStats {
  int steps = 0;
  int max_iterations = 0;
  double max_residual = 0.0;
  int nonconverged = 0;
  double max_penetration = 0.0;
  double time = 0.0;                  ///< sum of the steps' dt [s]
  Eigen::VectorXd La;                 ///< m impulses summed over the steps [N s]
  std::vector<unsigned char> active;  ///< per contact: active in at least one of the steps
};

/// Starts a new output interval (no allocation).
void reset_interval(IntervalStats& is);

/// Totals over a run.
struct RunStats {
  long steps = 0;
  long solver_iterations = 0;
  int max_solver_iterations = 0;
  long nonconverged_steps = 0;
  long nonconverged_corrections = 0;  ///< (S9) position solves that did not converge
  int dumps = 0;                      ///< contact problems written (Options::dump_unconverged)
  long factorisations = 0;
  double max_penetration = 0.0;
  double max_joint_violation = 0.0;
};

struct Data {
  double t = 0.0;              ///< time [s]
  Eigen::VectorXd q;           ///< nq positions (q_h from (S1a) until restore_positions)
  Eigen::VectorXd u;           ///< nu velocities
  Eigen::VectorXd h;           ///< nu smooth forces (S2) [N]
  Eigen::VectorXd u_free;      ///< nu velocity without constraint impulses (S5)
  Eigen::VectorXd u_begin;     ///< nu velocity at the step start
  Eigen::VectorXd q_begin;     ///< nq positions at the step start
  Eigen::VectorXd scratch_nu;  ///< nu workspace
  Eigen::VectorXd scratch_nq;  ///< nq workspace

  std::vector<FrameState> frames;        ///< one per Model::frames. The step evaluates only
                                         ///< Model::step_frames (the others keep the state of the
                                         ///< last evaluate_frames(model, data), e.g. make_data's);
                                         ///< after (S1a) those not in Model::rigid_row_frames stay
                                         ///< at q_h until (S9)
  std::vector<BodyBlock> blocks;         ///< one per Model::bodies
  bool factor_valid = false;             ///< (S3) blocks hold a factor of the current Mhat
  double factor_dt = 0.0;                ///< dt the factor was computed with

  std::vector<ConstraintRow> rows;       ///< m rows (joints, then contacts)
  std::vector<unsigned char> active;     ///< per contact: active in this step
  Eigen::VectorXd gd_begin;              ///< m relative velocities at the evaluation point
  Eigen::VectorXd g_end;                 ///< m position-level values after the step (S9)
  double t_eval = 0.0;                   ///< time where h and the laws are evaluated (S1) [s]
  ContactProblem problem;                ///< (S5) G, b over all m rows; inactive blocks skipped
  std::vector<DelassusEntry> delassus;   ///< fixed pattern of G
  Eigen::VectorXd La;                    ///< m impulses of the last step [N s] (warm start)
  Eigen::VectorXd La_position;           ///< m position-correction multipliers
  ProxWorkspace prox;
  /// Workspace of the kRetry policy's Newton solver, created on its first use (SparseLU is not
  /// movable, so it is held by pointer).
  std::unique_ptr<NewtonWorkspace> newton;
  // Position correction (S9) swaps these in for problem.blocks and problem.b.
  std::vector<ContactBlock> blocks_position;
  Eigen::VectorXd b_position;
  // Dense Delassus path (DelassusMethod::kDense): W dense and Mhat^-1 W.
  Eigen::MatrixXd W_dense, V_dense;

  // Sampled control (S10, engine/control.h).
  Eigen::VectorXd signals;                 ///< one per Model::signals, held between samples
  std::vector<SensorState> sensors;        ///< one per Model::sensors
  std::vector<ControllerRun> controllers;  ///< one per Model::controllers
  std::vector<double> element_scratch;     ///< one force element's output row (sensors)
  bool control_started = false;            ///< the controllers took their sample at t0
  /// One per Model::observers (engine/observer.h (O2)); nullptr: the observer does not apply.
  std::vector<std::unique_ptr<ObserverState>> observers;

  StepStats step_stats;
  IntervalStats interval_stats;
  RunStats run_stats;
};

/// Sizes a Data for the model and sets the initial state q0, u0 at t0 (allocates).
Data make_data(const Model& model);

/// (S11a) Average force of constraint row `row` over the output interval so far:
/// sum La / sum dt over its steps [N or N m]; before the interval's first step the last step's
/// La / dt.
double average_force(const Model& model, const Data& data, int row);

}  // namespace rubsim
