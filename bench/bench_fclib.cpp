// Time for prox Gauss-Seidel and for the semi-smooth Newton solver (contacts/newton_solver.h) to
// reach the Siconos accuracy (Q6) 1e-4 and 1e-8 from La = 0 on each fclib problem (issue 7: no
// slower than Siconos' NSGS, and Newton no slower than Siconos' Newton and PROX on
// spheres-in-a-box; shared/fclib/README.md).
//
//   bench_fclib [--benchmark_filter=...]      data: RUBSIM_FCLIB_DIR (environment) or the
//                                              tests/data/fclib folder of the source tree
// Counters: iterations (sweeps), error (fclib_error at exit), converged (1 or 0).
// local:N is ProxOptions::local_iterations (1: plain prox sweep, the default).
// newton: solve_newton with default NewtonOptions but tol_fclib (counters: iterations = Newton
// iterations, i.e. factorisations; line_search = merit evaluations; fallbacks = prox fallbacks).
// newton_cold: the same with a fresh NewtonWorkspace per solve, i.e. including the pattern of J
// and the symbolic analysis that a warm workspace keeps between solves of one pattern.
// The problem is read and condensed once, outside the timed loop; each timed solve starts from
// zero with a sized workspace, as Siconos' figures are for the solver call alone.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "contacts/fclib_io.h"
#include "contacts/newton_solver.h"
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

void newton_to_accuracy(benchmark::State& state, const rubsim::ContactProblem& problem, double tol,
                        bool cold) {
  rubsim::NewtonOptions options;
  options.tol_fclib = tol;
  rubsim::NewtonWorkspace work;
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  rubsim::NewtonStats stats = rubsim::solve_newton(problem, options, La, work);  // sizes work
  for (auto _ : state) {
    La.setZero();
    if (cold) {
      rubsim::NewtonWorkspace fresh;
      stats = rubsim::solve_newton(problem, options, La, fresh);
    } else {
      stats = rubsim::solve_newton(problem, options, La, work);
    }
    benchmark::DoNotOptimize(La.data());
  }
  state.counters["iterations"] = stats.iterations;
  state.counters["error"] = stats.fclib_error;
  state.counters["converged"] = stats.status == rubsim::SolveStatus::kConverged ? 1 : 0;
  state.counters["line_search"] = stats.line_search_steps;
  state.counters["fallbacks"] = stats.fallbacks;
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
      for (const bool cold : {false, true}) {
        const std::string name = std::string("fclib/") + kProblems[k].label +
                                 (tol == 1e-4 ? "/tol:1e-4" : "/tol:1e-8") +
                                 (cold ? "/newton_cold" : "/newton");
        const rubsim::ContactProblem* problem = &problems[k];
        benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
          newton_to_accuracy(state, *problem, tol, cold);
        })->Unit(benchmark::kMicrosecond);
      }
    }
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
