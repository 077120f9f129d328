// Prox Gauss-Seidel and Jacobi (contacts/prox_solver.h) on small problems with closed-form or
// manufactured solutions, their agreement, warm start, and the statuses of failed solves.
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "contacts/prox.h"
#include "contacts/prox_solver.h"
#include "tests/contacts/problem_factory.h"
#include "tests/support/tolerances.h"

namespace {

using rubsim::BlockKind;
using rubsim::ContactBlock;
using rubsim::ContactProblem;
using rubsim::ProxMethod;
using rubsim::ProxOptions;
using rubsim::ProxWorkspace;
using rubsim::SolveStats;
using rubsim::SolveStatus;
using rubsim::tol::kAnalytic;
using rubsim::tol::kSolverAgreement;
using rubsim::test::make_block;
using rubsim::test::make_problem;
using rubsim::test::manufactured_problem;
using rubsim::test::Manufactured;
using rubsim::test::random_spd;

ProxOptions tight(ProxMethod method = ProxMethod::kGaussSeidel) {
  ProxOptions options;
  options.method = method;
  options.tol_La = 1e-13;
  options.tol_residual = 1e-13;
  options.max_iterations = 100000;
  return options;
}

/// Solves from zero and requires convergence.
Eigen::VectorXd solve(const ContactProblem& problem, const ProxOptions& options,
                      SolveStats* stats_out = nullptr) {
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  ProxWorkspace work;
  const SolveStats stats = rubsim::solve_prox(problem, options, La, work);
  INFO("status " << rubsim::to_string(stats.status) << " after " << stats.iterations
                 << " iterations, residual " << stats.residual);
  REQUIRE(stats.status == SolveStatus::kConverged);
  if (stats_out) *stats_out = stats;
  return La;
}

/// Checks (P1)-(P4) one by one on the result, with the physical meaning of each law.
void require_laws(const ContactProblem& problem, const Eigen::VectorXd& La, double tol) {
  const Eigen::VectorXd y = problem.G * La + problem.b;
  for (const ContactBlock& block : problem.blocks) {
    const int o = block.offset;
    if (!block.active) {
      REQUIRE(La.segment(o, block.size).norm() == 0.0);
      continue;
    }
    if (block.kind == BlockKind::kBilateral) {
      REQUIRE(y.segment(o, block.size).norm() <= tol);  // joint closed
      continue;
    }
    REQUIRE(La[o] >= 0.0);                   // contact pushes, never pulls
    REQUIRE(y[o] >= -tol);                   // no approach after the step
    REQUIRE(std::abs(La[o] * y[o]) <= tol);  // force only while closed
    if (block.kind == BlockKind::kUnilateral) continue;
    const int nT = block.size - 1;
    const Eigen::VectorXd La_T = La.segment(o + 1, nT);
    const Eigen::VectorXd y_T = y.segment(o + 1, nT);
    REQUIRE(La_T.norm() <= block.mu * La[o] + tol);  // inside the friction cone
    if (y_T.norm() > 1e-6) {                         // sliding: maximal dissipation
      const Eigen::VectorXd expected = -block.mu * La[o] * y_T / y_T.norm();
      REQUIRE((La_T - expected).norm() <= tol * 1e3);
    }
  }
}

}  // namespace

TEST_CASE("single unilateral contact: La_N = max(0, -b / G)", "[contacts][solver]") {
  for (const ProxMethod method : {ProxMethod::kGaussSeidel, ProxMethod::kJacobi}) {
    for (const double b : {-2.0, -1e-3, 0.0, 1.0}) {
      const ContactProblem problem =
          make_problem(Eigen::MatrixXd::Constant(1, 1, 4.0), Eigen::VectorXd::Constant(1, b),
                       {make_block(BlockKind::kUnilateral, 0, 1)});
      const Eigen::VectorXd La = solve(problem, tight(method));
      REQUIRE(La[0] == Approx(std::max(0.0, -b / 4.0)).margin(kAnalytic));
    }
  }
}

