// Oracles of the sparse factorisation (engine/factor.h) and of its use in (S3): the CHOLMOD path
// with its hand-written triangular sweeps and the UMFPACK path against dense solves; a spinning
// linear body whose speed ramp crosses the refactorisation trigger many times and switches from
// CHOLMOD (symmetric Mhat at rest) to UMFPACK (gyroscopic Mhat), each factor checked against a
// dense solve of Mhat at the speed it was taken at.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <cmath>
#include <random>
#include <vector>

#include "engine/data.h"
#include "engine/factor.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

using Sparse = Eigen::SparseMatrix<double>;

/// Sparse n x n matrix: a tridiagonal band plus `extra` random off-diagonal pairs (i, j), (j, i)
/// (the pattern of a shaft with a few couplings), its diagonal 1 to 2 above the row's sum of
/// |off-diagonal| (so SPD when symmetric, nonsingular otherwise); unsymmetric: a skew part on
/// the same pattern (the gyroscopic term's shape).
Sparse random_matrix(int n, int extra, bool symmetric, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<Eigen::Triplet<double>> t;
  std::vector<double> row_sum(static_cast<size_t>(n), 0.0);
  auto pair = [&](int i, int j, double scale) {
    const double s = scale * u(rng), k = symmetric ? 0.0 : scale * u(rng);
    t.emplace_back(i, j, s + k);
    t.emplace_back(j, i, s - k);
    row_sum[static_cast<size_t>(i)] += std::abs(s + k);
    row_sum[static_cast<size_t>(j)] += std::abs(s - k);
  };
  for (int i = 0; i + 1 < n; ++i) pair(i, i + 1, 1.0);
  for (int e = 0; e < extra; ++e) {
    const int i = pick(rng), j = pick(rng);
    if (std::abs(i - j) >= 2) pair(i, j, 0.5);
  }
  for (int i = 0; i < n; ++i)
    t.emplace_back(i, i, 1.0 + std::abs(u(rng)) + row_sum[static_cast<size_t>(i)]);
  Sparse A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  return A;
}

/// Same pattern, new values (a refactorisation at another speed or step).
Sparse perturbed(const Sparse& A, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.9, 1.1);
  Sparse B = A;
  // Scale symmetric pairs alike, so that a symmetric matrix stays symmetric.
  for (int col = 0; col < B.outerSize(); ++col)
    for (Sparse::InnerIterator it(B, col); it; ++it)
      if (it.row() >= col) {
        const double s = u(rng);
        it.valueRef() *= s;
        if (it.row() != col) B.coeffRef(col, it.row()) *= s;
      }
  return B;
}

double relative_error(const Eigen::VectorXd& x, const Eigen::VectorXd& reference) {
  return (x - reference).norm() / reference.norm();
}

}  // namespace

TEST_CASE("SparseFactor: the CHOLMOD path (hand-written sweeps) and the UMFPACK path solve as a "
          "dense factorisation does, before and after refactorisation", "[engine][factor]") {
  std::mt19937 rng(31);
  for (const bool symmetric : {true, false}) {
    for (const int n : {1, 2, 7, 60, 300}) {
      INFO((symmetric ? "CHOLMOD" : "UMFPACK") << ", n = " << n);
      Sparse A = random_matrix(n, n / 3, symmetric, rng);
      SparseFactor factor;
      factor.analyze(A, symmetric, "test body");
      CHECK(factor.size() == n);
      CHECK(factor.symmetric() == symmetric);
      for (int refactor = 0; refactor < 3; ++refactor) {
        factor.factorize(A);
        const Eigen::MatrixXd dense(A);
        for (int rhs = 0; rhs < 3; ++rhs) {
          const Eigen::VectorXd b = Eigen::VectorXd::NullaryExpr(n, [&]() {
            return std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
          });
          const Eigen::VectorXd reference =
              symmetric ? Eigen::VectorXd(dense.llt().solve(b)) : Eigen::VectorXd(dense.partialPivLu().solve(b));
          Eigen::VectorXd x(n);
          factor.solve(b.data(), x.data());
          CHECK(relative_error(x, reference) <= tol::kSparseFactor);
          CHECK((A * x - b).norm() <= tol::kSparseFactor * b.norm());
          Eigen::VectorXd in_place = b;  // b and x may alias
          factor.solve(in_place.data(), in_place.data());
          CHECK(in_place == x);
        }
        A = perturbed(A, rng);
      }
    }
  }
}

TEST_CASE("SparseFactor: an indefinite matrix (CHOLMOD) and a singular one (UMFPACK) throw naming "
          "the owner", "[engine][factor]") {
  Sparse A(3, 3);
  A.insert(0, 0) = 1.0;
  A.insert(1, 1) = -1.0;
  A.insert(2, 2) = 1.0;
  SparseFactor cholmod;
  cholmod.analyze(A, true, "linear body 'shaft'");
  CHECK_THROWS_WITH(cholmod.factorize(A), Catch::Matchers::Contains("linear body 'shaft'") &&
                                              Catch::Matchers::Contains("not positive definite"));
  Sparse S(2, 2);
  S.insert(0, 0) = 1.0;
  S.insert(1, 0) = 2.0;
  S.insert(0, 1) = 2.0;
  S.insert(1, 1) = 4.0;  // rank 1
  SparseFactor umfpack;
  umfpack.analyze(S, false, "linear body 'rotor'");
  CHECK_THROWS_WITH(umfpack.factorize(S), Catch::Matchers::Contains("linear body 'rotor'") &&
                                              Catch::Matchers::Contains("singular"));
}

