// The contact-force estimate of [T 4.1] (controller/contact_force_estimate.h): statics in plain
// numbers, then a known rotating force of contact size on the ring of a controlled linkage
// stand-in, without and with sensor noise.
#include <catch2/catch.hpp>
#include <cmath>
#include <iostream>

#include "controller/contact_force_estimate.h"
#include "controller/filters.h"
#include "elements/cascade.h"
#include "engine/data.h"
#include "engine/step.h"
#include "tests/controller/bearing_plant.h"

using namespace rubsim;
using namespace rubsim::control;

TEST_CASE("static estimate: F_c = J^-T (C q - F_act)", "[controller][estimate]") {
  const BearingModel m = test::asymmetric_bearing_model();
  const Eigen::Vector2d F_c(30.0, -70.0), q(0.1e-3, -0.2e-3);
  const Eigen::Vector2d F_act = m.C * q - m.J.transpose() * F_c;  // (BM1) at rest
  EstimatorState s;
  EstimatorParams p;
  for (int k = 0; k < 200; ++k) estimate_contact_force(m, p, 2e-4, q, F_act, s);
  REQUIRE(s.valid);
  CHECK((s.raw - F_c).norm() < 1e-9);
  CHECK((s.F_c - F_c).norm() < 1e-9);
  EstimatorParams bad;
  bad.sections = 9;
  CHECK_THROWS_WITH(validate(bad, "controller 'c'"), Catch::Contains("sections"));
}

namespace {

struct EstimateRun {
  double rms_raw = 0.0;         ///< unfiltered (C24) against F(t_{k-1}) [N]
  double rms_filtered = 0.0;    ///< filtered against H[F] [N]
  double rms_lag = 0.0;         ///< filtered against F(t_{k-1}) itself [N]
  double mean_magnitude = 0.0;  ///< mean |F_c est| [N]
};

/// A 100 N force rotating at 20 Hz on the ring (a synchronous full annular rub at 1200 rpm) of the
/// controlled linkage stand-in (FL, holding a 0.1 mm circle in phase with the force); compares
/// the estimate over 0.1 ... 0.3 s.
EstimateRun run_estimate(double noise_q, double noise_F, EstimatorParams ep) {
  const BearingModel m = test::asymmetric_bearing_model();
  const double F0 = 100.0, W = 2.0 * M_PI * 20.0, R = 0.1e-3;
  CascadeOptions o;
  o.model = m;
  o.estimator = ep;
  o.prescribed_target = [R, W](double t) {
    const Eigen::Vector2d e(std::cos(W * t), std::sin(W * t)), e_t(-e(1), e(0));
    return RingTarget{R * e, R * W * e_t, -R * W * W * e};
  };
  auto controller = std::make_shared<CascadeController>(o);
  test::BearingPlantOptions po;
  po.plant = m;
  po.dt = o.T_c / 4.0;
  po.ring_load = [F0, W](double t) {
    return Eigen::Vector2d(F0 * std::cos(W * t), F0 * std::sin(W * t));
  };
  po.noise_q = noise_q;
  po.noise_F = noise_F;
  const test::BearingPlant plant = test::make_bearing_plant(po, controller);
  Data data = make_data(plant.model);
  // The same filter (C25) on the true force at t_{k-1}: the oracle of the filtered estimate.
  const double c = low_pass_coefficient(o.T_c, time_constant(ep.cutoff));
  std::array<Eigen::Vector2d, kMaxEstimatorSections> y{};
  bool started = false;
  EstimateRun r;
  long n = 0;
  long samples = 0;
  for (int i = 0; i < 6000; ++i) {
    step(plant.model, data);
    const auto& st = static_cast<const CascadeState&>(*data.controllers[0].state);
    if (st.samples == samples) continue;
    samples = st.samples;
    if (!st.estimator.valid) continue;
    const Eigen::Vector2d F_true = po.ring_load(data.t - o.T_c);  // the estimate refers to t_{k-1}
    if (!started)
      for (auto& v : y) v = F_true;
    started = true;
    Eigen::Vector2d H = F_true;
    for (int j = 0; j < (ep.cutoff > 0.0 ? ep.sections : 0); ++j)
      H = low_pass(c, H, y[static_cast<size_t>(j)]);
    if (data.t < 0.1) continue;
    r.rms_raw += (st.estimator.raw - F_true).squaredNorm();
    r.rms_filtered += (st.estimator.F_c - H).squaredNorm();
    r.rms_lag += (st.estimator.F_c - F_true).squaredNorm();
    r.mean_magnitude += st.estimator.F_c.norm();
    ++n;
  }
  r.rms_raw = std::sqrt(r.rms_raw / n);
  r.rms_filtered = std::sqrt(r.rms_filtered / n);
  r.rms_lag = std::sqrt(r.rms_lag / n);
  r.mean_magnitude /= n;
  return r;
}

}  // namespace

TEST_CASE("the estimate matches a known rotating ring force of contact size",
          "[controller][estimate]") {
  SECTION("noise-free: unfiltered to 0.2 %, filtered equal to H[F]") {
    EstimatorParams ep;  // 2 sections at 300 Hz
    const EstimateRun r = run_estimate(0.0, 0.0, ep);
    std::cout << "[estimate] 100 N at 20 Hz, no noise: rms error unfiltered " << r.rms_raw
              << " N, filtered vs H[F] " << r.rms_filtered << " N, filtered vs F " << r.rms_lag
              << " N (filter lag), mean |F_c| " << r.mean_magnitude << " N\n";
    CHECK(r.rms_raw < 0.2);
    CHECK(r.rms_filtered < 0.2);
    CHECK(r.mean_magnitude == Approx(100.0).epsilon(0.01));
    CHECK(r.rms_lag < 15.0);  // 2 x 3.8 deg of lag at 20 Hz: |1 - H| = 0.13
  }
  SECTION("with sensor noise: 0.5 um on the probes, 0.5 N on the load washers") {
    for (double cutoff : {300.0, 100.0}) {
      EstimatorParams ep;
      ep.cutoff = cutoff;
      const EstimateRun r = run_estimate(0.5e-6, 0.5, ep);
      std::cout << "[estimate] with noise, " << ep.sections << " x " << cutoff
                << " Hz: rms error vs H[F] " << r.rms_filtered << " N, vs F " << r.rms_lag
                << " N, unfiltered " << r.rms_raw << " N, mean |F_c| " << r.mean_magnitude
                << " N\n";
      CHECK(r.rms_filtered < (cutoff > 200.0 ? 40.0 : 10.0));
    }
  }
}
