// Semi-smooth Newton on the Alart-Curnier equations (contacts/newton_solver.h): its Jacobian
// against finite differences, closed-form and manufactured solutions, agreement with
// Gauss-Seidel on random problems, rank-deficient problems, workspace reuse, statuses, and the
// fclib collection to the Siconos accuracy 1e-8 (spheres-in-a-box included, where Gauss-Seidel
// stalls).
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "contacts/fclib_io.h"
#include "contacts/newton_solver.h"
#include "contacts/prox_solver.h"
#include "tests/contacts/problem_factory.h"
#include "tests/support/tolerances.h"

namespace {

using rubsim::BlockKind;
using rubsim::ContactBlock;
using rubsim::ContactProblem;
using rubsim::NewtonOptions;
using rubsim::NewtonStats;
using rubsim::NewtonWorkspace;
using rubsim::SolveStatus;
using rubsim::test::make_block;
using rubsim::test::make_problem;
using rubsim::test::manufactured_problem;
using rubsim::test::Manufactured;
using rubsim::test::mixed_blocks;
using rubsim::test::random_spd;

/// Newton to round-off: both tests of (N8) at their tightest useful level.
NewtonOptions tight() {
  NewtonOptions options;
  options.tol_fclib = rubsim::tol::kNewtonTight;
  options.tol_residual = rubsim::tol::kNewtonTight;
  return options;
}

rubsim::ProxOptions tight_prox() {
  rubsim::ProxOptions options;
  options.tol_La = 1e-14;
  options.tol_residual = 1e-14;
  options.max_iterations = 200000;
  return options;
}

/// Solves from zero with Newton and requires convergence.
Eigen::VectorXd solve(const ContactProblem& problem, const NewtonOptions& options,
                      NewtonStats* stats_out = nullptr) {
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  NewtonWorkspace work;
  const NewtonStats stats = rubsim::solve_newton(problem, options, La, work);
  INFO("status " << rubsim::to_string(stats.status) << " after " << stats.iterations
                 << " iterations, error " << stats.fclib_error << ", residual " << stats.residual
                 << ", fallbacks " << stats.fallbacks);
  REQUIRE(stats.status == SolveStatus::kConverged);
  if (stats_out) *stats_out = stats;
  return La;
}

Eigen::VectorXd solve_gauss_seidel(const ContactProblem& problem) {
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  rubsim::ProxWorkspace work;
  const rubsim::SolveStats stats = rubsim::solve_prox(problem, tight_prox(), La, work);
  REQUIRE(stats.status == SolveStatus::kConverged);
  return La;
}

std::string data(const std::string& name) { return std::string(RUBSIM_FCLIB_DIR) + "/" + name; }

}  // namespace

TEST_CASE("the Alart-Curnier Jacobian (N4) matches finite differences of Phi (N3)",
          "[contacts][newton]") {
  // Central differences at random points, where Phi is smooth with probability 1; the points
  // cover every branch of (N2): open and closed normals, sticking and sliding tangents.
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int open = 0, sticking = 0, sliding = 0;
  for (int seed = 0; seed < 10; ++seed) {
    const Manufactured m = manufactured_problem(rng, 6, 0.5);
    const int n = m.problem.rows();
    Eigen::VectorXd La(n);
    for (int j = 0; j < n; ++j) La[j] = u(rng);
    NewtonWorkspace work;
    rubsim::alart_curnier(m.problem, La, work);
    const Eigen::MatrixXd J(work.J);
    for (const ContactBlock& block : m.problem.blocks) {
      if (block.kind != BlockKind::kFriction3D) continue;
      const int o = block.offset;
      if (work.A(o, 0) == 0.0) {
        ++open;
      } else if (work.A(o + 1, 0) == 0.0) {
        ++sticking;
      } else {
        ++sliding;
      }
    }
    const double h = 1e-6;
    Eigen::MatrixXd J_fd(n, n);
    for (int c = 0; c < n; ++c) {
      Eigen::VectorXd La_h = La;
      La_h[c] += h;
      rubsim::alart_curnier(m.problem, La_h, work);
      const Eigen::VectorXd Phi_plus = work.Phi;
      La_h[c] -= 2.0 * h;
      rubsim::alart_curnier(m.problem, La_h, work);
      J_fd.col(c) = (Phi_plus - work.Phi) / (2.0 * h);
    }
    CAPTURE(seed, (J - J_fd).cwiseAbs().maxCoeff());
    REQUIRE((J - J_fd).cwiseAbs().maxCoeff() <= rubsim::tol::kNewtonJacobianFd);
  }
  REQUIRE(open > 0);
  REQUIRE(sticking > 0);
  REQUIRE(sliding > 0);
}

