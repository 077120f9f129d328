// Scalar functions of time that shape loads and prescribed motions.
//
//   (F1) constant   f(t) = a
//   (F2) step       f(t) = a for t >= t0, else 0
//   (F3) ramp       f(t) = a * clamp((t - t0) / T, 0, 1)
//   (F4) sine       f(t) = a * sin(2 pi f t + phase) for t >= t0, else 0
//   (F5) pulse      f(t) = a for t0 <= t < t0 + T, else 0
//   (F6) table      piecewise-linear through (t_i, f_i), constant outside
#pragma once

#include <string>
#include <vector>

namespace rubsim {

enum class TimeFunctionKind { kConstant, kStep, kRamp, kSine, kPulse, kTable };

struct TimeFunction {
  TimeFunctionKind kind = TimeFunctionKind::kConstant;
  double a = 1.0;          ///< amplitude [unit of the shaped quantity]
  double t0 = 0.0;         ///< switch-on time [s]
  double T = 0.0;          ///< duration (ramp, pulse) [s]
  double frequency = 0.0;  ///< sine frequency [Hz]
  double phase = 0.0;      ///< sine phase [rad]
  std::vector<double> table_t, table_f;  ///< (F6) strictly increasing times [s] and values

  double operator()(double t) const;
  /// Integral of f from 0 to t (closed form per kind; the spin angle of a speed profile).
  double integral(double t) const;
  /// Time derivative df/dt (piecewise; 0 at the jumps of (F2), (F5)).
  double derivative(double t) const;
};

/// Throws std::invalid_argument naming `owner` if the parameters are not admissible.
void validate(const TimeFunction& f, const std::string& owner);

const char* to_string(TimeFunctionKind kind);

}  // namespace rubsim
