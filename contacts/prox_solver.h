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
#pragma once

#include <Eigen/Core>
#include <string>

#include "contacts/contact_problem.h"

namespace rubsim {

enum class ProxMethod { kGaussSeidel, kJacobi };

/// Typed solver options; defaults are what the time stepper uses.
struct ProxOptions {
  ProxMethod method = ProxMethod::kGaussSeidel;
  double alpha = 1.0;           ///< relaxation, r_i = alpha / G_ii, 0 < alpha < 2 (Jacobi: <= 1)
  double tol_La = 1e-10;        ///< on the change of La, relative to 1 + |La|_inf [N s]
  double tol_residual = 1e-10;  ///< on law_residual [m/s]
  int max_iterations = 10000;
};

enum class SolveStatus { kConverged, kMaxIterations, kDiverged };

/// Statistics of one solve; written to the output per step.
struct SolveStats {
  SolveStatus status = SolveStatus::kConverged;
  int iterations = 0;
  double residual = 0.0;   ///< law_residual at exit
  double change = 0.0;     ///< last |La^{k+1} - La^k|_inf
};

/// Workspace sized once per problem size, so that solving allocates nothing.
struct ProxWorkspace {
  Eigen::VectorXd y, La_old, r, diag;
  void resize(int m);
};

/// The law residual shared by solvers and tests: the infinity norm over active blocks of the
/// natural map La - prox(La - y) with r = 1 (zero exactly at a solution of (P1)-(P4)), inactive
/// blocks contribute |La|. Units of La times 1/r: used with r = 1 it mixes [N s] and [m/s]
/// consistently only for a scaled problem, so solvers report it next to the change of La.
double law_residual(const ContactProblem& problem, const Eigen::VectorXd& La,
                    ProxWorkspace& work);

/// Solves problem for La, starting from La as given (warm start). Never throws on
/// non-convergence: the status says what happened.
SolveStats solve_prox(const ContactProblem& problem, const ProxOptions& options,
                      Eigen::VectorXd& La, ProxWorkspace& work);

/// Throws std::invalid_argument naming the option if alpha, tolerances or iterations are invalid.
void validate(const ProxOptions& options);

const char* to_string(SolveStatus status);

}  // namespace rubsim
