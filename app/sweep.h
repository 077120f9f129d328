// Parameter sweeps (docs/sweeps.md): a sweep file names a base scenario and the parameters to
// vary; every combination is a case, simulated from the base scenario's text with the values put
// in, with one HDF5 output per case and a summary table (CSV and HDF5) of each case's parameter
// values, rub state, contact force, deflection, whirl ratio, wall time and status.
//
// Cases (combine: grid or zip), for parameters p = 0..P-1 with n_p values v_p[i]:
//   (W1) grid: every combination, the last parameter fastest:
//        case c = sum_p i_p prod_{q > p} n_q, 0 <= i_p < n_p;  n_cases = prod_p n_p
//   (W2) zip:  case c takes the c-th value of every parameter (all n_p equal)
//   (W3) range {start, stop, count}: v[i] = start + (stop - start) i / (count - 1)
//        (spacing: log: v[i] = start (stop / start)^(i / (count - 1)))
//   (W4) a parameter's value goes to each of its targets: value at the key path =
//        scale * v^power (defaults 1, 1: v itself), written in the shortest form that reads back
//        as the same double
// The values replace the text of scalars of the base scenario in place (the base file's comments
// and layout stay; its line numbers too), so each case's scenario is an ordinary scenario file
// (written to the output folder, and stored in the case's HDF5 root attribute `rubsim model`).
//
// Key paths address a scalar of the base scenario: `options.dt`, `bodies[0].u0[2]`,
// `contacts[rub].mu` (a list element by index or by its `name`), `rotor.speed.a`. The scalar must
// exist in the base file (a sweep replaces values, it adds no keys) and be a plain scalar.
//
// Output folder (resumable):
//   sweep.manifest             the cases' scenario fingerprints; a restart refuses another sweep
//   cases/case_NNNN.yaml       the case's scenario text
//   cases/case_NNNN.h5         the case's `rubsim run` output (written as .h5.part, then renamed)
//   cases/case_NNNN.done       the case's summary row (written as .done.tmp, then renamed): the
//                              record that the case is finished; a restart skips it
//   summary.csv, summary.h5    one row per case in case order, written when every case is done
#pragma once

#include <csignal>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/rub_analysis.h"

