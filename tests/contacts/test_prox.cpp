// Properties of the projections (X1)-(X4) of contacts/prox.h over many seeded points: feasible,
// idempotent, identity inside the set, the variational inequality of a projection, and a
// brute-force projection as oracle for the disk and the cone.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "contacts/prox.h"
#include "tests/support/tolerances.h"

namespace {

using rubsim::tol::kBruteForce;
using rubsim::tol::kProx;

constexpr int kSamples = 2000;
constexpr double kPi = 3.14159265358979323846;

/// Minimises f over [lo, hi] by golden-section search (f unimodal there).
template <typename F>
double golden_min(F f, double lo, double hi) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = lo, b = hi;
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > 1e-13 * (1.0 + std::abs(a) + std::abs(b))) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

/// Minimises f(theta) over the circle: dense grid, then golden section around the best node.
template <typename F>
double circle_min(F f) {
  constexpr int kGrid = 720;
  int best = 0;
  for (int k = 1; k < kGrid; ++k) {
    if (f(2 * kPi * k / kGrid) < f(2 * kPi * best / kGrid)) best = k;
  }
  const double h = 2 * kPi / kGrid;
  return golden_min(f, 2 * kPi * best / kGrid - h, 2 * kPi * best / kGrid + h);
}

/// Brute-force distance from x to the disk of radius R: over directions theta, the best radius
/// along theta is clamp(x . e_theta, 0, R) (a 1-D quadratic), then minimise over theta.
double disk_distance_brute_force(const Eigen::Vector2d& x, double R) {
  auto dist2 = [&](double theta) {
    const Eigen::Vector2d e(std::cos(theta), std::sin(theta));
    const double rho = std::clamp(x.dot(e), 0.0, R);
    return (x - rho * e).squaredNorm();
  };
  return std::sqrt(dist2(circle_min(dist2)));
}

/// Brute-force distance from x to the cone {|z_T| <= mu z_N}: over directions theta and normal
/// parts t in [0, T], the best tangential length is clamp(x_T . e_theta, 0, mu t).
double cone_distance_brute_force(const Eigen::Vector3d& x, double mu) {
  const double T = 2.0 * x.norm() + 1.0;
  auto dist2_t = [&](double theta, double t) {
    const Eigen::Vector2d e(std::cos(theta), std::sin(theta));
    const Eigen::Vector2d x_T(x[1], x[2]);
    const double rho = std::clamp(x_T.dot(e), 0.0, mu * t);
    return (t - x[0]) * (t - x[0]) + (x_T - rho * e).squaredNorm();
  };
  auto dist2 = [&](double theta) {
    return dist2_t(theta, golden_min([&](double t) { return dist2_t(theta, t); }, 0.0, T));
  };
  return std::sqrt(dist2(circle_min(dist2)));
}

Eigen::Vector2d random_2d(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector2d(u(rng), u(rng));
}

Eigen::Vector3d random_3d(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

/// A random point of the disk of radius R (uniform in area).
Eigen::Vector2d random_in_disk(std::mt19937& rng, double R) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double rho = R * std::sqrt(u(rng));
  const double theta = 2 * kPi * u(rng);
  return Eigen::Vector2d(rho * std::cos(theta), rho * std::sin(theta));
}

/// A random point of the cone {|z_T| <= mu z_N} with z_N <= 10.
Eigen::Vector3d random_in_cone(std::mt19937& rng, double mu) {
  std::uniform_real_distribution<double> u(0.0, 10.0);
  const double z_N = u(rng);
  const Eigen::Vector2d z_T = random_in_disk(rng, mu * z_N);
  return Eigen::Vector3d(z_N, z_T[0], z_T[1]);
}

}  // namespace

TEST_CASE("prox_normal: projection onto the half-line x >= 0", "[contacts][prox]") {
  std::mt19937 rng(20240501);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int s = 0; s < kSamples; ++s) {
    const double x = u(rng);
    const double p = rubsim::prox_normal(x);
    REQUIRE(p >= 0.0);                     // feasible
    REQUIRE(rubsim::prox_normal(p) == p);  // idempotent
    if (x >= 0.0) REQUIRE(p == x);         // identity inside
    const double z = std::abs(u(rng));     // any z >= 0
    REQUIRE((x - p) * (z - p) <= kProx);   // variational inequality
  }
  REQUIRE(std::isnan(rubsim::prox_normal(std::nan(""))));
}

