// Coulomb friction: block on an incline sticks for tan(alpha) < mu and slides with
// a = g (sin alpha - mu cos alpha) otherwise; a block sliding on a plane stops at v0/(mu g) after
// v0^2/(2 mu g); a disk in a ring rolls without slip when friction suffices and slides with the
// Coulomb torque otherwise.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/data.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

// Displacement of the block along the slope direction.
double along_slope(const Data& data, const Eigen::VectorXd& start, double alpha) {
  return (data.q(0) - start(0)) * std::cos(alpha) - (data.q(1) - start(1)) * std::sin(alpha);
}

}  // namespace

TEST_CASE("block on an incline sticks when tan(alpha) < mu", "[physics][friction]") {
  const double alpha = 0.3, mu = 0.4;  // tan(0.3) = 0.309 < 0.4
  Options o;
  o.dt = 1e-3;
  const Model model = test::block_on_incline(alpha, mu, 0.0, o);
  Data data = make_data(model);
  const Eigen::VectorXd start = data.q;
  double max_slip_speed = 0.0;
  for (int k = 0; k < 2000; ++k) {
    step(model, data);
    max_slip_speed = std::max(max_slip_speed, data.u.head<2>().norm());
  }
  CHECK(std::abs(along_slope(data, start, alpha)) <= tol::kStickDrift);
  CHECK(max_slip_speed <= tol::kStickSpeed);
  // Friction carries the slope component of the weight: sum La_T / dt = m g sin(alpha).
  const double la_T = (data.La(1) + data.La(3)) / o.dt;
  CHECK(std::abs(la_T) == Approx(2.0 * test::kG * std::sin(alpha)).epsilon(1e-6));
}

TEST_CASE("block on an incline slides with the exact deceleration", "[physics][friction]") {
  const double alpha = 0.5, mu = 0.3;  // tan(0.5) = 0.546 > 0.3
  Options o;
  o.dt = 1e-3;
  const Model model = test::block_on_incline(alpha, mu, 0.0, o);
  Data data = make_data(model);
  const Eigen::VectorXd start = data.q;
  const double T = 1.0;
  while (data.t < T - 0.5 * o.dt) step(model, data);
  const double a = test::kG * (std::sin(alpha) - mu * std::cos(alpha));
  CHECK(along_slope(data, start, alpha) == Approx(0.5 * a * T * T).epsilon(tol::kSlideDistance));
  const double v = data.u(0) * std::cos(alpha) - data.u(1) * std::sin(alpha);
  CHECK(v == Approx(a * T).epsilon(1e-9));
}

TEST_CASE("sliding block on a plane stops at v0/(mu g) after v0^2/(2 mu g)", "[physics][friction]") {
  const double mu = 0.25, v0 = 2.0, dt = 1e-4;
  Options o;
  o.dt = dt;
  const Model model = test::block_on_incline(0.0, mu, v0, o);
  Data data = make_data(model);
  const double x0 = data.q(0);
  double t_stop = -1.0;
  while (data.t < 1.5) {
    step(model, data);
    if (t_stop < 0.0 && std::abs(data.u(0)) < 1e-9) t_stop = data.t;
  }
  CHECK(t_stop == Approx(v0 / (mu * test::kG)).margin(2 * dt));
  CHECK(data.q(0) - x0 == Approx(v0 * v0 / (2 * mu * test::kG)).margin(v0 * dt));
  CHECK(std::abs(data.u(0)) < 1e-9);
}

TEST_CASE("disk in a ring: rolls without slip when friction suffices, slides otherwise",
          "[physics][friction][ring]") {
  // Slip velocity of the contact point s = v_t + R_d omega decays at 3 mu g for a solid disk
  // pressed by its weight (N = m g): it reaches zero at s0 / (3 mu g) and stays zero.
  const double omega0 = 2.0, R_d = 0.05, dt = 1e-5;
  const double s0 = R_d * omega0;
  Options o;
  o.dt = dt;
  auto slip = [&](const Data& d) {
    // velocity of the disk's rim point at the contact, along the ring's tangent e_z x o
    const Eigen::Vector3d o3(d.q(0), d.q(1), 0.0);
    const Eigen::Vector3d out = o3.normalized(), t = Eigen::Vector3d::UnitZ().cross(out);
    const Eigen::Vector3d v(d.u(0), d.u(1), 0.0);
    return (v + d.u(2) * Eigen::Vector3d::UnitZ().cross(R_d * out)).dot(t);
  };
  SECTION("enough friction: sticks after s0/(3 mu g) and rolls") {
    const double mu = 0.5;
    const Model model = test::disk_in_ring(mu, omega0, 0.0, o);
    Data data = make_data(model);
    const double t_stick = s0 / (3 * mu * test::kG);
    while (data.t < 0.9 * t_stick) step(model, data);
    CHECK(std::abs(slip(data)) > 0.05 * s0);
    while (data.t < 1.1 * t_stick) step(model, data);
    double max_slip = 0.0;
    while (data.t < 3.0 * t_stick) {
      step(model, data);
      max_slip = std::max(max_slip, std::abs(slip(data)));
    }
    CHECK(max_slip <= tol::kRollingSlip);
    CHECK(std::abs(data.u(1)) > 0.1 * s0);  // the disk rolls along the ring wall
  }
  SECTION("little friction: still sliding, the spin decays at 2 mu g / R_d") {
    // While sliding only the friction torque mu N R_d acts on the spin: omega' = -2 mu g / R_d.
    const double mu = 0.01;
    const Model model = test::disk_in_ring(mu, omega0, 0.0, o);
    Data data = make_data(model);
    const double T = 0.2;
    double min_slip = 1e300;
    while (data.t < T - 0.5 * dt) {
      step(model, data);
      min_slip = std::min(min_slip, std::abs(slip(data)));
    }
    CHECK(min_slip > 0.2 * s0);
    CHECK(data.u(2) == Approx(omega0 - 2 * mu * test::kG * T / R_d).epsilon(tol::kSlipDecay));
  }
}