TEST_CASE("(S3): a speed ramp refactorises Mhat at the trigger and switches from CHOLMOD to "
          "UMFPACK, every factor solves as a dense Mhat at its speed", "[engine][factor]") {
  // A 4-DOF rotor-like linear body: two planes of a disk on springs, gyroscopic coupling
  // G = g [[0, 1], [-1, 0]] in each pair; spin 0 until 0.1 s, then a ramp to 20 rad/s at 0.9 s.
  const int n = 4;
  const double m = 2.0, k = 1e4, d = 5.0, g = 0.3;
  Sparse M(n, n), D(n, n), K(n, n), G(n, n);
  for (int i = 0; i < n; ++i) {
    M.insert(i, i) = m;
    D.insert(i, i) = d;
    K.insert(i, i) = k * (1.0 + 0.1 * i);
  }
  for (int p = 0; p < n; p += 2) {
    G.insert(p, p + 1) = g;
    G.insert(p + 1, p) = -g;
  }
  ModelBuilder b;
  Options& o = b.options();
  o.dt = 1e-4;
  o.output_interval = 0.0;
  const double dt = o.dt, theta = o.theta, tol_refactor = o.refactor_tolerance;
  Eigen::VectorXd q0(n);
  q0 << 1e-3, 0.0, -1e-3, 5e-4;
  const int body = b.add_linear_body("disk", M, D, K, Eigen::VectorXd::Zero(n), q0,
                                     Eigen::VectorXd::Zero(n));
  TimeFunction spin;
  spin.kind = TimeFunctionKind::kRamp;
  spin.a = 20.0;
  spin.t0 = 0.1;
  spin.T = 0.8;
  b.set_spin(body, spin, G, Sparse(n, n), Sparse(n, n));
  const Model model = b.build();
  Data data = make_data(model);

  // The trigger of Options::refactor_tolerance on the speeds the steps see (t_eval = t + theta dt)
  long expected = 0;
  double Omega_f = 0.0;
  bool first = true;
  std::mt19937 rng(32);
  bool cholmod_seen = false, umfpack_seen = false;
  double worst = 0.0;
  for (int step_index = 0; step_index < 10000; ++step_index) {
    const double Omega = spin(data.t + theta * dt);
    if (first || std::abs(Omega - Omega_f) > tol_refactor * std::max(std::abs(Omega_f), 1.0)) {
      ++expected;
      Omega_f = Omega;
      first = false;
    }
    step(model, data);
    const BodyBlock& block = data.blocks[static_cast<size_t>(body)];
    REQUIRE(block.Omega_factor == Omega_f);
    // A factor at rest is CHOLMOD's, one at speed UMFPACK's (Mhat has the skew theta dt Omega G)
    CHECK(block.sparse.symmetric() == (Omega_f == 0.0));
    (block.sparse.symmetric() ? cholmod_seen : umfpack_seen) = true;
    const Eigen::MatrixXd Mhat = Eigen::MatrixXd(M) + theta * dt * (Eigen::MatrixXd(D) + Omega_f * Eigen::MatrixXd(G)) +
                                 theta * theta * dt * dt * Eigen::MatrixXd(K);
    const Eigen::VectorXd rhs = Eigen::VectorXd::NullaryExpr(n, [&]() {
      return std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    });
    Eigen::VectorXd x(n);
    solve_mhat(model, data, rhs, x);
    worst = std::max(worst, relative_error(x, Mhat.partialPivLu().solve(rhs)));
  }
  CAPTURE(expected, data.run_stats.factorisations);
  CHECK(cholmod_seen);
  CHECK(umfpack_seen);
  CHECK(worst <= tol::kSparseFactor);
  CHECK(data.run_stats.factorisations == expected);
  // The count of a continuous ramp: 1 at rest, 1 / tol steps of tol rad/s up to 1 rad/s, then
  // ln(20) / ln(1 + tol) relative steps to 20 rad/s (82.4); sampled, each refactorisation
  // overshoots by up to one step's change of speed, dOmega = 25 rad/s^2 dt, so at least
  // 1 + 1 / (tol + dOmega) + ln(20) / ln(1 + tol + dOmega) (78.5).
  auto count = [](double step) { return 1.0 + 1.0 / step + std::log(20.0) / std::log1p(step); };
  const double dOmega = spin.a / spin.T * dt;
  CHECK(static_cast<double>(expected) <= count(tol_refactor));
  CHECK(static_cast<double>(expected) >= std::floor(count(tol_refactor + dOmega)));
}
