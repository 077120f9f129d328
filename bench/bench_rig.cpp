// Whole-run timings of the 12 mm rig scenarios (issue 7, target 1) and the convergence study
// that fixes their step: the uncontrolled backward-whirl case and its controlled twin [T 4.2.2],
// 1.0 s undisturbed + 1.0 s with the arising load, output every 1e-4 s (HDF5 written to a
// temporary file, as `rubsim run` does), the cascade at 5 kHz.
//
// For each step dt: wall time (median of `repeats` runs) and the contact-force figures of the rub
// phase (from the first contact after the load), compared with one run at dt / 4:
//   mean    mean contact force over the rub phase                                   [N]
//   peakS   peak of the contact force as the rig's 5 kHz acquisition [T 3.4] sees it: the
//           force averaged over each sample period of 2e-4 s (the percussion of the period
//           over its length), over the whole rub phase                              [N]
//   peakS1  the same after the first revolution in contact ([T 4.2.2]'s "after the first
//           impact")                                                                [N]
//   peak    the largest La_N / dt of one step: at an impact this is the percussion over dt,
//           which grows without bound as dt -> 0, so it is printed, not a convergence figure
// The step is converged where mean and peakS1 are within 2 % of the run at dt / 4 (docs/benchmarks.md
// "Convergence of the rig scenarios"). peakS is printed with its deviation too; where it is set by
// the first impact (the controlled catch) it depends on where the impact falls in the sample
// period and the controller's sampling phase, and it does not settle as dt falls.
//
//   bench_rig [--t-end T] [--repeats N] [--cb MODES] [--only controlled|uncontrolled] [dt ...]
//   defaults: 2.0 s, 3 runs, full FE rotor, both cases, dt = 1e-4 5e-5
//   --cb MODES: the rotor as Craig-Bampton with MODES fixed-interface modes per plane and 2
//   torsion modes (boundary nodes: magnetic-bearing and auxiliary-bearing disks)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/model/controlled_scenarios.h"
#include "rotor/model/rub_scenarios.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

struct Settings {
  double t_end = 2.0;
  int repeats = 3;
  int cb_modes = 0;
  bool uncontrolled = true, controlled = true;
  std::vector<double> dts;
};

struct Figures {
  double wall = 0.0, mean = 0.0, peak = 0.0, peakS = 0.0, peakS1 = 0.0;
  long steps = 0;
  double iterations = 0.0;  ///< solver iterations per step
};

