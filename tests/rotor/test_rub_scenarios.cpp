// The uncontrolled rub scenarios of [T] (rotor/model/rub_scenarios.h), short CI variants: the excitation
// at 0.05 s instead of 1.0 s (0.6 s for the 40 mm rig, whose 3rd-order drive excitation ramps in
// over 0.5 s), 3-6 revolutions after it. Asserted what [T] reports, with the factor 2 on forces
// that the issue allows (docs/rig-parameters.md, "Uncontrolled rub scenarios", has the full-length
// figures): the regime, the contact force, the deflection beyond the gap where the mount yields,
// no contact before the excitation; and the implicit ring mount: a 3-DOF linear body decays like
// the exact damped oscillator at dt = 1e-4 s, where the same mount as explicit spring-dampers with
// 5 % damping gained energy while the theta scheme evaluated them at q_k (an explicit force there
// adds (omega dt)^2 / 2 of the energy per step, the damping takes 2 zeta omega dt); at the
// predicted positions (decision 0004, the default) they decay like the exact oscillator.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>

#include "engine/data.h"
#include "engine/simulate.h"
#include "engine/step.h"
#include "rotor/model/rub_scenarios.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

/// [T] peak forces may be missed by this factor either way (issue 4: "within a factor of 2").
constexpr double kThesisForceFactor = 2.0;

struct Run {
  RubHistory history;
  RunSummary summary;
  double max_deflection = 0.0;  // |disk centre| to ground after t_load [m]
  double max_ring = 0.0;        // |ring centre| [m]
};