TEST_CASE("Newton: single unilateral contact, La_N = max(0, -b / G)", "[contacts][newton]") {
  for (const double b : {-2.0, -1e-3, 0.0, 1.0}) {
    const ContactProblem problem =
        make_problem(Eigen::MatrixXd::Constant(1, 1, 4.0), Eigen::VectorXd::Constant(1, b),
                     {make_block(BlockKind::kUnilateral, 0, 1)});
    const Eigen::VectorXd La = solve(problem, tight());
    REQUIRE(La[0] == Approx(std::max(0.0, -b / 4.0)).margin(rubsim::tol::kAnalytic));
  }
}

TEST_CASE("Newton: spatial friction contact in closed form", "[contacts][newton]") {
  // Decoupled G = diag(g_N, g_T, g_T): La_N = -b_N / g_N; sticking iff |b_T| / g_T <= mu La_N.
  const double g_N = 2.0, g_T = 3.0, mu = 0.5, b_N = -1.0;
  const Eigen::MatrixXd G = Eigen::Vector3d(g_N, g_T, g_T).asDiagonal();
  const double La_N = -b_N / g_N;
  const double tol = rubsim::tol::kAnalytic;
  SECTION("sticking: La_T = -b_T / g_T") {
    const Eigen::Vector3d b(b_N, 0.3, -0.4);
    const Eigen::VectorXd La =
        solve(make_problem(G, b, {make_block(BlockKind::kFriction3D, 0, 3, mu)}), tight());
    REQUIRE((La - Eigen::Vector3d(La_N, -0.3 / g_T, 0.4 / g_T)).norm() <= tol);
  }
  SECTION("sliding: La_T = -mu La_N b_T / |b_T|") {
    const Eigen::Vector3d b(b_N, 3.0, -4.0);
    const Eigen::VectorXd La =
        solve(make_problem(G, b, {make_block(BlockKind::kFriction3D, 0, 3, mu)}), tight());
    REQUIRE((La - Eigen::Vector3d(La_N, -mu * La_N * 0.6, mu * La_N * 0.8)).norm() <= tol);
  }
  SECTION("separating: no force") {
    const Eigen::Vector3d b(0.5, 3.0, -4.0);
    const Eigen::VectorXd La =
        solve(make_problem(G, b, {make_block(BlockKind::kFriction3D, 0, 3, mu)}), tight());
    REQUIRE(La.norm() == 0.0);
  }
}

TEST_CASE("Newton: planar friction with normal-tangent coupling slides in closed form",
          "[contacts][newton]") {
  // G = [[a, c], [c, d]], sliding with y_T > 0: La_N = -b_N / (a - c mu), La_T = -mu La_N.
  const double a = 2.0, c = 0.5, d = 1.0, mu = 0.3;
  Eigen::Matrix2d G;
  G << a, c, c, d;
  const ContactProblem problem =
      make_problem(G, Eigen::Vector2d(-1.0, 2.0), {make_block(BlockKind::kFriction2D, 0, 2, mu)});
  const Eigen::VectorXd La = solve(problem, tight());
  const double La_N = 1.0 / (a - c * mu);
  REQUIRE(La[0] == Approx(La_N).margin(rubsim::tol::kAnalytic));
  REQUIRE(La[1] == Approx(-mu * La_N).margin(rubsim::tol::kAnalytic));
  REQUIRE((G * La + problem.b)[1] > 0.0);
}

TEST_CASE("Newton: bilateral rows, a linear problem, take one plain Newton step",
          "[contacts][newton]") {
  Eigen::Matrix2d G;
  G << 2.0, 0.8, 0.8, 1.0;
  const Eigen::Vector2d b(-3.0, 1.0);
  const ContactProblem problem = make_problem(G, b, {make_block(BlockKind::kBilateral, 0, 2)});
  NewtonOptions options = tight();
  options.regularisation = 0.0;  // (N5) plain Newton: exact for a linear Phi
  NewtonStats stats;
  const Eigen::VectorXd La = solve(problem, options, &stats);
  REQUIRE(stats.iterations == 1);
  REQUIRE((La + G.inverse() * b).norm() <= rubsim::tol::kAnalytic);
}

