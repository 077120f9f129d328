// The run loop: steps from t0 to t_end, writes output rows every output_every steps (with the
// observers' rows, engine/observer.h), flushes the file every flush_interval of simulated time,
// reports progress on stderr, returns a summary. A stop request (RunOptions::stop, set by a
// signal handler) ends the run after the current step with the file flushed and closed.
#pragma once

#include <csignal>
#include <functional>
#include <limits>
#include <string>

#include "engine/data.h"
#include "engine/element.h"
#include "engine/model.h"

namespace rubsim {

struct RunOptions {
  std::string output_path;          ///< HDF5 file; empty: no file
  bool progress = false;            ///< progress lines on stderr
  double progress_interval = 2.0;   ///< wall-clock seconds between progress lines
  /// Called at t0 and after every output interval (also without a file), with the state after
  /// the step: for post-processing in memory (rub-state histories, custom observers).
  std::function<void(const Model&, const Data&)> observer;
  /// Nonzero: end the run after the current step (set asynchronously, e.g. by a SIGINT handler,
  /// app/interrupt.h). The file is flushed and closed with every row so far (and the observers'
  /// rows so far); RunSummary::interrupted says so. nullptr: no stop requests.
  const volatile std::sig_atomic_t* stop = nullptr;
};

/// Totals of a run, printed at its end.
struct RunSummary {
  long steps = 0;
  double t_end = 0.0;               ///< simulated time reached [s]
  double wall_time = 0.0;           ///< [s]
  long solver_iterations = 0;
  int max_solver_iterations = 0;
  long nonconverged_steps = 0;
  long nonconverged_corrections = 0;
  long factorisations = 0;
  double max_penetration = 0.0;     ///< [m]
  double max_joint_violation = 0.0; ///< [m or rad]
  long output_rows = 0;
  bool interrupted = false;         ///< ended by RunOptions::stop before t_end
  /// Time of the last output row [s] (the file is complete up to it); NaN without rows.
  double t_last_row = std::numeric_limits<double>::quiet_NaN();
};

/// Runs the model from data's state to model.options.t_end. Throws SolverError (kStop policy),
/// std::runtime_error for output trouble, and a std::runtime_error naming the time if the state
/// becomes non-finite or a speed exceeds kDivergedSpeed (naming the body).
/// A generalised speed above this [m/s or rad/s] is no motion but a blown-up run: simulate stops
/// with the time, the body and the value (as for a non-finite state).
inline constexpr double kDivergedSpeed = 1e12;

RunSummary simulate(const Model& model, Data& data, const RunOptions& options);

/// The closing summary as a few human-readable lines.
std::string format_summary(const RunSummary& summary);

}  // namespace rubsim
