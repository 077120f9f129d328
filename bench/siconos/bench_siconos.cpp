// Issue 7 target 2: rubsim against Siconos on the same models at the same step (peer_cases.h),
// Moreau-Jean theta = 0.5, Gauss-Seidel (rubsim prox, Siconos NSGS) at tolerance 1e-8:
//   (a) the Jeffcott rotor in a rigid clearance with Coulomb friction, both regimes,
//   (b) the 40-element finite-element shaft with one rubbing disk.
// Each engine runs the whole simulation once untimed and then `--reps` times, alternating rubsim
// and Siconos so that both see the same machine load; the table gives the medians of the stepping
// loop's wall and CPU time per simulated second (model building excluded, the first step's
// factorisation included), the ratio Siconos / rubsim, and the mean contact force of both runs.
// Run: build/bench/siconos/bench_siconos [--reps N] [--rubsim-only]
// --rubsim-only: rubsim's (a) cases alone, `--reps` times each, CPU time per step (for profiling).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "bench/siconos/peer_cases.h"

using namespace rubsim::peer;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Timing {
  std::vector<double> wall, cpu;
  double force = 0.0;
  double sweeps = 0.0;  // per step
  long unconverged = 0;
};

void row(const char* name, const Settings& s, int reps, const std::function<Trajectory()>& rubsim,
         const std::function<Trajectory()>& siconos) {
  Timing r, q;
  (void)rubsim();  // warm-up, untimed: first-call costs (page faults, lazy symbol binding)
  (void)siconos();
  for (int k = 0; k < reps; ++k) {
    for (auto [run, t] : {std::pair{&rubsim, &r}, std::pair{&siconos, &q}}) {
      const Trajectory tr = (*run)();
      t->wall.push_back(tr.seconds / s.t_end);
      t->cpu.push_back(tr.cpu_seconds / s.t_end);
      t->force = tr.force_mean;
      t->sweeps = static_cast<double>(tr.solver_iterations) / (s.t_end / s.dt);
      t->unconverged = tr.unconverged_steps;
    }
  }
  const double rw = median(r.wall), rc = median(r.cpu), qw = median(q.wall), qc = median(q.cpu);
  const char* solver = s.siconos_solver == Settings::SiconosSolver::kLemke ? "Lemke" : "NSGS";
  std::printf(
      "| %s | %s | %g | %ld | %.4g (%.4g) | %.4g (%.4g) | %.2f (%.2f) | %.6g / %.6g (%+.1e) "
      "| %.3g / %.3g | %ld / %ld |\n",
      name, solver, s.dt, std::lround(s.t_end / s.dt), rw, rc, qw, qc, qw / rw, qc / rc, r.force,
      q.force, r.force / q.force - 1.0, r.sweeps, q.sweeps, r.unconverged, q.unconverged);
  std::fflush(stdout);
}

/// rubsim's Jeffcott cases alone (no Siconos run), for profilers: CPU time per step.
void rubsim_only(int reps) {
  JeffcottCase fw = forward_rub_case(), bw = backward_whirl_case();
  for (const JeffcottCase* c : {&fw, &bw}) {
    const Record record{0, c->settings.t_end - 2.0 * 2.0 * M_PI / c->Omega};
    const double steps = c->settings.t_end / c->settings.dt;
    std::vector<double> cpu;
    double force = 0.0;
    for (int k = 0; k < reps; ++k) {
      const Trajectory tr = rubsim_jeffcott(*c, record);
      cpu.push_back(tr.cpu_seconds / steps);
      force = tr.force_mean;
    }
    std::printf("%s: %.0f steps, CPU %.4g us per step (median of %d), mean la_N %.6g N\n",
                c == &fw ? "forward rub" : "backward whirl", steps, 1e6 * median(cpu), reps, force);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  bool only_rubsim = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--reps") == 0 && i + 1 < argc) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(argv[i], "--rubsim-only") == 0) {
      only_rubsim = true;
    } else {
      std::fprintf(stderr, "usage: bench_siconos [--reps N] [--rubsim-only]\n");
      return 2;
    }
  }
  try {
    if (only_rubsim) {
      rubsim_only(reps);
      return 0;
    }
    std::printf(
        "rubsim vs Siconos %s, Moreau-Jean theta = 0.5, Gauss-Seidel / NSGS tol 1e-8, "
        "median of %d runs each\n",
        siconos_version().c_str(), reps);
    std::printf(
        "| case | Siconos solver | dt [s] | steps | rubsim wall (CPU) [s per simulated s] "
        "| Siconos wall (CPU) [s per simulated s] | ratio Siconos / rubsim, wall (CPU) | "
        "mean la_N rubsim / Siconos [N] (rel. diff.) | sweeps per step rubsim / Siconos "
        "| unconverged steps rubsim / Siconos |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n");
    using Solver = Settings::SiconosSolver;
    for (Solver solver : {Solver::kNsgs, Solver::kLemke}) {
      JeffcottCase fw = forward_rub_case(), bw = backward_whirl_case();
      ShaftCase sh;
      for (Settings* st : {&fw.settings, &bw.settings, &sh.settings}) st->siconos_solver = solver;
      const Record rf{0, fw.settings.t_end - 4.0 * 2.0 * M_PI / fw.Omega};
      const Record rb{0, bw.settings.t_end - 2.0 * 2.0 * M_PI / bw.Omega};
      const Record rs{0, sh.settings.t_end - 0.1};
      row(
          "(a) Jeffcott, forward synchronous full annular rub", fw.settings, reps,
          [&] { return rubsim_jeffcott(fw, rf); }, [&] { return siconos_jeffcott(fw, rf); });
      row(
          "(a) Jeffcott, rolling backward whirl", bw.settings, reps,
          [&] { return rubsim_jeffcott(bw, rb); }, [&] { return siconos_jeffcott(bw, rb); });
      row(
          "(b) FE shaft, 40 elements (205 DOFs), one rubbing disk", sh.settings, reps,
          [&] { return rubsim_shaft(sh, rs); }, [&] { return siconos_shaft(sh, rs); });
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_siconos: %s\n", e.what());
    return 1;
  }
  return 0;
}
