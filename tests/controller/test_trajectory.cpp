// The activation routine and target trajectory (controller/trajectory.h) on scripted measurement
// sequences in plain numbers: switch-on within one sample, the phases in order, hysteresis, the
// clamp that keeps the rotor deflection within delta0, latency compensation.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "controller/trajectory.h"

using namespace rubsim::control;

namespace {

constexpr double kTc = 2e-4;

TrajectoryParams params() {
  TrajectoryParams p;
  p.delta0 = 0.3e-3;
  p.r_limit = 0.15e-3;
  p.r_release = 0.1e-3;
  p.t_release = 0.01;
  p.A = 0.02;
  p.f_perm = 20.0;
  p.k_perm = 2e5;
  p.v_return = 0.01;
  p.latency = 0.0;
  return p;
}

/// A synchronous orbit of radius r at angle Omega t.
Eigen::Vector2d orbit(double r, double Omega, double t) {
  return r * Eigen::Vector2d(std::cos(Omega * t), std::sin(Omega * t));
}

}  // namespace

TEST_CASE("activation: off below r_limit, on at the first sample above it",
          "[controller][trajectory]") {
  const TrajectoryParams p = params();
  TrajectoryState s;
  RingTarget target;
  // The deflection grows by 1 um per sample from 0.1 mm; r_limit = 0.15 mm is crossed between
  // samples 50 and 51.
  int first_on = -1;
  for (int k = 0; k <= 80; ++k) {
    TrajectoryMeasurement y;
    y.r_r = orbit(0.1e-3 + k * 1e-6 + 0.5e-6, 100.0, k * kTc);
    trajectory_update(p, kTc, k * kTc, y, s, target);
    if (y.r_r.norm() <= p.r_limit) {
      CHECK(s.phase == Phase::kInactive);
      CHECK(target.r.norm() == 0.0);
    } else if (first_on < 0) {
      first_on = k;
      CHECK(s.phase == Phase::kApproach);
      CHECK(s.t_on == Approx(k * kTc));
      // (C18): from the measured r_N, one step on.
      CHECK(s.r_Nd == Approx(y.r_r.norm() + p.A * kTc));
    }
  }
  CHECK(first_on == 50);
  CHECK(s.activations == 1);
}

TEST_CASE("phases advance in order 0, 1, 2, 3, 0 on a scripted catch and release",
          "[controller][trajectory]") {
  const TrajectoryParams p = params();
  TrajectoryState s;
  RingTarget target;
  const double Omega = 2.0 * M_PI * 20.0;
  std::vector<Phase> sequence{Phase::kInactive};
  Eigen::Vector2d r_a = Eigen::Vector2d::Zero();  // the ring follows its target exactly
  double max_rho = -1.0, min_rho = 1.0;
  for (int k = 0; k < 2500; ++k) {
    const double t = k * kTc;
    // Rotor deflection: 0.05 mm, a load raises it to 0.25 mm from t = 0.02 s, gone at t = 0.2 s.
    const double r = t < 0.02 ? 0.05e-3 : t < 0.2 ? 0.25e-3 : 0.05e-3;
    TrajectoryMeasurement y;
    y.r_r = orbit(r, Omega, t);
    y.r_a = r_a;
    trajectory_update(p, kTc, t, y, s, target);
    r_a = target.r;
    if (s.phase != sequence.back()) sequence.push_back(s.phase);
    max_rho = std::max(max_rho, s.rho);
    if (t < 0.2) min_rho = std::min(min_rho, s.rho);
    // (C21): the wall never nearer the centre than r_release.
    CHECK(s.rho >= p.r_release - p.delta0);
    if (s.phase == Phase::kContact) {
      CHECK(t > 0.02);
      CHECK(t < 0.2 + p.t_release + kTc);
    }
  }
  const std::vector<Phase> expected{Phase::kInactive, Phase::kApproach, Phase::kContact,
                                    Phase::kRelease, Phase::kInactive};
  CHECK(sequence == expected);
  CHECK(max_rho <= 0.0);  // (C21)
  // In contact r_Nd reaches delta0 + f_perm / k_perm and the ring sits opposite the rotor.
  CHECK(min_rho == Approx(0.25e-3 - p.delta0 - p.f_perm / p.k_perm).margin(1e-6));
  CHECK(s.t_off > 0.2 + p.t_release);
  CHECK(target.r.norm() == 0.0);
}

