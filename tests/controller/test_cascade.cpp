// The cascade controller (elements/cascade.h) in closed loop with the engine: the tracking runs
// of [T 2.6.1] (a 50 Hz circle of 0.4 mm, with and without a rotating disturbance of contact
// size; feedback linearisation against the PID of [T Table 2.3]; run by tracking.h, shared with
// controller/tools/tracking_circle, which writes them to HDF5 for docs/validation.md), current
// saturation and stroke limit, independence of the engine step, the same tracking on the rig's
// five-body linkage with its magnetic actuators (FL, PID, FL with the disturbance feedforward
// (C8a)), a full catch-rub-release cycle
// of a Jeffcott rotor in the ring (FL and PID, the contact-force estimate against the engine's
// contact force), the HDF5 columns, no allocation, and the build-time checks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>

#include "elements/cascade.h"
#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"
#include "engine/step.h"
#include "tests/controller/bearing_plant.h"
#include "tests/controller/tolerances.h"
#include "tests/controller/tracking.h"
#include "tests/support/malloc_counter.h"

using namespace rubsim;
using namespace rubsim::control;

namespace {

using test::tracking_circle;
using test::TrackingStats;

/// The circle on the linkage stand-in (tests/controller/tracking.h), 0.3 s, statistics over the
/// last 0.2 s (10 periods).
TrackingStats track(ActuatorLaw law, double F_dist, double dt = 5e-5,
                    const BearingModel& m = test::asymmetric_bearing_model(), double t_end = 0.3,
                    const std::function<void(CascadeOptions&)>& tweak = {}) {
  test::TrackingRun run;
  run.law = law;
  run.F_dist = F_dist;
  run.dt = dt;
  run.model = m;
  run.t_end = t_end;
  run.tweak = tweak;
  return test::track(run);
}

void print(const char* what, const TrackingStats& r) {
  std::printf("%s\n", test::tracking_line(what, r).c_str());
}

}  // namespace

TEST_CASE("tracking of a 50 Hz circle of 0.4 mm: FL equal on both actuators, PID worse on 61",
          "[controller][tracking]") {
  const TrackingStats fl = track(ActuatorLaw::kFeedbackLinearisation, 0.0);
  const TrackingStats pid = track(ActuatorLaw::kPid, 0.0);
  const TrackingStats fl_d =
      track(ActuatorLaw::kFeedbackLinearisation, test::kContactSizeDisturbance);
  const TrackingStats pid_d = track(ActuatorLaw::kPid, test::kContactSizeDisturbance);
  print("FL, no disturbance", fl);
  print("PID, no disturbance", pid);
  print("FL, 50 N rotating disturbance", fl_d);
  print("PID, 50 N rotating disturbance", pid_d);
  const BearingModel m = test::asymmetric_bearing_model();
  const TrackingStats fl_noff =
      track(ActuatorLaw::kFeedbackLinearisation, 0.0, 5e-5, m, 0.3,
            [](CascadeOptions& o) { o.acceleration_feedforward = false; });
  const TrackingStats fl_cont =
      track(ActuatorLaw::kFeedbackLinearisation, 0.0, 5e-5, m, 0.3,
            [](CascadeOptions& o) { o.gain_design = GainDesign::kContinuous; });
  print("FL as [T 2.94], no q''_d feedforward", fl_noff);
  print("FL, continuous gains [T 2.98]", fl_cont);
  std::printf("[tracking] target amplitudes x60 %.3f mm, x61 %.3f mm\n", fl.amplitude(0) * 1e3,
              fl.amplitude(1) * 1e3);
  // Comparable amplitudes (the test's J has columns of about unit length).
  CHECK(fl.amplitude(0) == Approx(fl.amplitude(1)).epsilon(0.1));
  // [T Fig. 2.17]: the FL error is almost equal at both actuators (a figure, no number): the
  // rms ratio within tol::kEqualOnBothActuators of 1 (regression value: measured 0.906) ...
  CHECK(fl.rms(0) / fl.rms(1) == Approx(1.0).margin(tol::kEqualOnBothActuators));
  // ... and far below the PID's; [T Fig. 2.13]: the PID does not match the target on actuator 61.
  CHECK(fl.rms.maxCoeff() < 0.5 * pid.rms.minCoeff());
  CHECK(pid.rms(1) > 2.0 * pid.rms(0));
  CHECK(pid.rms(1) > 0.1 * test::kCircleRadius);
  // Without the acceleration feedforward (C9) the error is the (2.96) response: far larger.
  CHECK(fl_noff.rms.minCoeff() > 5.0 * fl.rms.maxCoeff());
  // With the disturbance both stay stable within the actuators' range; FL is better on 61.
  CHECK(pid_d.rms(1) > pid_d.rms(0));
  CHECK(fl_d.rms(1) < pid_d.rms(1));
  CHECK(fl_d.i_peak < 5.0);
  CHECK(pid_d.i_peak < 5.0);
}

