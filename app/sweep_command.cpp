#include "app/sweep_command.h"

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/interrupt.h"
#include "app/rub_analysis.h"
#include "app/scenario.h"
#include "app/sweep.h"

#ifdef RUBSIM_WITH_MPI
#include <mpi.h>
#endif

namespace rubsim {

namespace {

using Clock = std::chrono::steady_clock;

/// RUBSIM_SWEEP_ABORT_AFTER (sweep.h): records after which the process ends; 0: never.
long abort_after() {
  const char* v = std::getenv(kAbortAfterEnv);
  return v ? std::atol(v) : 0;
}

/// Progress lines on stderr: each finished case, the count, the elapsed and the estimated
/// remaining wall time (elapsed / cases finished in this run * cases left).
class Progress {
 public:
  Progress(std::size_t total, std::size_t todo, bool quiet)
      : total_(total), todo_(todo), quiet_(quiet), start_(Clock::now()) {}
  void finished(const SweepCase& c, const CaseResult& r, std::size_t done_total) {
    ++done_;
    if (r.status != CaseStatus::kOk) ++failed_;
    if (quiet_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const double left = elapsed / static_cast<double>(done_) * static_cast<double>(todo_ - done_);
    std::fprintf(stderr,
                 "rubsim sweep: %s (%s): %s in %.2f s%s%s; %zu of %zu cases done (%zu not ok in "
                 "this run), %.1f s elapsed, ~%.1f s left\n",
                 case_name(c.index).c_str(), c.label.c_str(), to_string(r.status), r.wall_time,
                 r.message.empty() ? "" : ": ", r.message.c_str(), done_total, total_, failed_,
                 elapsed, left);
  }

 private:
  std::size_t total_, todo_, done_ = 0, failed_ = 0;
  bool quiet_;
  Clock::time_point start_;
};

/// Cases still to run: those without a record (and, with retry_failed, the failed ones).
std::vector<int> cases_to_run(const std::vector<std::optional<CaseResult>>& records,
                              bool retry_failed) {
  std::vector<int> todo;
  for (std::size_t i = 0; i < records.size(); ++i)
    if (!records[i] || (retry_failed && records[i]->status != CaseStatus::kOk))
      todo.push_back(static_cast<int>(i));
  return todo;
}

/// The summary in case order, printed, and the exit code.
int finish(const SweepSpec& spec, const std::vector<SweepCase>& cases,
           const std::vector<std::optional<CaseResult>>& records, bool quiet) {
  std::vector<CaseResult> results;
  int failed = 0;
  for (const auto& r : records) {
    if (!r) throw std::runtime_error("sweep: a case has no record after the run");
    results.push_back(*r);
    if (r->status != CaseStatus::kOk) ++failed;
  }
  write_summary(spec, cases, results);
  if (!quiet) {
    std::cout << "sweep " << spec.path << ": " << cases.size() << " cases, " << failed
              << " not ok\n";
    for (const CaseResult& r : results) {
      std::cout << "  " << case_name(r.index) << "  "
                << cases[static_cast<std::size_t>(r.index)].label << "  " << to_string(r.status);
      if (r.has_rub)
        std::cout << "  final " << rotor::to_string(r.rub.summary.final_state) << ", peak force "
                  << r.rub.peak_force << " N";
      if (!r.message.empty()) std::cout << "  (" << r.message << ")";
      std::cout << "\n";
    }
    std::cout << "summary: " << spec.output << "/summary.csv, " << spec.output << "/summary.h5\n";
  }
  return failed == 0 ? 0 : 2;
}

/// The end of an interrupted sweep: what is recorded, how to resume; the exit code 130 / 143.
int interrupted(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                const std::vector<std::optional<CaseResult>>& records) {
  std::size_t done = 0;
  for (const auto& r : records) done += r ? 1 : 0;
  std::fprintf(stderr,
               "rubsim sweep: interrupted: %zu of %zu cases recorded in %s/cases, no summary "
               "written; run the same command again to resume\n",
               done, cases.size(), spec.output.c_str());
  return interrupt_exit_code();
}

int run_local(const SweepSpec& spec, const std::vector<SweepCase>& cases, const SweepArgs& args) {
  prepare_output(spec, cases);
  std::vector<std::optional<CaseResult>> records = read_records(spec, cases);
  const std::vector<int> todo = cases_to_run(records, args.retry_failed);
  std::size_t done_total = cases.size() - todo.size();
  int jobs = std::max(1, args.jobs);
  if (jobs > 1 && !hdf5_thread_safe()) {
    std::fprintf(stderr,
                 "rubsim sweep: the HDF5 library is not thread-safe: running one case at a "
                 "time instead of -j %d\n",
                 jobs);
    jobs = 1;
  }
  jobs = std::min<int>(jobs, static_cast<int>(std::max<std::size_t>(1, todo.size())));
  if (!args.quiet)
    std::fprintf(stderr, "rubsim sweep: %zu cases, %zu done before, %zu to run on %d thread%s\n",
                 cases.size(), done_total, todo.size(), jobs, jobs == 1 ? "" : "s");
  Progress progress(cases.size(), todo.size(), args.quiet);
  const long stop_after = abort_after();
  long recorded = 0;
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  const volatile std::sig_atomic_t* stop = install_interrupt_handlers();
  auto worker = [&]() {
    for (std::size_t i; *stop == 0 && (i = next++) < todo.size();) {
      const SweepCase& c = cases[static_cast<std::size_t>(todo[i])];
      const CaseResult r = run_case(spec, c, stop);
      if (r.status == CaseStatus::kInterrupted) return;  // no record: the case runs on resume
      std::lock_guard<std::mutex> lock(mutex);
      try {
        write_record(spec, r);
      } catch (...) {
        if (!error) error = std::current_exception();
        next = todo.size();
        return;
      }
      records[static_cast<std::size_t>(c.index)] = r;
      progress.finished(c, r, ++done_total);
      if (stop_after > 0 && ++recorded >= stop_after) {
        std::fflush(stderr);
        std::_Exit(3);  // the test hook: as if killed right after the record
      }
    }
  };
  std::vector<std::thread> threads;
  for (int k = 1; k < jobs; ++k) threads.emplace_back(worker);
  worker();
  for (std::thread& t : threads) t.join();
  if (error) std::rethrow_exception(error);
  if (*stop != 0) return interrupted(spec, cases, records);
  return finish(spec, cases, records, args.quiet);
}

#ifdef RUBSIM_WITH_MPI

constexpr int kTagResult = 1;  ///< worker -> rank 0: the last case's record text (empty first)
constexpr int kTagAssign = 2;  ///< rank 0 -> worker: the next case index, -1 to stop

/// MPI_Init_thread / MPI_Finalize around the MPI sweep.
struct MpiSession {
  MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
  }
  ~MpiSession() { MPI_Finalize(); }
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank = 0, size = 1;
};

/// True when every rank passes `ok`.
bool all_ok(bool ok) {
  int mine = ok ? 1 : 0, all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  return all == 1;
}

int run_mpi(const SweepArgs& args, const MpiSession& mpi) {
  // Every rank reads the sweep and forms the cases (the same files on every machine); rank 0
  // alone checks the output folder and the records. A failure on any rank stops all.
  std::optional<SweepSpec> spec;
  std::vector<SweepCase> cases;
  std::vector<std::optional<CaseResult>> records;
  std::exception_ptr error;
  try {
    spec = read_sweep(args.sweep, args.output);
    cases = sweep_cases(*spec);
    if (mpi.rank == 0) {
      prepare_output(*spec, cases);
      records = read_records(*spec, cases);
    }
  } catch (...) {
    error = std::current_exception();
  }
  if (!all_ok(!error)) {
    if (mpi.rank == 0 && error) std::rethrow_exception(error);
    if (mpi.rank == 0) throw std::runtime_error("sweep: another MPI rank could not read the sweep");
    return 1;  // rank 0 reports
  }
  const volatile std::sig_atomic_t* stop = install_interrupt_handlers();
  if (mpi.rank != 0) {  // worker: ask, run, report, until told to stop
    std::string message;
    while (true) {
      MPI_Send(message.data(), static_cast<int>(message.size()), MPI_CHAR, 0, kTagResult,
               MPI_COMM_WORLD);
      int index = -1;
      MPI_Recv(&index, 1, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (index < 0) return 0;
      message = encode_result(
          *spec, run_case(*spec, cases[static_cast<std::size_t>(index)], stop));
    }
  }
  // Rank 0: hand out the cases, record the results. It polls (MPI_Iprobe and a short sleep)
  // rather than block in MPI_Recv, so that it leaves its core to a worker.
  const std::vector<int> todo = cases_to_run(records, args.retry_failed);
  std::size_t done_total = cases.size() - todo.size(), next = 0;
  if (!args.quiet)
    std::fprintf(stderr,
                 "rubsim sweep: %zu cases, %zu done before, %zu to run on %d MPI worker "
                 "rank%s\n",
                 cases.size(), done_total, todo.size(), mpi.size - 1, mpi.size == 2 ? "" : "s");
  if (args.jobs > 1 && !args.quiet)
    std::fprintf(stderr, "rubsim sweep: -j %d is ignored under MPI (one case per worker rank)\n",
                 args.jobs);
  Progress progress(cases.size(), todo.size(), args.quiet);
  const long stop_after = abort_after();
  long recorded = 0;
  int running = mpi.size - 1;
  while (running > 0) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status);
    if (!flag) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    int length = 0;
    MPI_Get_count(&status, MPI_CHAR, &length);
    std::string text(static_cast<std::size_t>(length), '\0');
    MPI_Recv(text.data(), length, MPI_CHAR, status.MPI_SOURCE, kTagResult, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
    if (length > 0 && !error) {
      try {
        const CaseResult r = decode_result(
            *spec, text, "the record from MPI rank " + std::to_string(status.MPI_SOURCE));
        const SweepCase& c = cases.at(static_cast<std::size_t>(r.index));
        if (r.fingerprint != c.fingerprint)
          throw std::runtime_error("MPI rank " + std::to_string(status.MPI_SOURCE) + " ran " +
                                   case_name(r.index) +
                                   " from another scenario text (fingerprint " +
                                   "differs): do all machines see the same sweep and base files?");
        if (r.status != CaseStatus::kInterrupted) {  // an interrupted case runs on resume
          write_record(*spec, r);
          records[static_cast<std::size_t>(r.index)] = r;
          progress.finished(c, r, ++done_total);
          if (stop_after > 0 && ++recorded >= stop_after) {
            std::fflush(stderr);
            std::_Exit(3);  // the test hook: as if killed right after the record
          }
        }
      } catch (...) {
        error = std::current_exception();
      }
    }
    int index = -1;
    if (!error && *stop == 0 && next < todo.size()) index = todo[next++];
    MPI_Send(&index, 1, MPI_INT, status.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
    if (index < 0) --running;
  }
  if (error) std::rethrow_exception(error);
  if (*stop != 0) return interrupted(*spec, cases, records);
  return finish(*spec, cases, records, args.quiet);
}

#endif  // RUBSIM_WITH_MPI

/// Started by mpirun / mpiexec (Open MPI, MPICH, PMIx): then the sweep initialises MPI. A plain
/// start does not (no singleton MPI_Init).
bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

#ifndef RUBSIM_WITH_MPI
/// The number of ranks mpirun started, from its environment (1 when not known).
int mpi_world_size_from_env() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v)) return std::max(1, std::atoi(n));
  return 1;
}
#endif

}  // namespace

