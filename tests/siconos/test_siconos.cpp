// Peer cross-check with Siconos (issue 6): the same models, built with rubsim's ModelBuilder and
// with Siconos' C++ API (bench/siconos/peer_cases.h), Moreau-Jean theta = 0.5 at the same step,
// Gauss-Seidel / NSGS at tolerance 1e-8, compared trajectory by trajectory:
//   - bouncing ball: the same impact sequence within one step;
//   - block sliding on a plane: the same stop time within one step;
//   - block on an incline: sticks below tan(alpha) = mu (same stop time), slides above (same
//     distance);
//   - Jeffcott rotor in a rigid clearance with Coulomb friction, forward synchronous full annular
//     rub and rolling backward whirl: the same steady contact force within 0.5 % and the same rub
//     regime (rotor/rub_state.h classifies both trajectories);
//   - finite-element shaft with one rubbing disk: the same steady contact force within 0.5 %.
// Run: ctest --test-dir build -L siconos --output-on-failure
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>

#include "bench/siconos/compare.h"
#include "bench/siconos/peer_cases.h"
#include "tests/siconos/peer_tolerances.h"

using namespace rubsim;
using namespace rubsim::peer;
using rotor::RubState;

#if defined(__SANITIZE_ADDRESS__)
// Under RUBSIM_SANITIZE: Siconos 4.4's object graph (simulation, systems, interactions) holds
// itself by shared_ptr cycles, which LeakSanitizer reports at exit as indirect leaks only (no
// rubsim allocation among them). Leak detection is off for this peer program alone; every other
// sanitizer check stays on.
extern "C" const char* __asan_default_options() { return "detect_leaks=0"; }
#endif

namespace {

constexpr double kG = 9.81;

// Impacts of rubsim's run that open a bounce of at least kPeerResolvedBounce steps, and the
// matching impacts of Siconos' run.
void check_impacts(const BallCase& c) {
  const Trajectory a = rubsim_ball(c), b = siconos_ball(c);
  const std::vector<long> ia = impact_steps(a), ib = impact_steps(b);
  std::size_t resolved = 0;
  while (resolved < ia.size() &&
         (resolved == 0 || ia[resolved] - ia[resolved - 1] >= tol::kPeerResolvedBounce))
    ++resolved;
  CAPTURE(c.e, ia, ib, resolved);
  REQUIRE(resolved >= 4);
  REQUIRE(ib.size() >= resolved);
  for (std::size_t k = 0; k < resolved; ++k) {
    CAPTURE(k, ia[k], ib[k]);
    CHECK(std::labs(ia[k] - ib[k]) <= tol::kPeerImpactSteps);
  }
  // The first impact lies in the step that contains the analytic contact time sqrt(2 h0 / g).
  const double t1 = std::sqrt(2.0 * c.h0 / kG);
  CHECK(std::abs(static_cast<double>(ia[0]) - t1 / c.settings.dt) <= 1.0);
}

// Stop steps of both engines and against the analytic stop time; both stay at rest afterwards.
void check_stop(const BlockCase& c, double t_stop) {
  const Trajectory a = rubsim_block(c), b = siconos_block(c);
  const long sa = stop_step(a, tol::kPeerRestSpeed), sb = stop_step(b, tol::kPeerRestSpeed);
  const double analytic = t_stop / c.settings.dt;
  CAPTURE(sa, sb, analytic);
  REQUIRE(sa > 0);
  REQUIRE(sb > 0);
  CHECK(std::labs(sa - sb) <= tol::kPeerStopSteps);
  CHECK(std::abs(static_cast<double>(sa) - analytic) <= static_cast<double>(tol::kPeerStopSteps));
  CHECK(std::abs(static_cast<double>(sb) - analytic) <= static_cast<double>(tol::kPeerStopSteps));
}

// Same steady force and the same dominant and final rub state for both engines.
void check_rub(const JeffcottCase& c, double t_from, RubState expected) {
  const Trajectory a = rubsim_jeffcott(c), b = siconos_jeffcott(c);
  const double Na = mean_force(a, t_from), Nb = mean_force(b, t_from);
  const rotor::RubClassification ca = classify(a, c), cb = classify(b, c);
  CAPTURE(Na, Nb, rotor::to_string(ca.summary.dominant), rotor::to_string(cb.summary.dominant),
          ca.summary.min_whirl_ratio, cb.summary.min_whirl_ratio);
  CHECK(Na == Approx(Nb).epsilon(tol::kPeerForce));
  CHECK(ca.summary.dominant == expected);
  CHECK(cb.summary.dominant == expected);
  CHECK(ca.summary.final_state == cb.summary.final_state);
  CHECK(ca.summary.revolutions == cb.summary.revolutions);
  CHECK(a.unconverged_steps == 0);
  CHECK(b.unconverged_steps == 0);
}

}  // namespace