TEST_CASE("controller outputs do not depend on the engine step for fixed T_c", "[controller][dt]") {
  // FL with the disturbance, dt = T_c / 2 and T_c / 10: the current commands sample by sample.
  const TrackingStats a =
      track(ActuatorLaw::kFeedbackLinearisation, 50.0, 1e-4, test::asymmetric_bearing_model(), 0.1);
  const TrackingStats b =
      track(ActuatorLaw::kFeedbackLinearisation, 50.0, 2e-5, test::asymmetric_bearing_model(), 0.1);
  REQUIRE(a.i.size() == b.i.size());
  double d = 0.0, peak = 0.0;
  for (size_t k = 0; k < a.i.size(); ++k) {
    d = std::max(d, std::abs(a.i[k] - b.i[k]));
    peak = std::max(peak, std::abs(b.i[k]));
  }
  INFO("max current difference " << d << " A of " << peak << " A");
  CHECK(d < 0.01 * peak);
}

TEST_CASE("current saturation and stroke limit are respected and reported",
          "[controller][saturation]") {
  BearingModel m = test::asymmetric_bearing_model();
  SECTION("current clamp") {
    m.i_max = 0.5;  // 95 N: below the 200 N the circle needs on actuator 61
    CascadeOptions o;
    o.model = m;
    o.prescribed_target = tracking_circle;
    auto controller = std::make_shared<CascadeController>(o);
    test::BearingPlantOptions po;
    po.plant = m;
    const test::BearingPlant plant = test::make_bearing_plant(po, controller);
    Data data = make_data(plant.model);
    std::vector<double> row(controller->output_labels().size());
    const auto labels = controller->output_labels();
    const size_t col_sat61 =
        static_cast<size_t>(std::find(labels.begin(), labels.end(), "sat61 [-]") - labels.begin());
    int flagged = 0;
    for (int s = 0; s < 2000; ++s) {
      step(plant.model, data);
      const auto& st = static_cast<const CascadeState&>(*data.controllers[0].state);
      CHECK(std::abs(data.signals(0)) <= 0.5);
      CHECK(std::abs(data.signals(1)) <= 0.5);
      controller->output(st, row.data());
      if (row[col_sat61] == 1.0) ++flagged;
    }
    const auto& st = static_cast<const CascadeState&>(*data.controllers[0].state);
    CHECK(st.saturated_samples[1] > 0);
    CHECK(flagged > 0);
  }
  SECTION("stroke clamp of the actuator target") {
    m.stroke = 0.3e-3;  // below the 0.4 mm circle
    CascadeOptions o;
    o.model = m;
    o.prescribed_target = tracking_circle;
    auto controller = std::make_shared<CascadeController>(o);
    test::BearingPlantOptions po;
    po.plant = m;
    const test::BearingPlant plant = test::make_bearing_plant(po, controller);
    Data data = make_data(plant.model);
    for (int s = 0; s < 2000; ++s) {
      step(plant.model, data);
      const auto& st = static_cast<const CascadeState&>(*data.controllers[0].state);
      CHECK(st.q_d.cwiseAbs().maxCoeff() <= m.stroke);
    }
    CHECK(static_cast<const CascadeState&>(*data.controllers[0].state).stroke_clamp_samples > 0);
  }
}

