// Linear bodies in the theta scheme: the iteration matrix is factorised once and the elastic part
// stays stable at a step far above its highest period; theta = 0.5 keeps the energy of a free
// linear oscillator, the unconditional stability holds for any dt.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/data.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

TEST_CASE("stiff spring chain is stable at dt >> its highest period, factorised once",
          "[engine][linear]") {
  const int n = 40;
  const double m = 0.01, k = 1e7;  // omega_max ~ 2 sqrt(k/m) = 6.3e4 rad/s
  Options o;
  o.dt = 1e-3;                      // omega_max dt ~ 63
  Model model = test::spring_chain(n, m, k, o);
  Data data = make_data(model);
  data.u.setConstant(1.0);  // excite every mode
  evaluate_frames(model, data);
  const double E0 = kinetic_energy(model, data) + potential_energy(model, data);
  double E_max = E0;
  for (int s = 0; s < 5000; ++s) {
    step(model, data);
    E_max = std::max(E_max, kinetic_energy(model, data) + potential_energy(model, data));
  }
  CHECK(data.run_stats.factorisations == 1);
  CHECK(E_max <= E0 * (1.0 + tol::kLinearEnergy));
}

TEST_CASE("single linear oscillator: theta = 0.5 conserves energy, theta = 1 damps",
          "[engine][linear]") {
  Options o;
  o.dt = 1e-3;
  for (double theta : {0.5, 1.0}) {
    o.theta = theta;
    Model model = test::spring_chain(1, 1.0, 400.0, o);  // omega = 20 rad/s
    Data data = make_data(model);
    data.q(0) = 0.01;
    const double E0 = 0.5 * 400.0 * 1e-4;
    for (int s = 0; s < 10000; ++s) step(model, data);
    const double E = 0.5 * data.u(0) * data.u(0) + 0.5 * 400.0 * data.q(0) * data.q(0);
    if (theta == 0.5)
      CHECK(E == Approx(E0).epsilon(1e-10));
    else
      CHECK(E < 0.5 * E0);
  }
}
