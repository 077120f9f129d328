// The online rub-state classifier (rotor/rub_state.h RubClassifier) against the batch
// classify_rub and against a reference transcription of (RS1)-(RS4) over a whole history:
//   - on a real scenario history (the 12 mm rig's hammer impact at 600 rpm, backward whirl): the
//     history recorded by rub_recorder, classified by classify_rub, and the same samples pushed
//     one at a time during the run (rub_sample) give identical figures, revolution by revolution,
//     and both equal the reference loop (sums in the same order: equal, not close);
//   - the optional inputs: spin from the speed (RS2) and contact from the force threshold;
//   - memory: the classifier keeps no per-sample history, so its heap stays flat over a 10x longer
//     history (it would grow by >= 8 B per sample if it kept one column of it).
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/model/rub_scenarios.h"
#include "rotor/rub_state.h"
#include "tests/support/heap.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

constexpr double kTwoPi = 6.283185307179586476925287;

/// (RS3)-(RS4) over a whole history, written out as the definitions read (the batch loop before
/// the classifier went online): gamma given, contact flags and forces given.
std::vector<RevolutionStats> reference_revolutions(const RubHistory& h, const RubStateOptions& o) {
  const size_t n = h.t.size();
  const std::vector<double> psi = unwrapped_phase_angle(h.x, h.y);
  const std::vector<double>& gamma = h.gamma;
  const double direction = gamma[n - 1] >= gamma[0] ? 1.0 : -1.0;
  auto revolution = [&](size_t k) {
    return static_cast<long>(
        std::floor((direction * (gamma[k] - gamma[0]) + o.revolution_tolerance) / kTwoPi));
  };
  std::vector<RevolutionStats> out;
  size_t a = 0;
  while (a < n) {
    const long j = revolution(a);
    size_t b = a + 1;
    while (b < n && revolution(b) == j) ++b;
    if (b >= n) break;
    RevolutionStats r;
    r.index = static_cast<int>(j);
    r.first_sample = static_cast<int>(a);
    r.end_sample = static_cast<int>(b);
    r.t_begin = h.t[a];
    r.t_end = h.t[b];
    const double T = r.t_end - r.t_begin;
    double contact_time = 0.0, impulse = 0.0, contact_impulse = 0.0, radius_time = 0.0;
    for (size_t k = a; k < b; ++k) {
      const double dt = h.t[k + 1] - h.t[k];
      const double radius = std::hypot(h.x[k], h.y[k]);
      impulse += h.la_N[k] * dt;
      radius_time += radius * dt;
      r.peak_force = std::max(r.peak_force, h.la_N[k]);
      r.max_radius = std::max(r.max_radius, radius);
      if (h.contact[k]) {
        contact_time += dt;
        contact_impulse += h.la_N[k] * dt;
        if (k > 0 && !h.contact[k - 1]) ++r.impacts;
      }
    }
    r.contact_fraction = contact_time / T;
    r.mean_force = impulse / T;
    r.mean_contact_force = contact_time > 0.0 ? contact_impulse / contact_time : 0.0;
    r.mean_radius = radius_time / T;
    r.max_radius_ratio = r.max_radius / h.delta0;
    r.whirl_angle = psi[b] - psi[a];
    r.spin_angle = gamma[b] - gamma[a];
    r.whirl_ratio = r.whirl_angle / r.spin_angle;
    r.whirl = whirl_direction(r.whirl_ratio, o);
    r.state = classify_revolution(r.contact_fraction, r.impacts, r.whirl_ratio, o);
    out.push_back(r);
    a = b;
  }
  return out;
}

void check_same(const std::vector<RevolutionStats>& a, const std::vector<RevolutionStats>& b) {
  REQUIRE(a.size() == b.size());
  for (size_t j = 0; j < a.size(); ++j) {
    INFO("revolution " << j);
    const RevolutionStats &p = a[j], &q = b[j];
    CHECK(p.index == q.index);
    CHECK(p.first_sample == q.first_sample);
    CHECK(p.end_sample == q.end_sample);
    CHECK(p.t_begin == q.t_begin);
    CHECK(p.t_end == q.t_end);
    CHECK(p.contact_fraction == q.contact_fraction);
    CHECK(p.impacts == q.impacts);
    CHECK(p.whirl_angle == q.whirl_angle);
    CHECK(p.spin_angle == q.spin_angle);
    CHECK(p.whirl_ratio == q.whirl_ratio);
    CHECK(p.whirl == q.whirl);
    CHECK(p.peak_force == q.peak_force);
    CHECK(p.mean_force == q.mean_force);
    CHECK(p.mean_contact_force == q.mean_contact_force);
    CHECK(p.max_radius == q.max_radius);
    CHECK(p.mean_radius == q.mean_radius);
    CHECK(p.max_radius_ratio == q.max_radius_ratio);
    CHECK(p.state == q.state);
  }
}

