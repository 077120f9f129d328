#include "controller/pid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "base/format.h"

namespace rubsim {

double pid_update(const PidGains& g, double reference, double measurement, PidState& s,
                  bool hold_integral) {
  const double e = reference - measurement;                        // (C1)
  if (!hold_integral) s.integral += g.T_c * e;                     // (C2)
  const double d = s.started ? (e - s.e_prev) / g.T_c : 0.0;       // (C3)
  s.e_prev = e;
  s.started = true;
  const double v = g.K_P * e + g.K_I * s.integral + g.K_D * d;     // (C4)
  return std::clamp(v, -g.v_max, g.v_max);
}

void validate(const PidGains& g, const char* owner) {
  auto fail = [&](const std::string& what) { throw std::invalid_argument(std::string(owner) + ": " + what); };
  if (!(g.T_c > 0.0)) fail("sample period T_c must be > 0 s, got " + num(g.T_c) + " s");
  if (!(g.v_max > 0.0)) fail("output limit must be > 0");
  if (!std::isfinite(g.K_P) || !std::isfinite(g.K_I) || !std::isfinite(g.K_D))
    fail("gains must be finite");
}

}  // namespace rubsim