TEST_CASE("spatial friction contact: sticking and sliding in closed form", "[contacts][solver]") {
  // Decoupled G = diag(g_N, g_T, g_T): La_N = -b_N / g_N; sticking iff |b_T| / g_T <= mu La_N.
  const double g_N = 2.0, g_T = 3.0, mu = 0.5, b_N = -1.0;
  Eigen::MatrixXd G = Eigen::Vector3d(g_N, g_T, g_T).asDiagonal();
  const double La_N = -b_N / g_N;
  SECTION("sticking: La_T = -b_T / g_T, the contact does not slip") {
    const Eigen::Vector3d b(b_N, 0.3, -0.4);  // |b_T| / g_T = 0.1667 < mu La_N = 0.25
    const ContactProblem problem =
        make_problem(G, b, {make_block(BlockKind::kFriction3D, 0, 3, mu)});
    const Eigen::VectorXd La = solve(problem, tight());
    REQUIRE(La[0] == Approx(La_N).margin(kAnalytic));
    REQUIRE(La[1] == Approx(-0.3 / g_T).margin(kAnalytic));
    REQUIRE(La[2] == Approx(0.4 / g_T).margin(kAnalytic));
    REQUIRE((G * La + b).norm() <= kAnalytic);
  }
  SECTION("sliding: La_T = -mu La_N b_T / |b_T|, slip along b_T") {
    const Eigen::Vector3d b(b_N, 3.0, -4.0);  // |b_T| / g_T = 1.667 > mu La_N
    const ContactProblem problem =
        make_problem(G, b, {make_block(BlockKind::kFriction3D, 0, 3, mu)});
    const Eigen::VectorXd La = solve(problem, tight());
    REQUIRE(La[0] == Approx(La_N).margin(kAnalytic));
    REQUIRE(La[1] == Approx(-mu * La_N * 3.0 / 5.0).margin(kAnalytic));
    REQUIRE(La[2] == Approx(mu * La_N * 4.0 / 5.0).margin(kAnalytic));
    const Eigen::Vector3d y = G * La + b;
    REQUIRE(y[1] / y.tail<2>().norm() == Approx(0.6).margin(kAnalytic));  // slips along b_T
  }
  SECTION("separating: no force at all, however fast the tangential motion") {
    const Eigen::Vector3d b(0.5, 3.0, -4.0);
    const ContactProblem problem =
        make_problem(G, b, {make_block(BlockKind::kFriction3D, 0, 3, mu)});
    REQUIRE(solve(problem, tight()).norm() == 0.0);
  }
}

TEST_CASE("planar friction with normal-tangent coupling slides in closed form",
          "[contacts][solver]") {
  // G = [[a, c], [c, d]], sliding with y_T > 0: La_T = -mu La_N and y_N = 0 give
  // La_N = -b_N / (a - c mu).
  const double a = 2.0, c = 0.5, d = 1.0, mu = 0.3;
  Eigen::Matrix2d G;
  G << a, c, c, d;
  const Eigen::Vector2d b(-1.0, 2.0);
  const ContactProblem problem = make_problem(G, b, {make_block(BlockKind::kFriction2D, 0, 2, mu)});
  for (const ProxMethod method : {ProxMethod::kGaussSeidel, ProxMethod::kJacobi}) {
    const Eigen::VectorXd La = solve(problem, tight(method));
    const double La_N = -b[0] / (a - c * mu);
    REQUIRE(La[0] == Approx(La_N).margin(kAnalytic));
    REQUIRE(La[1] == Approx(-mu * La_N).margin(kAnalytic));
    REQUIRE((G * La + b)[1] > 0.0);  // slides in the assumed direction
  }
}