void add_sweep_command(CLI::App& app, SweepArgs& args) {
  CLI::App* sweep = app.add_subcommand(
      "sweep",
      "run a parameter sweep: every case of a sweep file, a summary table (resumable; "
      "under mpirun the cases are distributed over the ranks)");
  sweep->add_option("SWEEP", args.sweep, "sweep file (YAML, docs/sweeps.md)")->required();
  sweep->add_option("-o,--output", args.output,
                    "output folder (default: the sweep file's `output`, else <sweep name>_sweep "
                    "in the current directory)");
  sweep->add_option("-j,--jobs", args.jobs, "local worker threads (default 1)")
      ->check(CLI::PositiveNumber);
  sweep->add_flag("--retry-failed", args.retry_failed,
                  "run the cases that failed in an earlier run again");
  sweep->add_flag("-q,--quiet", args.quiet, "no progress lines and no summary on stdout");
}

int sweep_command(const SweepArgs& args) {
#ifndef RUBSIM_WITH_MPI
  // Without MPI every rank would run the whole sweep into the same folder.
  if (launched_by_mpi() && mpi_world_size_from_env() > 1)
    throw ScenarioError("rubsim sweep: started by mpirun with " +
                        std::to_string(mpi_world_size_from_env()) +
                        " ranks, but this rubsim was built without MPI (install libopenmpi-dev "
                        "and rebuild, or run without mpirun and use -j)");
#else
  if (launched_by_mpi()) {
    const MpiSession mpi;
    if (mpi.size > 1) return run_mpi(args, mpi);
    const SweepSpec spec = read_sweep(args.sweep, args.output);
    return run_local(spec, sweep_cases(spec), args);
  }
#endif
  const SweepSpec spec = read_sweep(args.sweep, args.output);
  return run_local(spec, sweep_cases(spec), args);
}

