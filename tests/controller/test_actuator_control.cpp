// Actuator control kernels (controller/actuator_control.h): the poles of the sampled closed loop
// with feedback linearisation against exp(s T_c) for the poles of [T Table 2.4], the engine's
// sampled loop against that discrete recursion, and the current map with its clamp.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <complex>
#include <iostream>
#include <unsupported/Eigen/MatrixFunctions>

#include "controller/actuator_control.h"
#include "elements/cascade.h"
#include "engine/data.h"
#include "engine/step.h"
#include "tests/controller/bearing_plant.h"
#include "tests/controller/tolerances.h"

using namespace rubsim;
using namespace rubsim::control;

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// The sampled closed loop z_{k+1} = Phi z_k, z = (q, q', q_{k-1}): the plant (BM1) without contact
/// under the zero-order hold (exact discretisation), the force (C8), (C9) with target 0 and the
/// velocity (C12), evaluated through the kernel itself (it is linear in q and q').
Matrix6d sampled_loop(const BearingModel& m, const std::array<PdGains, 2>& gains, double T_c) {
  // A = [[0, I, 0], [-M^-1 C, -M^-1 D, M^-1], [0, 0, 0]]: exp(A T_c) holds Ad and Bd.
  Matrix6d A = Matrix6d::Zero();
  const Eigen::Matrix2d Minv = m.M.inverse();
  A.block<2, 2>(0, 2).setIdentity();
  A.block<2, 2>(2, 0) = -Minv * m.C;
  A.block<2, 2>(2, 2) = -Minv * m.D;
  A.block<2, 2>(2, 4) = Minv;
  const Matrix6d E = (A * T_c).exp();
  const Eigen::Matrix4d Ad = E.topLeftCorner<4, 4>();
  const Eigen::Matrix<double, 4, 2> Bd = E.topRightCorner<4, 2>();
  Eigen::Matrix2d Kq, Kv;  // F = Kq q + Kv q'
  const Eigen::Vector2d zero = Eigen::Vector2d::Zero();
  for (int j = 0; j < 2; ++j) {
    const Eigen::Vector2d e = Eigen::Vector2d::Unit(j);
    Kq.col(j) = feedback_linearisation(m, gains, e, zero, zero, zero, zero, true);
    Kv.col(j) = feedback_linearisation(m, gains, zero, e, zero, zero, zero, true);
  }
  // q'_k = (q_k - q_{k-1}) / T_c  =>  F = (Kq + Kv / T_c) q_k - Kv / T_c q_{k-1}
  Matrix6d Phi = Matrix6d::Zero();
  Phi.topLeftCorner<4, 4>() = Ad;
  Phi.block<4, 2>(0, 0) += Bd * (Kq + Kv / T_c);
  Phi.block<4, 2>(0, 4) = -Bd * Kv / T_c;
  Phi.block<2, 2>(4, 0).setIdentity();
  return Phi;
}

/// Distance in the s-plane [1/s] from s to the nearest eigenvalue z of Phi, mapped by log(z) / T_c.
double nearest(const Eigen::VectorXcd& eig, std::complex<double> s, double T_c) {
  double d = 1e300;
  for (Eigen::Index i = 0; i < eig.size(); ++i)
    d = std::min(d, std::abs(std::log(eig(i)) / T_c - s));
  return d;
}

}  // namespace

TEST_CASE("the sampled FL loop has the poles exp(s T_c) of -270 +- 50j", "[controller][poles]") {
  const BearingModel m = test::asymmetric_bearing_model();
  const double T_c = 2e-4;
  const PolePair p;  // [T Table 2.4]
  const std::complex<double> s(p.a, p.b);
  auto print = [&](const char* what, const PdGains& g, const Eigen::VectorXcd& eig) {
    std::cout << "[poles] " << what << ": k0 = " << g.k0 << " 1/s^2, k1 = " << g.k1
              << " 1/s; log(z) / T_c =";
    for (Eigen::Index i = 0; i < eig.size(); ++i) std::cout << " " << std::log(eig(i)) / T_c;
    std::cout << " 1/s\n";
  };
  SECTION("sampled design (C11): exact on the double integrator, within tolerance on the plant") {
    const PdGains g = pd_gains(p, T_c, GainDesign::kSampled);
    const Eigen::VectorXcd eig =
        Eigen::EigenSolver<Matrix6d>(sampled_loop(m, {{g, g}}, T_c)).eigenvalues();
    print("sampled design", g, eig);
    // Each actuator contributes the pair exp(s T_c), exp(conj(s) T_c) and a fast pole z3.
    int hits = 0;
    for (Eigen::Index i = 0; i < eig.size(); ++i) {
      const std::complex<double> s_i = std::log(eig(i)) / T_c;
      if (std::abs(s_i - s) < tol::kSampledPoles ||
          std::abs(s_i - std::conj(s)) < tol::kSampledPoles)
        ++hits;
    }
    CHECK(hits == 4);
    // On the plant the design assumes (D = C = 0, the double integrator after (C8)) it is exact.
    BearingModel free = m;
    free.D.setZero();
    free.C.setZero();
    const Eigen::VectorXcd eig0 =
        Eigen::EigenSolver<Matrix6d>(sampled_loop(free, {{g, g}}, T_c)).eigenvalues();
    CHECK(nearest(eig0, s, T_c) < 1e-6);
    CHECK(nearest(eig0, std::conj(s), T_c) < 1e-6);
  }
  SECTION("continuous design (C10) [T 2.98]: the sampled loop misses them") {
    const PdGains g = pd_gains(p, T_c, GainDesign::kContinuous);
    CHECK(g.k0 == Approx(270.0 * 270.0 + 50.0 * 50.0));
    CHECK(g.k1 == Approx(540.0));
    const Eigen::VectorXcd eig =
        Eigen::EigenSolver<Matrix6d>(sampled_loop(m, {{g, g}}, T_c)).eigenvalues();
    print("continuous design", g, eig);
    CHECK(nearest(eig, s, T_c) > 4.0 * tol::kSampledPoles);
  }
}

