// Activation routine and target trajectory of the cascade [T 2.5, Figs. 2.10, 2.11]: a state
// machine on plain numbers that turns the measured rotor and ring centres into the ring target.
// Coordinates: the bearing plane (y, z) [m], origin at the undeformed rotor centre; modified
// polar coordinates (a radius may be negative) as in [T Fig. 2.11]. docs/controller.md.
//
//   (C15) r = |r_r|, phi = atan2(r_r,z, r_r,y),  r_N = |r_r - r_a|    (measured)
//         r'_k = LP[(r_k - r_{k-1}) / T_c],  phi'_k = LP[angle(r_r,k-1 -> r_r,k) / T_c]
//         (LP: the low-pass (C25) with tau_rate)
//   (C16) latency compensation [T 2.104, 2.105]:  r_c = r + l T_c r',  phi_c = phi + l T_c phi'
//   (C17) phases: 0 inactive --(r > r_limit)--> 1 approach --(delta0 - r_N <= contact_tolerance)-->
//         2 contact --(r < r_release for t_release)--> 3 release --(rho = 0)--> 0;
//         1 --(r < r_release for t_release)--> 3;  3 --(r > r_limit)--> 1.  [T 2.5]
//   (C18) approach [T 2.102]: r_Nd starts at the measured r_N and moves at v_pmax = A e^(alpha r_c)
//         towards r_Nd,perm:  r_Nd,k = r_Nd,k-1 + v_pmax T_c  (the sampled form of
//         r_N + int (v_pmax - r_N') dt)
//   (C19) contact [T 2.103]: r_Nd,perm = delta0 + f_perm / k_perm (approached at v_pmax too)
//   (C20) ring target [T 2.100, 2.101]: r_a,d = rho e(phi_c),  rho = r_c - r_Nd,
//         e = (cos phi_c, sin phi_c), e_t = (-sin phi_c, cos phi_c)
//         r'_a,d = rho' e + rho phi' e_t,  r''_a,d = -rho phi'^2 e + 2 rho' phi' e_t
//         (rho' = r' - r'_Nd, in contact -r'_Nd unless contact_radial_feedforward: then the
//         actuator loop's velocity term damps the radial motion of rotor and ring together;
//         rho'' and phi'' neglected)
//   (C20a) rate-limited direction (target_rate_min/max): phi_a follows phi_c at a rate within
//         [w_min, w_max]: phi_a,k = phi_a,k-1 + clamp(wrap(phi_c - phi_a,k-1), w_min T_c, w_max T_c),
//         phi' of (C20) is the rate of phi_a (phi' clamped to the bounds while phi_a follows);
//         phi_a = phi_c in phase 0 and at the switch-on. e, e_t of (C20), (C21a) use phi_a
//   (C21) clamp max(-r_a_max, r_release - delta0) <= rho <= 0: the ring centre lies on the ray
//         opposite the (compensated) rotor direction, so the ring wall in the rotor's direction,
//         at rho + delta0, is never farther than delta0 from the undeformed rotor centre — the
//         target never lets the rotor deflection exceed the clearance delta0 [T 2.1] (reported
//         when it acts) — and never nearer than r_release: the ring does not push the rotor below
//         the release threshold, nor through the centre (where phi would flip the target)
//   (C21a) yield compensation (in contact, option yield_compensation): the upper bound 0 of
//         (C21) becomes rho_max = max(rho_min, -max(0, y . e)), y = C_loop F_c the yield of the
//         ring under the contact-force estimate F_c (C24) of the last sample through the closed
//         actuator loop's static compliance C_loop (the cascade computes it): the target is
//         pulled back by as much as the rotor's push moves the ring, so the ring wall, not only
//         its target, stays at delta0 from the undeformed rotor centre
//   (C22) release: rho moves to 0 at v_return, still synchronised with phi_c (separates the
//         contact and returns the ring to concentric)
//   (C17a) free-orbit release (t_free finite): 2 --(r < r_free and delta0 - r_N >
//         contact_tolerance, both for t_free)--> 3: no contact and the rotor's orbit inside the
//         circle r_free < delta0 for longer than an orbit period — the load is gone (a free orbit
//         ringing down after a blow, which the concentric ring clears). Latched until r <
//         r_release for t_release; while latched the switch-on 0 -> 1, 3 -> 1 needs r > delta0 -
//         contact_tolerance (the rotor at the concentric ring's wall) instead of r > r_limit
// In phase 0 the target is the concentric position (the actuator loop keeps holding it).
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>

