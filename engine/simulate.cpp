#include "engine/simulate.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "engine/output.h"
#include "engine/stages.h"
#include "engine/step.h"

namespace rubsim {

namespace {

/// (O3) without a file: the observers update their state, their rows go nowhere.
class NoRows final : public ObserverRows {
 public:
  void append(int, const double*, int) override {}
};

void observe_without_output(const Model& model, Data& data) {
  NoRows rows;
  for (size_t o = 0; o < model.observers.size(); ++o)
    if (data.observers[o]) model.observers[o]->observe(model, data, *data.observers[o], rows);
}

}  // namespace

RunSummary simulate(const Model& model, Data& data, const RunOptions& options) {
  using Clock = std::chrono::steady_clock;
  const Options& o = model.options;
  const auto start = Clock::now();
  std::unique_ptr<Output> output;
  RunSummary summary;
  evaluate_frames(model, data);
  constraint_positions(model, data, data.g_end);
  bool observers = false;  // some observer applies to the model (reads every frame)
  for (const auto& state : data.observers) observers = observers || state != nullptr;
  if (!options.output_path.empty() && model.output_every > 0) {
    output = std::make_unique<Output>(model, options.output_path);
    output->write(model, data);
    output->observe(model, data);
    ++summary.output_rows;
    summary.t_last_row = data.t;
  } else if (observers && model.output_every > 0) {
    observe_without_output(model, data);
  }
  if (options.observer) options.observer(model, data);
  reset_interval(data.interval_stats);
  const long n_steps = std::lround((o.t_end - data.t) / o.dt);
  const long flush_every = std::max(1L, std::lround(o.flush_interval / o.dt));
  long body_frames = 0;
  for (const Frame& f : model.frames) body_frames += f.body >= 0 ? 1 : 0;
  const bool all_frames = static_cast<long>(model.step_frames.size()) == body_frames;
  auto last_progress = start;
  for (long k = 1; k <= n_steps; ++k) {
    step(model, data);
    Eigen::Index fastest = 0;
    const double u_max = data.u.size() > 0 ? data.u.cwiseAbs().maxCoeff(&fastest) : 0.0;
    if (u_max > kDivergedSpeed) {  // finite, but no physical motion: a blown-up run
      std::string body = "?";
      for (const Body& b : model.bodies)
        if (fastest >= b.u_offset && fastest < b.u_offset + b.nu) body = b.name;
      std::ostringstream msg;
      msg << "the state diverged at t = " << data.t << " s (step " << k << "): |u| = " << u_max
          << " (generalised m/s or rad/s) at velocity " << fastest << " of body '" << body
          << "', above " << kDivergedSpeed << "; an explicit force too stiff for dt = " << o.dt
          << " s, or a model without a bound on its motion";
      if (output) output->flush();
      throw std::runtime_error(msg.str());
    }
    if (!data.u.allFinite() || !data.q.allFinite()) {
      std::ostringstream msg;
      msg << "state became non-finite at t = " << data.t << " s (step " << k
          << "); last solver status " << to_string(data.step_stats.solve.status) << " after "
          << data.step_stats.solve.iterations << " iterations, residual "
          << data.step_stats.solve.residual;
      if (output) output->flush();
      throw std::runtime_error(msg.str());
    }
    if (model.output_every > 0 && k % model.output_every == 0) {
      if (output) {
        output->write(model, data);
        ++summary.output_rows;
        summary.t_last_row = data.t;
      }
      // Observers may read any frame; the step evaluates only Model::step_frames.
      if ((observers || options.observer) && !all_frames) evaluate_frames(model, data);
      if (output)
        output->observe(model, data);
      else if (observers)
        observe_without_output(model, data);
      if (options.observer) options.observer(model, data);
      reset_interval(data.interval_stats);  // (S11a) the row closed the interval
    }
    if (output && k % flush_every == 0) output->flush();
    if (options.stop != nullptr && *options.stop != 0 && k < n_steps) {
      summary.interrupted = true;
      break;
    }
    if (options.progress) {
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_progress).count() >= options.progress_interval) {
        const double elapsed = std::chrono::duration<double>(now - start).count();
        const double done = static_cast<double>(k) / static_cast<double>(n_steps);
        std::fprintf(stderr, "rubsim: t = %.4f s of %.4f s (%.0f %%), %.1f s elapsed, ~%.1f s left\n",
                     data.t, o.t_end, 100.0 * done, elapsed, elapsed * (1.0 - done) / done);
        last_progress = now;
      }
    }
  }
  if (output) output->close();
  const RunStats& s = data.run_stats;
  summary.steps = s.steps;
  summary.t_end = data.t;
  summary.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  summary.solver_iterations = s.solver_iterations;
  summary.max_solver_iterations = s.max_solver_iterations;
  summary.nonconverged_steps = s.nonconverged_steps;
  summary.nonconverged_corrections = s.nonconverged_corrections;
  summary.factorisations = s.factorisations;
  summary.max_penetration = s.max_penetration;
  summary.max_joint_violation = s.max_joint_violation;
  return summary;
}

std::string format_summary(const RunSummary& s) {
  std::ostringstream out;
  out << "steps:                 " << s.steps << " (to t = " << s.t_end << " s)\n"
      << "wall time:             " << s.wall_time << " s ("
      << (s.wall_time > 0 ? s.t_end / s.wall_time : 0.0) << " simulated s per s)\n"
      << "solver iterations:     " << s.solver_iterations << " total, "
      << (s.steps > 0 ? static_cast<double>(s.solver_iterations) / s.steps : 0.0)
      << " per step, max " << s.max_solver_iterations << "\n"
      << "non-converged steps:   " << s.nonconverged_steps << " (position corrections: "
      << s.nonconverged_corrections << ")\n"
      << "factorisations:        " << s.factorisations << "\n"
      << "largest penetration:   " << s.max_penetration << " m (set-valued contacts)\n"
      << "largest joint drift:   " << s.max_joint_violation << "\n"
      << "output rows:           " << s.output_rows << "\n";
  return out.str();
}

}  // namespace rubsim
