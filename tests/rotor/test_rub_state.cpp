// Rub-state classification kernel (rotor/rub_state.h) on synthetic orbits with exact figures:
// a circle at +1x in permanent contact is full annular rub, a circle at -3x backward whirl,
// intermittent contact partial rub, a small orbit without contact no contact; the run summary,
// the phase angle, the rule table and the validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "rotor/rub_state.h"
#include "tests/support/tolerances.h"

using namespace rubsim::rotor;
namespace tol = rubsim::tol;

namespace {

constexpr int kSamples = 200;  // per revolution

// Orbit of radius r whirling at `ratio` times the spin Omega, sampled kSamples times per
// revolution over `revolutions` revolutions (plus the closing sample); permanent contact with
// force N when `contact`, else none.
RubHistory circle(double r, double ratio, int revolutions, bool contact, double N,
                  double Omega = 50.0) {
  RubHistory h;
  h.delta0 = 1e-3;
  const double dt = 2.0 * M_PI / (std::abs(Omega) * kSamples);
  const int n = revolutions * kSamples + 1;
  for (int k = 0; k < n; ++k) {
    const double t = k * dt, gamma = Omega * t, psi = ratio * gamma + 0.3;
    h.t.push_back(t);
    h.gamma.push_back(gamma);
    h.x.push_back(r * std::cos(psi));
    h.y.push_back(r * std::sin(psi));
    h.contact.push_back(contact ? 1 : 0);
    h.la_N.push_back(contact ? N : 0.0);
  }
  return h;
}

}  // namespace

TEST_CASE("rub state: circle at +1x in permanent contact is synchronous full annular rub",
          "[rotor][rub_state]") {
  const RubClassification c = classify_rub(circle(1e-3, 1.0, 5, true, 50.0));
  REQUIRE(c.revolutions.size() == 5);
  for (const RevolutionStats& r : c.revolutions) {
    CAPTURE(r.index);
    CHECK(r.state == RubState::kFullAnnularRub);
    CHECK(r.contact_fraction == Approx(1.0).margin(tol::kRubStateExact));
    CHECK(r.impacts == 0);
    CHECK(r.whirl_ratio == Approx(1.0).margin(tol::kRubStateExact));
    CHECK(r.whirl == WhirlDirection::kForward);
    CHECK(r.spin_angle == Approx(2.0 * M_PI).margin(tol::kRubStateExact));
    CHECK(r.end_sample - r.first_sample == kSamples);
    CHECK(r.peak_force == 50.0);
    CHECK(r.mean_force == Approx(50.0).epsilon(tol::kRubStateExact));
    CHECK(r.mean_contact_force == Approx(50.0).epsilon(tol::kRubStateExact));
    CHECK(r.max_radius_ratio == Approx(1.0).epsilon(tol::kRubStateExact));
  }
  CHECK(c.summary.revolutions == 5);
  CHECK(c.summary.histogram[static_cast<size_t>(RubState::kFullAnnularRub)] == 5);
  CHECK(c.summary.dominant == RubState::kFullAnnularRub);
  CHECK(c.summary.final_state == RubState::kFullAnnularRub);
  CHECK(c.summary.peak_force == 50.0);
  CHECK(c.summary.mean_force == Approx(50.0).epsilon(tol::kRubStateExact));
}

TEST_CASE("rub state: circle at -3x in permanent contact is backward whirl", "[rotor][rub_state]") {
  const RubClassification c = classify_rub(circle(1e-3, -3.0, 4, true, 800.0));
  REQUIRE(c.revolutions.size() == 4);
  for (const RevolutionStats& r : c.revolutions) {
    CHECK(r.state == RubState::kBackwardWhirl);
    CHECK(r.whirl_ratio == Approx(-3.0).margin(tol::kRubStateExact));
    CHECK(r.whirl == WhirlDirection::kBackward);
    CHECK(r.contact_fraction == Approx(1.0).margin(tol::kRubStateExact));
  }
  CHECK(c.summary.dominant == RubState::kBackwardWhirl);
  CHECK(c.summary.min_whirl_ratio == Approx(-3.0).margin(tol::kRubStateExact));
  // (RS1) the unwrapped phase follows -3 gamma, the wrapped one stays in (-pi, pi].
  const RubHistory h = circle(1e-3, -3.0, 4, true, 800.0);
  for (size_t k = 0; k < h.t.size(); ++k) {
    CHECK(c.phase_unwrapped[k] == Approx(-3.0 * h.gamma[k] + 0.3).margin(1e-10));
    CHECK(c.phase[k] > -M_PI);
    CHECK(c.phase[k] <= M_PI);
  }
}

