// The synchronous orbit filter (controller/synchronous_filter.h, (C26)) on scripted orbits in
// plain numbers: a synchronous circle passes unchanged (at constant speed and through a speed
// ramp), a 3x circle and a backward 1x circle are left at |h(j 2 Omega)|, a step of the 1x
// amplitude settles as the step response of h, the rate r'_1x, the parameter checks, and no
// allocation; and in the cascade (option orbit_filter): a 3x orbit above r_limit does not switch
// it on, a 1x orbit does, the extra output columns.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "controller/synchronous_filter.h"
#include "elements/cascade.h"
#include "engine/data.h"
#include "engine/step.h"
#include "tests/controller/bearing_plant.h"
#include "tests/support/malloc_counter.h"

using namespace rubsim;
using namespace rubsim::control;

namespace {

constexpr double kTc = 2e-4;
constexpr double kOmega = 2233.0 * 2.0 * M_PI / 60.0;  // the 40 mm rig [T 4.1.1], 233.8 rad/s

/// r e^(j (order theta + phase)).
Eigen::Vector2d circle(double r, double order, double theta, double phase = 0.0) {
  return r * Eigen::Vector2d(std::cos(order * theta + phase), std::sin(order * theta + phase));
}

/// |h(j w)| of n sections with tau.
double gain(double w, double tau, int n) { return std::pow(1.0 + w * w * tau * tau, -0.5 * n); }

/// Largest |r_1x - expected| over samples [k0, k1) of a 1x circle of 0.1 mm plus `extra` of
/// radius r_extra and order `order` at constant speed.
double residual(const SynchronousFilterParams& p, double r_extra, double order, int k0, int k1) {
  SynchronousFilterState s;
  double worst = 0.0;
  for (int k = 0; k < k1; ++k) {
    const double theta = kOmega * k * kTc;
    const Eigen::Vector2d sync = circle(0.1e-3, 1.0, theta, 0.3);
    const Eigen::Vector2d r = sync + circle(r_extra, order, theta, 1.1);
    synchronous_filter_update(p, kTc, r, kOmega, s);
    if (k >= k0) worst = std::max(worst, (s.r_1x - sync).norm());
  }
  return worst;
}

}  // namespace

TEST_CASE("synchronous filter: a 1x circle passes unchanged once settled, its rate is j Omega r_1x",
          "[controller][synchronous_filter]") {
  for (int n = 1; n <= SynchronousFilterParams::kMaxSections; ++n) {
    SynchronousFilterParams p;
    p.tau = 0.02;
    p.sections = n;
    SynchronousFilterState s;
    double worst = 0.0, worst_rate = 0.0;
    for (int k = 0; k < 6000; ++k) {  // 1.2 s, 45 revolutions
      const double theta = kOmega * k * kTc;
      const Eigen::Vector2d r = circle(0.2e-3, 1.0, theta, 0.7);
      synchronous_filter_update(p, kTc, r, kOmega, s);
      if (k < 4000) continue;  // settled after 0.8 s = 40 tau (the sections start at 0)
      worst = std::max(worst, (s.r_1x - r).norm());
      const Eigen::Vector2d v = kOmega * Eigen::Vector2d(-r(1), r(0));
      worst_rate = std::max(worst_rate, (s.r_1x_dot - v).norm());
    }
    CHECK(worst < 1e-15);  // 5e-12 of the radius
    CHECK(worst_rate < 1e-12);
  }
}