TEST_CASE("Newton finds the manufactured solution of every block kind and state",
          "[contacts][newton]") {
  std::mt19937 rng(7);
  for (int seed = 0; seed < 10; ++seed) {
    const Manufactured m = manufactured_problem(rng, 9, 0.5);
    NewtonStats stats;
    const Eigen::VectorXd La = solve(m.problem, tight(), &stats);
    CAPTURE(seed, stats.iterations, (La - m.La).lpNorm<Eigen::Infinity>());
    REQUIRE((La - m.La).lpNorm<Eigen::Infinity>() <= rubsim::tol::kAnalytic);
    REQUIRE(stats.fallbacks == 0);
  }
}

TEST_CASE("Newton and Gauss-Seidel agree on random SPD problems", "[contacts][newton]") {
  // Random b (no manufactured state): the solution is whatever the laws give; for an SPD G and
  // these mu it is unique, so two different solvers must find the same La.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int seed = 0; seed < 10; ++seed) {
    int m = 0;
    const std::vector<ContactBlock> blocks = mixed_blocks(12, &m);
    Eigen::VectorXd b(m);
    for (int j = 0; j < m; ++j) b[j] = u(rng);
    const ContactProblem problem = make_problem(random_spd(rng, m, 0.5), b, blocks);
    NewtonStats stats;
    const Eigen::VectorXd La_newton = solve(problem, tight(), &stats);
    const Eigen::VectorXd La_gs = solve_gauss_seidel(problem);
    CAPTURE(seed, stats.iterations, (La_newton - La_gs).lpNorm<Eigen::Infinity>());
    REQUIRE((La_newton - La_gs).lpNorm<Eigen::Infinity>() <= rubsim::tol::kNewtonAgreement);
  }
}

TEST_CASE("rank-deficient G: regularised steps, and prox fallbacks for a singular J",
          "[contacts][newton]") {
  // Two unilateral contacts at the same point (identical rows of G): any La_1 + La_2 = 1/2 with
  // La >= 0 solves the problem, and the plain Jacobian R G of two closed contacts is singular.
  Eigen::Matrix2d G;
  G << 2.0, 2.0, 2.0, 2.0;
  const ContactProblem problem = make_problem(
      G, Eigen::Vector2d(-1.0, -1.0),
      {make_block(BlockKind::kUnilateral, 0, 1), make_block(BlockKind::kUnilateral, 1, 1)});
  SECTION("regularised (default): Newton steps only") {
    NewtonStats stats;
    const Eigen::VectorXd La = solve(problem, tight(), &stats);
    REQUIRE(stats.fallbacks == 0);
    REQUIRE(stats.factorisation_failures == 0);
    REQUIRE(La.minCoeff() >= 0.0);
    REQUIRE(La.sum() == Approx(0.5).margin(rubsim::tol::kAnalytic));
  }
  SECTION("plain Newton: the factorisation fails, prox sweeps (N7) solve it") {
    NewtonOptions options = tight();
    options.regularisation = 0.0;
    NewtonStats stats;
    const Eigen::VectorXd La = solve(problem, options, &stats);
    REQUIRE(stats.factorisation_failures >= 1);
    REQUIRE(stats.fallbacks >= 1);
    REQUIRE(La.minCoeff() >= 0.0);
    REQUIRE(La.sum() == Approx(0.5).margin(rubsim::tol::kAnalytic));
  }
}

TEST_CASE("Newton: warm start from the solution needs no iteration", "[contacts][newton]") {
  std::mt19937 rng(13);
  const Manufactured m = manufactured_problem(rng, 6, 0.5);
  Eigen::VectorXd La = solve(m.problem, tight());
  NewtonWorkspace work;
  NewtonOptions options;
  options.tol_fclib = 1e-10;
  const NewtonStats stats = rubsim::solve_newton(m.problem, options, La, work);
  REQUIRE(stats.status == SolveStatus::kConverged);
  REQUIRE(stats.iterations == 0);
  REQUIRE(stats.fclib_error <= 1e-10);
}