namespace {

/// The Jeffcott rotor of bearing_plant.h (2 kg, 50 Hz) at 600 rpm in the ring of a linkage
/// stand-in heavier than the rotor (6 and 10 kg, J = I); unbalance ramped up from 0.02 s, down from
/// 0.25 s. Statistics of the steady contact over 0.1 ... 0.25 s.
struct RubRun {
  std::vector<Phase> phases;             ///< the phases in the order they were entered
  double r_max_controlled = 0.0;         ///< peak rotor deflection while active [m]
  double la_min = 1e300, la_max = 0.0;   ///< la_N range in steady contact [N]
  double la_mean = 0.0, est_mean = 0.0;  ///< mean la_N and |F_c est| in steady contact [N]
  double est_rms = 0.0;                  ///< rms |F_c est - F_c| in steady contact [N]
  double t_on = 0.0, t_off = 0.0;
  long saturated = 0, gap_clamps = 0;
  double integral_change_in_contact = 0.0;  ///< PID: largest integral change in contact [m s]
};

/// The rub plant with the cascade controller "cascade".
test::BearingPlant rub_plant(double F_u, double noise_q = 0.0, double output_interval = 0.0,
                             ActuatorLaw law = ActuatorLaw::kFeedbackLinearisation,
                             double k_perm = 5e5,
                             bool yield_compensation = true) {
  BearingModel m;
  m.M << 6.0, 0.5, 0.5, 10.0;
  m.D << 30.0, 5.0, 5.0, 60.0;
  m.C << 3e4, 4e3, 4e3, 6e4;
  m.J.setIdentity();
  CascadeOptions o;
  o.model = m;
  o.trajectory.delta0 = 0.3e-3;
  o.trajectory.r_limit = 0.15e-3;
  o.trajectory.r_release = 0.08e-3;
  o.trajectory.A = 0.02;
  o.trajectory.f_perm = 20.0;
  o.trajectory.k_perm = k_perm;  // FL: about the loop's static stiffness M k0 (4e5 ... 6.8e5 N/m)
  o.trajectory.v_return = 0.01;
  o.trajectory.yield_compensation = yield_compensation;
  o.law = law;
  test::BearingPlantOptions po;
  po.plant = m;
  po.dt = 5e-5;
  po.t_end = 0.45;
  po.output_interval = output_interval;
  po.jeffcott = true;
  po.Omega = 2.0 * M_PI * 10.0;
  po.rotor.F_u = F_u;
  po.rotor.t_off = 0.25;
  po.noise_q = noise_q;
  return test::make_bearing_plant(po, std::make_shared<CascadeController>(o));
}

RubRun rub_cycle(double F_u, double noise_q = 0.0,
                 ActuatorLaw law = ActuatorLaw::kFeedbackLinearisation, double k_perm = 5e5,
                 bool yield_compensation = true) {
  const test::BearingPlant plant = rub_plant(F_u, noise_q, 0.0, law, k_perm, yield_compensation);
  const double dt = plant.model.options.dt, t_off = 0.25;
  Data data = make_data(plant.model);
  RubRun r;
  long n = 0;
  std::array<double, 2> integral_on_contact{};
  const int row = plant.model.contact_row[static_cast<size_t>(plant.contact)];
  const int rotor_q = plant.model.bodies[static_cast<size_t>(plant.rotor)].q_offset;
  for (int s = 0; s < 9000; ++s) {
    step(plant.model, data);
    const auto& st = static_cast<const CascadeState&>(*data.controllers[0].state);
    const Phase ph = st.trajectory.phase;
    if (r.phases.empty() || r.phases.back() != ph) {
      r.phases.push_back(ph);
      if (ph == Phase::kContact) integral_on_contact = {st.pid[0].integral, st.pid[1].integral};
    }
    if (ph == Phase::kContact)
      for (size_t j = 0; j < 2; ++j)
        r.integral_change_in_contact = std::max(
            r.integral_change_in_contact, std::abs(st.pid[j].integral - integral_on_contact[j]));
    const Eigen::Vector2d r_r = data.q.segment<2>(rotor_q), r_a = data.q.segment<2>(0);
    const double la_N = data.La(row) / dt;
    if (ph != Phase::kInactive) r.r_max_controlled = std::max(r.r_max_controlled, r_r.norm());
    if (data.t > 0.1 && data.t < t_off) {
      // The contact force on the ring points from its centre to the rotor's.
      const Eigen::Vector2d F_c = la_N * (r_r - r_a).normalized();
      r.la_min = std::min(r.la_min, la_N);
      r.la_max = std::max(r.la_max, la_N);
      r.la_mean += la_N;
      r.est_mean += st.estimator.F_c.norm();
      r.est_rms += (st.estimator.F_c - F_c).squaredNorm();
      ++n;
    }
    r.saturated = st.saturated_samples[0] + st.saturated_samples[1];
    r.gap_clamps = st.gap_clamp_samples;
    r.t_on = st.trajectory.t_on;
    r.t_off = st.trajectory.t_off;
  }
  r.la_mean /= static_cast<double>(n);
  r.est_mean /= static_cast<double>(n);
  r.est_rms = std::sqrt(r.est_rms / static_cast<double>(n));
  return r;
}

void print(const char* what, const RubRun& r) {
  std::printf(
      "[rub] %s: on at %.4f s, back to phase 0 at %.4f s; peak deflection %.1f um; steady la_N "
      "%.1f ... %.1f N, "
      "mean %.1f N, mean |F_c est| %.1f N, rms |est - true| %.2f N; gap clamps %ld, saturated "
      "samples %ld\n",
      what, r.t_on, r.t_off, r.r_max_controlled * 1e6, r.la_min, r.la_max, r.la_mean, r.est_mean,
      r.est_rms, r.gap_clamps, r.saturated);
}

const std::vector<Phase> kCycle{Phase::kInactive, Phase::kApproach, Phase::kContact,
                                Phase::kRelease, Phase::kInactive};

}  // namespace