TEST_CASE("bilateral rows close the joint: La_B = -G^-1 b", "[contacts][solver]") {
  Eigen::Matrix2d G;
  G << 2.0, 0.8, 0.8, 1.0;
  const Eigen::Vector2d b(-3.0, 1.0);
  const ContactProblem problem = make_problem(G, b, {make_block(BlockKind::kBilateral, 0, 2)});
  const Eigen::Vector2d expected = -G.inverse() * b;
  for (const ProxMethod method : {ProxMethod::kGaussSeidel, ProxMethod::kJacobi}) {
    const Eigen::VectorXd La = solve(problem, tight(method));
    REQUIRE((La - expected).norm() <= kAnalytic);
  }
}

TEST_CASE("mixed problem: manufactured solution of every block kind and state",
          "[contacts][solver]") {
  std::mt19937 rng(7);
  for (int seed = 0; seed < 5; ++seed) {
    const Manufactured m = manufactured_problem(rng, 6, 0.5);
    for (const int local : {1, 10}) {
      ProxOptions options = tight();
      options.local_iterations = local;
      const Eigen::VectorXd La = solve(m.problem, options);
      require_laws(m.problem, La, 1e-9);
      REQUIRE((La - m.La).lpNorm<Eigen::Infinity>() <= kAnalytic);
      ProxWorkspace work;
      REQUIRE(rubsim::law_residual(m.problem, La, work) <= 1e-12);
      REQUIRE(rubsim::fclib_error(m.problem, La, work) <= 1e-12);
      REQUIRE(rubsim::fclib_error(m.problem, m.La, work) <= 1e-14);
    }
  }
}

TEST_CASE("Gauss-Seidel and Jacobi agree on random problems with friction", "[contacts][solver]") {
  std::mt19937 rng(11);
  for (int seed = 0; seed < 5; ++seed) {
    const Manufactured m = manufactured_problem(rng, 8, 0.3);
    SolveStats gs_stats, jacobi_stats;
    const Eigen::VectorXd La_gs = solve(m.problem, tight(ProxMethod::kGaussSeidel), &gs_stats);
    ProxOptions jacobi = tight(ProxMethod::kJacobi);
    jacobi.alpha = 0.5;
    const Eigen::VectorXd La_jacobi = solve(m.problem, jacobi, &jacobi_stats);
    REQUIRE((La_gs - La_jacobi).lpNorm<Eigen::Infinity>() <= kSolverAgreement);
    REQUIRE(gs_stats.iterations < jacobi_stats.iterations);  // Gauss-Seidel uses fresher data
  }
}

TEST_CASE("warm start from the solution converges in one iteration", "[contacts][solver]") {
  std::mt19937 rng(13);
  const Manufactured m = manufactured_problem(rng, 6, 0.5);
  for (const ProxMethod method : {ProxMethod::kGaussSeidel, ProxMethod::kJacobi}) {
    ProxOptions options = tight(method);
    options.alpha = method == ProxMethod::kJacobi ? 0.5 : 1.0;
    Eigen::VectorXd La = solve(m.problem, options);
    ProxWorkspace work;
    options.tol_La = 1e-10;
    options.tol_residual = 1e-10;
    const SolveStats stats = rubsim::solve_prox(m.problem, options, La, work);
    REQUIRE(stats.status == SolveStatus::kConverged);
    REQUIRE(stats.iterations == 1);
    REQUIRE(stats.change <= 1e-10);
  }
}

TEST_CASE("non-convergence is reported with statistics, never as a result", "[contacts][solver]") {
  std::mt19937 rng(17);
  const Manufactured m = manufactured_problem(rng, 6, 2.0);
  ProxOptions options = tight();
  options.max_iterations = 3;
  Eigen::VectorXd La = Eigen::VectorXd::Zero(m.problem.rows());
  ProxWorkspace work;
  const SolveStats stats = rubsim::solve_prox(m.problem, options, La, work);
  REQUIRE(stats.status == SolveStatus::kMaxIterations);
  REQUIRE(std::string(rubsim::to_string(stats.status)) == "max_iterations");
  REQUIRE(stats.iterations == 3);
  REQUIRE(std::isfinite(stats.residual));
  REQUIRE(stats.residual > options.tol_residual);
  REQUIRE(stats.residual == rubsim::law_residual(m.problem, La, work));
  REQUIRE(stats.change > 0.0);
}