void add_runup_command(CLI::App& app, RunUpArgs& args) {
  CLI::App* runup = app.add_subcommand(
      "runup",
      "run-up / run-down analysis of result files: rub state and contact force over "
      "speed, jumps, hysteresis");
  runup
      ->add_option("RESULT", args.files,
                   "one result file whose speed rises and falls, or a run-up and a run-down file")
      ->required()
      ->expected(1, 2);
  runup
      ->add_option("--rub", args.rub,
                   "the rub analysis as a YAML map, e.g. '{disk_frame: disk, ring_frame: ring, "
                   "contact: rub, clearance: 1.0e-3}' (keys of a sweep file's `rub`)")
      ->required();
  runup->add_option("--bin-width", args.bin_width,
                    "speed bin of the hysteresis comparison [rad/s] (default: 1/40 of the range)");
  runup->add_option("-o,--output", args.csv, "CSV file of the revolutions of both runs");
  runup->add_flag("-q,--quiet", args.quiet, "no analysis on stdout");
}

int runup_command(const RunUpArgs& args) {
  const RubSpec spec = parse_rub_spec(args.rub, "--rub");
  RunUpOptions options;
  options.bin_width = args.bin_width;
  // The result files are the command's input: one that cannot be read, or lacks the rub's frames
  // and contact, is bad input (exit 1), not a failed run.
  auto read = [&spec](const std::string& file) {
    try {
      return rub_history_from_h5(file, spec);
    } catch (const std::exception& e) {
      throw ScenarioError(e.what());
    }
  };
  rotor::RubHistory up, down;
  if (args.files.size() == 1) {
    std::tie(up, down) = split_at_top_speed(read(args.files[0]));
  } else {
    up = read(args.files[0]);
    down = read(args.files[1]);
  }
  const RunUpAnalysis analysis = analyse_run_up(up, down, options);
  if (!args.quiet) std::cout << format_run_up(analysis);
  if (!args.csv.empty()) {
    std::ofstream out(args.csv, std::ios::binary);
    out << run_up_csv(analysis);
    if (!out) throw std::runtime_error("cannot write '" + args.csv + "'");
    if (!args.quiet) std::cout << "output: " << args.csv << "\n";
  }
  return 0;
}

}  // namespace rubsim
