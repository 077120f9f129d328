#include "controller/synchronous_filter.h"

#include <cmath>
#include <stdexcept>

#include "controller/filters.h"

namespace rubsim::control {

void validate(const SynchronousFilterParams& p, const std::string& owner) {
  if (!(p.tau > 0.0 && std::isfinite(p.tau)))
    throw std::invalid_argument(owner + ": synchronous orbit filter: tau must be > 0 s, got " +
                                std::to_string(p.tau));
  if (!(p.sections >= 1 && p.sections <= SynchronousFilterParams::kMaxSections))
    throw std::invalid_argument(owner + ": synchronous orbit filter: sections must lie in 1 ... " +
                                std::to_string(SynchronousFilterParams::kMaxSections) + ", got " +
                                std::to_string(p.sections));
}

namespace {

/// z e^(j a) for z = (y, z) read as y + j z.
Eigen::Vector2d rotate(const Eigen::Vector2d& z, double a) {
  const double c = std::cos(a), s = std::sin(a);
  return Eigen::Vector2d(c * z(0) - s * z(1), s * z(0) + c * z(1));
}

}  // namespace

const Eigen::Vector2d& synchronous_filter_update(const SynchronousFilterParams& p, double T_c,
                                                 const Eigen::Vector2d& r_r, double Omega,
                                                 SynchronousFilterState& s) {
  const int n = p.sections;
  // (C26) shaft angle (trapezoidal rule on the measured speed); only its increments matter, the
  // demodulation and the remodulation use the same angle.
  if (s.started) s.theta = std::remainder(s.theta + 0.5 * T_c * (s.Omega + Omega), 2.0 * kPi);
  s.Omega = Omega;
  s.started = true;
  const Eigen::Vector2d d = rotate(r_r, -s.theta);    // demodulation
  const double c = low_pass_coefficient(T_c, p.tau);  // (C25) per section, from D = 0
  Eigen::Vector2d x = d;
  for (int i = 0; i < n; ++i) x = low_pass(c, x, s.D[static_cast<size_t>(i)]);
  const Eigen::Vector2d& D = s.D[static_cast<size_t>(n - 1)];
  const Eigen::Vector2d& D_in = n > 1 ? s.D[static_cast<size_t>(n - 2)] : d;
  const Eigen::Vector2d D_dot = (D_in - D) / p.tau;
  const Eigen::Vector2d jOmegaD(-Omega * D(1), Omega * D(0));
  s.r_1x = rotate(D, s.theta);  // remodulation
  s.r_1x_dot = rotate(jOmegaD + D_dot, s.theta);
  return s.r_1x;
}

}  // namespace rubsim::control
