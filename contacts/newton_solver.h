// Semi-smooth (generalised) Newton solver for a ContactProblem on the Alart-Curnier
// augmented-Lagrangian equations, with a regularised Jacobian, a line search on a merit function
// and prox sweeps as the fallback. The second solver of issue 7: it reaches the Siconos accuracy
// (Q6) on problems where Gauss-Seidel stalls (fclib's spheres-in-a-box, W rank deficient).
//
// Unknown La (m), y = G La + b (P1). Per block, with the prox parameters r_j of prox_solver.h
// (r_j = 1 / G_jj, the two tangent rows of a spatial contact share 1 / max(G_T1T1, G_T2T2)),
// R = diag(r):
//
//   (N1) x = La - R y                                                 augmented multiplier
//   (N2) P(x), per block: bilateral  P_B = x_B                      (La_B free)
//                         normal     P_N = max(0, x_N)
//                         friction   P_T = proj onto the disk (interval) of radius mu P_N of x_T
//                         inactive   P = 0
//   (N3) Phi(La) = La - P(La - R (G La + b)) = 0   <=>   (P1)-(P4)            [AC91, CKPS98]
//        the augmented normal P_N (not La_N) sets the friction radius: the classical
//        Alart-Curnier choice (the "Jean-Moreau" variant uses mu La_N); both have the same roots.
//   (N4) generalised Jacobian: J = I - A + A R G, with A = dP/dx in the B-subdifferential,
//        block diagonal:  normal a_N = [x_N > 0]; tangent inside the disk dP_T/dx_T = I;
//        outside (|x_T| > mu P_N) with n = x_T / |x_T|:
//        dP_T/dx_T = mu P_N / |x_T| (I - n n^T),  dP_T/dx_N = mu a_N n              [CKPS98]
//   (N5) regularised Newton step: (J + delta_k A) d = -Phi(La_k), i.e. one Newton step of the
//        proximal subproblem with G + delta_k R^-1 (proximal point [R76]), so that the system
//        stays regular where G is rank deficient (more contacts than body DOF);
//        delta_k = delta * min(1, |Phi_k| / |Phi_0|) -> 0, so the step becomes the plain
//        Newton step near the solution (regularisation ~ residual as in [YF01]).
//   (N6) merit psi(La) = |Phi(La)|^2 / 2; Armijo backtracking t = beta^l, l = 0, 1, ...:
//        accept La_k + t d when psi(La_k + t d) <= (1 - 2 sigma t) max_{i<=k, i>k-M} psi_i
//        (non-monotone reference over the last M merits [GLL86]; M = 1 is the monotone rule)
//   (N7) fallback: when no t >= beta^max_line_search passes (N6) or the factorisation fails,
//        fallback_sweeps prox Gauss-Seidel sweeps (Q1)-(Q4) from La_k, then Newton again.
//   (N8) convergence (every enabled test): fclib_error (Q6) <= tol_fclib and
//        law_residual <= tol_residual (prox_solver.h).
//
// Linear algebra: J has the pattern of G plus the diagonal blocks, which does not depend on La;
// it is assembled in place into a fixed compressed-column pattern and factorised by Eigen's
// SparseLU (COLAMD ordering), whose symbolic analysis is done once per pattern.
//
// [AC91]   P. Alart, A. Curnier, A mixed formulation for frictional contact problems prone to
//          Newton like solution methods, Comput. Methods Appl. Mech. Engrg. 92 (1991) 353-375.
// [CKPS98] P. W. Christensen, A. Klarbring, J.-S. Pang, N. Stromberg, Formulation and
//          comparison of algorithms for frictional contact problems, Int. J. Numer. Meth. Engng.
//          42 (1998) 145-173.
// [R76]    R. T. Rockafellar, Monotone operators and the proximal point algorithm, SIAM J.
//          Control Optim. 14 (1976) 877-898.
// [YF01]   N. Yamashita, M. Fukushima, On the rate of convergence of the Levenberg-Marquardt
//          method, Computing Suppl. 15 (2001) 239-249.
// [GLL86]  L. Grippo, F. Lampariello, S. Lucidi, A nonmonotone line search technique for
//          Newton's method, SIAM J. Numer. Anal. 23 (1986) 707-716.
//
// Allocation: the first solve with a workspace, or with a problem whose G pattern or block
// layout differs from the last one, sizes the vectors, builds the pattern of J and runs the
// symbolic analysis. After that a solve allocates only inside Eigen's SparseLU::factorize and
// SparseLU::solve, once per Newton iteration (measured: 9 blocks, 120 kB per iteration on
// spheres-in-a-box); the line search, the fallback sweeps and the tests (N8) allocate nothing.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <vector>

#include "contacts/contact_problem.h"
#include "contacts/prox_solver.h"

