#include "controller/actuator_control.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "base/format.h"

namespace rubsim::control {

PdGains pd_gains(const PolePair& p, double T_c, GainDesign design) {
  if (!(p.a < 0.0) || !(p.b >= 0.0))
    throw std::invalid_argument("pole pair a +- j b: needs a < 0 and b >= 0 [1/s], got a = " +
                                std::to_string(p.a) + ", b = " + std::to_string(p.b));
  if (p.real && !(p.a + p.b < 0.0))
    throw std::invalid_argument("real pole pair a +- b: needs a + b < 0 [1/s] (both stable), got a = " +
                                std::to_string(p.a) + ", b = " + std::to_string(p.b));
  if (!(T_c > 0.0))
    throw std::invalid_argument("pole design: T_c must be > 0 s, got " + num(T_c) + " s");
  PdGains g;
  if (design == GainDesign::kContinuous) {
    g.k0 = p.a * p.a + (p.real ? -1.0 : 1.0) * p.b * p.b;  // (C10), (C10a)
    g.k1 = -2.0 * p.a;
    return g;
  }
  const double p1 = 2.0 * std::exp(p.a * T_c) *
                    (p.real ? std::cosh(p.b * T_c) : std::cos(p.b * T_c));  // (C11), (C10a)
  const double p0 = std::exp(2.0 * p.a * T_c);
  const double z3 = (3.0 - p1 - p0) / (1.0 + p1 + p0);
  g.k1 = 2.0 * p0 * z3 / T_c;
  g.k0 = 2.0 * (2.0 - p1 - z3 - p0 * z3) / (T_c * T_c);
  return g;
}

Eigen::Vector2d feedback_linearisation(const BearingModel& m, const std::array<PdGains, 2>& gains,
                                       const Eigen::Vector2d& q, const Eigen::Vector2d& qd,
                                       const Eigen::Vector2d& q_d, const Eigen::Vector2d& qd_d,
                                       const Eigen::Vector2d& qdd_d, bool feedforward) {
  Eigen::Vector2d v;
  for (int j = 0; j < 2; ++j) {
    const PdGains& g = gains[static_cast<size_t>(j)];
    const double ff = feedforward ? qdd_d(j) : 0.0;
    v(j) = ff - g.k1 * (qd(j) - qd_d(j)) - g.k0 * (q(j) - q_d(j));  // (C9)
  }
  return m.M * v + m.D * qd + m.C * q;  // (C8)
}

CurrentCommand current_command(const BearingModel& m, const CurrentCompensation& compensation,
                               const Eigen::Vector2d& F, const Eigen::Vector2d& x) {
  CurrentCommand c;
  for (int j = 0; j < 2; ++j) {
    double i = F(j) / m.k_i_lin + (compensation ? compensation(F(j), x(j)) : 0.0);  // (C14)
    c.saturated[static_cast<size_t>(j)] = std::abs(i) > m.i_max;
    c.i(j) = std::clamp(i, -m.i_max, m.i_max);
  }
  return c;
}

}  // namespace rubsim::control
