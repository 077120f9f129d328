#include "controller/contact_force_estimate.h"

#include <Eigen/LU>
#include <stdexcept>
#include <string>

#include "controller/filters.h"

namespace rubsim::control {

void validate(const EstimatorParams& p, const std::string& owner) {
  if (!(p.cutoff >= 0.0))
    throw std::invalid_argument(owner + ": estimator cutoff must be >= 0 Hz, got " +
                                std::to_string(p.cutoff));
  if (p.sections < 0 || p.sections > kMaxEstimatorSections)
    throw std::invalid_argument(owner + ": estimator sections must lie in 0 ... " +
                                std::to_string(kMaxEstimatorSections) + ", got " +
                                std::to_string(p.sections));
}

void estimate_contact_force(const BearingModel& m, const EstimatorParams& p, double T_c,
                            const Eigen::Vector2d& q, const Eigen::Vector2d& F, EstimatorState& s) {
  if (s.samples >= 2) {
    const Eigen::Vector2d qdd = (q - 2.0 * s.q1 + s.q2) / (T_c * T_c);
    const Eigen::Vector2d qd = (q - s.q2) / (2.0 * T_c);
    const Eigen::Vector2d Q = m.M * qdd + m.D * qd + m.C * s.q1 - 0.5 * (s.F1 + F);
    s.raw = m.J.transpose().inverse() * Q;  // (C24)
    const int n = p.cutoff > 0.0 ? p.sections : 0;
    if (!s.valid)
      for (int j = 0; j < n; ++j) s.y[static_cast<size_t>(j)] = s.raw;
    const double c = low_pass_coefficient(T_c, time_constant(p.cutoff));
    Eigen::Vector2d x = s.raw;
    for (int j = 0; j < n; ++j) x = low_pass(c, x, s.y[static_cast<size_t>(j)]);  // (C25)
    s.F_c = x;
    s.valid = true;
  }
  s.q2 = s.q1;
  s.q1 = q;
  s.F1 = F;
  ++s.samples;
}

}  // namespace rubsim::control