TEST_CASE("non-finite input reports kDiverged and validate throws", "[contacts][solver]") {
  std::mt19937 rng(19);
  Manufactured m = manufactured_problem(rng, 3, 0.5);
  SECTION("NaN in b") {
    m.problem.b[4] = std::numeric_limits<double>::quiet_NaN();
    REQUIRE_THROWS_WITH(rubsim::validate(m.problem), Catch::Contains("b row 4"));
  }
  SECTION("infinity in G") {
    m.problem.G.coeffRef(5, 5) = std::numeric_limits<double>::infinity();
    REQUIRE_THROWS_WITH(rubsim::validate(m.problem), Catch::Contains("G(5, 5)"));
  }
  SECTION("NaN in the warm start") {
    Eigen::VectorXd La = Eigen::VectorXd::Zero(m.problem.rows());
    La[7] = std::numeric_limits<double>::quiet_NaN();
    ProxWorkspace work;
    const SolveStats stats = rubsim::solve_prox(m.problem, tight(), La, work);
    REQUIRE(stats.status == SolveStatus::kDiverged);
    REQUIRE(stats.iterations == 1);
    return;
  }
  for (const ProxMethod method : {ProxMethod::kGaussSeidel, ProxMethod::kJacobi}) {
    Eigen::VectorXd La = Eigen::VectorXd::Zero(m.problem.rows());
    ProxWorkspace work;
    const SolveStats stats = rubsim::solve_prox(m.problem, tight(method), La, work);
    REQUIRE(stats.status == SolveStatus::kDiverged);
    REQUIRE(std::string(rubsim::to_string(stats.status)) == "diverged");
    REQUIRE(stats.iterations == 1);
    REQUIRE(La.allFinite());  // the last finite iterate: here the zero start
  }
}

TEST_CASE("a zero diagonal gives no NaN: documented rule, then a solution or a status",
          "[contacts][solver]") {
  // Contact 1 has no mobility at all (zero row and column of G).
  Eigen::Matrix3d G = Eigen::Matrix3d::Zero();
  G(0, 0) = 2.0;
  ContactProblem problem = make_problem(
      G.topLeftCorner(2, 2), Eigen::Vector2d(-1.0, 0.5),
      {make_block(BlockKind::kUnilateral, 0, 1), make_block(BlockKind::kUnilateral, 1, 1)});
  SECTION("a separating immobile contact carries no force") {
    SolveStats stats;
    const Eigen::VectorXd La = solve(problem, tight(), &stats);
    REQUIRE(stats.tiny_diagonal_rows == 1);
    REQUIRE(La[0] == Approx(0.5).margin(kAnalytic));
    REQUIRE(La[1] == 0.0);
  }
  SECTION("an approaching immobile contact has no solution: kMaxIterations, finite") {
    problem.b[1] = -0.5;
    ProxOptions options = tight();
    options.max_iterations = 50;
    Eigen::VectorXd La = Eigen::VectorXd::Zero(2);
    ProxWorkspace work;
    const SolveStats stats = rubsim::solve_prox(problem, options, La, work);
    REQUIRE(stats.status == SolveStatus::kMaxIterations);
    REQUIRE(La.allFinite());
    REQUIRE(stats.residual >= 0.5);  // y_N = -0.5 m/s stays
  }
  SECTION("an immobile sliding contact takes the full Coulomb force") {
    Eigen::Matrix3d G3 = Eigen::Matrix3d::Zero();
    G3(0, 0) = 2.0;
    const ContactProblem sliding = make_problem(G3, Eigen::Vector3d(-1.0, 0.3, -0.4),
                                                {make_block(BlockKind::kFriction3D, 0, 3, 0.5)});
    SolveStats stats;
    const Eigen::VectorXd La = solve(sliding, tight(), &stats);
    REQUIRE(stats.tiny_diagonal_rows == 2);
    REQUIRE(La[0] == Approx(0.5).margin(kAnalytic));
    REQUIRE(La[1] == Approx(-0.25 * 0.6).margin(kAnalytic));
    REQUIRE(La[2] == Approx(0.25 * 0.8).margin(kAnalytic));
  }
}

