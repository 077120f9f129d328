// Time for prox Gauss-Seidel to reach the Siconos accuracy (Q6) 1e-4 and 1e-8 from La = 0 on
// each fclib problem (issue 7: no slower than Siconos' NSGS, shared/fclib/README.md).
//
//   bench_fclib [--benchmark_filter=...]      data: RUBSIM_FCLIB_DIR (environment) or the
//                                              tests/data/fclib folder of the source tree
// Counters: iterations (sweeps), error (fclib_error at exit), converged (1 or 0).
// local:N is ProxOptions::local_iterations (1: plain prox sweep, the default).
// The problem is read and condensed once, outside the timed loop; each timed solve starts from
// zero with a sized workspace, as Siconos' figures are for the solver call alone.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "contacts/fclib_io.h"
#include "contacts/prox_solver.h"

namespace {

struct Problem {
  const char* label;
  const char* file;
};

const std::vector<Problem> kProblems = {
    {"CubeH8", "CubeH8.hdf5"},
    {"LMGC_GFCP00046", "LMGC_GlobalFrictionContactProblem00046.hdf5"},
    {"LMGC_100_PR_PerioBox", "LMGC_100_PR_PerioBox-i00361-60-03000.hdf5"},
    {"Box_Stacks", "Box_Stacks-i0122-82-5.hdf5"},
    {"Capsules", "Capsules-i125-1213.hdf5"},
    {"Spheres", "Spheres-i099-356-679.hdf5"},
    {"spheres-in-a-box", "spheres-in-a-box-98-i10000-256-10.hdf5"},
};

std::string data_dir() {
  const char* env = std::getenv("RUBSIM_FCLIB_DIR");
  return env ? env : RUBSIM_FCLIB_DIR;
}

void solve_to_accuracy(benchmark::State& state, const rubsim::ContactProblem& problem, double tol,
                       int local_iterations, int max_iterations) {
  rubsim::ProxOptions options;
  options.tol_fclib = tol;
  options.local_iterations = local_iterations;
  options.max_iterations = max_iterations;
  rubsim::ProxWorkspace work;
  work.resize(problem.rows());
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  rubsim::SolveStats stats;
  for (auto _ : state) {
    La.setZero();
    stats = rubsim::solve_prox(problem, options, La, work);
    benchmark::DoNotOptimize(La.data());
  }
  state.counters["iterations"] = stats.iterations;
  state.counters["error"] = stats.fclib_error;
  state.counters["converged"] = stats.status == rubsim::SolveStatus::kConverged ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::vector<rubsim::ContactProblem> problems;
  problems.reserve(kProblems.size());
  for (const Problem& p : kProblems) {
    problems.push_back(rubsim::read_fclib_problem(data_dir() + "/" + p.file));
  }
  for (std::size_t k = 0; k < kProblems.size(); ++k) {
    for (const double tol : {1e-4, 1e-8}) {
      for (const int local : {1, 10}) {
        const std::string name = std::string("fclib/") + kProblems[k].label +
                                 (tol == 1e-4 ? "/tol:1e-4" : "/tol:1e-8") +
                                 "/local:" + std::to_string(local);
        const int max_iterations = 100000;  // Siconos' cap in the reference figures
        const rubsim::ContactProblem* problem = &problems[k];
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
          solve_to_accuracy(state, *problem, tol, local, max_iterations);
        })->Unit(benchmark::kMicrosecond);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
