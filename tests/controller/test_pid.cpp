// The sampled PID kernel against the exact zero-order-hold discretisation of simple loops.
#include <catch2/catch.hpp>
#include <cmath>

#include "controller/pid.h"

using namespace rubsim;

TEST_CASE("P control of an integrator plant matches the exact ZOH recursion", "[controller][pid]") {
  // Plant y' = v with v held over each period: y_{k+1} = y_k + T_c v_k exactly, so with
  // v_k = K_P (r - y_k): y_k = r (1 - (1 - K_P T_c)^k).
  PidGains g;
  g.K_P = 500.0;
  g.T_c = 2e-4;
  PidState s;
  const double r = 1e-3;
  double y = 0.0;
  for (int k = 1; k <= 200; ++k) {
    const double v = pid_update(g, r, y, s);
    y += g.T_c * v;
    CHECK(y == Approx(r * (1.0 - std::pow(1.0 - g.K_P * g.T_c, k))).epsilon(1e-12));
  }
}

TEST_CASE("integral and derivative parts, limit and hold", "[controller][pid]") {
  PidGains g;
  g.K_I = 2.0;
  g.K_D = 0.5;
  g.T_c = 1e-3;
  PidState s;
  // Constant error 1: integral T_c k, derivative 0 after the first sample.
  double v = 0.0;
  for (int k = 1; k <= 10; ++k) v = pid_update(g, 1.0, 0.0, s);
  CHECK(v == Approx(2.0 * 10 * 1e-3));
  // Holding the integral keeps it.
  for (int k = 0; k < 5; ++k) v = pid_update(g, 1.0, 0.0, s, true);
  CHECK(s.integral == Approx(10 * 1e-3));
  // A ramp in the error gives the derivative slope.
  PidState ramp;
  PidGains d;
  d.K_D = 1.0;
  d.T_c = 1e-3;
  pid_update(d, 0.0, 0.0, ramp);
  CHECK(pid_update(d, 1e-3, 0.0, ramp) == Approx(1.0));
  g.v_max = 1e-3;
  CHECK(pid_update(g, 1e6, 0.0, s) == Approx(1e-3));
  g.T_c = 0.0;
  REQUIRE_THROWS_WITH(validate(g, "actuator 61 PID"), Catch::Matchers::Contains("T_c"));
}
