// Regime maps of the Jeffcott rotor in a rigid clearance (examples/studies/jeffcott_*.sweep.yaml:
// a planar disk m = 1 kg on an isotropic spring k = 1e4 N/m, d = 10 N s/m, omega_n = 100 rad/s,
// zeta = 0.05, in a fixed ring, clearance delta = 1 mm, disk radius R = 10 mm, Coulomb mu, the
// spin Omega in the contact's tangential velocity), speed x friction, run by `rubsim sweep -j 2`.
// The cases the analytical results decide are labelled as they say:
//   - started in forward contact whirl with the unbalance eps = e / delta = 0.5: where
//     (1 + mu^2) n^2 + 2 [(1 - eta^2) + 2 mu zeta eta] n + (1 - eta^2)^2 + (2 zeta eta)^2
//       - eps^2 eta^4 = 0
//     has a root n = N / (k delta) > 0 with cos(theta) + mu sin(theta) > 0, the final and the
//     dominant state are synchronous full annular rub and the mean normal force is k delta n;
//     where it has no positive root, the rotor cannot stay in full annular rub;
//   - started in backward (rolling) whirl without unbalance: above
//     omega* = omega_n [zeta / mu + sqrt(1 + (zeta / mu)^2)] for the whirl speed Omega R / delta
//     the final state is backward whirl, rolling (whirl ratio -R / delta) with
//     N = (m (Omega R / delta)^2 - k) delta; below it the rotor leaves the ring (no contact).
#include <catch2/catch.hpp>
#include <cmath>
#include <optional>

#include "app/sweep.h"
#include "tests/app/sweep_test_support.h"

using namespace rubsim;
using namespace rubsim::sweep_test;
using rotor::RubState;

namespace {

// The Jeffcott rotor of examples/studies/jeffcott_ring.yaml.
constexpr double kM = 1.0, kK = 1.0e4, kD = 10.0, kDelta = 1.0e-3, kR = 0.010, kEps = 0.5;
const double kOmegaN = std::sqrt(kK / kM), kZeta = kD / (2.0 * std::sqrt(kK * kM));

// Tolerances, calibrated on these runs (dt = 5e-5 s, classification from t = 0.5 s on): the
// mean force of full annular rub is 0.19-0.58 % below k delta n (the transient from the start
// has not quite died out at zeta = 0.05); rolling whirl is 1.0e-3 below its N (first order in
// dt: 2.0e-4 at dt = 1e-5 s) and within 4.1e-6 of its whirl ratio. The bounds leave a factor
// of 3 or more.
constexpr double kFullRubForce = 2e-2;
constexpr double kRollingForce = 3e-3;
constexpr double kRollingRatio = 5e-5;

/// The stable positive root n of the forward full-annular-rub equation, if there is one.
std::optional<double> stable_forward_root(double eta, double mu) {
  const double a = 1.0 + mu * mu, b = 2.0 * ((1.0 - eta * eta) + 2.0 * mu * kZeta * eta);
  const double c = std::pow(1.0 - eta * eta, 2) + std::pow(2.0 * kZeta * eta, 2) -
                   kEps * kEps * std::pow(eta, 4);
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::nullopt;
  for (double n : {(-b + std::sqrt(disc)) / (2.0 * a), (-b - std::sqrt(disc)) / (2.0 * a)}) {
    if (n <= 0.0) continue;
    const double cos_theta = (1.0 - eta * eta + n) / (kEps * eta * eta);
    const double sin_theta = (2.0 * kZeta * eta + mu * n) / (kEps * eta * eta);
    if (cos_theta + mu * sin_theta > 0.0) return n;
  }
  return std::nullopt;
}

bool any_positive_root(double eta, double mu) {
  const double a = 1.0 + mu * mu, b = 2.0 * ((1.0 - eta * eta) + 2.0 * mu * kZeta * eta);
  const double c = std::pow(1.0 - eta * eta, 2) + std::pow(2.0 * kZeta * eta, 2) -
                   kEps * kEps * std::pow(eta, 4);
  const double disc = b * b - 4.0 * a * c;
  return disc >= 0.0 && (-b + std::sqrt(disc)) / (2.0 * a) > 0.0;
}

/// Runs an example sweep with -j 2 into a fresh folder; returns its spec, cases and records.
struct MapRun {
  SweepSpec spec;
  std::vector<SweepCase> cases;
  std::vector<CaseResult> results;
};
MapRun run_example(const std::string& name) {
  const std::string out = fresh_dir(name);
  const std::string file =
      std::string(RUBSIM_SOURCE_DIR) + "/examples/studies/" + name + ".sweep.yaml";
  REQUIRE(shell(rubsim_exe() + " sweep " + quoted(file) + " -o " + quoted(out) + " -j 2 --quiet") ==
          0);
  MapRun run{read_sweep(file, out), {}, {}};
  run.cases = sweep_cases(run.spec);
  for (const auto& r : read_records(run.spec, run.cases)) {
    REQUIRE(r.has_value());
    REQUIRE(r->status == CaseStatus::kOk);
    REQUIRE(r->has_rub);
    run.results.push_back(*r);
  }
  REQUIRE(summary_cases(out).size() == run.cases.size());
  return run;
}

}  // namespace

