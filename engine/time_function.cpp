#include "engine/time_function.h"

#include "base/format.h"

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
  // prim(x): an antiderivative of f; the integral from 0 to t is prim(t) - prim(0).
  const double w = kTwoPi * frequency;
  auto prim = [&](double x) {
    switch (kind) {
      case TimeFunctionKind::kConstant: return a * x;
      case TimeFunctionKind::kStep: return a * std::max(0.0, x - t0);
      case TimeFunctionKind::kRamp:
        if (T <= 0.0) return a * std::max(0.0, x - t0);
        if (x <= t0) return 0.0;
        if (x <= t0 + T) return 0.5 * a * (x - t0) * (x - t0) / T;
        return 0.5 * a * T + a * (x - t0 - T);
      case TimeFunctionKind::kSine:
        if (x <= t0) return 0.0;
        if (w == 0.0) return a * std::sin(phase) * (x - t0);
        return a / w * (std::cos(w * t0 + phase) - std::cos(w * x + phase));
      case TimeFunctionKind::kPulse: return a * std::clamp(x - t0, 0.0, std::max(T, 0.0));
      case TimeFunctionKind::kTable: {
        // Trapezoids from the first point (constant extension before it and after the last).
        const double x0 = table_t.front();
        if (x <= x0) return table_f.front() * (x - x0);
        double sum = 0.0;
        for (size_t i = 1; i < table_t.size() && table_t[i - 1] < x; ++i) {
          const double s1 = std::min(x, table_t[i]);
          sum += 0.5 * ((*this)(table_t[i - 1]) + (*this)(s1)) * (s1 - table_t[i - 1]);
        }
        if (x > table_t.back()) sum += table_f.back() * (x - table_t.back());
        return sum;
      }
    }
    return 0.0;
  };
  return prim(t) - prim(0.0);
}

void validate(const TimeFunction& f, const std::string& owner) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(owner + ": time function '" + to_string(f.kind) + "': " + what);
  };
  if (!std::isfinite(f.a) || !std::isfinite(f.t0) || !std::isfinite(f.T) ||
      !std::isfinite(f.frequency) || !std::isfinite(f.phase))
    fail("parameters must be finite");
  if (f.kind == TimeFunctionKind::kRamp && f.T < 0.0)
    fail("duration T must be >= 0 s (0: a step), got " + num(f.T) + " s");
  if (f.kind == TimeFunctionKind::kPulse && !(f.T > 0.0))  // T = 0 would carry no impulse
    fail("duration T must be > 0 s, got " + num(f.T) + " s");
  if (f.kind == TimeFunctionKind::kSine && f.frequency < 0.0)
    fail("frequency must be >= 0 Hz, got " + num(f.frequency) + " Hz");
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