TEST_CASE("a Jeffcott rotor is caught, rubs at the target force, and is released",
          "[controller][rub]") {
  SECTION("free orbit 0.31 mm: caught below the clearance, held at f_perm = 20 N") {
    const RubRun r = rub_cycle(60.0);
    print("F_u 60 N", r);
    CHECK(r.phases == kCycle);
    CHECK(r.t_on > 0.02);
    CHECK(r.t_on < 0.05);
    CHECK(r.t_off > 0.25);
    CHECK(r.r_max_controlled < 0.3e-3);  // the rotor deflection stays below the gap
    CHECK(r.la_min > 0.0);               // permanent contact (synchronous full annular rub)
    CHECK(r.la_mean == Approx(20.0).epsilon(0.2));
    CHECK(r.est_mean == Approx(r.la_mean).epsilon(0.05));  // [T 4.1] estimate against the engine
    CHECK(r.est_rms < 0.15 * r.la_mean);  // the filter's lag on the force turning at 10 Hz
    CHECK(r.saturated == 0);
  }
  SECTION("free orbit 0.52 mm: the target is clamped; the yield compensation holds the gap") {
    const RubRun r = rub_cycle(100.0);
    print("F_u 100 N", r);
    // Caught, held, released; the end of the load (at 0.25 s) may re-activate it briefly (the
    // rotor swinging back through r_limit), but it ends inactive.
    REQUIRE(r.phases.size() >= kCycle.size());
    CHECK(std::vector<Phase>(r.phases.begin(), r.phases.begin() + 4) ==
          std::vector<Phase>(kCycle.begin(), kCycle.begin() + 4));
    CHECK(r.phases.back() == Phase::kInactive);
    CHECK(r.gap_clamps > 0);
    CHECK(r.la_min > 0.0);
    // (C21a): the ring wall held at delta0, so the deflection stays at the gap within the
    // contact tolerance (10 um) ...
    CHECK(r.r_max_controlled < 0.3e-3 + 10e-6);
    // ... where without it the rotor passes the gap by the ring loop's yield, contact force over
    // M k0 (6 and 10 kg ring masses: 4e5 ... 6.8e5 N/m).
    const RubRun r0 = rub_cycle(100.0, 0.0, ActuatorLaw::kFeedbackLinearisation, 5e5, false);
    print("F_u 100 N, no (C21a)", r0);
    CHECK(r0.phases == kCycle);
    CHECK(r0.r_max_controlled > 0.3e-3 + 0.5 * r0.la_max / (10.0 * 67541.7));
    CHECK(r0.r_max_controlled < 0.3e-3 + r0.la_max / (6.0 * 67541.7) + 5e-6);
    CHECK(r.la_mean > r0.la_mean);  // holding the rotor at the gap takes more force
  }
  SECTION("PID [T Table 2.3], integral part off in contact") {
    const RubRun r = rub_cycle(60.0, 0.0, ActuatorLaw::kPid, 8e5);  // k_perm about P
    print("F_u 60 N, PID", r);
    CHECK(r.phases == kCycle);
    CHECK(r.integral_change_in_contact == 0.0);
    CHECK(r.r_max_controlled < 0.3e-3);
  }
  SECTION("with 1 um probe noise") {
    const RubRun r = rub_cycle(60.0, 1e-6);
    print("F_u 60 N, 1 um noise", r);
    CHECK(r.phases == kCycle);
    CHECK(r.la_mean == Approx(20.0).epsilon(0.2));
  }
}