TEST_CASE("the workspace keeps the analysis for the same pattern and redoes it for a new one",
          "[contacts][newton]") {
  std::mt19937 rng(17);
  const Manufactured first = manufactured_problem(rng, 6, 0.5);
  Manufactured second = manufactured_problem(rng, 6, 0.5);  // same layout, dense G: same pattern
  NewtonWorkspace work;
  Eigen::VectorXd La;
  const NewtonStats s1 = rubsim::solve_newton(first.problem, tight(), La, work);
  REQUIRE(s1.analysed);
  const Eigen::VectorXd La_first = La;
  La.setZero();
  const NewtonStats s2 = rubsim::solve_newton(first.problem, tight(), La, work);
  REQUIRE_FALSE(s2.analysed);
  REQUIRE(La == La_first);  // deterministic: the same bytes
  REQUIRE(s2.iterations == s1.iterations);
  La.setZero();
  const NewtonStats s3 = rubsim::solve_newton(second.problem, tight(), La, work);
  REQUIRE_FALSE(s3.analysed);
  REQUIRE(s3.status == SolveStatus::kConverged);
  REQUIRE((La - second.La).lpNorm<Eigen::Infinity>() <= rubsim::tol::kAnalytic);
  // a sparser G (decoupled blocks) is a new pattern: analysed again, still solved
  Eigen::MatrixXd G_sparse = Eigen::MatrixXd(second.problem.G);
  for (int i = 0; i < G_sparse.rows(); ++i) {
    for (int j = 0; j < G_sparse.cols(); ++j) {
      if (std::abs(i - j) > 2) G_sparse(i, j) = 0.0;
    }
  }
  second.problem.G = G_sparse.sparseView();
  La.setZero();
  const NewtonStats s4 = rubsim::solve_newton(second.problem, tight(), La, work);
  REQUIRE(s4.analysed);
  REQUIRE(s4.status == SolveStatus::kConverged);
  REQUIRE(La == solve(second.problem, tight()));  // same result as a fresh workspace
}

TEST_CASE("Newton: inactive blocks get La = 0 and do not act", "[contacts][newton]") {
  std::mt19937 rng(23);
  Manufactured m = manufactured_problem(rng, 4, 0.5);
  ContactProblem reduced = m.problem;
  const int last = static_cast<int>(m.problem.blocks.size()) - 1;
  m.problem.blocks[last].active = false;
  Eigen::VectorXd La = Eigen::VectorXd::Ones(m.problem.rows());  // nonzero warm start
  NewtonWorkspace work;
  const NewtonStats stats = rubsim::solve_newton(m.problem, tight(), La, work);
  REQUIRE(stats.status == SolveStatus::kConverged);
  const int o = m.problem.blocks[last].offset;
  REQUIRE(La.tail(m.problem.rows() - o).norm() == 0.0);
  reduced.G = Eigen::MatrixXd(m.problem.G).topLeftCorner(o, o).sparseView();
  reduced.b = m.problem.b.head(o);
  reduced.blocks.pop_back();
  REQUIRE((La.head(o) - solve(reduced, tight())).lpNorm<Eigen::Infinity>() <=
          rubsim::tol::kAnalytic);
}

TEST_CASE("Newton: a zero diagonal gives no NaN, a solution or a status", "[contacts][newton]") {
  // Contact 1 has no mobility at all (zero row and column of G).
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
  G(0, 0) = 2.0;
  ContactProblem problem = make_problem(
      G, Eigen::Vector2d(-1.0, 0.5),
      {make_block(BlockKind::kUnilateral, 0, 1), make_block(BlockKind::kUnilateral, 1, 1)});
  SECTION("a separating immobile contact carries no force") {
    NewtonStats stats;
    const Eigen::VectorXd La = solve(problem, tight(), &stats);
    REQUIRE(stats.tiny_diagonal_rows == 1);
    REQUIRE(La[0] == Approx(0.5).margin(rubsim::tol::kAnalytic));
    REQUIRE(La[1] == 0.0);
  }
  SECTION("an approaching immobile contact has no solution: kMaxIterations, finite") {
    problem.b[1] = -0.5;
    NewtonOptions options = tight();
    options.max_iterations = 20;
    Eigen::VectorXd La = Eigen::VectorXd::Zero(2);
    NewtonWorkspace work;
    const NewtonStats stats = rubsim::solve_newton(problem, options, La, work);
    REQUIRE(stats.status == SolveStatus::kMaxIterations);
    REQUIRE(stats.iterations == 20);
    REQUIRE(La.allFinite());
    REQUIRE(stats.residual >= 0.5);  // y_N = -0.5 m/s stays
  }
}