TEST_CASE("hysteresis: a deflection between r_release and r_limit changes nothing",
          "[controller][trajectory]") {
  const TrajectoryParams p = params();
  TrajectoryState s;
  RingTarget target;
  for (int k = 0; k < 2000; ++k) {
    TrajectoryMeasurement y;
    // Above r_limit for 0.01 s, then oscillating between r_release and r_limit.
    const double r = k < 50 ? 0.2e-3 : 0.125e-3 + 0.02e-3 * std::sin(0.05 * k);
    y.r_r = orbit(r, 200.0, k * kTc);
    trajectory_update(p, kTc, k * kTc, y, s, target);
  }
  CHECK(s.phase == Phase::kApproach);
  CHECK(s.activations == 1);
  // A short dip below r_release (shorter than t_release) does not release either.
  for (int k = 2000; k < 2030; ++k) {
    TrajectoryMeasurement y;
    y.r_r = orbit(0.05e-3, 200.0, k * kTc);
    trajectory_update(p, kTc, k * kTc, y, s, target);
  }
  CHECK(s.phase == Phase::kApproach);
}

TEST_CASE("the target never lets the rotor deflection exceed delta0 (C21)",
          "[controller][trajectory]") {
  const TrajectoryParams p = params();
  TrajectoryState s;
  RingTarget target;
  // A rotor pushed far beyond the clearance: the ring target is clamped to the concentric
  // position instead of following it outwards; the ring wall in the rotor's direction,
  // rho + delta0, stays within delta0 at every sample.
  int clamped = 0;
  for (int k = 0; k < 1500; ++k) {
    const double t = k * kTc;
    const double r = 0.05e-3 + 0.6e-3 * std::min(1.0, t / 0.2);  // grows to 0.65 mm
    TrajectoryMeasurement y;
    y.r_r = orbit(r, 150.0, t);
    y.r_a = target.r;
    trajectory_update(p, kTc, t, y, s, target);
    const Eigen::Vector2d e = y.r_r.normalized();
    CHECK(target.r.dot(e) <= 1e-15);  // the wall in the rotor's direction: rho + delta0 <= delta0
    CHECK(target.r.norm() <= p.r_a_max + 1e-15);
    if (s.clamped_gap) ++clamped;
  }
  CHECK(clamped > 0);
  CHECK(s.phase == Phase::kContact);
}

TEST_CASE("latency compensation extrapolates the rotor angle by l T_c phi'",
          "[controller][trajectory]") {
  TrajectoryParams p = params();
  p.tau_rate = 0.0;
  p.latency = 3.0;
  const double Omega = 300.0;
  TrajectoryState s;
  RingTarget target;
  for (int k = 0; k < 100; ++k) {
    TrajectoryMeasurement y;
    y.r_r = orbit(0.2e-3, Omega, k * kTc);
    trajectory_update(p, kTc, k * kTc, y, s, target);
  }
  const double t = 99 * kTc;
  CHECK(s.phi_dot == Approx(Omega).epsilon(1e-9));
  CHECK(std::remainder(s.phi_c - Omega * (t + 3.0 * kTc), 2.0 * M_PI) == Approx(0.0).margin(1e-9));
  // The target is synchronised with the compensated angle (C20): opposite the rotor.
  CHECK(std::remainder(std::atan2(-target.r(1), -target.r(0)) - s.phi_c, 2.0 * M_PI) ==
        Approx(0.0).margin(1e-9));
  // With the shaft speed instead of the measured orbit rate.
  p.orbit_rate_from_shaft_speed = true;
  TrajectoryMeasurement y;
  y.r_r = orbit(0.2e-3, Omega, 100 * kTc);
  y.Omega = 123.0;
  trajectory_update(p, kTc, 100 * kTc, y, s, target);
  CHECK(s.phi_dot == 123.0);
}

TEST_CASE("inadmissible trajectory parameters are refused with the parameter named",
          "[controller][trajectory]") {
  TrajectoryParams p = params();
  p.r_limit = 0.4e-3;
  CHECK_THROWS_WITH(validate(p, "controller 'c'"),
                    Catch::Contains("controller 'c'") && Catch::Contains("r_limit"));
  p = params();
  p.r_release = 0.2e-3;
  CHECK_THROWS_WITH(validate(p, "c"), Catch::Contains("r_release"));
  p = params();
  p.k_perm = 0.0;
  CHECK_THROWS_WITH(validate(p, "c"), Catch::Contains("k_perm"));
  p = params();
  p.target_rate_min = 1.0;
  CHECK_THROWS_WITH(validate(p, "c"), Catch::Contains("target_rate_min"));
  p = params();
  p.t_free = -1.0;
  CHECK_THROWS_WITH(validate(p, "c"), Catch::Contains("t_free"));
  p = params();
  p.t_free = 0.05;
  p.r_free = 0.295e-3;  // above delta0 - contact_tolerance
  CHECK_THROWS_WITH(validate(p, "c"), Catch::Contains("r_free"));
  p.r_free = 0.1e-3;  // below r_limit
  CHECK_THROWS_WITH(validate(p, "c"), Catch::Contains("r_free"));
  p.r_free = 0.28e-3;
  CHECK_NOTHROW(validate(p, "c"));
}