TEST_CASE("regime map, forward start: full annular rub exactly where a stable root exists",
          "[app][sweep][physics]") {
  const MapRun run = run_example("jeffcott_forward");
  REQUIRE(run.results.size() == 9);
  int decided_rub = 0, decided_none = 0;
  for (const CaseResult& r : run.results) {
    const double Omega = r.values[0], mu = r.values[1], eta = Omega / kOmegaN;
    const std::optional<double> n = stable_forward_root(eta, mu);
    CAPTURE(Omega, mu, eta, r.rub.mean_force, rotor::to_string(r.rub.summary.final_state));
    if (n) {
      ++decided_rub;
      CHECK(r.rub.summary.final_state == RubState::kFullAnnularRub);
      CHECK(r.rub.summary.dominant == RubState::kFullAnnularRub);
      CHECK(r.rub.mean_force == Approx(kK * kDelta * *n).epsilon(kFullRubForce));
      CHECK(r.rub.whirl_ratio == Approx(1.0).margin(1e-3));
    } else if (!any_positive_root(eta, mu)) {
      ++decided_none;
      CHECK(r.rub.summary.final_state != RubState::kFullAnnularRub);
    }
  }
  CHECK(decided_rub == 5);   // eta = 1.2 (every mu), eta = 2 (mu = 0.1, 0.4)
  CHECK(decided_none == 4);  // eta = 0.8 (every mu), eta = 2 with mu = 0.8
}

TEST_CASE("regime map, backward start: rolling whirl above omega*, off the ring below",
          "[app][sweep][physics]") {
  const MapRun run = run_example("jeffcott_backward");
  REQUIRE(run.results.size() == 9);
  int above = 0, below = 0;
  for (const CaseResult& r : run.results) {
    const double Omega = r.values[0], mu = r.values[1];
    const double omega_w = Omega * kR / kDelta;
    const double omega_star = kOmegaN * (kZeta / mu + std::sqrt(1.0 + std::pow(kZeta / mu, 2)));
    CAPTURE(Omega, mu, omega_w, omega_star, rotor::to_string(r.rub.summary.final_state));
    if (omega_w > omega_star) {
      ++above;
      CHECK(r.rub.summary.final_state == RubState::kBackwardWhirl);
      CHECK(r.rub.summary.dominant == RubState::kBackwardWhirl);
      CHECK(r.rub.whirl_ratio == Approx(-kR / kDelta).epsilon(kRollingRatio));
      CHECK(r.rub.mean_force ==
            Approx((kM * omega_w * omega_w - kK) * kDelta).epsilon(kRollingForce));
    } else {
      ++below;
      CHECK(r.rub.summary.final_state == RubState::kNoContact);
    }
  }
  CHECK(above == 5);  // Omega = 14 (mu = 0.2, 0.4), Omega = 20 (every mu)
  CHECK(below == 4);
}