TEST_CASE("the controller's columns go to controllers/<name> in the HDF5 output",
          "[controller][output]") {
  const test::BearingPlant plant = rub_plant(60.0, 0.0, 1e-3);
  Data data = make_data(plant.model);
  RunOptions run;
  run.output_path = std::string(RUBSIM_BINARY_DIR) + "/cascade_rub.h5";
  simulate(plant.model, data, run);
  const std::vector<std::string> labels =
      read_column_labels(run.output_path, "controllers/cascade");
  const auto& c = static_cast<const CascadeController&>(*plant.model.controllers[0].controller);
  REQUIRE(labels.size() == c.output_labels().size() + 1);
  CHECK(labels[0] == "time");
  CHECK(labels[1] == "phase [-]");
  const Eigen::MatrixXd series = read_series(run.output_path, "controllers/cascade");
  REQUIRE(series.rows() > 400);
  std::vector<double> phases{series(0, 1)};
  for (Eigen::Index i = 1; i < series.rows(); ++i)
    if (series(i, 1) != phases.back()) phases.push_back(series(i, 1));
  CHECK(phases == std::vector<double>{0.0, 1.0, 2.0, 3.0, 0.0});
  const auto col = [&](const char* name) {
    return static_cast<Eigen::Index>(std::find(labels.begin(), labels.end(), name) -
                                     labels.begin());
  };
  CHECK(series.col(col("active [-]")).maxCoeff() == 1.0);
  CHECK(series.col(col("|F_c| est [N]")).maxCoeff() > 10.0);
}

TEST_CASE("the step with the cascade controller allocates nothing", "[controller][alloc]") {
  CascadeOptions o;
  o.model = test::asymmetric_bearing_model();
  test::BearingPlantOptions po;
  po.plant = o.model;
  po.rotor_orbit = [](double t) {
    return Eigen::Vector2d(0.2e-3 * std::cos(300.0 * t), 0.2e-3 * std::sin(300.0 * t));
  };
  po.noise_q = 1e-7;
  const test::BearingPlant plant =
      test::make_bearing_plant(po, std::make_shared<CascadeController>(o));
  Data data = make_data(plant.model);
  for (int i = 0; i < 10; ++i) step(plant.model, data);
  test::count_mallocs(true);
  for (int i = 0; i < 2000; ++i) step(plant.model, data);
  test::count_mallocs(false);
  CHECK(test::malloc_count() == 0);
  CHECK(static_cast<const CascadeState&>(*data.controllers[0].state).trajectory.phase !=
        Phase::kInactive);
}

TEST_CASE("wrong sensor counts and periods are refused when the model is built",
          "[controller][build]") {
  CascadeOptions o;
  o.name = "aab";
  auto c = std::make_shared<CascadeController>(o);
  ModelBuilder b;
  b.add_planar_body("m", 1.0, 1.0, Eigen::Vector3d::Zero());
  const int s0 = b.add_signal("i60"), s1 = b.add_signal("i61");
  b.add_controller(c, 2e-4, {}, {s0, s1});
  CHECK_THROWS_WITH(b.build(), Catch::Contains("controller 'aab'") && Catch::Contains("sensors"));
  test::BearingPlantOptions po;
  po.plant = o.model;
  po.T_c = 4e-4;
  CHECK_THROWS_WITH(test::make_bearing_plant(po, c),
                    Catch::Contains("controller 'aab'") && Catch::Contains("T_c"));
  // (C8a) is a term of feedback linearisation: refused with the PID.
  CascadeOptions bad = o;
  bad.law = ActuatorLaw::kPid;
  bad.disturbance_feedforward = true;
  CHECK_THROWS_WITH(CascadeController(bad),
                    Catch::Contains("controller 'aab'") && Catch::Contains("disturbance_feedforward"));
}

