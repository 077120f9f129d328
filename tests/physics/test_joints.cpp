// Bilateral joints: a pendulum on a revolute joint and a closed-loop slider-crank. With the
// position correction (S9) the constraint drift stays bounded over 10^5 steps; the energy behaves
// as the scheme predicts: Moreau-Jean enforces the joint on the velocity with W(q_k), so each step
// moves along the tangent at q_k and the projection (S9) puts it back; the energy error of this
// first-order treatment grows linearly in time at a rate proportional to dt (it halves with the
// step); theta = 1 adds numerical damping, so the energy then never exceeds its initial value.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/data.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

struct Run {
  double max_violation = 0.0;
  double E0 = 0.0, E_min = 1e300, E_max = -1e300, E_end = 0.0;
};

Run run(const Model& model, long steps) {
  Data data = make_data(model);
  evaluate_frames(model, data);
  Run r;
  r.E0 = kinetic_energy(model, data) + potential_energy(model, data);
  double E_prev = r.E0;
  for (long k = 0; k < steps; ++k) {
    step(model, data);
    r.max_violation = std::max(r.max_violation, data.step_stats.max_joint_violation);
    const double E = kinetic_energy(model, data) + potential_energy(model, data);
    r.E_min = std::min(r.E_min, E);
    r.E_max = std::max(r.E_max, E);
    E_prev = E;
  }
  r.E_end = E_prev;
  return r;
}

}  // namespace

TEST_CASE("pendulum: drift bounded over 1e5 steps, energy as the scheme predicts", "[physics][joints]") {
  Options o;
  o.dt = 1e-3;
  SECTION("theta = 0.5: the energy error is first order in dt") {
    o.theta = 0.5;
    const Run r = run(test::pendulum(1.0, o), 100000);
    CHECK(r.max_violation <= tol::kJointDrift);
    CHECK(std::abs(r.E_end - r.E0) <= tol::kPendulumEnergyDrift * std::abs(r.E0));
    Options coarse = o;
    coarse.dt = 2e-3;
    coarse.output_interval = 2e-3;
    const Run r1 = run(test::pendulum(1.0, coarse), 5000);  // 10 s
    const Run r2 = run(test::pendulum(1.0, o), 10000);      // 10 s
    const double ratio = (r1.E_end - r1.E0) / (r2.E_end - r2.E0);
    CAPTURE(r1.E0 - r1.E_end, r2.E0 - r2.E_end);
    CHECK(ratio == Approx(2.0).epsilon(tol::kFirstOrderRatio));
  }
  SECTION("theta = 1 damps: the energy never exceeds its initial value and decays") {
    o.theta = 1.0;
    const Run r = run(test::pendulum(1.0, o), 100000);
    CHECK(r.max_violation <= tol::kJointDrift);
    CHECK(r.E_max <= r.E0 + tol::kEnergyRoundoff);
    CHECK(r.E_end < r.E0 - 0.1);
  }
  SECTION("without position correction the drift grows") {
    o.position_correction = false;
    o.gap_stabilisation = 0.0;
    const Run r = run(test::pendulum(1.0, o), 100000);
    CHECK(r.max_violation > 10 * tol::kJointDrift);
  }
}

TEST_CASE("slider-crank: closed loop stays closed over 1e5 steps", "[physics][joints]") {
  Options o;
  o.dt = 1e-4;
  const Run r = run(test::slider_crank(20.0, o), 100000);
  CHECK(r.max_violation <= tol::kJointDrift);
  // No gravity, no friction: the kinetic energy changes only by the scheme's first-order error.
  CHECK(std::abs(r.E_end - r.E0) <= tol::kCrankEnergyLoss * r.E0);
}