TEST_CASE("(C10a) a real pole pair: the sampled loop has the poles exp(s1 T_c), exp(s2 T_c)",
          "[controller][poles]") {
  // A compliant contact loop (C9a) as the 40 mm examples had until session 7: s1 = -10, s2 = -600.
  const double T_c = 2e-4;
  PolePair p;
  p.a = -305.0;
  p.b = 295.0;
  p.real = true;
  const PdGains g = pd_gains(p, T_c, GainDesign::kSampled);
  BearingModel free = test::asymmetric_bearing_model();
  free.D.setZero();
  free.C.setZero();
  const Eigen::VectorXcd eig =
      Eigen::EigenSolver<Matrix6d>(sampled_loop(free, {{g, g}}, T_c)).eigenvalues();
  CHECK(nearest(eig, std::complex<double>(-10.0, 0.0), T_c) < 1e-6);
  CHECK(nearest(eig, std::complex<double>(-600.0, 0.0), T_c) < 1e-6);
  const PdGains c = pd_gains(p, T_c, GainDesign::kContinuous);
  CHECK(c.k0 == Approx(10.0 * 600.0));  // s1 s2
  CHECK(c.k1 == Approx(610.0));         // -(s1 + s2)
  p.b = 310.0;                          // a + b > 0: one pole unstable
  CHECK_THROWS_WITH(pd_gains(p, T_c, GainDesign::kSampled), Catch::Contains("a + b < 0"));
}

TEST_CASE("the engine's sampled FL loop follows the discrete recursion Phi^k z0",
          "[controller][poles]") {
  const BearingModel m = test::asymmetric_bearing_model();
  CascadeOptions o;
  o.model = m;
  o.prescribed_target = [](double) { return RingTarget{}; };
  auto controller = std::make_shared<CascadeController>(o);
  test::BearingPlantOptions po;
  po.plant = m;
  po.dt = o.T_c / 10.0;
  po.q0 = Eigen::Vector2d(0.1e-3, -0.05e-3);
  const test::BearingPlant plant = test::make_bearing_plant(po, controller);
  Data data = make_data(plant.model);
  const Matrix6d Phi = sampled_loop(m, controller->gains(), o.T_c);
  Vector6d z;
  z << po.q0, Eigen::Vector2d::Zero(), po.q0;
  double err = 0.0;
  for (int k = 0; k < 150; ++k) {
    for (int i = 0; i < 10; ++i) step(plant.model, data);
    z = Phi * z;
    err = std::max(err, (data.q.head<2>() - z.head<2>()).cwiseAbs().maxCoeff());
  }
  INFO("max deviation " << err << " m of q0 = 0.1 mm");
  CHECK(err < tol::kEngineRecursion * 0.1e-3);
  CHECK(data.q.head<2>().norm() < 5e-3 * 0.1e-3);  // settled (poles at |z| = 0.947 per sample)
}

TEST_CASE("current command: i = F / k_i,lin + i_c, clamped to i_max and reported",
          "[controller][current]") {
  BearingModel m;
  m.k_i_lin = 190.0;
  m.i_max = 5.0;
  const CurrentCompensation i_c = [](double F, double x) { return 1e-4 * F + 100.0 * x; };
  const CurrentCommand a =
      current_command(m, i_c, Eigen::Vector2d(380.0, -190.0), Eigen::Vector2d(1e-3, 0.0));
  CHECK(a.i(0) == Approx(2.0 + 0.038 + 0.1));
  CHECK(a.i(1) == Approx(-1.0 - 0.019));
  CHECK(!a.saturated[0]);
  CHECK(!a.saturated[1]);
  const CurrentCommand b =
      current_command(m, {}, Eigen::Vector2d(2000.0, -950.1), Eigen::Vector2d::Zero());
  CHECK(b.i(0) == 5.0);
  CHECK(b.i(1) == -5.0);
  CHECK(b.saturated[0]);
  CHECK(b.saturated[1]);
}

TEST_CASE("pole pairs in the right half plane are refused", "[controller][poles]") {
  CHECK_THROWS_WITH(pd_gains(PolePair{10.0, 5.0}, 2e-4, GainDesign::kSampled),
                    Catch::Contains("a < 0"));
  CascadeOptions o;
  o.poles[1].a = 1.0;
  CHECK_THROWS_WITH(CascadeController(o),
                    Catch::Contains("controller 'cascade'") && Catch::Contains("actuator 61"));
}