void check_same(const RubSummary& a, const RubSummary& b) {
  CHECK(a.revolutions == b.revolutions);
  CHECK(a.histogram == b.histogram);
  CHECK(a.dominant == b.dominant);
  CHECK(a.final_state == b.final_state);
  CHECK(a.contact_fraction == b.contact_fraction);
  CHECK(a.impacts == b.impacts);
  CHECK(a.peak_force == b.peak_force);
  CHECK(a.mean_force == b.mean_force);
  CHECK(a.max_radius == b.max_radius);
  CHECK(a.min_whirl_ratio == b.min_whirl_ratio);
  CHECK(a.max_whirl_ratio == b.max_whirl_ratio);
}

/// A forward whirl orbit at r_w = 0.5 with one contact arc per revolution: n samples per
/// revolution at spin speed Omega [rad/s], sample k.
struct Orbit {
  int per_revolution = 64;
  double Omega = 50.0, delta0 = 1e-3;
  double t(long k) const { return k * kTwoPi / (Omega * per_revolution); }
  double gamma(long k) const { return Omega * t(k); }
  double x(long k) const { return 0.9e-3 * std::cos(0.5 * gamma(k)); }
  double y(long k) const { return 0.9e-3 * std::sin(0.5 * gamma(k)); }
  bool contact(long k) const { return (k % per_revolution) < per_revolution / 4; }
  double la_N(long k) const { return contact(k) ? 100.0 + (k % 7) : 0.0; }
};

}  // namespace

TEST_CASE("rub state online: a real scenario history pushed sample by sample is classified as "
          "the batch classify_rub and the reference", "[rotor][rub]") {
  RubScenarioOptions so;
  so.t_load = 0.05;
  so.t_end = so.t_load + 4.0 * 60.0 / 600.0;  // 4 revolutions after the hammer
  const RubScenario sc = make_rub_scenario(RubScenarioKind::kRig12HammerImpact600rpm, so);
  RubHistory history;
  auto record = rub_recorder(sc.recipe, history);
  RubClassifier all(sc.recipe.delta0), after_load(sc.recipe.delta0);
  std::vector<double> phase, phase_unwrapped;
  RunOptions o;
  o.observer = [&](const Model& m, const Data& d) {
    record(m, d);
    const RubSample s = rub_sample(m, d, sc.recipe);
    all.push(s.t, s.x, s.y, s.gamma, s.contact, s.la_N);
    phase.push_back(all.phase());
    phase_unwrapped.push_back(all.phase_unwrapped());
    if (s.t >= sc.t_load) after_load.push(s.t, s.x, s.y, s.gamma, s.contact, s.la_N);
  };
  Data data = make_data(sc.rig.model);
  simulate(sc.rig.model, data, o);
  REQUIRE(all.samples() == history.t.size());

  // The whole run: batch, online and reference agree exactly.
  const RubClassification batch = classify_rub(history);
  REQUIRE(batch.revolutions.size() >= 4);
  check_same(all.revolutions(), batch.revolutions);
  check_same(all.revolutions(), reference_revolutions(history, RubStateOptions{}));
  check_same(all.summary(), batch.summary);
  check_same(all.result().summary, batch.summary);
  CHECK(all.result().phase.empty());
  CHECK(phase == phase_angle(history.x, history.y));
  CHECK(phase_unwrapped == unwrapped_phase_angle(history.x, history.y));
  CHECK(phase_unwrapped == batch.phase_unwrapped);
  CHECK(history.gamma == batch.gamma);

  // From the load on (as the scenario tests classify): backward whirl at the end, both ways.
  const RubHistory from = history_from(history, sc.t_load);
  const RubClassification c = classify_rub(from);
  check_same(after_load.revolutions(), c.revolutions);
  check_same(after_load.revolutions(), reference_revolutions(from, RubStateOptions{}));
  check_same(after_load.summary(), c.summary);
  REQUIRE(c.summary.revolutions >= 3);
  CHECK(after_load.summary().final_state == RubState::kBackwardWhirl);
  CHECK(after_load.summary().impacts >= 1);
}

