// Steps per second of the time stepper on contact-rich models (issue 2's core benchmark):
// a column of 50 resting balls (50 frictional contacts, one Gauss-Seidel-coupled chain) and a
// chain of 20 links on revolute joints falling onto the floor (20 joints + 20 contacts); and the
// per-step fixed cost on the 2-DOF Jeffcott rotor rubbing in a ring (BM_JeffcottRub).
// Run: build/bench/bench_step --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/step.h"
#include "tests/support/models.h"

using namespace rubsim;

namespace {

void run_steps(benchmark::State& state, const Model& model, int warmup) {
  Data data = make_data(model);
  for (int k = 0; k < warmup; ++k) step(model, data);
  long iterations = 0, steps = 0;
  for (auto _ : state) {
    step(model, data);
    iterations += data.step_stats.solve.iterations;
    ++steps;
  }
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["prox it/step"] = static_cast<double>(iterations) / static_cast<double>(steps);
  state.counters["active"] = data.step_stats.active_contacts;
}

void BM_BallColumn50(benchmark::State& state) {
  Options o;
  o.dt = 1e-3;
  o.prox.max_iterations = 100000;
  o.prox.tol_La = o.prox.tol_residual = 1e-8;
  const Model model = test::ball_column(50, 0.3, o);
  run_steps(state, model, 100);
}
BENCHMARK(BM_BallColumn50);

void BM_LinkChain20(benchmark::State& state) {
  Options o;
  o.dt = 1e-4;
  o.prox.tol_La = o.prox.tol_residual = 1e-8;
  const Model model = test::link_chain(20, 0.3, o);
  run_steps(state, model, 2000);
}
BENCHMARK(BM_LinkChain20);

// The per-step fixed cost on a tiny model (decision 0005): the Jeffcott rotor of the Siconos peer
// case (C3), forward synchronous full annular rub (bench/siconos/peer_cases.h): one spinning
// 2-DOF linear body, one frictional circle-in-circle contact, a load rotating with the spin.
void BM_JeffcottRub(benchmark::State& state) {
  Options o;
  o.dt = 1e-4;
  o.output_interval = 0.0;
  o.prox.tol_fclib = 1e-8;  // as bench_siconos
  const Model model = test::jeffcott_ring(o);
  run_steps(state, model, 1000);
}
BENCHMARK(BM_JeffcottRub);

}  // namespace

BENCHMARK_MAIN();