TEST_CASE("synchronous filter: a 1x orbit through a speed ramp passes unchanged",
          "[controller][synchronous_filter]") {
  // 2080 -> 2350 rpm in 3 s [T 4.1.3], sped up 10 times: the angle is the integral of Omega, which
  // the trapezoidal rule of (C26) integrates exactly for a linear ramp.
  const double w0 = 2080.0 * M_PI / 30.0, w1 = 2350.0 * M_PI / 30.0, T = 0.3;
  SynchronousFilterParams p;
  p.tau = 0.02;
  p.sections = 2;
  SynchronousFilterState s;
  double worst = 0.0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = k * kTc;
    const double Omega = w0 + (w1 - w0) * t / T;
    const double theta = w0 * t + 0.5 * (w1 - w0) * t * t / T;
    const Eigen::Vector2d r = circle(0.15e-3 + 0.05e-3 * t / T, 1.0, theta);  // growing too
    synchronous_filter_update(p, kTc, r, Omega, s);
    if (k > 1250) worst = std::max(worst, (s.r_1x - r).norm());  // 12.5 tau: settled
  }
  // The amplitude ramp (0.167 mm/s) is followed with the lag n tau of h: 6.7 um.
  CHECK(worst < 7e-6);
  CHECK(worst > 6e-6);
}

TEST_CASE("synchronous filter: 3x and backward 1x circles are left at |h(j 2 Omega)|",
          "[controller][synchronous_filter]") {
  for (int n = 1; n <= 2; ++n) {
    SynchronousFilterParams p;
    p.tau = 0.02;
    p.sections = n;
    // Settled after 0.5 s (25 tau); the 3x circle of the 40 mm rig's drive, 0.27 mm [T 4.1.1].
    const double r3 = 0.27e-3;
    const double w = 2.0 * kOmega;  // both demodulate to -+2 Omega
    const double forward3 = residual(p, r3, 3.0, 2500, 5000);
    const double backward1 = residual(p, r3, -1.0, 2500, 5000);
    INFO("sections " << n << ": 3x left " << forward3 / r3 << ", backward 1x left "
                     << backward1 / r3 << ", |h(j 2 Omega)| " << gain(w, p.tau, n));
    CHECK(forward3 / r3 == Approx(gain(w, p.tau, n)).epsilon(0.01));
    CHECK(backward1 / r3 == Approx(gain(w, p.tau, n)).epsilon(0.01));
  }
  // The stated levels: tau = 20 ms at 2233 rpm leaves 10.6 % (one section), 1.1 % (two).
  SynchronousFilterParams p;
  p.tau = 0.02;
  p.sections = 1;
  CHECK(residual(p, 0.27e-3, 3.0, 2500, 5000) < 0.11 * 0.27e-3);
  p.sections = 2;
  CHECK(residual(p, 0.27e-3, 3.0, 2500, 5000) < 0.012 * 0.27e-3);
}

TEST_CASE("synchronous filter: a step of the 1x amplitude settles as the step response of h",
          "[controller][synchronous_filter]") {
  // 95 % of the step: 3.00 tau with one section, 4.74 tau with two.
  const double settle95[] = {3.00, 4.74};
  for (int n = 1; n <= 2; ++n) {
    SynchronousFilterParams p;
    p.tau = 0.02;
    p.sections = n;
    SynchronousFilterState s;
    const int k_step = 2000;  // 20 tau: settled on the first amplitude
    double t95 = -1.0, previous = 0.0;
    bool monotone = true;
    for (int k = 0; k < 5000; ++k) {
      const double theta = kOmega * k * kTc;
      const double a = k < k_step ? 0.1e-3 : 0.2e-3;
      synchronous_filter_update(p, kTc, circle(a, 1.0, theta), kOmega, s);
      const double r = s.r_1x.norm();
      if (k >= k_step) {
        monotone = monotone && r >= previous - 1e-18;
        if (t95 < 0.0 && r >= 0.195e-3) t95 = (k - k_step + 1) * kTc;
      }
      previous = r;
    }
    INFO("sections " << n << ": 95 % after " << t95 / p.tau << " tau");
    CHECK(monotone);
    CHECK(t95 / p.tau == Approx(settle95[n - 1]).margin(0.02));
    CHECK(s.r_1x.norm() == Approx(0.2e-3).epsilon(1e-9));
  }
}

