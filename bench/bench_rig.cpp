// Whole-run timings of the 12 mm rig scenarios (issue 7, target 1): the uncontrolled
// backward-whirl case and its controlled twin [T 4.2.2], 1.0 s undisturbed + 1.0 s with the
// arising load, output every 1e-4 s (HDF5 written to a temporary file, as `rubsim run` does), the
// cascade at 5 kHz. For each step dt in the list: wall time (median of `repeats` runs), peak and
// mean contact force after the load, and their deviation from the run at dt / 4 (the step is
// converged where both are within 2 %).
//
//   bench_rig [t_end] [repeats] [dt ...]        defaults: 2.0 s, 3 runs, dt = 1e-4 5e-5
//   bench_rig 2.0 3 1e-4 5e-5                    the figures of docs/benchmarks.md
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/controlled_scenarios.h"
#include "rotor/rub_scenarios.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

struct Figures {
  double wall = 0.0, peak = 0.0, mean = 0.0;
  long steps = 0;
  double iterations = 0.0;  ///< solver iterations per step
};

Figures run_once(bool controlled, double dt, double t_end, const std::string& path) {
  RubScenarioOptions so;
  so.t_load = 1.0;
  so.t_end = t_end;
  so.dt = dt;
  so.output_interval = std::max(dt, 1e-4);
  const auto kind = RubScenarioKind::kRig12SynchronousLoad500rpm;
  ControlledRubScenario c;
  RubScenario u;
  const RubScenario* sc = nullptr;
  if (controlled) {
    c = make_controlled_rub_scenario(kind, so);
    sc = &c.scenario;
  } else {
    u = make_rub_scenario(kind, so);
    sc = &u;
  }
  const Model& model = sc->rig.model;
  Data data = make_data(model);
  Figures f;
  double sum = 0.0;
  long n = 0;
  RunOptions ro;
  ro.output_path = path;
  const int contact = sc->recipe.contacts.front();
  const int row = model.contact_row[static_cast<size_t>(contact)];
  ro.observer = [&](const Model& m, const Data& d) {
    if (d.t < sc->t_load) return;
    const double la = d.La(row) / m.options.dt;
    f.peak = std::max(f.peak, la);
    sum += la;
    ++n;
  };
  const auto start = std::chrono::steady_clock::now();
  const RunSummary s = simulate(model, data, ro);
  f.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  f.mean = n > 0 ? sum / static_cast<double>(n) : 0.0;
  f.steps = s.steps;
  f.iterations = static_cast<double>(s.solver_iterations) / static_cast<double>(std::max(1L, s.steps));
  return f;
}

Figures median_run(bool controlled, double dt, double t_end, int repeats, const std::string& path) {
  std::vector<Figures> runs;
  for (int r = 0; r < repeats; ++r) runs.push_back(run_once(controlled, dt, t_end, path));
  std::sort(runs.begin(), runs.end(), [](const Figures& a, const Figures& b) { return a.wall < b.wall; });
  return runs[runs.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const double t_end = argc > 1 ? std::atof(argv[1]) : 2.0;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  std::vector<double> dts;
  for (int i = 3; i < argc; ++i) dts.push_back(std::atof(argv[i]));
  if (dts.empty()) dts = {1e-4, 5e-5};
  const std::string path = "bench_rig.h5";
  std::printf("12 mm rig, 500 rpm, load at 1.0 s, t_end %.2f s, output every 1e-4 s, median of %d\n", t_end, repeats);
  std::printf("%-12s %-10s %10s %12s %10s %12s %10s %10s %10s\n", "case", "dt [s]", "wall [s]", "real-time x",
              "it/step", "peak [N]", "mean [N]", "d peak", "d mean");
  for (bool controlled : {false, true}) {
    for (double dt : dts) {
      const Figures f = median_run(controlled, dt, t_end, repeats, path);
      const Figures ref = run_once(controlled, dt / 4.0, t_end, path);
      std::printf("%-12s %-10.1e %10.3f %12.2f %10.1f %12.1f %10.1f %9.1f%% %9.1f%%\n",
                  controlled ? "controlled" : "uncontrolled", dt, f.wall, t_end / f.wall, f.iterations, f.peak, f.mean,
                  100.0 * (f.peak - ref.peak) / std::max(ref.peak, 1e-12),
                  100.0 * (f.mean - ref.mean) / std::max(ref.mean, 1e-12));
    }
  }
  std::remove(path.c_str());
  return 0;
}