TEST_CASE("rub state online: spin from the speed (RS2) and contact from the force threshold, as "
          "the batch", "[rotor][rub]") {
  const Orbit orbit;
  RubHistory h;
  h.delta0 = orbit.delta0;
  for (long k = 0; k < 10 * orbit.per_revolution + 5; ++k) {
    h.t.push_back(orbit.t(k));
    h.x.push_back(orbit.x(k));
    h.y.push_back(orbit.y(k));
    h.Omega.push_back(orbit.Omega * (1.0 + 0.1 * std::sin(0.01 * k)));  // ripple
    h.la_N.push_back(orbit.la_N(k));
  }
  RubStateOptions o;
  o.contact_force_threshold = 100.5;  // the samples at 100 N count as open
  const RubClassification batch = classify_rub(h, o);
  RubInputs in;
  in.spin_speed = true;
  in.contact_flags = false;
  RubClassifier online(h.delta0, o, in);
  for (size_t k = 0; k < h.t.size(); ++k) {
    online.push(h.t[k], h.x[k], h.y[k], h.Omega[k], true /* ignored */, h.la_N[k]);
    CHECK(online.gamma() == batch.gamma[k]);
  }
  REQUIRE(batch.revolutions.size() >= 9);
  check_same(online.revolutions(), batch.revolutions);
  check_same(online.summary(), batch.summary);
  CHECK(batch.summary.dominant == RubState::kPartialRub);
  CHECK(batch.summary.impacts > 0);
}

TEST_CASE("rub state online: the errors name the quantity and the sample", "[rotor][rub]") {
  CHECK_THROWS_WITH(RubClassifier(0.0), Catch::Contains("clearance delta0"));
  RubClassifier c(1e-3);
  c.push(0.0, 1e-4, 0.0, 0.0, false, 0.0);
  CHECK_THROWS_WITH(c.push(0.0, 1e-4, 0.0, 0.1, false, 0.0),
                    Catch::Contains("t must increase strictly, t[1]"));
  RubClassifier d(1e-3);
  d.push(0.0, 1e-4, 0.0, 0.0, false, 0.0);
  d.push(0.1, 1e-4, 0.0, 0.5, false, 0.0);
  CHECK_THROWS_WITH(d.push(0.2, 1e-4, 0.0, 0.4, false, 0.0),
                    Catch::Contains("spin angle must be monotonic, gamma[2]"));
  RubClassifier e(1e-3);
  CHECK_THROWS_WITH(e.push(0.0, 1e-4, 0.0, 0.0, true, -1.0), Catch::Contains("la_N[0]"));
  RubStateOptions o;
  o.min_samples_per_revolution = 8;
  RubClassifier f(1e-3, o);
  CHECK_THROWS_WITH([&] {
    for (int k = 0; k < 6; ++k) f.push(0.1 * k, 1e-4, 0.0, 2.0 * k, false, 0.0);
  }(),
                    Catch::Contains("revolution 0 has 4 samples"));
}

TEST_CASE("rub state online: heap use does not grow with the samples pushed", "[rotor][memory]") {
  // 2000 samples per revolution (a 5 kHz rig at 150 rpm). From 20000 to 200000 samples the
  // classifier closes 90 revolutions (90 RevolutionStats, about 14 KB, with the vector's doubling
  // 40 KB at most); a history of the samples would take 180000 * 41 B = 7.4 MB, one column of
  // it 1.4 MB. Bound: 256 KB, 5 times below one column.
  constexpr long kWarm = 20000, kSamples = 200000;
  constexpr double kGrowthBound = 256.0 * 1024.0;  // [B]
  Orbit orbit;
  orbit.per_revolution = 2000;
  RubClassifier c(orbit.delta0);
  auto push = [&](long begin, long end) {
    for (long k = begin; k < end; ++k)
      c.push(orbit.t(k), orbit.x(k), orbit.y(k), orbit.gamma(k), orbit.contact(k), orbit.la_N(k));
  };
  push(0, kWarm);
  const double at_warm = test::heap_in_use();
  push(kWarm, kSamples);
  const double at_end = test::heap_in_use();
  INFO("heap in use: " << at_warm << " B at " << kWarm << " samples, " << at_end << " B at "
                       << kSamples);
  REQUIRE(c.samples() == static_cast<size_t>(kSamples));
  CHECK(c.summary().revolutions == static_cast<int>(kSamples / orbit.per_revolution) - 1);
  CHECK(c.summary().dominant == RubState::kPartialRub);
  if (RUBSIM_HEAP_COUNTED) {
    REQUIRE(at_warm > 0.0);  // the count is live
    REQUIRE(at_end - at_warm < kGrowthBound);
  } else {
    WARN("heap not counted (no glibc mallinfo2, or AddressSanitizer)");
  }
}