TEST_CASE("synchronous filter: parameters are checked, the update allocates nothing",
          "[controller][synchronous_filter][alloc]") {
  SynchronousFilterParams p;
  p.tau = 0.0;
  CHECK_THROWS_WITH(validate(p, "controller 'x'"),
                    Catch::Contains("controller 'x'") && Catch::Contains("tau"));
  p.tau = 0.02;
  p.sections = 0;
  CHECK_THROWS_WITH(validate(p, "controller 'x'"), Catch::Contains("sections"));
  p.sections = SynchronousFilterParams::kMaxSections + 1;
  CHECK_THROWS_WITH(validate(p, "controller 'x'"), Catch::Contains("sections"));
  p.sections = 3;
  CHECK_NOTHROW(validate(p, "controller 'x'"));
  SynchronousFilterState s;
  test::count_mallocs(true);
  for (int k = 0; k < 1000; ++k)
    synchronous_filter_update(p, kTc, circle(1e-4, 3.0, kOmega * k * kTc), kOmega, s);
  test::count_mallocs(false);
  CHECK(test::malloc_count() == 0);
}

TEST_CASE("cascade with orbit_filter synchronous: a 3x orbit does not switch it on, a 1x does",
          "[controller][synchronous_filter][cascade]") {
  // The scripted rotor centre: a 3x circle of 0.2 mm (above r_limit = 0.15 mm) throughout, a 1x
  // circle of 0.2 mm added at 0.1 s; the plant of tests/controller/bearing_plant.h.
  auto run = [](bool filtered, double& t_on, long& activations, std::size_t& columns) {
    CascadeOptions o;
    o.model = test::asymmetric_bearing_model();
    if (filtered) {
      o.orbit_filter = OrbitFilter::kSynchronous;
      o.synchronous_filter.tau = 0.01;
      o.synchronous_filter.sections = 2;
    }
    test::BearingPlantOptions po;
    po.plant = o.model;
    po.Omega = kOmega;
    po.rotor_orbit = [](double t) {
      Eigen::Vector2d r = circle(0.2e-3, 3.0, kOmega * t);
      if (t >= 0.1) r += circle(0.2e-3, 1.0, kOmega * t);
      return r;
    };
    auto c = std::make_shared<CascadeController>(o);
    columns = c->output_labels().size();
    const test::BearingPlant plant = test::make_bearing_plant(po, c);
    Data data = make_data(plant.model);
    long mallocs = 0;
    while (data.t < 0.2 - 1e-12) {
      if (data.t > 0.15) test::count_mallocs(true);
      step(plant.model, data);
      if (data.t > 0.15) {
        test::count_mallocs(false);
        mallocs += test::malloc_count();
      }
    }
    CHECK(mallocs == 0);
    const auto& s = static_cast<const CascadeState&>(*data.controllers[0].state);
    t_on = s.trajectory.activations > 0 ? s.trajectory.t_on : -1.0;
    activations = s.trajectory.activations;
  };
  double t_on_raw = 0.0, t_on_1x = 0.0;
  long n_raw = 0, n_1x = 0;
  std::size_t cols_raw = 0, cols_1x = 0;
  run(false, t_on_raw, n_raw, cols_raw);
  run(true, t_on_1x, n_1x, cols_1x);
  INFO("raw: " << n_raw << " activations, last on " << t_on_raw << " s; filtered: " << n_1x
               << ", on " << t_on_1x << " s");
  CHECK(n_raw >= 1);
  CHECK(t_on_raw < 0.01);  // the raw 3x orbit switches it on at once
  REQUIRE(n_1x == 1);      // filtered: only the 1x component, 0.2 mm from 0.1 s
  // |r_1x| passes 0.15 mm at 75 % of the step response of two sections (2.7 tau, 27 ms).
  CHECK(t_on_1x > 0.1 + 0.02);
  CHECK(t_on_1x < 0.1 + 0.035);
  CHECK(cols_1x == cols_raw + 3);
}