Run run(const RubScenario& sc) {
  Run r;
  Data data = make_data(sc.rig.model);
  auto record = rub_recorder(sc.recipe, r.history);
  RunOptions o;
  o.observer = [&](const Model& m, const Data& d) {
    record(m, d);
    if (d.t < sc.t_load) return;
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

bool within_factor(double value, double reference, double factor) {
  return value >= reference / factor && value <= reference * factor;
}

RubScenarioOptions short_run(double t_load, double revolutions_after, double rpm_value) {
  RubScenarioOptions so;
  so.t_load = t_load;
  so.t_end = t_load + revolutions_after * 60.0 / rpm_value;
  return so;
}

}  // namespace

TEST_CASE("rub scenarios: the fixed ring stays the default of the rig models", "[rotor][rub]") {
  RigModelOptions o;
  const RigModel fixed = rig12_model(o);
  CHECK(fixed.ring_body == -1);
  CHECK(fixed.ring_frame == fixed.model.find_frame("ring"));
  for (RingSupport support : {RingSupport::kMounted, RingSupport::kMountedSprings}) {
    o.ring_support = support;
    const RigModel mounted = rig12_model(o);
    REQUIRE(mounted.ring_body >= 0);
    CHECK(mounted.model.bodies[static_cast<size_t>(mounted.ring_body)].kind ==
          (support == RingSupport::kMounted ? BodyKind::kLinear : BodyKind::kPlanar));
    CHECK(mounted.ring_frame == mounted.model.find_frame("ring/plane"));
    CHECK(mounted.model.contacts[static_cast<size_t>(mounted.contact)].frame2 ==
          mounted.ring_frame);
  }
  o.ring_k = -1.0;
  CHECK_THROWS_AS(rig12_model(o), std::invalid_argument);
}

TEST_CASE("rub scenarios: the ring mount as a linear body is implicit and decays exactly, "
          "explicit springs gain energy at dt = 1e-4 s when evaluated at q_k", "[rotor][rub]") {
  // Ring m = 2 kg on k = 1.6e7 N/m with 5 % damping (the previous session's mount, which needed
  // dt = 1e-5 s): omega dt = 0.28 at 1e-4 s. Pushed 0.1 mm (inside the 0.3 mm gap), let go; the
  // mount's energy E = (k (x^2 + y^2) + m (vx^2 + vy^2)) / 2 after 20 ms (9 periods) against the
  // exact E0 e^(-2 zeta omega t).
  RigModelOptions o;
  o.ring_mass = 2.0;
  o.ring_inertia = 4.6e-3;
  o.options.dt = 1e-4;
  o.options.output_interval = 0.0;
  const double omega = std::sqrt(o.ring_k / o.ring_mass), x0 = 1e-4, t = 0.02;
  const int steps = static_cast<int>(std::lround(t / o.options.dt));
  auto energy_ratio = [&](RingSupport support, double zeta,
                          ExplicitForcesAt at = ExplicitForcesAt::kPredicted) {
    o.ring_support = support;
    o.options.explicit_forces_at = at;
    o.ring_d = 2.0 * zeta * std::sqrt(o.ring_k * o.ring_mass);
    const RigModel rig = rig12_model(o);
    Data d = make_data(rig.model);
    const Body& ring = rig.model.bodies[static_cast<size_t>(rig.ring_body)];
    d.q(ring.q_offset) = x0;
    auto energy = [&] {
      const auto q = d.q.segment<2>(ring.q_offset);
      const auto u = d.u.segment<2>(ring.u_offset);
      return 0.5 * (o.ring_k * q.squaredNorm() + o.ring_mass * u.squaredNorm());
    };
    const double E0 = energy();
    for (int k = 0; k < steps && !d.active[static_cast<size_t>(rig.contact)]; ++k)
      step(rig.model, d);
    return energy() / E0;
  };
  // The linear body, theta = 0.5: the trapezoidal rule (unconditionally stable), exactly: its
  // discrete solution s_{k+1} = (I - dt/2 A)^-1 (I + dt/2 A) s_k of x'' + 2 zeta omega x' +
  // omega^2 x = 0 to round-off, and 8 % from the continuous decay (phase error (omega dt)^2 / 12
  // per radian moves the energy ripple of +-zeta).
  const double zeta = 0.05;
  Eigen::Matrix2d A;
  A << 0.0, 1.0, -omega * omega, -2.0 * zeta * omega;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  const Eigen::Matrix2d T = (I - 0.5 * o.options.dt * A).inverse() * (I + 0.5 * o.options.dt * A);
  Eigen::Vector2d s(x0, 0.0);
  for (int k = 0; k < steps; ++k) s = T * s;
  const double trapezoidal = (s(0) * s(0) + s(1) * s(1) / (omega * omega)) / (x0 * x0);
  const double exact = std::exp(-2.0 * zeta * omega * t);  // 3.5e-3
  const double linear = energy_ratio(RingSupport::kMounted, zeta);
  CHECK(linear == Approx(trapezoidal).epsilon(1e-9));
  CHECK(linear == Approx(exact).epsilon(0.1));
  // Explicit spring-dampers, evaluated at q_k (the theta scheme before decision 0004,
  // explicit_forces_at = kBeginOfStep): per step the energy grows by (omega dt)^2 / 2 (4.0 %) and
  // the damping takes 2 zeta omega dt (2.8 %): it grows, and with 1 % damping it grows until the
  // ring hits the rotor.
  const double old_springs =
      energy_ratio(RingSupport::kMountedSprings, 0.05, ExplicitForcesAt::kBeginOfStep);
  const double old_springs_01 =
      energy_ratio(RingSupport::kMountedSprings, 0.01, ExplicitForcesAt::kBeginOfStep);
  // At the predicted positions (S1a, the default) the springs' step is Stoermer-Verlet: the
  // energy decays with the damping.
  const double springs = energy_ratio(RingSupport::kMountedSprings, 0.05);
  const double springs_01 = energy_ratio(RingSupport::kMountedSprings, 0.01);
  CAPTURE(linear, springs, springs_01, old_springs, old_springs_01, exact, trapezoidal,
          std::exp(-2.0 * 0.01 * omega * t));
  CHECK(old_springs > 1.0);
  CHECK(old_springs_01 > 4.0);
  // measured 3.40e-3 against 3.49e-3 (zeta 0.05) and 0.3239 against 0.3226 (zeta 0.01)
  CHECK(springs == Approx(exact).epsilon(0.1));
  CHECK(springs_01 == Approx(std::exp(-2.0 * 0.01 * omega * t)).epsilon(0.1));
  // With the scenarios' zeta = 0.7 the explicit mount is stable either way (2 zeta omega dt >
  // (omega dt)^2 / 2), and close to the implicit one.
  CHECK(energy_ratio(RingSupport::kMountedSprings, 0.7, ExplicitForcesAt::kBeginOfStep) < 1e-6);
  CHECK(energy_ratio(RingSupport::kMountedSprings, 0.7) < 1e-6);
}

TEST_CASE("rub scenarios: hammer on the big disk at 600 rpm ends in backward whirl [T 4.2.5]",
          "[rotor][rub]") {
  const RubScenario sc =
      make_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, short_run(0.05, 4.0, 600.0));
  const Run r = run(sc);
  CHECK_FALSE(contact_before(r.history, sc.t_load));
  const RubClassification c = classify_rub(history_from(r.history, sc.t_load));
  REQUIRE(c.summary.revolutions >= 3);
  // Full-length run: backward whirl from the 1st revolution, r_w -18.9, f_c 1.
  CHECK(c.summary.final_state == RubState::kBackwardWhirl);
  CHECK(c.revolutions.back().whirl_ratio < -10.0);
  CHECK(c.revolutions.back().contact_fraction > 0.95);
  // [T]: "up to 3200 N", "the deflection of the rotor goes up to 0.5 mm" (full run: 4.0 kN,
  // 0.53 mm); la_N = La_N / dt at dt = 1e-4 s, a 0.1 ms mean like the rig's 5 kHz estimate.
  CHECK(within_factor(c.summary.peak_force, 3200.0, kThesisForceFactor));
  CHECK(r.max_deflection > 1.3 * sc.recipe.delta0);
  CHECK(r.max_deflection < 0.7e-3);
  CHECK(r.max_ring > 0.0);
  CHECK(r.summary.max_penetration < 1e-6);
  CHECK(r.summary.nonconverged_steps == 0);
}