TEST_CASE("tracking of a 50 Hz circle of 0.4 mm on the rig's linkage [T 2.6.1]",
          "[controller][tracking][rig]") {
  auto rig = [](ActuatorLaw law, double F_dist, bool feedforward = false) {
    test::TrackingRun run;
    run.tweak = [feedforward](CascadeOptions& o) { o.disturbance_feedforward = feedforward; };
    run.plant = test::TrackingPlant::kRigLinkage;
    run.law = law;
    run.F_dist = F_dist;
    run.dt = 2e-5;
    return test::track(run);
  };
  const TrackingStats fl = rig(ActuatorLaw::kFeedbackLinearisation, 0.0);
  const TrackingStats pid = rig(ActuatorLaw::kPid, 0.0);
  const TrackingStats fl_d = rig(ActuatorLaw::kFeedbackLinearisation, test::kContactSizeDisturbance);
  const TrackingStats pid_d = rig(ActuatorLaw::kPid, test::kContactSizeDisturbance);
  print("rig: FL, no disturbance", fl);
  print("rig: PID, no disturbance", pid);
  print("rig: FL, 50 N rotating disturbance", fl_d);
  print("rig: PID, 50 N rotating disturbance", pid_d);
  const TrackingStats ff = rig(ActuatorLaw::kFeedbackLinearisation, 0.0, true);
  const TrackingStats ff_d = rig(ActuatorLaw::kFeedbackLinearisation, test::kContactSizeDisturbance, true);
  print("rig: FL + (C8a), no disturbance", ff);
  print("rig: FL + (C8a), 50 N disturbance", ff_d);
  std::printf("[tracking] rig target amplitudes x60 %.3f mm, x61 %.3f mm\n", fl.amplitude(0) * 1e3,
              fl.amplitude(1) * 1e3);
  // [T Fig. 2.17]: FL tracks both actuators with nearly equal error, here within 5 % of the radius
  // (the plant is the five-body linkage with the magnetic actuators; the controller's model is its
  // linearisation (AB11) and the current map its (AB6) fit: plant and model differ); the rms
  // ratio within tol::kEqualOnBothActuators of 1 (regression value: measured 0.882).
  CHECK(fl.rms(0) / fl.rms(1) == Approx(1.0).margin(tol::kEqualOnBothActuators));
  CHECK(fl.peak.maxCoeff() < 0.05 * test::kCircleRadius);
  // The PID of [T Table 2.3] is unequal on the two actuators ([T Fig. 2.13]: worse on 61; on this
  // linkage, where 61 carries the ring and has twice the gains, worse on 60 — docs/validation.md).
  CHECK(std::max(pid.rms(0), pid.rms(1)) > 2.0 * std::min(pid.rms(0), pid.rms(1)));
  CHECK(pid.rms.maxCoeff() > 2.0 * fl.rms.maxCoeff());
  // Under the contact-size disturbance FL alone yields by F / (M k0); with the estimate's
  // feedforward (C8a) the error is cut by more than half, stays nearly equal on both actuators and
  // is below the PID's worst ([T Figs. 2.14, 2.18]: a significant improvement over the PID).
  CHECK(ff_d.rms.maxCoeff() < 0.5 * fl_d.rms.minCoeff());
  CHECK(ff_d.rms(0) / ff_d.rms(1) == Approx(1.0).margin(tol::kEqualOnBothActuators));  // 1.074
  CHECK(ff_d.rms.maxCoeff() < 0.7 * pid_d.rms.maxCoeff());
  // Without the disturbance (C8a) changes the tracking by little (the estimate sees the inertia
  // the model already cancels), and every run stays below the current limit.
  CHECK(ff.rms.maxCoeff() < 1.2 * fl.rms.maxCoeff());
  for (const TrackingStats* r : {&fl, &pid, &fl_d, &pid_d, &ff, &ff_d}) CHECK(r->i_peak < 5.0);
}
