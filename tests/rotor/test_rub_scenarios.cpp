// The uncontrolled rub scenarios of [T] (rotor/rub_scenarios.h), short CI variants: the load at
// 0.05 s instead of 1.0 s. Asserted only what the full-length runs (rotor/README.md,
// "Uncontrolled rub scenarios") showed physically: no contact before the excitation, contact
// after it, set-valued penetration bounded, the mounted ring yields so the rotor deflection
// exceeds the gap [T 4.2.2], and the hammer case [T 4.2.5] reaches backward whirl within its
// first revolutions after the impact.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/rub_scenarios.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

struct Run {
  RubHistory history;
  RunSummary summary;
  double max_deflection = 0.0;  // |disk centre| to ground [m]
  double max_ring = 0.0;        // |ring centre| [m]
};

Run run(const RubScenario& sc) {
  Run r;
  Data data = make_data(sc.rig.model);
  auto record = rub_recorder(sc.recipe, r.history);
  RunOptions o;
  o.observer = [&](const Model& m, const Data& d) {
    record(m, d);
    const Eigen::Vector3d p = d.frames[static_cast<size_t>(sc.recipe.disk_frame)].r;
    r.max_deflection = std::max(r.max_deflection, std::hypot(p.x(), p.y()));
    const Eigen::Vector3d g = d.frames[static_cast<size_t>(sc.recipe.ring_frame)].r;
    r.max_ring = std::max(r.max_ring, std::hypot(g.x(), g.y()));
  };
  r.summary = simulate(sc.rig.model, data, o);
  return r;
}

bool contact_before(const RubHistory& h, double t) {
  for (std::size_t k = 0; k < h.t.size() && h.t[k] < t; ++k)
    if (h.contact[k]) return true;
  return false;
}

}  // namespace

TEST_CASE("rub scenarios: the fixed ring stays the default of the rig models", "[rotor][rub]") {
  RigModelOptions o;
  const RigModel fixed = rig12_model(o);
  CHECK(fixed.ring_body == -1);
  CHECK(fixed.ring_frame == fixed.model.find_frame("ring"));
  o.ring_support = RingSupport::kMounted;
  const RigModel mounted = rig12_model(o);
  REQUIRE(mounted.ring_body >= 0);
  CHECK(mounted.ring_frame == mounted.model.find_frame("ring/plane"));
  CHECK(mounted.model.contacts[static_cast<size_t>(mounted.contact)].frame2 == mounted.ring_frame);
  o.ring_k = -1.0;
  CHECK_THROWS_AS(rig12_model(o), std::invalid_argument);
}

TEST_CASE("rub scenarios: hammer on the big disk at 600 rpm ends in backward whirl [T 4.2.5]",
          "[rotor][rub]") {
  RubScenarioOptions so;
  so.t_load = 0.05;
  so.t_end = 0.36;  // three revolutions after the impact
  const RubScenario sc = make_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, so);
  const Run r = run(sc);
  CHECK_FALSE(contact_before(r.history, so.t_load));
  const RubClassification c = classify_rub(history_from(r.history, so.t_load));
  REQUIRE(c.summary.revolutions >= 3);
  CHECK(c.summary.impacts > 0);
  // Full-length run: backward whirl from the 2nd revolution on, r_w about -19, f_c 0.88-0.98.
  CHECK(c.summary.final_state == RubState::kBackwardWhirl);
  CHECK(c.revolutions.back().whirl_ratio < -10.0);
  CHECK(c.revolutions.back().contact_fraction > 0.8);
  // The mount yields: deflection beyond the 0.3 mm gap (full run: 0.8 mm), bounded.
  CHECK(r.max_deflection > sc.recipe.delta0);
  CHECK(r.max_deflection < 2e-3);
  CHECK(r.max_ring > 0.0);
  CHECK(r.summary.max_penetration < 1e-6);
}

TEST_CASE("rub scenarios: the 500 rpm synchronous load brings the disk to the ring [T 4.2.2]",
          "[rotor][rub]") {
  RubScenarioOptions so;
  so.t_load = 0.05;
  so.t_end = 0.30;  // two revolutions after the load
  const RubScenario sc = make_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm, so);
  const Run r = run(sc);
  CHECK_FALSE(contact_before(r.history, so.t_load));
  const RubClassification c = classify_rub(history_from(r.history, so.t_load));
  REQUIRE(c.summary.revolutions >= 2);
  CHECK(c.summary.contact_fraction > 0.0);
  CHECK(c.summary.peak_force > 0.0);
  CHECK(r.summary.max_penetration < 1e-6);
}

TEST_CASE("rub scenarios: builds all four cases and rejects a load after the end",
          "[rotor][rub]") {
  RubScenarioOptions so;
  so.t_load = 0.05;
  so.t_end = 0.1;
  for (RubScenarioKind k :
       {RubScenarioKind::kRig12SynchronousLoad500rpm, RubScenarioKind::kRig12HammerImpact600rpm,
        RubScenarioKind::kRig12RadialPulse11Hz, RubScenarioKind::kRig40SynchronousLoad2233rpm}) {
    const RubScenario sc = make_rub_scenario(k, so);
    CHECK(sc.recipe.contact >= 0);
    CHECK(sc.recipe.delta0 == Approx(0.3e-3));
    CHECK(sc.rig.ring_body >= 0);
  }
  so.t_end = 0.01;
  CHECK_THROWS_AS(make_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, so),
                  std::invalid_argument);
}
