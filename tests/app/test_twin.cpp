// The run figures against an uncontrolled twin (RA4, app/rub_analysis.h): peak and mean contact
// force from t_from, the peak after the first spin revolution, the reductions, and the history
// read back from observers/rotor_phase as `rubsim run --twin` does.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "app/rotor_scenario.h"
#include "app/rub_analysis.h"
#include "engine/h5_series.h"
#include "rotor/model/rub_observer.h"
#include "rotor/rub_state.h"

using namespace rubsim;

namespace {

/// A history at 100 samples per revolution of Omega = 2 pi rad/s: no contact before t = 1 s, an
/// impact of 500 N at the first contact sample, then full annular rub at la(t) = 20 + 5 sin(...).
rotor::RubHistory synthetic(double scale) {
  rotor::RubHistory h;
  h.delta0 = 1e-3;
  const double dt = 0.01;
  for (int k = 0; k <= 400; ++k) {
    const double t = k * dt;
    h.t.push_back(t);
    h.gamma.push_back(2.0 * M_PI * t);
    const bool contact = t >= 1.0 - 1e-12;
    h.x.push_back(contact ? h.delta0 * std::cos(2.0 * M_PI * t) : 0.2e-3);
    h.y.push_back(contact ? h.delta0 * std::sin(2.0 * M_PI * t) : 0.0);
    h.contact.push_back(contact ? 1 : 0);
    const double la = !contact ? 0.0 : (k == 100 ? 500.0 : 20.0 + 5.0 * std::sin(7.0 * t));
    h.la_N.push_back(scale * la);
  }
  return h;
}

}  // namespace

TEST_CASE("twin comparison: peak, mean and peak after the first revolution from t_from (RA4)",
          "[app][rub]") {
  const rotor::RubHistory h = synthetic(1.0);
  const RunForces f = run_forces(h, 1.0);
  // Independent sums over the same samples: left rectangles over [1, 4] s.
  double impulse = 0.0, peak_late = 0.0;
  for (size_t k = 100; k + 1 < h.t.size(); ++k) impulse += h.la_N[k] * (h.t[k + 1] - h.t[k]);
  for (size_t k = 200; k < h.t.size(); ++k) peak_late = std::max(peak_late, h.la_N[k]);
  CHECK(f.samples == 301);
  CHECK(f.peak_force == 500.0);  // the impact
  CHECK(f.mean_force == Approx(impulse / 3.0).epsilon(1e-12));
  CHECK(f.peak_after_first_revolution == Approx(peak_late).epsilon(1e-12));
  CHECK(f.peak_after_first_revolution < 26.0);  // the impact left out
  CHECK_THROWS_WITH(run_forces(h, 5.0), Catch::Contains("no sample at or after"));

  const std::string text = format_twin_comparison(run_forces(synthetic(0.1), 1.0), f, "twin.h5");
  CHECK_THAT(text, Catch::Contains("(-90.0 %)"));  // every figure scaled by 0.1
  CHECK_THAT(text, Catch::Contains("twin.h5"));
  CHECK(f.row_interval == Approx(0.01));
  CHECK_THAT(text, !Catch::Contains("note:"));  // equal output intervals
  // a twin written at another output interval: its impact peaks are averages over other times
  RunForces coarse = f;
  coarse.row_interval = 0.02;
  CHECK_THAT(format_twin_comparison(f, coarse, "twin.h5"),
             Catch::Contains("note: rows every 0.01 s here, every 0.02 s in the twin"));
}

TEST_CASE("twin comparison: the history read back from observers/rotor_phase is the one written",
          "[app][rub]") {
  const std::string path = std::string(RUBSIM_TEST_OUTPUT_DIR) + "/twin_rotor_phase.h5";
  const rotor::RubHistory h = synthetic(1.0);
  {  // observers/rotor_phase as the rub-state observer writes it (rotor/model/rub_observer.h)
    H5Writer w(path);
    std::vector<std::string> labels = rotor::rotor_phase_labels();
    labels.insert(labels.begin(), "time");
    const int id = w.add_series("observers/rotor_phase", "rotor phase", labels);
    w.start_swmr();
    for (size_t k = 0; k < h.t.size(); ++k) {
      const double row[8] = {h.t[k], h.x[k], h.y[k], 0.0, 0.0, h.gamma[k], h.la_N[k],
                             static_cast<double>(h.contact[k])};
      w.append(id, row, 8);
    }
  }
  const rotor::RubHistory back = rotor_phase_from_h5(path);
  REQUIRE(back.t.size() == h.t.size());
  for (size_t k = 0; k < h.t.size(); k += 37) {
    CHECK(back.t[k] == h.t[k]);
    CHECK(back.x[k] == h.x[k]);
    CHECK(back.y[k] == h.y[k]);
    CHECK(back.la_N[k] == h.la_N[k]);
    CHECK(back.gamma[k] == Approx(h.gamma[k]).margin(1e-12));
  }
  const RunForces a = run_forces(h, 1.0), b = run_forces(back, 1.0);
  CHECK(b.peak_force == a.peak_force);
  CHECK(b.mean_force == Approx(a.mean_force).epsilon(1e-12));
  CHECK_THROWS_WITH(rotor_phase_from_h5(std::string(RUBSIM_TEST_OUTPUT_DIR) + "/no_such.h5"),
                    Catch::Contains("no_such.h5"));
}