TEST_CASE("rub scenarios: the 500 rpm synchronous load drives the rotor into backward whirl "
          "[T 4.2.2]", "[rotor][rub]") {
  const RubScenario sc = make_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm,
                                           short_run(0.05, 4.0, 500.0));
  const Run r = run(sc);
  CHECK_FALSE(contact_before(r.history, sc.t_load));
  const RubClassification c = classify_rub(history_from(r.history, sc.t_load));
  REQUIRE(c.summary.revolutions >= 3);
  // [T 4.2.1]: "A few revolutions after the first contact the rubbing state turns into backward
  // whirling"; full run: partial rub, then backward whirl from the 2nd revolution, r_w -22.7.
  CHECK(c.revolutions.front().state == RubState::kPartialRub);
  CHECK(c.summary.final_state == RubState::kBackwardWhirl);
  CHECK(c.revolutions.back().whirl_ratio < -10.0);
  // [T]: "up to 5000 N", the deflection "extraordinary high" (full run: 4.2 kN, 0.54 mm).
  CHECK(within_factor(c.summary.peak_force, 5000.0, kThesisForceFactor));
  CHECK(r.max_deflection > 1.3 * sc.recipe.delta0);
  CHECK(r.summary.max_penetration < 1e-6);
}

TEST_CASE("rub scenarios: the radial pulse at 11 Hz ends in backward whirl, the phase angle "
          "turns against the spin [T 2.6.2]", "[rotor][rub]") {
  const RubScenario sc =
      make_rub_scenario(RubScenarioKind::kRig12RadialPulse11Hz, short_run(0.05, 3.0, 660.0));
  const Run r = run(sc);
  CHECK_FALSE(contact_before(r.history, sc.t_load));
  const RubHistory after = history_from(r.history, sc.t_load);
  const RubClassification c = classify_rub(after);
  REQUIRE(c.summary.revolutions >= 2);
  CHECK(c.summary.final_state == RubState::kBackwardWhirl);
  // [T Fig. 2.22 (b)]: the phase angle of the rotor centre falls steadily in backward whirl:
  // over the last revolution by |r_w| turns.
  const RevolutionStats& last = c.revolutions.back();
  const double dpsi = c.phase_unwrapped[static_cast<size_t>(last.end_sample)] -
                      c.phase_unwrapped[static_cast<size_t>(last.first_sample)];
  CHECK(dpsi < -10.0 * 2.0 * 3.14159265358979323846);
  CHECK(dpsi == Approx(last.whirl_ratio * last.spin_angle));
}

TEST_CASE("rub scenarios: 40 mm rig at 2233 rpm: no contact before the exciter, partial rub "
          "after it [T 4.1.1]", "[rotor][rub]") {
  // The 3rd-order drive excitation ramps in over 0.5 s; the exciter at 0.6 s, 8 revolutions.
  const RubScenario sc = make_rub_scenario(RubScenarioKind::kRig40SynchronousLoad2233rpm,
                                           short_run(0.6, 8.0, 2233.0));
  const Run r = run(sc);
  CHECK_FALSE(contact_before(r.history, sc.t_load));
  const RubClassification c = classify_rub(history_from(r.history, sc.t_load));
  REQUIRE(c.summary.revolutions >= 6);
  // [T]: "partial rub with multiple impacts ... up to 600 N", deflection about the gap.
  CHECK(c.summary.final_state == RubState::kPartialRub);
  CHECK(c.summary.dominant == RubState::kPartialRub);
  CHECK(c.summary.impacts >= c.summary.revolutions);
  CHECK(within_factor(c.summary.peak_force, 600.0, kThesisForceFactor));
  CHECK(r.max_deflection > sc.recipe.delta0);
  CHECK(r.max_deflection < 1.5 * sc.recipe.delta0);
}