TEST_CASE("Newton: an empty problem is solved at once", "[contacts][newton]") {
  ContactProblem problem;
  problem.G.resize(0, 0);
  problem.b.resize(0);
  Eigen::VectorXd La;
  NewtonWorkspace work;
  const NewtonStats stats = rubsim::solve_newton(problem, NewtonOptions{}, La, work);
  REQUIRE(stats.status == SolveStatus::kConverged);
  REQUIRE(stats.iterations == 0);
  REQUIRE(La.size() == 0);
}

TEST_CASE("Newton: a NaN warm start reports kDiverged", "[contacts][newton]") {
  std::mt19937 rng(19);
  const Manufactured m = manufactured_problem(rng, 3, 0.5);
  Eigen::VectorXd La = Eigen::VectorXd::Zero(m.problem.rows());
  La[7] = std::numeric_limits<double>::quiet_NaN();
  NewtonWorkspace work;
  const NewtonStats stats = rubsim::solve_newton(m.problem, tight(), La, work);
  REQUIRE(stats.status == SolveStatus::kDiverged);
  REQUIRE(stats.iterations == 0);
}

TEST_CASE("Newton options are validated with named quantities", "[contacts][newton]") {
  auto invalid = [](auto change, const char* name) {
    NewtonOptions options;
    change(options);
    REQUIRE_THROWS_WITH(rubsim::validate(options), Catch::Contains(name));
  };
  invalid([](NewtonOptions& o) { o.tol_fclib = -1.0; }, "tol_fclib");
  invalid([](NewtonOptions& o) { o.tol_residual = std::nan(""); }, "tol_residual");
  invalid([](NewtonOptions& o) { o.tol_fclib = 0.0; }, "both are 0");
  invalid([](NewtonOptions& o) { o.max_iterations = 0; }, "max_iterations");
  invalid([](NewtonOptions& o) { o.regularisation = -1e-3; }, "regularisation");
  invalid([](NewtonOptions& o) { o.sigma = 0.5; }, "sigma");
  invalid([](NewtonOptions& o) { o.beta = 1.0; }, "beta");
  invalid([](NewtonOptions& o) { o.max_line_search = -1; }, "max_line_search");
  invalid([](NewtonOptions& o) { o.nonmonotone_memory = 0; }, "nonmonotone_memory");
  invalid([](NewtonOptions& o) { o.fallback_sweeps = 0; }, "fallback_sweeps");
  REQUIRE_NOTHROW(rubsim::validate(NewtonOptions{}));
  ContactProblem problem;
  problem.G = Eigen::MatrixXd::Identity(4, 4).sparseView();
  problem.b = Eigen::VectorXd::Zero(4);
  problem.blocks = {make_block(BlockKind::kUnilateral, 0, 1)};
  Eigen::VectorXd La;
  NewtonWorkspace work;
  REQUIRE_THROWS_WITH(rubsim::solve_newton(problem, NewtonOptions{}, La, work),
                      Catch::Contains("blocks cover rows 0..0"));
}

TEST_CASE("Newton reaches fclib error 1e-8 on every fclib problem, spheres-in-a-box included",
          "[contacts][newton][fclib]") {
  const std::vector<const char*> files = {
      "CubeH8.hdf5",
      "LMGC_GlobalFrictionContactProblem00046.hdf5",
      "LMGC_100_PR_PerioBox-i00361-60-03000.hdf5",
      "Box_Stacks-i0122-82-5.hdf5",
      "Capsules-i125-1213.hdf5",
      "Spheres-i099-356-679.hdf5",
      "spheres-in-a-box-98-i10000-256-10.hdf5",  // Gauss-Seidel and Siconos' NSGS stall here
  };
  for (const char* name : files) {
    INFO(name);
    const ContactProblem problem = rubsim::read_fclib_problem(data(name));
    Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
    NewtonWorkspace work;
    NewtonOptions options;
    options.tol_fclib = rubsim::tol::kFclibError;
    const NewtonStats stats = rubsim::solve_newton(problem, options, La, work);
    INFO("iterations " << stats.iterations << ", error " << stats.fclib_error << ", fallbacks "
                       << stats.fallbacks << ", line search " << stats.line_search_steps);
    REQUIRE(stats.status == SolveStatus::kConverged);
    REQUIRE(stats.fclib_error <= rubsim::tol::kFclibError);
    rubsim::ProxWorkspace prox;
    REQUIRE(rubsim::fclib_error(problem, La, prox) == stats.fclib_error);
    // Newton's few iterations against Siconos' Alart-Curnier Newton (81 on spheres-in-a-box)
    REQUIRE(stats.iterations <= 81);
  }
}
