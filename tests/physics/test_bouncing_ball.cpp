// Bouncing ball with Newton restitution e: apex heights e^(2k) h0, impact times of the analytic
// sequence, rest without penetration for e = 0, energy never grows.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "engine/data.h"
#include "engine/simulate.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

struct Bounces {
  std::vector<double> impact_t, apex_h;
  double max_penetration = 0.0;
  double max_energy_increase = 0.0;
};

Bounces drop(double h0, double e, IntegratorKind integrator, double dt, double t_end) {
  Options o;
  o.dt = dt;
  o.t_end = t_end;
  o.integrator = integrator;
  const double R = 0.1;
  const Model model = test::bouncing_ball(h0, e, o, R);
  Data data = make_data(model);
  evaluate_frames(model, data);
  Bounces out;
  double energy = kinetic_energy(model, data) + potential_energy(model, data);
  double v_prev = data.u(1);
  while (data.t < t_end - 0.5 * dt) {
    step(model, data);
    const double v = data.u(1);
    const double y = data.q(1) - R;
    if (v_prev < 0.0 && v > 0.0) out.impact_t.push_back(data.t - dt);
    if (v_prev > 0.0 && v <= 0.0) out.apex_h.push_back(y + 0.5 * v * v / test::kG);
    out.max_penetration = std::max(out.max_penetration, -y);
    const double E = kinetic_energy(model, data) + potential_energy(model, data);
    out.max_energy_increase = std::max(out.max_energy_increase, E - energy);
    energy = E;
    v_prev = v;
  }
  return out;
}

}  // namespace

TEST_CASE("bouncing ball: apex heights e^(2k) h0 and analytic impact times", "[physics][ball]") {
  const double h0 = 1.0, e = 0.8, dt = 1e-4;
  for (IntegratorKind integrator : {IntegratorKind::kMoreauJeanTheta, IntegratorKind::kMoreauMidpoint,
                                    IntegratorKind::kHalfExplicit}) {
    CAPTURE(to_string(integrator));
    const Bounces b = drop(h0, e, integrator, dt, 3.0);
    REQUIRE(b.apex_h.size() >= 5);
    // Impact k happens at t_k = t_1 + sum_{i<k} 2 e^i v_1 / g, v_1 = sqrt(2 g h0).
    const double v1 = std::sqrt(2.0 * test::kG * h0);
    double t_expected = v1 / test::kG;
    for (size_t k = 0; k < 5; ++k) {
      CAPTURE(k);
      CHECK(b.apex_h[k] == Approx(std::pow(e, 2.0 * (k + 1)) * h0).margin(tol::kBallApex));
      CHECK(std::abs(b.impact_t[k] - t_expected) <= tol::kBallImpactSteps * dt * (k + 1));
      t_expected += 2.0 * std::pow(e, k + 1) * v1 / test::kG;
    }
  }
}

TEST_CASE("bouncing ball: energy never grows", "[physics][ball]") {
  for (double e : {0.0, 0.5, 1.0}) {
    CAPTURE(e);
    const Bounces b = drop(0.5, e, IntegratorKind::kMoreauJeanTheta, 1e-3, 2.0);
    CHECK(b.max_energy_increase <= tol::kEnergyRoundoff);
  }
}

TEST_CASE("bouncing ball: e = 0 comes to rest with bounded penetration", "[physics][ball]") {
  const double dt = 1e-3;
  Options o;
  o.dt = dt;
  const Model model = test::bouncing_ball(0.3, 0.0, o);
  Data data = make_data(model);
  double max_pen = 0.0;
  for (int k = 0; k < 2000; ++k) {
    step(model, data);
    max_pen = std::max(max_pen, -(data.q(1) - 0.1));
  }
  // Rest: no velocity, resting on the plane, contact force = weight.
  CHECK(std::abs(data.u(1)) <= 1e-9);
  CHECK(std::abs(data.q(1) - 0.1) <= tol::kRestPenetration);
  CHECK(max_pen <= tol::kRestPenetration);
  const double la_N = data.La(0) / dt;
  CHECK(la_N == Approx(1.0 * test::kG).epsilon(1e-9));
}