TEST_CASE("rub scenarios: builds all four cases, names, recipes, rejects a load after the end",
          "[rotor][rub]") {
  RubScenarioOptions so;
  so.t_load = 0.05;
  so.t_end = 0.1;
  for (RubScenarioKind k : rub_scenario_kinds()) {
    const RubScenario sc = make_rub_scenario(k, so);
    CHECK(rub_scenario_kind(to_string(k)) == k);
    CHECK(sc.recipe.contacts.size() == 1);
    CHECK(sc.recipe.contacts[0] == sc.rig.contact);
    CHECK(sc.recipe.disk_frame ==
          node_frame(sc.rig.handle, sc.rig.nodes.auxiliary_bearing_disk));
    CHECK(sc.recipe.ring_frame == sc.rig.ring_frame);
    CHECK(sc.recipe.delta0 == Approx(0.3e-3));
    CHECK(sc.rig.ring_body >= 0);
  }
  CHECK_THROWS_AS(rub_scenario_kind("rig12_500rpm"), std::invalid_argument);
  so.t_end = 0.01;
  CHECK_THROWS_AS(make_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, so),
                  std::invalid_argument);
  RubScenarioSpec spec = rub_scenario_spec(RubScenarioKind::kRig12HammerImpact600rpm);
  spec.excitations[0].T = 0.0;
  CHECK_THROWS_WITH(build_rub_scenario(spec), Catch::Contains("'hammer'") &&
                                                  Catch::Contains("T must be > 0 s"));
}

TEST_CASE("rub scenarios: the Hunt-Crossley rub approaches the set-valued one as the contact "
          "stiffness grows (hammer, 600 rpm)", "[rotor][rub][regularised]") {
  // Same case, same geometry, spatial friction for both (the regularised friction acts on the
  // whole tangential slip); the set-valued run at dt = 1e-5 s. Regularised steps resolve the
  // contact frequency (omega_c dt <= 0.1 at 3 kN). Figures of 0.3 s after the hammer:
  // docs/benchmarks.md "Rub: set-valued vs regularised" has the 0.6 s table.
  struct Figures {
    RubState state;
    double whirl_ratio, mean_force, deflection, ring;
  };
  auto figures = [](RubContactLaw law, double c_c, double dt) {
    RubScenarioOptions so = short_run(0.05, 3.0, 600.0);
    so.dt = dt;
    so.contact_law = law;
    so.c_c = c_c;
    so.alpha = 5.0;
    RubScenarioSpec spec = rub_scenario_spec(RubScenarioKind::kRig12HammerImpact600rpm, so);
    spec.options.friction = FrictionKind::kSpatial;
    // A 500 N blow (the preset's 135 N whirls too, but settles later than this short run ends):
    // the whirl is established within the first revolution, so both laws are compared in it.
    spec.excitations[0].F0 = Eigen::Vector2d(500.0, 0.0);
    const RubScenario sc = build_rub_scenario(spec);
    const Run r = run(sc);
    const RubClassification c = classify_rub(history_from(r.history, sc.t_load));
    const RevolutionStats& last = c.revolutions.back();
    return Figures{c.summary.final_state, last.whirl_ratio, last.mean_force, r.max_deflection,
                   r.max_ring};
  };
  const Figures sv = figures(RubContactLaw::kSetValued, 0.0, 1e-5);
  REQUIRE(sv.state == RubState::kBackwardWhirl);
  double previous[3] = {1e30, 1e30, 1e30};
  for (const auto& [c_c, dt] : {std::pair<double, double>{1e9, 1e-5}, {1e10, 1e-5}, {1e11, 5e-6}}) {
    INFO("c_c = " << c_c);
    const Figures hc = figures(RubContactLaw::kHuntCrossley, c_c, dt);
    CHECK(hc.state == RubState::kBackwardWhirl);  // the same regime at every stiffness
    CHECK(hc.whirl_ratio == Approx(sv.whirl_ratio).epsilon(0.01));
    // The softer the contact, the deeper the penetration (delta = (N / c_c)^(2/3): 0.2 mm at
    // 1e9, 10 um at 1e11), the wider the orbit and the larger the force; the differences to the
    // set-valued run fall with every decade of c_c.
    const double error[3] = {std::abs(hc.mean_force - sv.mean_force),
                             std::abs(hc.deflection - sv.deflection), std::abs(hc.ring - sv.ring)};
    for (int k = 0; k < 3; ++k) {
      CHECK(error[k] < previous[k]);
      previous[k] = error[k];
    }
    if (c_c == 1e11) {
      CHECK(hc.mean_force == Approx(sv.mean_force).epsilon(0.05));
      CHECK(hc.deflection == Approx(sv.deflection).epsilon(0.05));
      CHECK(hc.ring == Approx(sv.ring).epsilon(0.05));
    }
  }
}