namespace rubsim {

/// Where a parameter's value goes (W4).
struct SweepTarget {
  std::string path;             ///< key path into the base scenario
  double scale = 1.0;           ///< [unit of the target per unit of the parameter^power]
  double power = 1.0;           ///< [-]
  std::size_t text_offset = 0;  ///< byte offset of the scalar in the base text
  std::size_t text_length = 0;  ///< its length in bytes
};

struct SweepParameter {
  std::string name;  ///< summary column (a plain word)
  std::string unit;  ///< unit of the values ("-" when dimensionless)
  std::vector<double> values;
  std::vector<SweepTarget> targets;
};

/// Summary quantities per case (summary: [...] in the sweep file; default all that apply).
enum class SweepQuantity {
  kDominantState,
  kFinalState,
  kRevolutions,
  kContactFraction,
  kImpacts,
  kPeakForce,
  kMeanForce,
  kPeakDeflection,
  kWhirlRatio,
  kSteps,
  kNonconvergedSteps,
  kMaxPenetration,
};
const char* to_string(SweepQuantity quantity);

/// A sweep file, read and checked.
struct SweepSpec {
  std::string path;       ///< the sweep file as given
  std::string text;       ///< its text
  std::string base_path;  ///< the base scenario (relative paths resolved against the sweep file)
  std::string base_text;  ///< its text
  std::string output;     ///< output folder
  enum class Combine { kGrid, kZip } combine = Combine::kGrid;
  std::vector<SweepParameter> parameters;
  std::optional<RubSpec> rub;  ///< the rub analysis; without it no rub quantities
  std::vector<SweepQuantity> quantities;
};

/// One case: its index, one value per parameter, its scenario text.
struct SweepCase {
  int index = 0;
  std::vector<double> values;     ///< one per SweepSpec::parameters
  std::string scenario;           ///< the base text with the values put in (W4)
  std::uint64_t fingerprint = 0;  ///< of the scenario text and the rub analysis
  std::string label;              ///< "Omega = 120 rad/s, mu = 0.2"
};

/// Reads the sweep file `path`. `output_override` (the command line's -o) replaces the file's
/// `output`; without either, the output folder is `<name>_sweep` in the current folder (`name`:
/// the file name without `.yaml` and without `.sweep`). Throws ScenarioError "<file>:<line>:<col>: <where>: <key>: <what>" for a file that
/// cannot be read, a YAML or schema error, a key path that is not in the base scenario (naming
/// the base file's position where the path ends), a value that is not a plain scalar, and for
/// rub frames or contacts that the base scenario's model lacks; the base scenario's own errors
/// come with the base file's position.
SweepSpec read_sweep(const std::string& path, const std::string& output_override = "");

/// True when `text` is YAML with the top-level keys of a sweep file (`base` and `parameters`);
/// false for anything else, a scenario or text that is not YAML (its reader then says why).
bool is_sweep_text(const std::string& text);

/// As read_sweep, from text; `source` names the file in messages and its folder resolves `base`.
SweepSpec parse_sweep(const std::string& text, const std::string& source,
                      const std::string& output_override = "");

/// The `rub` map of a sweep file (disk_frame, ring_frame, contact, clearance [m], spin: a speed
/// [rad/s] or {body: NAME}, from [s]) read from YAML text, e.g. the `--rub` option of
/// `rubsim runup`; `source` names it in messages. Throws ScenarioError.
RubSpec parse_rub_spec(const std::string& text, const std::string& source);

/// (W1), (W2), (W4) every case of the sweep, in case order.
std::vector<SweepCase> sweep_cases(const SweepSpec& spec);

/// Status of a finished case; kInterrupted: stopped by a signal (app/interrupt.h), never
/// recorded, so that the sweep runs the case again when it resumes.
enum class CaseStatus { kOk, kFailed, kBadInput, kAnalysisFailed, kInterrupted };
const char* to_string(CaseStatus status);

/// The summary row of one case (what cases/case_NNNN.done records).
struct CaseResult {
  int index = 0;
  std::vector<double> values;
  std::uint64_t fingerprint = 0;
  CaseStatus status = CaseStatus::kOk;
  std::string message;     ///< why it failed (one line); empty when ok
  double wall_time = 0.0;  ///< simulation and analysis [s]
  long steps = 0;
  long nonconverged_steps = 0;
  double max_penetration = 0.0;  ///< [m]
  bool has_rub = false;          ///< the rub figures below are set
  RubFigures rub;
};

/// The file names of a case in the output folder.
std::string case_name(int index);                                  ///< "case_0003"
std::string case_output_path(const SweepSpec& spec, int index);    ///< .../cases/case_0003.h5
std::string case_record_path(const SweepSpec& spec, int index);    ///< .../cases/case_0003.done
std::string case_scenario_path(const SweepSpec& spec, int index);  ///< .../cases/case_0003.yaml

/// Creates the output folder and checks or writes sweep.manifest. Throws ScenarioError naming
/// the folder if it holds another sweep (a changed base scenario, parameters or rub analysis).
void prepare_output(const SweepSpec& spec, const std::vector<SweepCase>& cases);

/// Indices of the cases whose record exists (finished), read back; a record that cannot be read
/// or belongs to another case fingerprint throws ScenarioError naming it.
std::vector<std::optional<CaseResult>> read_records(const SweepSpec& spec,
                                                    const std::vector<SweepCase>& cases);

/// The case's Model, built from its scenario text with the base file's positions in messages;
/// throws ScenarioError / ModelError for a case the sweep cannot run (also: no output interval).
Model case_model(const SweepSpec& spec, const SweepCase& c);

/// Runs one case: builds its own Model from the case's scenario text (parse_scenario) and its own
/// Data, simulates into case_NNNN.h5.part, analyses the file (rub_history_from_h5, rub_figures),
/// renames it to case_NNNN.h5. Never throws for a failing case: the failure is the status
/// (kBadInput: the case's scenario or model is refused; kFailed: the run failed; kAnalysisFailed:
/// the rub analysis failed). Writes no record (write_record does). Thread-safe: cases may run
/// concurrently in threads of one process (needs a thread-safe HDF5, hdf5_thread_safe()).
/// `stop` (RunOptions::stop): a nonzero flag ends the run after its step; the case is then
/// kInterrupted and its partial file case_NNNN.h5.part is removed.
CaseResult run_case(const SweepSpec& spec, const SweepCase& c,
                    const volatile std::sig_atomic_t* stop = nullptr);

/// Writes the case's record atomically (a temporary file, flushed, then renamed).
void write_record(const SweepSpec& spec, const CaseResult& result);

/// The record's text (one `key: value` per line) and back; parse throws std::runtime_error naming
/// `source` and the line.
std::string encode_result(const SweepSpec& spec, const CaseResult& result);
CaseResult decode_result(const SweepSpec& spec, const std::string& text, const std::string& source);

/// Writes summary.csv and summary.h5 (each atomically) from the results in case order.
void write_summary(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                   const std::vector<CaseResult>& results);

/// Whether the HDF5 library serialises its calls (built thread-safe; Debian's libhdf5 is).
bool hdf5_thread_safe();

/// Environment variable read by the sweep runners: after this many records written by the
/// process, it ends at once with exit code 3, as if killed (for the resume tests).
inline constexpr const char* kAbortAfterEnv = "RUBSIM_SWEEP_ABORT_AFTER";

}  // namespace rubsim
