// The controlled rub scenarios (rotor/model/controlled_scenarios.h), short CI variants: the thesis'
// load cases on the 12 mm rig with the ring on the active auxiliary bearing and the cascade at
// 5 kHz, against their uncontrolled twins on the stiff mount (rotor/model/rub_scenarios.h)
// [T 4.2.2], the contact-force estimate [T 4.1] in the steady rub, the robustness to model errors
// and the hammer blow [T 4.2.5] with the hammer example's trajectory options.
//
// Forces are compared as the rig measures them: the contact impulse over each 5 kHz sample
// period divided by the period [T 3.4] (la = La / dt of a single step of an impact depends on
// dt; the impulse over a fixed window converges with the step).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/model/controlled_scenarios.h"
#include "rotor/rub_state.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

constexpr double kWindow = 2e-4;  // the rig's sample period [T 3.4] [s]
constexpr double kLate = 0.1;     // "after the catch": the last 0.1 s (about one revolution) [s]
constexpr double kGap = 0.3e-3;   // delta0 of the 12 mm rig [T 3] [m]

struct Outcome {
  RubSummary summary;
  double peak_force = 0.0;      ///< after t_load, impulse per 5 kHz window / window [N]
  double mean_force = 0.0;      ///< after t_load [N]
  double max_deflection = 0.0;  ///< |rotor centre| (ground) after t_load [m]
  double late_deflection = 0.0; ///< the same over the last kLate seconds (after the catch) [m]
  double max_current = 0.0;     ///< [A]
  double final_ring = 0.0;      ///< |ring centre| at the end [m]
  int final_phase = -1;         ///< cascade phase at the end (0 inactive)
  long activations = 0;         ///< cascade switch-ons
  double t_off = NAN;           ///< the cascade's last return to phase 0 [s]
  /// Over the last kLate seconds, per 5 kHz window: the mean magnitude of the true contact force
  /// (normal and friction impulse over the window / window) and of the cascade's estimate (C24)
  /// at the window's end (which refers to the window before: compared one window late) [N].
  double late_true_force = 0.0, late_estimate = 0.0;
  long late_windows = 0;
};

Outcome run(const RubScenario& sc, const Model& model, int controller, int ring_frame) {
  Data data = make_data(model);
  RubHistory history;
  RubRecipe recipe = sc.recipe;
  auto record = rub_recorder(recipe, history);
  Outcome out;
  const int every = static_cast<int>(std::lround(kWindow / model.options.dt));
  long step = 0;
  double impulse = 0.0, total = 0.0, previous_true = -1.0;
  Eigen::Vector2d impulse_vector = Eigen::Vector2d::Zero();
  RunOptions ro;  // output (and the observer) every step: see the options below
  ro.observer = [&](const Model& m, const Data& d) {
    if (step++ % every == 0) record(m, d);
    if (d.t <= sc.t_load) return;
    for (int c : recipe.contacts) {
      const Eigen::Index row = m.contact_row[static_cast<size_t>(c)];
      impulse += d.La(row);
      // normal and friction (planar friction: one tangent row; a bare normal row has none)
      const double friction = m.contact_rows[static_cast<size_t>(c)] > 1 ? d.La(row + 1) : 0.0;
      impulse_vector += Eigen::Vector2d(d.La(row), friction);
    }
    if (step % every == 0) {
      out.peak_force = std::max(out.peak_force, impulse / kWindow);
      total += impulse;
      impulse = 0.0;
      if (controller >= 0 && d.t > m.options.t_end - kLate) {
        const auto& st = static_cast<const control::CascadeState&>(
            *d.controllers[static_cast<size_t>(controller)].state);
        if (previous_true >= 0.0) {  // the estimate of this sample refers to the window before
          out.late_true_force += previous_true;
          out.late_estimate += st.estimator.F_c.norm();
          ++out.late_windows;
        }
        previous_true = impulse_vector.norm() / kWindow;
      }
      impulse_vector.setZero();
    }
    const double deflection = d.frames[static_cast<size_t>(recipe.disk_frame)].r.head<2>().norm();
    out.max_deflection = std::max(out.max_deflection, deflection);
    if (d.t > m.options.t_end - kLate) out.late_deflection = std::max(out.late_deflection, deflection);
    for (Eigen::Index i = 0; i < d.signals.size(); ++i) out.max_current = std::max(out.max_current, std::abs(d.signals(i)));
  };
  simulate(model, data, ro);
  out.mean_force = total / (data.t - sc.t_load);
  if (out.late_windows > 0) {
    out.late_true_force /= static_cast<double>(out.late_windows);
    out.late_estimate /= static_cast<double>(out.late_windows);
  }
  out.summary = classify_rub(history_from(history, sc.t_load)).summary;
  if (ring_frame >= 0) out.final_ring = data.frames[static_cast<size_t>(ring_frame)].r.head<2>().norm();
  if (controller >= 0) {
    double v[64];
    model.controllers[static_cast<size_t>(controller)].controller->output(
        *data.controllers[static_cast<size_t>(controller)].state, v);
    out.final_phase = static_cast<int>(v[0]);
    const auto& st = static_cast<const control::CascadeState&>(
        *data.controllers[static_cast<size_t>(controller)].state);
    out.activations = st.trajectory.activations;
    out.t_off = st.trajectory.t_off;
  }
  return out;
}