namespace rubsim {

/// Typed options of solve_newton; the defaults solve every fclib problem to 1e-8 (Q6).
struct NewtonOptions {
  /// > 0: converged needs fclib_error (Q6) <= tol_fclib [-]; 0: not tested.
  double tol_fclib = 1e-8;
  /// > 0: converged needs law_residual <= tol_residual [N s, as La for r = 1]; 0: not tested.
  double tol_residual = 0.0;
  int max_iterations = 200;  ///< Newton iterations (each one factorisation) [-]
  /// (N5) proximal regularisation delta at the start, relative to the unit diagonal of R G,
  /// >= 0 (0: plain Newton, singular where G is rank deficient). Every fclib problem converges
  /// to 1e-8 without a fallback for 1e-4..1 (docs/benchmarks.md); 1e-2 is near the fewest
  /// iterations on spheres-in-a-box and Capsules [-].
  double regularisation = 1e-2;
  double sigma = 1e-4;          ///< (N6) Armijo sufficient-decrease parameter, in (0, 0.5) [-]
  double beta = 0.5;            ///< (N6) backtracking factor, in (0, 1) [-]
  int max_line_search = 20;     ///< (N6) backtracking steps before the fallback [-]
  int nonmonotone_memory = 10;  ///< (N6) M, merits the Armijo reference is taken over, >= 1 [-]
  int fallback_sweeps = 20;     ///< (N7) prox Gauss-Seidel sweeps per fallback, >= 1 [-]
};

/// Statistics of one solve_newton call (shares SolveStatus with the prox solvers).
struct NewtonStats {
  SolveStatus status = SolveStatus::kMaxIterations;
  int iterations = 0;              ///< Newton iterations (factorisations attempted) [-]
  double fclib_error = 0.0;        ///< (Q6) at exit [-]
  double residual = 0.0;           ///< law_residual at exit [N s]
  double merit = 0.0;              ///< (N6) psi at exit [(N s)^2]
  int line_search_steps = 0;       ///< (N6) merit evaluations over all iterations [-]
  int fallbacks = 0;               ///< (N7) fallbacks to prox sweeps [-]
  int factorisation_failures = 0;  ///< numerically singular (J + delta A) [-]
  bool analysed = false;           ///< this call ran the symbolic analysis (new pattern) [-]
  int tiny_diagonal_rows = 0;      ///< rows that used the degenerate-diagonal rule of prox_solver.h
};

/// Workspace of solve_newton: the Jacobian pattern, its symbolic factorisation and every vector
/// of the iteration. Holds the pattern of the last problem; a problem with the same G pattern
/// and block layout reuses it.
struct NewtonWorkspace {
  Eigen::VectorXd y;          ///< m: (P1) G La + b at the iterate [m/s]
  Eigen::VectorXd r;          ///< m: prox parameters (N1) [kg]
  Eigen::VectorXd Phi;        ///< m: (N3) at the iterate [N s]
  Eigen::VectorXd d;          ///< m: Newton direction (N5) [N s]
  Eigen::VectorXd rhs;        ///< m: -Phi, right-hand side of (N5) [N s]
  Eigen::VectorXd La_trial;   ///< m: La + t d (N6) [N s]
  Eigen::VectorXd y_trial;    ///< m: G La_trial + b [m/s]
  Eigen::VectorXd Phi_trial;  ///< m: Phi(La_trial) [N s]
  /// m x 6: row j holds A(j, offset + c), c < size, of the block containing j (N4) [-]
  Eigen::Matrix<double, Eigen::Dynamic, 6, Eigen::RowMajor> A;
  Eigen::SparseMatrix<double> J;  ///< m x m: J + delta A (N4), (N5), compressed columns
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  ProxWorkspace prox;      ///< fallback sweeps (N7) and (Q6)
  Eigen::VectorXd merits;  ///< nonmonotone_memory: last merits (N6), ring buffer

  // Pattern of J and its map from G (built once per pattern).
  std::vector<int> columns;          ///< per block a: sorted union of its rows' columns in G and
                                     ///< its own columns, concatenated
  std::vector<int> block_start;      ///< blocks + 1: start of block a in `columns`
  std::vector<int> row_start;        ///< m + 1: start of row j in the row-wise numbering of J
  std::vector<int> g_position;       ///< nnz(G): position in its block's `columns` of each entry
  std::vector<int> g_row_start;      ///< m + 1: start of row j of G in `g_position`
  std::vector<int> to_column_major;  ///< nnz(J): row-wise entry -> index in J.valuePtr()
  std::vector<int> pattern_inner;    ///< nnz(G): column indices of G, row by row (pattern key)
  std::vector<int> pattern_blocks;   ///< 2 per block: offset, size (pattern key)
  bool analysed = false;             ///< lu holds the symbolic analysis of J's pattern
};

/// Solves problem for La by (N1)-(N8), starting from La as given (warm start); La of another size
/// than m is set to zero first, inactive blocks get La = 0. Never throws on non-convergence:
/// kMaxIterations, or kDiverged when Phi (N3) at the start is not finite (a non-finite warm start
/// or problem data; La is then left as given). Later iterates stay finite: (N6) rejects a
/// non-finite merit and the fallback (N7) keeps the last finite iterate. Throws
/// std::invalid_argument for an invalid layout (validate_layout) or options. An empty problem
/// (m = 0) is converged at once. Allocates as stated in the header comment.
NewtonStats solve_newton(const ContactProblem& problem, const NewtonOptions& options,
                         Eigen::VectorXd& La, NewtonWorkspace& work);

/// (N1)-(N4) at La, for tests and diagnostics: Phi(La) into work.Phi, y into work.y, the
/// generalised Jacobian J (N4) (delta = 0) into work.J; returns psi(La) (N6). Sizes the
/// workspace like solve_newton. Throws std::invalid_argument for an invalid layout or a La of
/// another size than m.
double alart_curnier(const ContactProblem& problem, const Eigen::VectorXd& La,
                     NewtonWorkspace& work);

/// Throws std::invalid_argument naming the option if a tolerance, iteration count or line-search
/// parameter is out of range, or if neither tolerance is enabled.
void validate(const NewtonOptions& options);

}  // namespace rubsim
