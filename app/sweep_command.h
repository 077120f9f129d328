// `rubsim sweep` and `rubsim runup` (docs/sweeps.md): the command-line side of app/sweep.h and
// app/rub_analysis.h.
//
// rubsim sweep SWEEP [-o DIR] [-j N] [--retry-failed] [--quiet]
//   Local: N worker threads take the unfinished cases one at a time; each case builds its own
//   Model (parse_scenario of its text) and Data and writes its own HDF5 file. HDF5 calls from
//   several threads are safe because Debian's libhdf5 is built thread-safe (the library
//   serialises every call behind its global lock; checked at start with H5is_library_threadsafe,
//   and without it the sweep runs one case at a time). The main thread writes the records and
//   prints the progress.
//   MPI (built with RUBSIM_WITH_MPI and started by mpirun with 2 or more ranks): rank 0 hands out
//   the cases one at a time to ranks 1..K-1, writes each finished case's record and the summary;
//   the workers run their cases and write their own case files. -j is ignored there.
//   Resumable either way: a case counts as finished once its record exists (sweep.h); a
//   restart runs only the cases without one.
//
// rubsim runup RESULT [RUNDOWN] --rub SPEC [--bin-width W] [-o CSV] [--quiet]
//   Run-up / run-down analysis (rub_analysis.h RU1-RU4) of one result file whose speed rises and
//   falls (split at the top speed) or of a run-up and a run-down file.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace rubsim {

struct SweepArgs {
  std::string sweep;
  std::string output;  ///< replaces the sweep file's `output` when not empty
  int jobs = 1;
  bool retry_failed = false;  ///< run failed cases of an earlier run again
  bool quiet = false;
};

void add_sweep_command(CLI::App& app, SweepArgs& args);

/// Runs the sweep. Returns 0 when every case is ok, 2 when the sweep finished with failed cases
/// (the summary lists them). Throws ScenarioError for a bad sweep file or output folder (exit 1),
/// std::runtime_error for trouble writing records or the summary (exit 2).
int sweep_command(const SweepArgs& args);

struct RunUpArgs {
  std::vector<std::string> files;  ///< one (up and down) or two (up, down) result files
  std::string rub;                 ///< the rub spec as a YAML map
  double bin_width = 0.0;          ///< [rad/s]; <= 0: automatic
  std::string csv;                 ///< CSV output of the revolutions; empty: none
  bool quiet = false;
};

void add_runup_command(CLI::App& app, RunUpArgs& args);

/// Runs the analysis and prints it. Throws ScenarioError for a bad --rub (exit 1),
/// std::runtime_error / std::invalid_argument for unreadable files or too short runs.
int runup_command(const RunUpArgs& args);

}  // namespace rubsim