TEST_CASE("column of 50 balls: each contact carries the weight above it", "[physics][column]") {
  // Statics: la_N of the contact under ball i is (n - i) m g; no ball moves.
  Options o;
  o.dt = 1e-3;
  o.prox.max_iterations = 100000;
  const int n = 50;
  const double m = 0.1;
  const Model model = test::ball_column(n, 0.3, o, 0.05, m);
  Data data = make_data(model);
  for (int k = 0; k < 500; ++k) step(model, data);
  for (int i = 0; i < n; ++i) {
    CAPTURE(i);
    CHECK(data.La(model.contact_row[static_cast<size_t>(i)]) / o.dt ==
          Approx((n - i) * m * test::kG).epsilon(tol::kColumnForce));
  }
  CHECK(data.u.cwiseAbs().maxCoeff() <= tol::kStickSpeed);
  CHECK(data.run_stats.max_penetration <= tol::kRestPenetration);
}

// (S11a) An output row's la is the impulse of its interval over the interval's time: the row
// force of an impact does not grow as 1/dt (the single step's La/dt does), every impulse between
// rows is kept (sum of la T_row = the total impulse, m (v_after - v_before) + m g t summed), and
// a row is flagged in contact when a step inside it was, though its last step is not.
TEST_CASE("output rows: the impact's average force over the interval is independent of dt",
          "[physics][ball][output]") {
  const double h0 = 0.05, e = 0.5, T_row = 2e-3, t_end = 0.16;
  struct Rows {
    double peak_row = 0.0, peak_step = 0.0, impulse = 0.0, p_change = 0.0;
    int flagged_rows = 0, flagged_without_last_step = 0;
  };
  auto run = [&](double dt) {
    Options o;
    o.dt = dt;
    o.t_end = t_end;
    o.output_interval = T_row;
    const Model model = test::bouncing_ball(h0, e, o, 0.1);
    Data data = make_data(model);
    const int row = model.contact_row[0];
    Rows r;
    const double p0 = data.u(1);  // m = 1 kg
    RunOptions ro;
    ro.observer = [&](const Model& m, const Data& d) {
      if (d.t == 0.0) return;
      const double la = average_force(m, d, row);
      r.peak_row = std::max(r.peak_row, la);
      r.impulse += la * T_row;
      if (d.interval_stats.active[0]) {
        ++r.flagged_rows;
        if (!d.active[0]) ++r.flagged_without_last_step;
      }
    };
    double peak_step = 0.0;
    // the single step's La / dt, for the contrast (steps taken by hand to see each one)
    {
      Data d2 = make_data(model);
      while (d2.t < t_end - 0.5 * dt) {
        step(model, d2);
        peak_step = std::max(peak_step, d2.La(row) / dt);
      }
    }
    r.peak_step = peak_step;
    simulate(model, data, ro);
    r.p_change = (data.u(1) - p0) + test::kG * data.t;  // impulse of the contact = dp + m g t
    return r;
  };
  const Rows a = run(1e-4), b = run(1e-5);
  CAPTURE(a.peak_row, b.peak_row, a.peak_step, b.peak_step);
  // the impacts' impulses 1 kg x (1 + e) v: about 1.5 N s at 0.99 m/s, i.e. ~740 N over 2 ms
  REQUIRE(a.peak_row > 500.0);
  REQUIRE(std::abs(b.peak_row - a.peak_row) < 0.02 * a.peak_row);
  REQUIRE(b.peak_step > 5.0 * a.peak_step);  // what a row would show without (S11a)
  REQUIRE(std::abs(a.impulse - a.p_change) < 1e-9 * std::max(1.0, a.p_change));
  REQUIRE(std::abs(b.impulse - b.p_change) < 1e-9 * std::max(1.0, b.p_change));
  REQUIRE(a.flagged_without_last_step > 0);  // bounces that begin and end inside one row
}