TEST_CASE("rub state: intermittent contact is partial rub, with exact figures",
          "[rotor][rub_state]") {
  // Each revolution: one impact at sample 10, contact for 30 samples with a half-sine force of
  // peak 400 N, free flight otherwise; the orbit whirls at +1x.
  RubHistory h = circle(0.9e-3, 1.0, 6, false, 0.0);
  double sum = 0.0;
  for (size_t k = 0; k + 1 < h.t.size(); ++k) {
    const int m = static_cast<int>(k % kSamples) - 10;
    if (m >= 0 && m < 30) {
      h.contact[k] = 1;
      h.la_N[k] = 400.0 * std::sin(M_PI * m / 30.0);
      if (k < kSamples) sum += h.la_N[k];
    }
  }
  const RubClassification c = classify_rub(h);
  REQUIRE(c.revolutions.size() == 6);
  for (const RevolutionStats& r : c.revolutions) {
    CAPTURE(r.index);
    CHECK(r.state == RubState::kPartialRub);
    CHECK(r.impacts == 1);
    CHECK(r.contact_fraction == Approx(30.0 / kSamples).margin(tol::kRubStateExact));
    CHECK(r.peak_force == 400.0);
    CHECK(r.mean_force == Approx(sum / kSamples).epsilon(tol::kRubStateExact));
    CHECK(r.mean_contact_force == Approx(sum / 30.0).epsilon(tol::kRubStateExact));
  }
  CHECK(c.summary.impacts == 6);
  CHECK(c.summary.contact_fraction == Approx(0.15).margin(tol::kRubStateExact));
  CHECK(c.summary.dominant == RubState::kPartialRub);
  // Without flags, contact is read from the force (la_N > threshold): the sin(0) = 0 samples at
  // the start of each contact drop out, so 29 samples remain and the impact moves by one.
  RubHistory forces_only = h;
  forces_only.contact.clear();
  const RubClassification f = classify_rub(forces_only);
  CHECK(f.revolutions[2].contact_fraction == Approx(29.0 / kSamples).margin(tol::kRubStateExact));
  CHECK(f.revolutions[2].impacts == 1);
  CHECK(f.revolutions[2].state == RubState::kPartialRub);
}

TEST_CASE("rub state: a small orbit without contact has no contact", "[rotor][rub_state]") {
  const RubClassification c = classify_rub(circle(2e-5, 1.0, 3, false, 0.0));
  REQUIRE(c.revolutions.size() == 3);
  for (const RevolutionStats& r : c.revolutions) {
    CHECK(r.state == RubState::kNoContact);
    CHECK(r.contact_fraction == 0.0);
    CHECK(r.impacts == 0);
    CHECK(r.peak_force == 0.0);
    CHECK(r.max_radius_ratio == Approx(0.02).epsilon(tol::kRubStateExact));
  }
  CHECK(c.summary.dominant == RubState::kNoContact);
}

TEST_CASE("rub state: spin speed instead of angle, incomplete last revolution",
          "[rotor][rub_state]") {
  RubHistory h = circle(1e-3, 1.0, 3, true, 10.0);
  h.Omega.assign(h.t.size(), 50.0);
  h.gamma.clear();
  // Half a revolution more: not complete, not classified.
  const double dt = h.t[1] - h.t[0];
  for (int k = 1; k <= kSamples / 2; ++k) {
    h.t.push_back(h.t.back() + dt);
    h.Omega.push_back(50.0);
    h.x.push_back(h.x.back());
    h.y.push_back(h.y.back());
    h.contact.push_back(1);
    h.la_N.push_back(10.0);
  }
  const RubClassification c = classify_rub(h);
  CHECK(c.revolutions.size() == 3);
  CHECK(c.gamma.back() ==
        Approx(50.0 * h.t.back()).epsilon(1e-12));  // (RS2), exact for constant Omega
  // Spinning the other way: a forward whirl is a whirl with the spin, ratio +1 again.
  RubHistory reverse = circle(1e-3, 1.0, 3, true, 10.0, -50.0);
  const RubClassification r = classify_rub(reverse);
  REQUIRE(r.revolutions.size() == 3);
  CHECK(r.revolutions[1].whirl_ratio == Approx(1.0).margin(tol::kRubStateExact));
  CHECK(r.revolutions[1].spin_angle == Approx(-2.0 * M_PI).margin(tol::kRubStateExact));
  CHECK(r.summary.dominant == RubState::kFullAnnularRub);
}