namespace rubsim::control {

enum class Phase : int {
  kInactive = 0,  ///< stand-by: ring concentric, rotor deflection watched
  kApproach = 1,  ///< synchronise with the orbit, close the gap at bounded relative speed
  kContact = 2,   ///< permanent contact at the target force
  kRelease = 3,   ///< separate and return to concentric
};

const char* to_string(Phase phase);

struct TrajectoryParams {
  double delta0 = 0.3e-3;            ///< radial clearance of the ring [m] [T 2.1]
  double r_limit = 0.15e-3;          ///< activation: rotor deflection above this [m] [T 2.5]
  double r_release = 0.1e-3;         ///< release: deflection below this (< r_limit: hysteresis) [m]
  double t_release = 2e-3;           ///< ... continuously for this long [s]
  double A = 5e-3;                   ///< v_pmax = A exp(alpha r_c) [m/s] [T 2.102]
  double alpha = 0.0;                ///< [1/m] [T 2.102]
  double f_perm = 20.0;              ///< target contact force in permanent contact [N] [T 2.103]
  double k_perm = 2e5;               ///< the conversion coefficient K_P of [T 2.103] [N/m]
  double contact_tolerance = 10e-6;  ///< contact taken as established when delta0 - r_N <= this [m]
  double latency = 0.0;              ///< l of [T 2.104, 2.105] [periods]: the sensors' latency plus
                                     ///< the computation delay, in periods (0: no compensation)
  double tau_rate = 1e-3;            ///< filter time constant of r' and phi' (C25) [s]
  double v_return = 5e-3;            ///< speed of the ring's return to concentric (C22) [m/s]
  double r_a_max = 0.5e-3;           ///< largest ring target radius |rho| [m]
  double rate_min_radius = 5e-6;     ///< phi' is not updated while r is below this (noise) [m]
  bool orbit_rate_from_shaft_speed = false;  ///< phi' = measured shaft speed Omega instead of (C15)
  bool contact_radial_feedforward = false;   ///< (C20): rho' includes r' in contact too
  bool yield_compensation = true;            ///< (C21a): the bound pulled back by the yield
  /// (C20a) bounds of the ring target's angular rate [rad/s] (positive: the sense of phi, the
  /// shaft's spin sense for Omega > 0); -inf / +inf (default): the target direction is phi_c
  double target_rate_min = -std::numeric_limits<double>::infinity();
  double target_rate_max = std::numeric_limits<double>::infinity();
  /// (C17a) free-orbit release: no contact and r < r_free for this long in phase 2 [s] (inf: off)
  double t_free = std::numeric_limits<double>::infinity();
  double r_free = 0.25e-3;  ///< (C17a) [m], in [r_limit, delta0 - contact_tolerance]
  /// (C21b) largest speed of the ring target [m/s] (inf: no limit)
  double v_target_max = std::numeric_limits<double>::infinity();
};

/// Throws std::invalid_argument naming `owner` and the parameter if it is not admissible.
void validate(const TrajectoryParams& params, const std::string& owner);

struct TrajectoryMeasurement {
  Eigen::Vector2d r_r = Eigen::Vector2d::Zero();  ///< rotor centre at the bearing plane [m]
  Eigen::Vector2d r_a = Eigen::Vector2d::Zero();  ///< ring centre [m]
  double Omega = 0.0;                             ///< shaft speed [rad/s]
  Eigen::Vector2d r_yield = Eigen::Vector2d::Zero();  ///< (C21a) the ring's expected yield under
                                                      ///< the estimated contact force [m]
};

/// The ring target r_a,d and its first two time derivatives (C20) [m, m/s, m/s^2].
struct RingTarget {
  Eigen::Vector2d r = Eigen::Vector2d::Zero();
  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  Eigen::Vector2d a = Eigen::Vector2d::Zero();
};

struct TrajectoryState {
  Phase phase = Phase::kInactive;
  bool started = false;
  Eigen::Vector2d r_r_prev = Eigen::Vector2d::Zero();  ///< rotor centre of the last sample [m]
  double r = 0.0, phi = 0.0;      ///< (C15) measured deflection [m], angle [rad]
  double r_dot = 0.0;             ///< filtered r' [m/s]
  double phi_dot = 0.0;           ///< orbit rate used (filtered phi' or Omega) [rad/s]
  double phi_dot_filtered = 0.0;  ///< filtered phi' of (C15) [rad/s]
  double r_c = 0.0, phi_c = 0.0;  ///< (C16) compensated [m], [rad]
  double phi_a = 0.0;             ///< (C20a) direction of the ring target [rad]
  double phi_a_dot = 0.0;         ///< (C20a) its rate [rad/s]
  double r_N = 0.0;               ///< measured |r_r - r_a| [m]
  double r_Nd = 0.0;              ///< desired r_N [m]
  double rho = 0.0;               ///< target ring radius (C20), <= rho_max [m]
  double rho_max = 0.0;           ///< upper bound of rho (C21), (C21a) [m]
  Eigen::Vector2d target_prev = Eigen::Vector2d::Zero();  ///< (C21b) the last sample's target [m]
  bool target_started = false;                            ///< (C21b) target_prev is set
  bool clamped_speed = false;  ///< (C21b) the speed limit acted at this sample
  double below_since = std::numeric_limits<double>::quiet_NaN();  ///< r < r_release since [s]
  double free_since = std::numeric_limits<double>::quiet_NaN();   ///< (C17a) free orbit since [s]
  bool free_release = false;    ///< (C17a) latch: the last release was a free-orbit release
  long free_releases = 0;       ///< (C17a) free-orbit releases so far
  bool clamped_gap = false;     ///< (C21) rho <= 0 acted at this sample
  bool clamped_radius = false;  ///< (C21) the lower bound of rho acted at this sample
  double t_on = std::numeric_limits<double>::quiet_NaN();   ///< last switch-on [s]
  double t_off = std::numeric_limits<double>::quiet_NaN();  ///< last return to phase 0 [s]
  long activations = 0;                                     ///< switch-ons so far
};

/// One sample at time t [s] with period T_c [s]: (C15)-(C22); writes the target. Allocation-free.
void trajectory_update(const TrajectoryParams& params, double T_c, double t,
                       const TrajectoryMeasurement& y, TrajectoryState& state, RingTarget& target);

}  // namespace rubsim::control