TEST_CASE("(C20a) with target_rate_min 0 the target direction never turns backward",
          "[controller][trajectory]") {
  TrajectoryParams p = params();
  p.target_rate_min = 0.0;
  TrajectoryState s;
  RingTarget target;
  // A backward orbit (-200 rad/s, as the free orbit after the hammer blow) of 0.2 mm: the
  // target direction phi_a stays where it was switched on; it moves only forward, by the
  // wrap-around step once the rotor is more than pi behind (then onto phi_c itself).
  const double w = -200.0;
  double phi_a_prev = 0.0;
  int forward_steps = 0;
  for (int k = 0; k < 500; ++k) {
    const double t = k * kTc;
    TrajectoryMeasurement y;
    y.r_r = orbit(0.2e-3, w, t);
    y.r_a = target.r;
    trajectory_update(p, kTc, t, y, s, target);
    if (k == 0) {
      REQUIRE(s.phase == Phase::kApproach);
      phi_a_prev = s.phi_a;
      continue;
    }
    const double step = std::remainder(s.phi_a - phi_a_prev, 2.0 * M_PI);
    CHECK(step >= 0.0);
    CHECK(s.phi_a_dot >= 0.0);
    if (step > 0.0) {
      ++forward_steps;
      CHECK(std::remainder(s.phi_a - s.phi_c, 2.0 * M_PI) == Approx(0.0).margin(1e-12));
    }
    phi_a_prev = s.phi_a;
  }
  // 0.1 s at 200 rad/s: 20 rad, the rotor passes pi behind the target six times.
  CHECK(forward_steps >= 5);
  CHECK(forward_steps <= 7);
  // Default bounds: the direction is phi_c at every sample.
  p.target_rate_min = -std::numeric_limits<double>::infinity();
  TrajectoryState s2;
  for (int k = 0; k < 100; ++k) {
    TrajectoryMeasurement y;
    y.r_r = orbit(0.2e-3, w, k * kTc);
    trajectory_update(p, kTc, k * kTc, y, s2, target);
    CHECK(s2.phi_a == s2.phi_c);
  }
}

namespace {

/// A catch (0.35 mm, ring wall met), then a backward free orbit of radius r_free_orbit clear of
/// the ring (measured ring centre at the origin: r_N = r < delta0); the state after `samples`.
TrajectoryState catch_then_free_orbit(const TrajectoryParams& p, double r_free_orbit, int samples,
                                      std::vector<Phase>* phases = nullptr) {
  TrajectoryState s;
  RingTarget target;
  const double w = -200.0;
  for (int k = 0; k < samples; ++k) {
    const double t = k * kTc;
    TrajectoryMeasurement y;
    // In contact for 0.02 s: the rotor at the ring wall (r_N = delta0); then the free orbit.
    if (t < 0.02) {
      y.r_r = orbit(0.35e-3, w, t);
      y.r_a = y.r_r - p.delta0 * y.r_r.normalized();
    } else {
      y.r_r = orbit(r_free_orbit, w, t);
    }
    trajectory_update(p, kTc, t, y, s, target);
    if (phases && (phases->empty() || phases->back() != s.phase)) phases->push_back(s.phase);
  }
  return s;
}

}  // namespace