TEST_CASE("Siconos peer: bouncing ball, same impact sequence within one step", "[siconos]") {
  BallCase c;  // e = 0.8, dt = 1e-3 s, 3 s: six impacts
  check_impacts(c);
  c.e = 0.5;
  c.settings.t_end = 1.4;
  check_impacts(c);
}

TEST_CASE("Siconos peer: sliding block, same stop time within one step", "[siconos]") {
  const BlockCase c;  // on a plane, mu = 0.25, v0 = 2 m/s, dt = 1e-3 s
  check_stop(c, c.v0 / (c.mu * kG));
}

TEST_CASE("Siconos peer: block on an incline sticks below tan(alpha) = mu, slides above",
          "[siconos]") {
  BlockCase c;
  c.alpha = 0.4;  // tan(alpha) = 0.423
  c.v0 = 0.5;
  SECTION("mu = 0.5: decelerates and sticks at the same step") {
    c.mu = 0.5;
    check_stop(c, c.v0 / (kG * (c.mu * std::cos(c.alpha) - std::sin(c.alpha))));
  }
  SECTION("mu = 0.35: slides the same distance") {
    c.mu = 0.35;
    const Trajectory a = rubsim_block(c), b = siconos_block(c);
    CHECK(stop_step(a, tol::kPeerRestSpeed) < 0);
    CHECK(stop_step(b, tol::kPeerRestSpeed) < 0);
    const std::size_t n = a.x.size() - 1;
    REQUIRE(b.x.size() == a.x.size());
    auto along = [&](const Trajectory& t) {
      return (t.x[n] - t.x[0]) * std::cos(c.alpha) - (t.y[n] - t.y[0]) * std::sin(c.alpha);
    };
    const double T = a.t[n];
    const double d = c.v0 * T + 0.5 * kG * (std::sin(c.alpha) - c.mu * std::cos(c.alpha)) * T * T;
    CAPTURE(along(a), along(b), d);
    CHECK(along(a) == Approx(along(b)).epsilon(tol::kPeerSlipDistance));
    CHECK(along(b) == Approx(d).epsilon(tol::kPeerSlipDistance));
  }
}

TEST_CASE("Siconos peer: Jeffcott rotor in forward synchronous full annular rub", "[siconos]") {
  const JeffcottCase c = forward_rub_case();  // 12 revolutions, load rotating with the spin
  check_rub(c, c.settings.t_end - 4.0 * 2.0 * M_PI / c.Omega, RubState::kFullAnnularRub);
}

TEST_CASE("Siconos peer: Jeffcott rotor in rolling backward whirl", "[siconos]") {
  const JeffcottCase c = backward_whirl_case();  // 6 spin revolutions, whirl ratio -10
  check_rub(c, c.settings.t_end - 2.0 * 2.0 * M_PI / c.Omega, RubState::kBackwardWhirl);
}

TEST_CASE("Siconos peer: finite-element shaft rubbing in a ring, same contact force", "[siconos]") {
  // 20 elements keep the test short (Siconos' dense 105 x 105 algebra); bench_siconos runs the
  // 40-element shaft of issue 7 and prints the same comparison.
  ShaftCase c;
  c.n_elements = 20;
  c.settings.siconos_solver = Settings::SiconosSolver::kLemke;
  const Trajectory a = rubsim_shaft(c), b = siconos_shaft(c);
  const double t_from = c.settings.t_end - 0.1;
  const double Na = mean_force(a, t_from), Nb = mean_force(b, t_from);
  CAPTURE(Na, Nb);
  CHECK(Na > 0.0);
  CHECK(Na == Approx(Nb).epsilon(tol::kPeerForce));
  CHECK(a.unconverged_steps == 0);
  CHECK(b.unconverged_steps == 0);
}