// One run. With `path` empty: no file, the observer at every step, for the force figures; else the
// timed run as `rubsim run` does it, output every max(dt, 1e-4) s to `path`.
Figures run_once(bool controlled, double dt, const Settings& st, const std::string& path) {
  RubScenarioOptions so;
  so.t_load = 1.0;
  so.t_end = st.t_end;
  so.dt = dt;
  so.output_interval = path.empty() ? dt : std::max(dt, 1e-4);
  so.cb_bending = st.cb_modes;
  const auto kind = RubScenarioKind::kRig12SynchronousLoad500rpm;
  const RubScenarioSpec spec = rub_scenario_spec(kind, so);
  ControlledRubScenario c;
  RubScenario u;
  const RubScenario* sc = nullptr;
  if (controlled) {
    static const ControlledScenarioOptions control;  // the examples' cascade
    c = build_controlled_rub_scenario(spec, control);
    sc = &c.scenario;
  } else {
    u = build_rub_scenario(spec);
    sc = &u;
  }
  const Model& model = sc->rig.model;
  Data data = make_data(model);
  const double revolution = 2.0 * M_PI / spec.options.Omega(so.t_load);  // constant speed
  const int row = model.contact_row[static_cast<size_t>(sc->recipe.contacts.front())];
  constexpr double kSample = 2e-4;  // the rig's acquisition period [T 3.4]
  Figures f;
  double sum = 0.0, t_first = -1.0, window = 0.0;  // window: percussion of the current sample
  long n = 0, sample = -1;
  RunOptions ro;
  ro.output_path = path;
  if (path.empty()) ro.observer = [&](const Model& m, const Data& d) {
    if (d.t < sc->t_load) return;
    const double la = d.La(row) / m.options.dt;
    if (t_first < 0.0) {
      if (la <= 0.0) return;
      t_first = d.t;
    }
    // Sample k covers (k kSample, (k + 1) kSample]; a step ending at t belongs to ceil(t / kSample) - 1.
    const long k = static_cast<long>(std::ceil(d.t / kSample - 1e-9)) - 1;
    if (k != sample) {
      if (sample >= 0) {
        const double fs = window / kSample;
        f.peakS = std::max(f.peakS, fs);
        if (static_cast<double>(sample) * kSample >= t_first + revolution) f.peakS1 = std::max(f.peakS1, fs);
      }
      sample = k;
      window = 0.0;
    }
    window += d.La(row);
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

// The force figures of an observed run with the median wall time of `repeats` timed runs.
Figures median_run(bool controlled, double dt, const Settings& st, const std::string& path) {
  std::vector<double> walls;
  for (int r = 0; r < st.repeats; ++r) walls.push_back(run_once(controlled, dt, st, path).wall);
  std::sort(walls.begin(), walls.end());
  Figures f = run_once(controlled, dt, st, "");
  f.wall = walls[walls.size() / 2];
  return f;
}

double deviation(double a, double ref) { return 100.0 * (a - ref) / std::max(std::abs(ref), 1e-12); }

[[noreturn]] void usage(const char* why) {
  std::fprintf(stderr, "bench_rig: %s\nusage: bench_rig [--t-end T] [--repeats N] [--cb MODES] "
                       "[--only controlled|uncontrolled] [dt ...]\n", why);
  std::exit(2);
}

Settings parse(int argc, char** argv) {
  Settings st;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage("an option lacks its value");
      return argv[++i];
    };
    if (!std::strcmp(a, "--t-end")) st.t_end = std::atof(value());
    else if (!std::strcmp(a, "--repeats")) st.repeats = std::atoi(value());
    else if (!std::strcmp(a, "--cb")) st.cb_modes = std::atoi(value());
    else if (!std::strcmp(a, "--only")) {
      const std::string v = value();
      if (v != "controlled" && v != "uncontrolled") usage("--only takes controlled or uncontrolled");
      st.controlled = v == "controlled";
      st.uncontrolled = v == "uncontrolled";
    } else {
      const double dt = std::atof(a);
      if (!(dt > 0.0)) usage("a step must be a positive number of seconds");
      st.dts.push_back(dt);
    }
  }
  if (st.dts.empty()) st.dts = {1e-4, 5e-5};
  if (st.repeats < 1 || !(st.t_end > 1.0) || st.cb_modes < 0) usage("bad --repeats, --t-end (> 1 s) or --cb");
  return st;
}

}  // namespace

int main(int argc, char** argv) {
  const Settings st = parse(argc, argv);
  const std::string path = "bench_rig.h5";
  std::printf("12 mm rig, 500 rpm, load at 1.0 s, t_end %.2f s, output every 1e-4 s, median of %d, rotor %s\n",
              st.t_end, st.repeats,
              st.cb_modes > 0 ? ("Craig-Bampton " + std::to_string(st.cb_modes) + " + " +
                                 std::to_string(st.cb_modes) + " + 2 modes").c_str()
                              : "full FE");
  std::printf("%-12s %-8s %8s %7s %7s %9s %9s %9s %9s %8s %8s %8s\n", "case", "dt [s]", "wall [s]", "RT x",
              "it/st", "peak [N]", "mean [N]", "peakS [N]", "peakS1[N]", "d mean", "d peakS", "d peakS1");
  for (bool controlled : {false, true}) {
    if (controlled ? !st.controlled : !st.uncontrolled) continue;
    for (double dt : st.dts) {
      const Figures f = median_run(controlled, dt, st, path);
      const Figures ref = run_once(controlled, dt / 4.0, st, "");
      std::printf("%-12s %-8.2e %8.3f %7.2f %7.1f %9.1f %9.2f %9.2f %9.2f %7.2f%% %7.2f%% %7.2f%%\n",
                  controlled ? "controlled" : "uncontrolled", dt, f.wall, st.t_end / f.wall, f.iterations, f.peak,
                  f.mean, f.peakS, f.peakS1, deviation(f.mean, ref.mean), deviation(f.peakS, ref.peakS),
                  deviation(f.peakS1, ref.peakS1));
      std::fflush(stdout);
    }
  }
  std::remove(path.c_str());
  return 0;
}