RubScenarioOptions short_run(double t_end) {
  RubScenarioOptions so;
  so.t_load = 0.1;
  so.t_end = t_end;
  so.dt = 2e-5;
  so.output_interval = so.dt;  // the observer sees every step
  return so;
}

void report(const char* name, const Outcome& u, const Outcome& k) {
  std::printf("%s: uncontrolled %s, peak %.0f N, mean %.0f N, deflection %.3f mm | controlled %s, peak %.0f N, "
              "mean %.1f N, deflection %.3f mm (last %.1f s: %.3f mm), max current %.2f A, final phase %d, "
              "ring %.3f mm\n",
              name, to_string(u.summary.dominant), u.peak_force, u.mean_force, u.max_deflection * 1e3,
              to_string(k.summary.dominant), k.peak_force, k.mean_force, k.max_deflection * 1e3, kLate,
              k.late_deflection * 1e3, k.max_current, k.final_phase, k.final_ring * 1e3);
}

}  // namespace

TEST_CASE("controlled 12 mm rig, 500 rpm, arising load: backward whirl avoided, contact force cut by 90 %",
          "[rotor][controlled][T 4.2.2]") {
  const RubScenarioOptions so = short_run(0.4);
  const RubScenario free = make_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm, so);
  const Outcome u = run(free, free.rig.model, -1, -1);
  const ControlledRubScenario c = make_controlled_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm, so);
  const Outcome k = run(c.scenario, c.scenario.rig.model, c.controller, c.bearing.ring_frame);
  report("[T 4.2.2] 500 rpm load", u, k);
  CHECK(u.summary.dominant == RubState::kBackwardWhirl);  // the twin, as [T 4.2.2]
  CHECK(k.summary.dominant != RubState::kBackwardWhirl);
  CHECK(k.mean_force < 0.1 * u.mean_force);
  CHECK(k.peak_force < 0.2 * u.peak_force);
  CHECK(k.max_current <= 5.0 + 1e-12);  // current limit
  // [T 4.2.2]: the deflection below the gap. The catch itself overshoots (the ring yields to the
  // first impacts); after it the yield compensation (C21a) keeps the ring wall at delta0, up to
  // the steady orbit's ripple (the largest deflection of the last 0.1 s is 0.307 mm, the mean
  // 0.298 mm in the full-length example).
  CHECK(k.late_deflection < 1.03 * kGap);
  // [T 4.1] the contact-force estimate (C24) from the load washers and the actuator motion through
  // the linkage model, against the engine's contact force (normal and friction) in the steady rub:
  // within 5 % in the mean (the full-length example: 20.70 N against 20.80 N, rms error 0.98 N).
  std::printf("[T 4.1] estimate over the last %.1f s: true |F_c| %.2f N, estimate %.2f N (%ld windows)\n",
              kLate, k.late_true_force, k.late_estimate, k.late_windows);
  CHECK(k.late_windows > 400);
  CHECK(k.late_estimate == Approx(k.late_true_force).epsilon(0.05));

  // Without the yield compensation the soft actuator loop lets the rotor past the gap.
  ControlledScenarioOptions o;
  o.cascade.trajectory.yield_compensation = false;
  const ControlledRubScenario c0 =
      make_controlled_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm, so, o);
  const Outcome k0 = run(c0.scenario, c0.scenario.rig.model, c0.controller, c0.bearing.ring_frame);
  report("[T 4.2.2] 500 rpm load, no (C21a)", u, k0);
  CHECK(k0.late_deflection > kGap);    // the ring yields by F / (M k0)
  CHECK(k0.mean_force < k.mean_force);  // ... and pushes less
}