TEST_CASE("rub state: run summary, histogram, dominant and final state", "[rotor][rub_state]") {
  // Revolutions: 2 no contact, 3 partial rub, 3 backward whirl (a tie of partial and backward
  // goes to the more severe backward whirl), then 1 full annular rub last.
  auto rev = [](RubState state, double peak) {
    RevolutionStats r;
    r.t_begin = 0.0;
    r.t_end = 0.1;
    r.state = state;
    r.peak_force = peak;
    r.mean_force = 0.5 * peak;
    r.contact_fraction = state == RubState::kNoContact ? 0.0 : 0.5;
    r.impacts = state == RubState::kPartialRub ? 2 : 0;
    return r;
  };
  std::vector<RevolutionStats> revolutions;
  for (int i = 0; i < 2; ++i) revolutions.push_back(rev(RubState::kNoContact, 0.0));
  for (int i = 0; i < 3; ++i) revolutions.push_back(rev(RubState::kPartialRub, 300.0));
  for (int i = 0; i < 3; ++i) revolutions.push_back(rev(RubState::kBackwardWhirl, 900.0));
  revolutions.push_back(rev(RubState::kFullAnnularRub, 20.0));
  const RubSummary s = summarize(revolutions);
  CHECK(s.revolutions == 9);
  CHECK(s.histogram == std::array<int, kRubStateCount>{{2, 3, 1, 3, 0}});
  CHECK(s.dominant == RubState::kBackwardWhirl);
  CHECK(s.final_state == RubState::kFullAnnularRub);
  CHECK(s.impacts == 6);
  CHECK(s.peak_force == 900.0);
  CHECK(s.mean_force == Approx((3 * 150.0 + 3 * 450.0 + 10.0) / 9.0).epsilon(1e-12));
  CHECK(s.contact_fraction == Approx(3.5 / 9.0).epsilon(1e-12));
  const std::string text = format_rub_summary(s);
  CHECK(text.find("dominant backward whirl") != std::string::npos);
  CHECK(text.find("final synchronous full annular rub") != std::string::npos);
  CHECK(summarize({}).dominant == RubState::kUnclassified);
}

TEST_CASE("rub state: the rules (RS5)-(RS9) at their thresholds", "[rotor][rub_state]") {
  const RubStateOptions o;
  CHECK(classify_revolution(0.0, 0, 1.0, o) == RubState::kNoContact);
  CHECK(classify_revolution(0.0, 1, 1.0, o) == RubState::kPartialRub);  // a one-sample touch
  CHECK(classify_revolution(o.permanent_fraction, 0, 1.0 + 0.99 * o.synchronous_tolerance, o) ==
        RubState::kFullAnnularRub);
  CHECK(classify_revolution(o.permanent_fraction, 0, 1.1, o) == RubState::kUnclassified);
  CHECK(classify_revolution(1.0, 0, 0.0, o) == RubState::kUnclassified);  // resting on the ring
  CHECK(classify_revolution(0.9, 3, 1.0, o) == RubState::kPartialRub);
  CHECK(classify_revolution(o.backward_fraction, 2, -o.backward_ratio, o) ==
        RubState::kBackwardWhirl);
  CHECK(classify_revolution(0.7, 2, -5.0, o) == RubState::kPartialRub);    // too little contact
  CHECK(classify_revolution(1.0, 0, -0.2, o) == RubState::kUnclassified);  // slow backward drift
}

TEST_CASE("rub state: inadmissible histories throw naming the quantity", "[rotor][rub_state]") {
  const RubHistory good = circle(1e-3, 1.0, 2, true, 10.0);
  auto throws_with = [](const RubHistory& h, const std::string& what) {
    CAPTURE(what);
    try {
      classify_rub(h);
      FAIL("no exception");
    } catch (const std::invalid_argument& error) {
      CHECK(std::string(error.what()).find(what) != std::string::npos);
    }
  };
  RubHistory h = good;
  h.x.pop_back();
  throws_with(h, "x has");
  h = good;
  h.t[5] = h.t[4];
  throws_with(h, "t must increase");
  h = good;
  h.gamma[7] = h.gamma[5];
  throws_with(h, "monotonic");
  h = good;
  h.delta0 = 0.0;
  throws_with(h, "delta0");
  h = good;
  h.la_N[3] = -1.0;
  throws_with(h, "la_N[3]");
  h = good;
  h.contact.clear();
  h.la_N.clear();
  throws_with(h, "neither contact flags");
  // 5 samples per revolution cannot resolve the whirl.
  h = good;
  RubHistory coarse;
  coarse.delta0 = 1e-3;
  for (size_t k = 0; k < h.t.size(); k += 40) {
    coarse.t.push_back(h.t[k]);
    coarse.gamma.push_back(h.gamma[k]);
    coarse.x.push_back(h.x[k]);
    coarse.y.push_back(h.y[k]);
    coarse.contact.push_back(1);
  }
  throws_with(coarse, "min_samples_per_revolution");
}