TEST_CASE("prox_friction_2d: projection onto the Coulomb interval", "[contacts][prox]") {
  std::mt19937 rng(20240502);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<double> mu_dist(0.0, 1.5);
  for (int s = 0; s < kSamples; ++s) {
    const double x = u(rng);
    const double mu = mu_dist(rng);
    const double La_N = u(rng);  // negative La_N must act as 0
    const double R = mu * std::max(La_N, 0.0);
    const double p = rubsim::prox_friction_2d(x, mu, La_N);
    REQUIRE(std::abs(p) <= R);
    REQUIRE(rubsim::prox_friction_2d(p, mu, La_N) == p);
    if (std::abs(x) <= R) REQUIRE(p == x);
    const double z = std::uniform_real_distribution<double>(-R, R)(rng);
    REQUIRE((x - p) * (z - p) <= kProx);
    // brute force: the interval's nearest end or x itself
    REQUIRE(std::abs(x - p) == Approx(std::max(std::abs(x) - R, 0.0)).margin(kProx));
  }
}

TEST_CASE("prox_friction_3d: projection onto the Coulomb disk", "[contacts][prox]") {
  std::mt19937 rng(20240503);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  std::uniform_real_distribution<double> mu_dist(0.0, 1.5);
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::Vector2d x = random_2d(rng, 10.0);
    const double mu = mu_dist(rng);
    const double La_N = u(rng);
    const double R = mu * std::max(La_N, 0.0);
    const Eigen::Vector2d p = rubsim::prox_friction_3d(x, mu, La_N);
    REQUIRE(p.norm() <= R * (1.0 + kProx));
    REQUIRE((rubsim::prox_friction_3d(p, mu, La_N) - p).norm() <= kProx * (1.0 + R));
    if (x.norm() <= R) REQUIRE(p == x);
    const Eigen::Vector2d z = random_in_disk(rng, R);
    REQUIRE((x - p).dot(z - p) <= kProx * (1.0 + x.squaredNorm()));
  }
  SECTION("against a brute-force projection") {
    for (int s = 0; s < 200; ++s) {
      const Eigen::Vector2d x = random_2d(rng, 10.0);
      const double R = std::uniform_real_distribution<double>(0.0, 8.0)(rng);
      const Eigen::Vector2d p = rubsim::prox_friction_3d(x, 1.0, R);
      // the brute-force minimum distance is attained by p, and by no better point
      REQUIRE((x - p).norm() == Approx(disk_distance_brute_force(x, R)).margin(kBruteForce));
    }
  }
}

TEST_CASE("project_coulomb_cone: projection onto the second-order cone", "[contacts][prox]") {
  std::mt19937 rng(20240504);
  std::uniform_real_distribution<double> mu_dist(0.0, 1.5);
  for (int s = 0; s < kSamples; ++s) {
    const Eigen::Vector3d x = random_3d(rng, 10.0);
    const double mu = s < 50 ? 0.0 : mu_dist(rng);  // mu = 0: the cone is the ray x_T = 0
    const Eigen::Vector3d p = rubsim::project_coulomb_cone(x, mu);
    const double scale = kProx * (1.0 + x.norm());
    REQUIRE(p[0] >= 0.0);  // feasible
    REQUIRE(std::hypot(p[1], p[2]) <= mu * p[0] + scale);
    REQUIRE((rubsim::project_coulomb_cone(p, mu) - p).norm() <= scale);  // idempotent
    const Eigen::Vector3d z = random_in_cone(rng, mu);
    REQUIRE((x - p).dot(z - p) <= scale * (1.0 + z.norm()));  // variational inequality
    // Moreau: x - P(x) is orthogonal to P(x) (the cone is a cone)
    REQUIRE(std::abs((x - p).dot(p)) <= scale * (1.0 + x.norm()));
  }
  SECTION("identity inside the cone") {
    for (int s = 0; s < kSamples; ++s) {
      const double mu = mu_dist(rng);
      const Eigen::Vector3d z = random_in_cone(rng, mu);
      REQUIRE((rubsim::project_coulomb_cone(z, mu) - z).norm() <= kProx * (1.0 + z.norm()));
    }
  }
  SECTION("polar cone maps to zero") {
    const Eigen::Vector3d x(-1.0, 0.2, -0.1);
    REQUIRE(rubsim::project_coulomb_cone(x, 0.5).norm() == 0.0);
    REQUIRE(rubsim::project_coulomb_cone(Eigen::Vector3d(-1.0, 0.0, 0.0), 0.0).norm() == 0.0);
  }
  SECTION("against a brute-force projection") {
    for (int s = 0; s < 100; ++s) {
      const Eigen::Vector3d x = random_3d(rng, 5.0);
      const double mu = mu_dist(rng);
      const Eigen::Vector3d p = rubsim::project_coulomb_cone(x, mu);
      REQUIRE((x - p).norm() == Approx(cone_distance_brute_force(x, mu)).margin(kBruteForce));
    }
  }
}
