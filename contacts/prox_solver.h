// Prox solvers for a ContactProblem (design section 4).
//
// Fixed-point iteration on the prox formulation, per block i with r_i = alpha / G_ii [T 5.11-5.13]:
//
//   (Q1) y = G La + b
//   (Q2) La_N <- prox_R+(La_N - r_N y_N)
//   (Q3) La_T <- prox_C(La_N)(La_T - r_T y_T)
//   (Q4) La_B <- La_B - r_B y_B
//
// Gauss-Seidel uses each updated block at once; Jacobi updates all blocks from the previous
// iterate. Convergence needs both |La^{k+1} - La^k|_inf <= tol_La (scaled by 1 + |La|_inf) and the
// law residual (law_residual) <= tol_residual.
//
// Choice of r (per row j of a block; G_jj its diagonal entry):
//   normal, planar tangent and bilateral rows:  r_j = alpha / G_jj
//   the two tangent rows of a spatial contact share r_T = alpha / max(G_T1T1, G_T2T2): the disk
//   projection (Q3) has the Coulomb law as its fixed point only for a scalar r_T.
//   Degenerate rows, G_jj <= kTinyDiagonal * max_j G_jj (or G_jj <= 0), take the largest diagonal
//   of the problem instead, r_j = alpha / max_j G_jj (alpha if every diagonal is zero), and are
//   counted in SolveStats::tiny_diagonal_rows. For a positive semi-definite G such a row is zero,
//   y_j = b_j does not depend on La: the iteration still finds La_j where a solution exists
//   (b_N >= 0 gives La_N = 0; a tangent row gives La_T = -mu La_N b_T / |b_T|) and otherwise
//   ends with kMaxIterations. No division by a zero diagonal, no NaN.
//
// One visit of a block (both methods): (Q1) gives y on its rows; then up to local_iterations
// sweeps of (Q2)-(Q4) over the block's own rows, each updating y with the block's diagonal part
// G_ii (y += G_ii dLa), so that local_iterations = 1 is the plain prox step and more sweeps
// approach the exact one-contact solution that Siconos' NSGS computes by a local Newton solve
// (shared/fclib/README.md). Local sweeps stop early once a sweep changes the block by less than
// kLocalRelativeStep of the block's first step. On the fclib problems more local sweeps save
// few outer sweeps and cost more time (docs/benchmarks.md): the default is the plain step.
//
// Accuracy measure of Siconos / fclib (fclib_error, shared/fclib/README.md): with u = G La + b,
// per spatial friction block a
//
//   (Q5) e_a = La_a - P_cone(La_a - [u_N + mu |u_T|, u_T])    (De Saxce's modified velocity)
//   (Q6) error = sqrt(sum_a |e_a|^2) / max(|b|, |La|, |u|)    (no division below machine eps)
//
// with the other kinds: planar friction the same in the plane, unilateral
// e = La_N - prox_R+(La_N - u_N), bilateral e = u_B, inactive blocks e = La.
// With tol_fclib > 0 the solver tests (Q6) instead of the change and law residual; as (Q6) costs
// a product with G (a sweep's work), it is evaluated on a schedule: after sweep 1, then after
// half the sweeps that the error decay between the last two tests predicts are still needed,
// never more than sqrt(k) sweeps after test k; and at max_iterations.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

#include "contacts/contact_problem.h"

namespace rubsim {

enum class ProxMethod { kGaussSeidel, kJacobi };

/// Typed solver options; defaults are what the time stepper uses.
struct ProxOptions {
  ProxMethod method = ProxMethod::kGaussSeidel;
  /// relaxation, r_i = alpha / G_ii, 0 < alpha < 2 (Jacobi: <= 1, less for strongly coupled G)
  double alpha = 1.0;
  double tol_La = 1e-10;        ///< on the change of La, relative to 1 + |La|_inf [N s]
  double tol_residual = 1e-10;  ///< on law_residual [m/s]
  int max_iterations = 10000;
  /// Prox sweeps over a block's own rows per visit (1: plain prox; about 10: near-exact
  /// one-contact solve of Siconos' NSGS); sweeps stop early when they no longer change La [-].
  int local_iterations = 1;
  /// > 0: converged when fclib_error(La) <= tol_fclib instead of the two tests above (Siconos'
  /// accuracy measure (Q6), used by the fclib benchmarks and replays) [-]. 0: not used.
  double tol_fclib = 0.0;
};

/// Relative diagonal below which a row is degenerate (see the r rule above) [-].
constexpr double kTinyDiagonal = 1e-12;
/// A local sweep stops when it changes the block by less than this fraction of its first step.
constexpr double kLocalRelativeStep = 1e-3;

enum class SolveStatus { kConverged, kMaxIterations, kDiverged };

/// Statistics of one solve; written to the output per step.
struct SolveStats {
  SolveStatus status = SolveStatus::kConverged;
  int iterations = 0;
  double residual = 0.0;  ///< law_residual at exit
  double change = 0.0;    ///< last |La^{k+1} - La^k|_inf [N s]
  double fclib_error = std::numeric_limits<double>::quiet_NaN();  ///< (Q6) at exit if tol_fclib > 0
  int tiny_diagonal_rows = 0;  ///< active rows that used the degenerate-diagonal rule
};

/// Workspace sized once per problem size, so that solving allocates nothing.
struct ProxWorkspace {
  Eigen::VectorXd y;       ///< m: G La + b (Jacobi sweep, residuals) [m/s]
  Eigen::VectorXd La_old;  ///< m: iterate before the current sweep [N s]
  Eigen::VectorXd r;       ///< m: prox parameter per row [kg]
  Eigen::VectorXd diag;    ///< m: G_jj [1/kg]
  /// m x 6: row j holds G(j, offset + c), c < size, of the block containing j [1/kg]
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> G_ii;
  /// Sizes every array for m rows; the only function here that allocates.
  void resize(int m);
  bool sized_for(int m) const { return y.size() == m && G_ii.rows() == m; }
};

/// The law residual shared by solvers and tests: the infinity norm over active blocks of the
/// natural map La - prox(La - y) with r = 1 (zero exactly at a solution of (P1)-(P4)), inactive
/// blocks contribute |La|. Units of La times 1/r: used with r = 1 it mixes [N s] and [m/s]
/// consistently only for a scaled problem, so solvers report it next to the change of La.
double law_residual(const ContactProblem& problem, const Eigen::VectorXd& La, ProxWorkspace& work);

/// (Q5), (Q6): the accuracy measure of Siconos and fclib, dimensionless. 0 at a solution.
/// La: m [N s]. Allocates nothing once work is sized for the problem.
double fclib_error(const ContactProblem& problem, const Eigen::VectorXd& La, ProxWorkspace& work);

/// Solves problem for La, starting from La as given (warm start); La of another size than m is
/// set to zero first. Never throws on non-convergence: the status says what happened
/// (kMaxIterations, or kDiverged when an iterate is not finite: La is then the last finite
/// iterate, or the input). Throws std::invalid_argument for an invalid layout or invalid options
/// (validate_layout, validate). Inactive blocks get La = 0. Allocates nothing once work is sized
/// for the problem (sizes it otherwise) and La has m rows.
SolveStats solve_prox(const ContactProblem& problem, const ProxOptions& options,
                      Eigen::VectorXd& La, ProxWorkspace& work);

/// Throws std::invalid_argument naming the option if alpha, tolerances or iterations are invalid.
void validate(const ProxOptions& options);

const char* to_string(SolveStatus status);

}  // namespace rubsim