TEST_CASE("(C17a) a free orbit inside r_free without contact for t_free releases, latched",
          "[controller][trajectory]") {
  TrajectoryParams p = params();
  p.t_free = 0.05;
  p.r_free = 0.28e-3;
  p.v_return = 0.01;
  // The free orbit at 0.25 mm (above r_limit, inside r_free): released after t_free, the ring
  // back at the centre, and no switch-on again although r > r_limit (the latch: the switch-on
  // needs the rotor at the concentric ring's wall, r > delta0 - contact_tolerance).
  std::vector<Phase> phases;
  const TrajectoryState s = catch_then_free_orbit(p, 0.25e-3, 1500, &phases);
  CHECK(phases == std::vector<Phase>{Phase::kApproach, Phase::kContact, Phase::kRelease,
                                     Phase::kInactive});  // switched on at the first sample
  CHECK(s.activations == 1);
  CHECK(s.free_releases == 1);
  CHECK(s.free_release);
  CHECK(s.rho == 0.0);
  CHECK(s.t_off > 0.02 + p.t_free);
  // Released at t_free after the orbit became free (the first free sample is at 0.02 s): the
  // return takes rho / v_return <= 0.2 mm / 0.01 m/s = 0.02 s more.
  CHECK(s.t_off <= 0.02 + p.t_free + 0.02 + 2 * kTc);
  // Outside r_free (0.29 mm): no release, contact phase kept (no contact but the orbit too
  // close to the wall for the concentric ring).
  const TrajectoryState s2 = catch_then_free_orbit(p, 0.29e-3, 1500);
  CHECK(s2.phase == Phase::kContact);
  CHECK(s2.free_releases == 0);
  // Default (t_free = inf): the contact phase is kept.
  TrajectoryParams q = params();
  const TrajectoryState s3 = catch_then_free_orbit(q, 0.25e-3, 1500);
  CHECK(s3.phase == Phase::kContact);
  CHECK(s3.free_releases == 0);
}

TEST_CASE(
    "(C17a) after a free-orbit release the rotor at the ring wall switches on again, "
    "r < r_release for t_release clears the latch",
    "[controller][trajectory]") {
  TrajectoryParams p = params();
  p.t_free = 0.05;
  p.r_free = 0.28e-3;
  TrajectoryState s = catch_then_free_orbit(p, 0.25e-3, 1500);
  REQUIRE(s.phase == Phase::kInactive);
  REQUIRE(s.free_release);
  RingTarget target;
  double t = 1500 * kTc;
  // A new load: the rotor reaches the concentric ring's wall: switch-on within one sample.
  TrajectoryMeasurement y;
  y.r_r = orbit(p.delta0 - 0.5 * p.contact_tolerance, 100.0, t);
  trajectory_update(p, kTc, t, y, s, target);
  CHECK(s.phase == Phase::kApproach);
  CHECK(s.activations == 2);
  CHECK_FALSE(s.free_release);
  // The latch is cleared by r < r_release for t_release: then r_limit switches on again.
  TrajectoryState s2 = catch_then_free_orbit(p, 0.25e-3, 1500);
  for (int k = 0; k < 100; ++k) {  // 0.02 s > t_release at 0.05 mm
    t += kTc;
    y.r_r = orbit(0.05e-3, 100.0, t);
    trajectory_update(p, kTc, t, y, s2, target);
  }
  CHECK_FALSE(s2.free_release);
  t += kTc;
  y.r_r = orbit(0.2e-3, 100.0, t);
  trajectory_update(p, kTc, t, y, s2, target);
  CHECK(s2.phase == Phase::kApproach);
}

TEST_CASE("(C21b) the ring target moves at most v_target_max T_c per sample",
          "[controller][trajectory]") {
  // A rotor that passes through the centre (a straight line through the origin, as the free
  // orbit after a blow): phi flips by pi and the unlimited target jumps across the bearing; with
  // v_target_max it slews, and its velocity is that of the limited path.
  TrajectoryParams p = params();
  p.v_target_max = 0.02;
  TrajectoryState s, s_free;
  RingTarget target, free_target;
  TrajectoryParams p_free = params();
  double largest_step = 0.0, largest_free_step = 0.0;
  Eigen::Vector2d previous = Eigen::Vector2d::Zero(), previous_free = Eigen::Vector2d::Zero();
  int clamped = 0;
  for (int k = 0; k < 500; ++k) {
    const double t = k * kTc;
    TrajectoryMeasurement y;
    y.r_r = Eigen::Vector2d(0.25e-3 * std::sin(2.0 * M_PI * 24.0 * t), 1e-6);
    trajectory_update(p, kTc, t, y, s, target);
    trajectory_update(p_free, kTc, t, y, s_free, free_target);
    if (k > 0) {
      largest_step = std::max(largest_step, (target.r - previous).norm());
      largest_free_step = std::max(largest_free_step, (free_target.r - previous_free).norm());
      if (s.clamped_speed) {
        ++clamped;
        CHECK((target.v * kTc - (target.r - previous)).norm() < 1e-15);
      }
    }
    previous = target.r;
    previous_free = free_target.r;
  }
  CHECK(s.activations >= 1);
  CHECK(largest_step <= 0.02 * kTc * (1.0 + 1e-12));
  CHECK(clamped > 0);
  CHECK(largest_free_step > 10.0 * 0.02 * kTc);  // unlimited, the target jumps
  p.v_target_max = 0.0;
  CHECK_THROWS_WITH(validate(p, "cascade"), Catch::Contains("v_target_max"));
}
