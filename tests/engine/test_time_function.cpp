// Time functions: derivative against central differences, integral against quadrature.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/time_function.h"

using namespace rubsim;

TEST_CASE("time functions: derivative and integral are consistent with f", "[engine][time]") {
  std::vector<TimeFunction> fs(6);
  fs[0].kind = TimeFunctionKind::kConstant;
  fs[0].a = 2.0;
  fs[1].kind = TimeFunctionKind::kStep;
  fs[1].t0 = -0.3;
  fs[2].kind = TimeFunctionKind::kRamp;
  fs[2].t0 = -0.2;
  fs[2].T = 0.7;
  fs[2].a = 3.0;
  fs[3].kind = TimeFunctionKind::kSine;
  fs[3].a = 1.5;
  fs[3].frequency = 2.0;
  fs[3].phase = 0.4;
  fs[3].t0 = 0.1;
  fs[4].kind = TimeFunctionKind::kPulse;
  fs[4].t0 = 0.25;
  fs[4].T = 0.1;
  fs[5].kind = TimeFunctionKind::kTable;
  fs[5].table_t = {-0.5, 0.2, 0.6, 1.0};
  fs[5].table_f = {1.0, 3.0, -1.0, 0.5};
  for (const TimeFunction& f : fs) {
    CAPTURE(to_string(f.kind));
    validate(f, "test");
    // integral from 0 to t by the midpoint rule on a fine grid
    double quad = 0.0;
    const int n = 200000;
    const double T = 1.3, h = T / n;
    for (int i = 0; i < n; ++i) quad += f((i + 0.5) * h) * h;
    CHECK(f.integral(T) == Approx(quad).margin(1e-5));
    for (double t : {0.05, 0.33, 0.77, 1.2}) {
      const double e = 1e-6;
      CHECK(f.derivative(t) == Approx((f(t + e) - f(t - e)) / (2 * e)).margin(1e-5));
    }
  }
  TimeFunction bad;
  bad.kind = TimeFunctionKind::kTable;
  bad.table_t = {0.0, 0.0};
  bad.table_f = {1.0, 2.0};
  REQUIRE_THROWS_WITH(validate(bad, "load 'push'"), Catch::Matchers::Contains("push") &&
                                                        Catch::Matchers::Contains("increasing"));
}