TEST_CASE("inactive blocks get La = 0 and do not act", "[contacts][solver]") {
  std::mt19937 rng(23);
  Manufactured m = manufactured_problem(rng, 4, 0.5);
  ContactProblem reduced = m.problem;
  const int last = static_cast<int>(m.problem.blocks.size()) - 1;
  m.problem.blocks[last].active = false;
  Eigen::VectorXd La = Eigen::VectorXd::Ones(m.problem.rows());  // nonzero warm start
  ProxWorkspace work;
  const SolveStats stats = rubsim::solve_prox(m.problem, tight(), La, work);
  REQUIRE(stats.status == SolveStatus::kConverged);
  require_laws(m.problem, La, 1e-9);
  // the same as the problem without that block's rows
  const int o = m.problem.blocks[last].offset;
  reduced.G = Eigen::MatrixXd(m.problem.G).topLeftCorner(o, o).sparseView();
  reduced.b = m.problem.b.head(o);
  reduced.blocks.pop_back();
  const Eigen::VectorXd La_reduced = solve(reduced, tight());
  REQUIRE((La.head(o) - La_reduced).lpNorm<Eigen::Infinity>() <= kAnalytic);
}

TEST_CASE("local iterations solve each contact more exactly: fewer sweeps, same solution",
          "[contacts][solver]") {
  std::mt19937 rng(29);
  const Manufactured m = manufactured_problem(rng, 12, 0.2, 20.0);
  SolveStats plain, local;
  const Eigen::VectorXd La_plain = solve(m.problem, tight(), &plain);
  ProxOptions options = tight();
  options.local_iterations = 20;
  const Eigen::VectorXd La_local = solve(m.problem, options, &local);
  REQUIRE((La_plain - La_local).lpNorm<Eigen::Infinity>() <= kSolverAgreement);
  REQUIRE((La_local - m.La).lpNorm<Eigen::Infinity>() <= kAnalytic);
  REQUIRE(2 * local.iterations < plain.iterations);  // measured 16 against 303
}

TEST_CASE("options and layout are validated with named quantities", "[contacts][solver]") {
  ProxOptions options;
  options.alpha = 2.0;
  REQUIRE_THROWS_WITH(rubsim::validate(options), Catch::Contains("alpha"));
  options = ProxOptions{};
  options.max_iterations = 0;
  REQUIRE_THROWS_WITH(rubsim::validate(options), Catch::Contains("max_iterations"));
  options = ProxOptions{};
  options.local_iterations = 0;
  REQUIRE_THROWS_WITH(rubsim::validate(options), Catch::Contains("local_iterations"));

  ContactProblem problem;
  problem.G = Eigen::MatrixXd::Identity(4, 4).sparseView();
  problem.b = Eigen::VectorXd::Zero(4);
  problem.blocks = {make_block(BlockKind::kUnilateral, 0, 1),
                    make_block(BlockKind::kFriction3D, 1, 2, 0.3)};
  REQUIRE_THROWS_WITH(rubsim::validate(problem), Catch::Contains("block 1 (friction3d"));
  problem.blocks[1] = make_block(BlockKind::kFriction3D, 1, 3, -0.3);
  REQUIRE_THROWS_WITH(rubsim::validate(problem), Catch::Contains("mu"));
  problem.blocks[1].mu = 0.3;
  REQUIRE_NOTHROW(rubsim::validate(problem));
  problem.blocks.pop_back();
  Eigen::VectorXd La;
  ProxWorkspace work;
  REQUIRE_THROWS_WITH(rubsim::solve_prox(problem, ProxOptions{}, La, work),
                      Catch::Contains("blocks cover rows 0..0"));
}