TEST_CASE("controlled 12 mm rig, 500 rpm: the catch survives +-30 % error in the controller's masses",
          "[rotor][controlled][robustness]") {
  // The controller's linkage model (BM1) detuned (perturb_bearing_model): feedback linearisation
  // cancels a wrong M v + D q' + C q and (C21a) uses a wrong loop compliance; the plant is the
  // same. Both still avoid backward whirl and keep the mean force at the nominal run's level
  // (examples/studies/rig12_robustness.sweep.yaml maps mass x gain errors: +30 % mass with -20 %
  // gain, a loop gain 1.6 times the design, fails into backward whirl).
  const RubScenarioOptions so = short_run(0.4);
  const RubScenario free = make_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm, so);
  const Outcome u = run(free, free.rig.model, -1, -1);
  for (double error : {-0.3, 0.3}) {
    ControlledScenarioOptions o;
    o.model_error.mass = error;
    const ControlledRubScenario c =
        make_controlled_rub_scenario(RubScenarioKind::kRig12SynchronousLoad500rpm, so, o);
    const Outcome k = run(c.scenario, c.scenario.rig.model, c.controller, c.bearing.ring_frame);
    INFO("mass error " << error);
    report(error < 0 ? "[T 4.2.2] 500 rpm, controller's masses -30 %"
                     : "[T 4.2.2] 500 rpm, controller's masses +30 %",
           u, k);
    CHECK(k.summary.dominant != RubState::kBackwardWhirl);
    CHECK(k.mean_force < 0.1 * u.mean_force);
    CHECK(k.late_deflection < 1.1 * kGap);
  }
}

TEST_CASE("controlled 12 mm rig, 600 rpm, hammer: no backward whirl, force cut by 90 %, the ring "
          "separates and the controller switches off", "[rotor][controlled][T 4.2.5]") {
  // [T 4.2.5] with the hammer example's trajectory options (examples/rig12_600rpm_hammer_
  // controlled.yaml): the target direction never turns backward (C20a), the free-orbit release
  // (C17a), t_release one revolution, the target's speed limit (C21b). Blow at 0.1 s, 1.6 s after.
  const RubScenarioOptions so = short_run(1.7);
  const RubScenario free = make_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, so);
  const Outcome u = run(free, free.rig.model, -1, -1);
  ControlledScenarioOptions o;
  control::TrajectoryParams& t = o.cascade.trajectory;
  t.target_rate_min = 0.0;
  t.t_free = 0.05;
  t.r_free = 0.28e-3;
  t.t_release = 0.1;
  t.v_target_max = 0.02;
  const ControlledRubScenario c =
      make_controlled_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, so, o);
  const Outcome k = run(c.scenario, c.scenario.rig.model, c.controller, c.bearing.ring_frame);
  report("[T 4.2.5] 600 rpm hammer", u, k);
  std::printf("[T 4.2.5] controlled: %ld activation(s), off at %.4f s\n", k.activations, k.t_off);
  CHECK(u.summary.dominant == RubState::kBackwardWhirl);  // the twin, as [T 4.2.5]
  CHECK(k.summary.dominant != RubState::kBackwardWhirl);
  CHECK(k.peak_force < 0.1 * u.peak_force);    // [T]: -95 %
  CHECK(k.mean_force < 0.01 * u.mean_force);
  CHECK(k.activations == 1);
  CHECK(k.t_off < so.t_end - 0.05);             // the ring separated, the controller is off ...
  CHECK(k.final_phase == 0);
  CHECK(k.final_ring < 1e-6);                   // ... and the ring concentric again
  CHECK(k.max_current <= 5.0 + 1e-12);
}
