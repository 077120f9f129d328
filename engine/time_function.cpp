#include "engine/time_function.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rubsim {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

double TimeFunction::operator()(double t) const {
  switch (kind) {
    case TimeFunctionKind::kConstant: return a;                                       // (F1)
    case TimeFunctionKind::kStep: return t >= t0 ? a : 0.0;                           // (F2)
    case TimeFunctionKind::kRamp:                                                     // (F3)
      return T > 0.0 ? a * std::clamp((t - t0) / T, 0.0, 1.0) : (t >= t0 ? a : 0.0);
    case TimeFunctionKind::kSine:                                                     // (F4)
      return t >= t0 ? a * std::sin(kTwoPi * frequency * t + phase) : 0.0;
    case TimeFunctionKind::kPulse: return (t >= t0 && t < t0 + T) ? a : 0.0;          // (F5)
    case TimeFunctionKind::kTable: {                                                  // (F6)
      if (t <= table_t.front()) return table_f.front();
      if (t >= table_t.back()) return table_f.back();
      const auto it = std::upper_bound(table_t.begin(), table_t.end(), t);
      const size_t i = static_cast<size_t>(it - table_t.begin());
      const double s = (t - table_t[i - 1]) / (table_t[i] - table_t[i - 1]);
      return table_f[i - 1] + s * (table_f[i] - table_f[i - 1]);
    }
  }
  return 0.0;
}

double TimeFunction::derivative(double t) const {
  switch (kind) {
    case TimeFunctionKind::kConstant:
    case TimeFunctionKind::kStep:
    case TimeFunctionKind::kPulse: return 0.0;
    case TimeFunctionKind::kRamp: return (T > 0.0 && t >= t0 && t < t0 + T) ? a / T : 0.0;
    case TimeFunctionKind::kSine:
      return t >= t0 ? a * kTwoPi * frequency * std::cos(kTwoPi * frequency * t + phase) : 0.0;
    case TimeFunctionKind::kTable: {
      if (t <= table_t.front() || t >= table_t.back()) return 0.0;
      const auto it = std::upper_bound(table_t.begin(), table_t.end(), t);
      const size_t i = static_cast<size_t>(it - table_t.begin());
      return (table_f[i] - table_f[i - 1]) / (table_t[i] - table_t[i - 1]);
    }
  }
  return 0.0;
}

double TimeFunction::integral(double t) const {
  switch (kind) {
    case TimeFunctionKind::kConstant: return a * t;
    case TimeFunctionKind::kStep: return t > t0 ? a * (t - std::max(t0, 0.0)) : 0.0;
    case TimeFunctionKind::kRamp: {
      if (T <= 0.0) return t > t0 ? a * (t - t0) : 0.0;
      if (t <= t0) return 0.0;
      if (t <= t0 + T) return 0.5 * a * (t - t0) * (t - t0) / T;
      return 0.5 * a * T + a * (t - t0 - T);
    }
    case TimeFunctionKind::kSine: {
      if (t <= t0 || frequency == 0.0) return t > t0 ? a * std::sin(phase) * (t - t0) : 0.0;
      const double w = kTwoPi * frequency;
      return a / w * (std::cos(w * t0 + phase) - std::cos(w * t + phase));
    }
    case TimeFunctionKind::kPulse:
      return a * std::max(0.0, std::min(t, t0 + T) - std::max(t0, 0.0)) * (t > t0 ? 1.0 : 0.0);
    case TimeFunctionKind::kTable: {
      // Trapezoids from 0 (constant extension before the first point).
      double sum = 0.0, s_prev = 0.0, f_prev = (*this)(0.0);
      auto add = [&](double s) {
        const double f = (*this)(s);
        sum += 0.5 * (f + f_prev) * (s - s_prev);
        s_prev = s;
        f_prev = f;
      };
      for (double ti : table_t)
        if (ti > 0.0 && ti < t) add(ti);
      add(t);
      return sum;
    }
  }
  return 0.0;
}

void validate(const TimeFunction& f, const std::string& owner) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(owner + ": time function '" + to_string(f.kind) + "': " + what);
  };
  if (!std::isfinite(f.a) || !std::isfinite(f.t0) || !std::isfinite(f.T) ||
      !std::isfinite(f.frequency) || !std::isfinite(f.phase))
    fail("parameters must be finite");
  if ((f.kind == TimeFunctionKind::kPulse || f.kind == TimeFunctionKind::kRamp) && f.T < 0.0)
    fail("duration T must be >= 0 s, got " + std::to_string(f.T) + " s");
  if (f.kind == TimeFunctionKind::kSine && f.frequency < 0.0)
    fail("frequency must be >= 0 Hz, got " + std::to_string(f.frequency) + " Hz");
  if (f.kind == TimeFunctionKind::kTable) {
    if (f.table_t.size() < 2 || f.table_t.size() != f.table_f.size())
      fail("table needs >= 2 points and as many values as times");
    for (size_t i = 1; i < f.table_t.size(); ++i)
      if (!(f.table_t[i] > f.table_t[i - 1])) fail("table times must be strictly increasing");
  }
}

const char* to_string(TimeFunctionKind kind) {
  switch (kind) {
    case TimeFunctionKind::kConstant: return "constant";
    case TimeFunctionKind::kStep: return "step";
    case TimeFunctionKind::kRamp: return "ramp";
    case TimeFunctionKind::kSine: return "sine";
    case TimeFunctionKind::kPulse: return "pulse";
    case TimeFunctionKind::kTable: return "table";
  }
  return "?";
}

}  // namespace rubsim
