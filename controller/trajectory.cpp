#include "controller/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "base/format.h"
#include "controller/filters.h"

namespace rubsim::control {

const char* to_string(Phase phase) {
  switch (phase) {
    case Phase::kInactive:
      return "inactive";
    case Phase::kApproach:
      return "approach";
    case Phase::kContact:
      return "contact";
    case Phase::kRelease:
      return "release";
  }
  return "?";
}

void validate(const TrajectoryParams& p, const std::string& owner) {
  auto fail = [&](const std::string& what, double v) {
    throw std::invalid_argument(owner + ": " + what + ", got " + num(v));
  };
  if (!(p.delta0 > 0.0)) fail("clearance delta0 must be > 0 m", p.delta0);
  if (!(p.r_limit > 0.0 && p.r_limit < p.delta0))
    fail("r_limit must lie in (0, delta0) m", p.r_limit);
  if (!(p.r_release >= 0.0 && p.r_release <= p.r_limit))
    fail("r_release must lie in [0, r_limit] m", p.r_release);
  if (!(p.t_release >= 0.0)) fail("t_release must be >= 0 s", p.t_release);
  if (!(p.A > 0.0)) fail("approach speed A must be > 0 m/s", p.A);
  if (!std::isfinite(p.alpha)) fail("alpha must be finite [1/m]", p.alpha);
  if (!(p.f_perm >= 0.0)) fail("target contact force f_perm must be >= 0 N", p.f_perm);
  if (!(p.k_perm > 0.0)) fail("conversion coefficient k_perm must be > 0 N/m", p.k_perm);
  if (!(p.contact_tolerance >= 0.0)) fail("contact_tolerance must be >= 0 m", p.contact_tolerance);
  if (!(p.latency >= 0.0)) fail("latency factor l must be >= 0", p.latency);
  if (!(p.tau_rate >= 0.0)) fail("tau_rate must be >= 0 s", p.tau_rate);
  if (!(p.v_return > 0.0)) fail("v_return must be > 0 m/s", p.v_return);
  if (!(p.r_a_max > 0.0)) fail("r_a_max must be > 0 m", p.r_a_max);
  if (!(p.rate_min_radius >= 0.0)) fail("rate_min_radius must be >= 0 m", p.rate_min_radius);
  if (!(p.target_rate_min <= 0.0 && p.target_rate_max >= 0.0))
    fail("target rate bounds must satisfy target_rate_min <= 0 <= target_rate_max [rad/s]",
         p.target_rate_min > 0.0 ? p.target_rate_min : p.target_rate_max);
  if (!(p.t_free >= 0.0)) fail("free-orbit release time t_free must be >= 0 s", p.t_free);
  if (std::isfinite(p.t_free) &&
      !(p.r_free >= p.r_limit && p.r_free <= p.delta0 - p.contact_tolerance))
    fail("free-orbit release radius r_free must lie in [r_limit, delta0 - contact_tolerance] m",
         p.r_free);
  if (!(p.v_target_max > 0.0)) fail("target speed limit v_target_max must be > 0 m/s", p.v_target_max);
}

namespace {

/// Moves x towards x_target by at most step >= 0; returns the change.
double move_towards(double& x, double x_target, double step) {
  const double dx = std::clamp(x_target - x, -step, step);
  x += dx;
  return dx;
}

}  // namespace

void trajectory_update(const TrajectoryParams& p, double T_c, double t,
                       const TrajectoryMeasurement& y, TrajectoryState& s, RingTarget& target) {
  // (C15) measured polar coordinates and filtered rates.
  s.r = y.r_r.norm();
  s.phi = std::atan2(y.r_r(1), y.r_r(0));
  s.r_N = (y.r_r - y.r_a).norm();
  const double c = low_pass_coefficient(T_c, p.tau_rate);
  if (s.started) {
    const double r_prev = s.r_r_prev.norm();
    low_pass(c, (s.r - r_prev) / T_c, s.r_dot);
    if (s.r > p.rate_min_radius && r_prev > p.rate_min_radius) {
      const double cross = s.r_r_prev(0) * y.r_r(1) - s.r_r_prev(1) * y.r_r(0);
      low_pass(c, std::atan2(cross, s.r_r_prev.dot(y.r_r)) / T_c, s.phi_dot_filtered);
    }
  }
  s.started = true;
  s.r_r_prev = y.r_r;
  s.phi_dot = p.orbit_rate_from_shaft_speed ? y.Omega : s.phi_dot_filtered;
  // (C16) latency compensation.
  s.r_c = s.r + p.latency * T_c * s.r_dot;
  s.phi_c = s.phi + p.latency * T_c * s.phi_dot;

  // (C17) phase transitions (at most one per sample, taken on this sample's measurement).
  if (s.r < p.r_release) {
    if (std::isnan(s.below_since)) s.below_since = t;
  } else {
    s.below_since = std::numeric_limits<double>::quiet_NaN();
  }
  const bool released = !std::isnan(s.below_since) && t - s.below_since >= p.t_release;
  // (C17a) free orbit: in phase 2, no contact and the rotor inside r_free.
  if (s.phase == Phase::kContact && s.r < p.r_free && p.delta0 - s.r_N > p.contact_tolerance) {
    if (std::isnan(s.free_since)) s.free_since = t;
  } else {
    s.free_since = std::numeric_limits<double>::quiet_NaN();
  }
  const bool free_orbit = !std::isnan(s.free_since) && t - s.free_since >= p.t_free;
  if (released) s.free_release = false;
  // (C17), (C17a): switch-on; after a free-orbit release only at the concentric ring's wall.
  const bool switch_on = s.r > (s.free_release ? p.delta0 - p.contact_tolerance : p.r_limit);
  auto activate = [&] {
    s.free_release = false;
    s.phase = Phase::kApproach;
    s.phi_a = s.phi_c;
    s.r_Nd = s.r_N;
    s.t_on = t;
    ++s.activations;
  };
  switch (s.phase) {
    case Phase::kInactive:
      if (switch_on) activate();
      break;
    case Phase::kApproach:
      if (released)
        s.phase = Phase::kRelease;
      else if (p.delta0 - s.r_N <= p.contact_tolerance)
        s.phase = Phase::kContact;
      break;
    case Phase::kContact:
      if (released) {
        s.phase = Phase::kRelease;
      } else if (free_orbit) {
        s.phase = Phase::kRelease;
        s.free_release = true;
        ++s.free_releases;
      }
      break;
    case Phase::kRelease:
      if (switch_on) activate();
      break;
  }

  // (C18)-(C22) target radius rho and its rate.
  s.clamped_gap = false;
  s.clamped_radius = false;
  double rho_dot = 0.0;
  switch (s.phase) {
    case Phase::kInactive:
      s.rho = 0.0;
      s.r_Nd = s.r_N;
      break;
    case Phase::kApproach:
    case Phase::kContact: {
      const double v_pmax = p.A * std::exp(p.alpha * s.r_c);                        // (C18)
      const double r_Nd_perm = p.delta0 + p.f_perm / p.k_perm;                      // (C19)
      const double r_Nd_dot = move_towards(s.r_Nd, r_Nd_perm, v_pmax * T_c) / T_c;  // (C18)
      s.rho = s.r_c - s.r_Nd;                                                       // (C20)
      rho_dot =
          (s.phase == Phase::kContact && !p.contact_radial_feedforward ? 0.0 : s.r_dot) - r_Nd_dot;
      break;
    }
    case Phase::kRelease:
      rho_dot = move_towards(s.rho, 0.0, p.v_return * T_c) / T_c;  // (C22)
      s.r_Nd = s.r_c - s.rho;
      if (s.rho == 0.0) {
        s.phase = Phase::kInactive;
        s.t_off = t;
      }
      break;
  }
  // (C20a) direction of the target.
  if (s.phase == Phase::kInactive) {
    s.phi_a = s.phi_c;
    s.phi_a_dot = s.phi_dot;
  } else {
    const double lo = p.target_rate_min * T_c, hi = p.target_rate_max * T_c;
    const double d = std::remainder(s.phi_c - s.phi_a, 2.0 * M_PI);
    const double step = std::clamp(d, lo, hi);
    if (step == d) {  // within the bounds: the measured direction itself
      s.phi_a = s.phi_c;
      s.phi_a_dot = std::clamp(s.phi_dot, p.target_rate_min, p.target_rate_max);
    } else {
      s.phi_a = std::remainder(s.phi_a + step, 2.0 * M_PI);
      s.phi_a_dot = step / T_c;
    }
  }
  const double rho_min = std::max(-p.r_a_max, p.r_release - p.delta0);
  // (C21a) yield compensation: the bound pulled in by the ring's yield under the rotor's push
  // (in contact only; never below rho_min).
  const Eigen::Vector2d e_r(std::cos(s.phi_a), std::sin(s.phi_a));
  s.rho_max = 0.0;
  if (p.yield_compensation && s.phase == Phase::kContact)
    s.rho_max = std::max(rho_min, -std::max(0.0, y.r_yield.dot(e_r)));
  if (s.rho > s.rho_max) {  // (C21)
    s.rho = s.rho_max;
    rho_dot = 0.0;
    s.clamped_gap = true;
  } else if (s.rho < rho_min) {
    s.rho = rho_min;
    rho_dot = 0.0;
    s.clamped_radius = true;
  }

  // (C20) target and its derivatives.
  const Eigen::Vector2d e(std::cos(s.phi_a), std::sin(s.phi_a)), e_t(-e(1), e(0));
  const double w = s.phi_a_dot;
  target.r = s.rho * e;
  target.v = rho_dot * e + s.rho * w * e_t;
  target.a = -s.rho * w * w * e + 2.0 * rho_dot * w * e_t;
  // (C21b) the ring target moves at most v_target_max per second.
  s.clamped_speed = false;
  if (std::isfinite(p.v_target_max)) {
    const Eigen::Vector2d step = target.r - s.target_prev;
    const double max_step = p.v_target_max * T_c;
    if (s.target_started && step.norm() > max_step) {
      target.r = s.target_prev + step * (max_step / step.norm());
      target.v = (target.r - s.target_prev) / T_c;
      target.a.setZero();
      s.clamped_speed = true;
    }
    s.target_prev = target.r;
    s.target_started = true;
  }
}

}  // namespace rubsim::control
