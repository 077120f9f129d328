// Parameter sweeps (app/sweep.h, `rubsim sweep`):
//   - the sweep file reader: grid and zip cases in order, ranges, targets with scale and power,
//     values put into the base text in place; every error names the file, line and column;
//   - case records round-trip bit for bit;
//   - a 2 x 3 sweep gives the same per-case results as six single `rubsim run`s (every HDF5
//     dataset bit-identical), with -j 1, with -j 2 and under `mpirun -np 2`;
//   - a sweep ended half-way (the abort hook right after a record, and a real SIGKILL during the
//     run) and restarted runs the remaining cases only, keeps the finished ones untouched and
//     lists every case once in the summary.
#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <thread>

#include "app/scenario.h"
#include "app/sweep.h"
#include "tests/app/sweep_test_support.h"

using namespace rubsim;
using namespace rubsim::sweep_test;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

/// A sweep folder with the test base scenario (jeffcott(100, 0.3, t_end)) and `sweep` text.
std::string setup_sweep(const std::string& dir, const std::string& sweep_text,
                        double t_end = 0.25) {
  write_file(dir + "/base.yaml", jeffcott(100.0, 0.3, t_end));
  write_file(dir + "/sweep.yaml", sweep_text);
  return dir + "/sweep.yaml";
}

/// The reader's error message for `sweep_text` over the test base scenario.
std::string sweep_error(const std::string& sweep_text) {
  const std::string dir = fresh_dir("errors");
  const std::string path = setup_sweep(dir, sweep_text);
  try {
    read_sweep(path);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  FAIL("no error for:\n" << sweep_text);
  return "";
}

const std::string kRub =
    "rub: {disk_frame: disk, ring_frame: ring, contact: rub, clearance: 1.0e-3}\n";

}  // namespace

TEST_CASE("sweep file: grid and zip cases, ranges, targets with scale and power", "[app][sweep]") {
  const std::string dir = fresh_dir("reader");
  const std::string path = setup_sweep(dir, sweep_2x3("base.yaml", 0.25));
  const SweepSpec spec = read_sweep(path, dir + "/out");
  CHECK(spec.base_path == (fs::path(dir) / "base.yaml").lexically_normal().string());
  CHECK(spec.output == dir + "/out");
  REQUIRE(spec.parameters.size() == 3);
  CHECK(spec.parameters[0].targets.size() == 4);
  const std::vector<SweepCase> cases = sweep_cases(spec);
  REQUIRE(cases.size() == 6);
  std::set<std::uint64_t> fingerprints;
  for (const SweepCase& c : cases) {
    CAPTURE(c.index, c.label);
    CHECK(c.values[0] == case_Omega(c.index));  // (W1): the last parameter fastest
    CHECK(c.values[1] == case_mu(c.index));
    fingerprints.insert(c.fingerprint);
    // The case's scenario builds the same model as the single run's scenario text.
    const Model a = parse_scenario(c.scenario, "case");
    const Model b = parse_scenario(jeffcott(case_Omega(c.index), case_mu(c.index), 0.25), "single");
    CHECK(a.contacts[0].mu == b.contacts[0].mu);
    CHECK(a.bodies[0].u0 == b.bodies[0].u0);
    CHECK(a.loads[0].F0 == b.loads[0].F0);
    CHECK(a.loads[0].Omega_F == b.loads[0].Omega_F);
    CHECK(a.options.t_end == b.options.t_end);
  }
  CHECK(fingerprints.size() == 6);
  CHECK(cases[4].label == "Omega = 150 rad/s, mu = 0.2, t_end = 0.25 s");
  // In place: the comment line and every other line of the base text stay as they were.
  CHECK_THAT(cases[0].scenario, StartsWith("# Jeffcott rotor in a rigid ring"));
  CHECK_THAT(cases[5].scenario, Contains("mu: 0.4\n"));
  CHECK_THAT(cases[5].scenario, Contains("force: [11.25, 0.0, 0.0]"));  // 5e-4 * 150^2
  CHECK_THAT(cases[5].scenario, Contains("velocity: [0.0, 0.15, 150]"));

  // zip, ranges (linear and log), a single-value parameter.
  const std::string zip =
      "base: base.yaml\ncombine: zip\nparameters:\n"
      "  - {name: mu, range: {start: 0.1, stop: 0.3, count: 3}, path: \"contacts[rub].mu\"}\n"
      "  - {name: dt, unit: s, range: {start: 1.0e-5, stop: 1.0e-4, count: 3, spacing: log},\n"
      "     path: options.dt}\n";
  const SweepSpec z = parse_sweep(zip, dir + "/zip.yaml");
  const std::vector<SweepCase> zc = sweep_cases(z);
  REQUIRE(zc.size() == 3);
  CHECK(zc[0].values[0] == 0.1);
  CHECK(zc[1].values[0] == Approx(0.2).epsilon(1e-15));
  CHECK(zc[2].values[0] == 0.3);
  CHECK(zc[1].values[1] == Approx(std::sqrt(1e-5 * 1e-4)).epsilon(1e-14));
  CHECK(zc[2].values[1] == 1.0e-4);
  CHECK(z.output == "zip_sweep");   // default: <sweep name>_sweep in the current folder
  CHECK(z.quantities.size() == 3);  // without `rub`: steps, non-converged steps, penetration
  CHECK(parse_sweep(zip, dir + "/map.sweep.yaml").output == "map_sweep");
}

TEST_CASE("sweep file: every study in examples/studies reads and builds each of its cases",
          "[app][sweep]") {
  // The studies not run in CI would otherwise rot unseen when a key or a base scenario changes.
  const std::filesystem::path studies = std::filesystem::path(RUBSIM_SOURCE_DIR) / "examples" /
                                        "studies";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(studies)) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 11 || name.compare(name.size() - 11, 11, ".sweep.yaml") != 0) continue;
    ++files;
    INFO(name);
    const SweepSpec spec = read_sweep(entry.path().string(), "unused_output");
    const std::vector<SweepCase> cases = sweep_cases(spec);
    REQUIRE(!cases.empty());
    for (const SweepCase& c : cases) {
      INFO("case " << c.index << ": " << c.label);
      CHECK_NOTHROW(parse_scenario(c.scenario, spec.base_path));
    }
  }
  CHECK(files >= 7);
}

TEST_CASE("sweep file: errors name the file, line and column, the parameter and the key",
          "[app][sweep]") {
  const std::string head = "base: base.yaml\nparameters:\n";
  const std::string mu = "  - {name: mu, values: [0.1], path: \"contacts[rub].mu\"}\n";
  CHECK_THAT(sweep_error(head + mu + "sumary: [peak_force]\n"),
             Contains("sweep.yaml:4:1: sweep: unknown key 'sumary' for a sweep file (did you mean "
                      "'summary'?)"));
  CHECK_THAT(sweep_error("parameters: []\n"),
             Contains("sweep.yaml:1:1: sweep: missing required key 'base'"));
  CHECK_THAT(sweep_error("base: nothere.yaml\nparameters: []\n"),
             Contains("sweep.yaml:1:7: sweep: base: cannot open scenario file"));
  CHECK_THAT(sweep_error(head + "  - {name: mu, values: [0.1], path: \"contacts[rub].muu\"}\n"),
             Contains("sweep.yaml:3:37: parameters[0] 'mu': path 'contacts[rub].muu': "
                      "contacts[rub] has no key 'muu' (did you mean 'mu'?)"));
  CHECK_THAT(sweep_error(head + "  - {name: mu, values: [0.1], path: \"contacts[rub].muu\"}\n"),
             Contains("base.yaml:30:5)"));  // where the base scenario's contact is
  CHECK_THAT(sweep_error(head + "  - {name: w, values: [1], path: \"bodies[disk].velocity[3]\"}\n"),
             Contains("bodies[disk].velocity has 3 items, no [3]"));
  CHECK_THAT(sweep_error(head + "  - {name: w, values: [1], path: \"bodies[dsk].mass\"}\n"),
             Contains("bodies has no item named 'dsk' (did you mean 'disk'?)"));
  CHECK_THAT(sweep_error(head + "  - {name: w, values: [1], path: \"bodies[disk].velocity\"}\n"),
             Contains("bodies[disk].velocity is a list"));
  CHECK_THAT(sweep_error(head + "  - {name: w, values: [1], path: \"options.solver.alpha\"}\n"),
             Contains("options has no key 'solver'"));
  CHECK_THAT(sweep_error(head + "  - {name: w, values: [1], path: \"bodies..mass\"}\n"),
             Contains("is not a key path"));
  CHECK_THAT(
      sweep_error(head + "  - {name: mu, values: [], path: \"contacts[rub].mu\"}\n"),
      Contains("sweep.yaml:3:24: parameters[0] 'mu': values [-]: expected at least one value"));
  CHECK_THAT(sweep_error(head + "  - {name: mu, range: {start: 0, stop: 1, count: 0}, path: "
                                "\"contacts[rub].mu\"}\n"),
             Contains("parameters[0] 'mu': range: count: must be >= 1, got 0"));
  CHECK_THAT(
      sweep_error(head + mu + "  - {name: mu, values: [0.2], path: \"contacts[rub].e\"}\n"),
      Contains("sweep.yaml:4:12: parameters[1] 'mu': name: a parameter named 'mu' exists already"));
  CHECK_THAT(sweep_error(head + mu + "  - {name: e, values: [0.2], path: \"contacts[rub].mu\"}\n"),
             Contains("is set by another target already"));
  CHECK_THAT(sweep_error(head + "  - {name: status, values: [0.2], path: \"contacts[rub].mu\"}\n"),
             Contains("'status' names a summary column already"));
  CHECK_THAT(sweep_error("base: base.yaml\ncombine: zip\nparameters:\n" + mu +
                         "  - {name: e, values: [0.1, 0.2], path: \"contacts[rub].e\"}\n"),
             Contains("sweep.yaml:2:10: sweep: combine: zip needs the same number of values for "
                      "every parameter: 'mu' has 1, 'e' has 2"));
  CHECK_THAT(sweep_error(head + mu + "summary: [peak_force]\n"),
             Contains("sweep.yaml:4:11: sweep: summary: peak_force needs the rub analysis"));
  CHECK_THAT(sweep_error(head + mu + kRub + "summary: [peak_forse]\n"),
             Contains("unknown quantity 'peak_forse' (did you mean 'peak_force'?)"));
  CHECK_THAT(
      sweep_error(head + mu +
                  "rub: {disk_frame: dsk, ring_frame: ring, contact: rub, clearance: 1.0e-3}\n"),
      Contains("sweep.yaml:4:19: sweep: rub: disk_frame: unknown frame 'dsk'"));
  CHECK_THAT(
      sweep_error(head + mu +
                  "rub: {disk_frame: disk, ring_frame: ring, contact: rb, clearance: 1.0e-3}\n"),
      Contains("sweep.yaml:4:52: sweep: rub: contact: unknown contact 'rb'; contacts: rub"));
  CHECK_THAT(
      sweep_error(head + mu +
                  "rub: {disk_frame: disk, ring_frame: ring, contact: rub, clearance: -1}\n"),
      Contains("rub: clearance [m]: must be > 0, got -1"));
  // The first case must build: the base scenario's own errors, with its position.
  CHECK_THAT(sweep_error(head + "  - {name: mu, values: [-0.1], path: \"contacts[rub].mu\"}\n"),
             Contains("[sweep case 0: mu = -0.1,"));
}

TEST_CASE("sweep records: written and read back bit for bit", "[app][sweep]") {
  const std::string dir = fresh_dir("records");
  const SweepSpec spec = read_sweep(setup_sweep(dir, sweep_2x3("base.yaml", 0.25)), dir + "/out");
  CaseResult r;
  r.index = 4;
  r.values = {150.0, 0.1 + 0.2, 0.25};
  r.fingerprint = 0xfedcba9876543210ull;
  r.status = CaseStatus::kAnalysisFailed;
  r.message = "rub analysis: 3 samples in revolution 2";
  r.wall_time = 1.0 / 3.0;
  r.steps = 123456;
  r.nonconverged_steps = 7;
  r.max_penetration = 1.2345678901234567e-13;
  r.has_rub = true;
  r.rub.summary.revolutions = 12;
  r.rub.summary.histogram = {1, 2, 3, 4, 2};
  r.rub.summary.dominant = rotor::RubState::kBackwardWhirl;
  r.rub.summary.final_state = rotor::RubState::kPartialRub;
  r.rub.summary.contact_fraction = 2.0 / 3.0;
  r.rub.summary.min_whirl_ratio = -10.000000000000002;
  r.rub.peak_force = 5286.123456789012;
  r.rub.mean_force = std::nextafter(18.5, 19.0);
  r.rub.peak_deflection = 3.18e-4;
  r.rub.whirl_ratio = std::numeric_limits<double>::quiet_NaN();
  const CaseResult b = decode_result(spec, encode_result(spec, r), "test");
  CHECK(b.index == r.index);
  CHECK(b.values == r.values);
  CHECK(b.fingerprint == r.fingerprint);
  CHECK(b.status == r.status);
  CHECK(b.message == r.message);
  CHECK(b.wall_time == r.wall_time);
  CHECK(b.steps == r.steps);
  CHECK(b.nonconverged_steps == r.nonconverged_steps);
  CHECK(b.max_penetration == r.max_penetration);
  CHECK(b.rub.summary.histogram == r.rub.summary.histogram);
  CHECK(b.rub.summary.dominant == r.rub.summary.dominant);
  CHECK(b.rub.summary.final_state == r.rub.summary.final_state);
  CHECK(b.rub.summary.contact_fraction == r.rub.summary.contact_fraction);
  CHECK(b.rub.summary.min_whirl_ratio == r.rub.summary.min_whirl_ratio);
  CHECK(b.rub.peak_force == r.rub.peak_force);
  CHECK(b.rub.mean_force == r.rub.mean_force);
  CHECK(b.rub.peak_deflection == r.rub.peak_deflection);
  CHECK(std::isnan(b.rub.whirl_ratio));
  CHECK_THROWS_WITH(decode_result(spec, "rubsim sweep case record 1\ncase: 4\n", "x.done"),
                    Contains("x.done': record is incomplete"));
}

TEST_CASE("rubsim sweep: a 2 x 3 sweep equals six single runs bit for bit, -j 1 and -j 2",
          "[app][sweep]") {
  const std::string dir = fresh_dir("equivalence");
  single_runs(dir, 0.25);
  const std::string sweep = setup_sweep(dir, sweep_2x3("base.yaml", 0.25));
  for (int jobs : {1, 2}) {
    CAPTURE(jobs);
    const std::string out = dir + "/out_j" + std::to_string(jobs);
    std::string stdout_text, stderr_text;
    REQUIRE(shell(rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out) + " -j " +
                      std::to_string(jobs),
                  &stdout_text, &stderr_text) == 0);
    CHECK_THAT(stderr_text, Contains("6 cases, 0 done before, 6 to run on " + std::to_string(jobs) +
                                     (jobs == 1 ? " thread\n" : " threads\n")));
    CHECK_THAT(stderr_text, Contains("~"));  // the estimate of the remaining time
    CHECK_THAT(stdout_text, Contains("6 cases, 0 not ok"));
    for (int c = 0; c < 6; ++c)
      require_same_datasets(out + "/cases/" + case_name(c) + ".h5",
                            dir + "/single_" + std::to_string(c) + ".h5");
    CHECK(summary_cases(out) == std::vector<int>({0, 1, 2, 3, 4, 5}));
    // A finished sweep started again runs nothing and writes the same summary.
    const std::string summary = slurp(out + "/summary.csv");
    REQUIRE(shell(rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out), nullptr,
                  &stderr_text) == 0);
    CHECK_THAT(stderr_text, Contains("6 cases, 6 done before, 0 to run"));
    CHECK(slurp(out + "/summary.csv") == summary);
  }
  // The summary's rub figures: full annular rub from the start (100 rad/s is eta = 1, 150 is 1.5).
  const std::string csv = slurp(dir + "/out_j2/summary.csv");
  CHECK_THAT(csv, StartsWith("case [-],Omega [rad/s],mu [-],t_end [s],status,dominant_state,"));
  CHECK_THAT(csv, Contains("synchronous full annular rub"));
}

TEST_CASE("rubsim sweep: the output folder of another sweep is refused", "[app][sweep]") {
  const std::string dir = fresh_dir("manifest");
  const std::string sweep = setup_sweep(dir, sweep_2x3("base.yaml", 0.02));
  const std::string out = dir + "/out";
  REQUIRE(shell(rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out) + " --quiet") == 0);
  std::string text = sweep_2x3("base.yaml", 0.02);
  text.replace(text.find("[0.1, 0.2, 0.4]"), 15, "[0.1, 0.2, 0.5]");
  write_file(sweep, text);
  std::string err;
  CHECK(shell(rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out), nullptr, &err) == 1);
  CHECK_THAT(err, Contains("rubsim: error: sweep output folder '" + out + "' holds another sweep"));
  CHECK_THAT(err, Contains("mu = 0.5"));
  CHECK(shell(rubsim_exe() + " sweep " + quoted(dir + "/missing.yaml"), nullptr, &err) == 1);
  CHECK_THAT(err, Contains("cannot open sweep file"));
}

TEST_CASE("rubsim sweep: aborted after two records and restarted, it runs the other four once",
          "[app][sweep][resume]") {
  const std::string dir = fresh_dir("resume_hook");
  single_runs(dir, 0.25);
  const std::string sweep = setup_sweep(dir, sweep_2x3("base.yaml", 0.25));
  const std::string out = dir + "/out";
  // The hook ends the process right after its second record, with the other thread in a case.
  CHECK(shell(std::string(kAbortAfterEnv) + "=2 " + rubsim_exe() + " sweep " + quoted(sweep) +
              " -o " + quoted(out) + " -j 2") == 3);
  REQUIRE(records(out) == 2);
  CHECK_FALSE(fs::exists(out + "/summary.csv"));
  std::vector<int> before;
  std::map<int, std::pair<FileStamp, FileStamp>> stamps;  // record, output
  std::map<int, std::string> texts;
  for (int c = 0; c < 6; ++c)
    if (fs::exists(case_record_path(read_sweep(sweep, out), c))) {
      before.push_back(c);
      stamps[c] = {stamp(out + "/cases/" + case_name(c) + ".done"),
                   stamp(out + "/cases/" + case_name(c) + ".h5")};
      texts[c] = slurp(out + "/cases/" + case_name(c) + ".done");
    }
  REQUIRE(before.size() == 2);
  std::string err;
  REQUIRE(shell(rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out) + " -j 2", nullptr,
                &err) == 0);
  CHECK_THAT(err, Contains("6 cases, 2 done before, 4 to run"));
  for (int c : before) {  // never re-run: the record and the output are the same files
    CAPTURE(c);
    CHECK_THAT(err, !Contains(case_name(c) + " ("));
    CHECK(stamp(out + "/cases/" + case_name(c) + ".done") == stamps[c].first);
    CHECK(stamp(out + "/cases/" + case_name(c) + ".h5") == stamps[c].second);
    CHECK(slurp(out + "/cases/" + case_name(c) + ".done") == texts[c]);
  }
  CHECK(records(out) == 6);
  CHECK(summary_cases(out) == std::vector<int>({0, 1, 2, 3, 4, 5}));
  for (int c = 0; c < 6; ++c)
    require_same_datasets(out + "/cases/" + case_name(c) + ".h5",
                          dir + "/single_" + std::to_string(c) + ".h5");
}

TEST_CASE("rubsim sweep: killed (SIGKILL) during the run and restarted, every case once",
          "[app][sweep][resume]") {
  const std::string dir = fresh_dir("resume_kill");
  const double t_end = 4.0;  // a case takes 0.15 s of CPU or more: the kill comes mid-sweep
  const std::string sweep = setup_sweep(dir, sweep_2x3("base.yaml", t_end), t_end);
  const std::string out = dir + "/out";
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {  // the sweep, silent
    const std::string null = "/dev/null";
    freopen(null.c_str(), "w", stdout);
    freopen(null.c_str(), "w", stderr);
    execl(RUBSIM_EXE, RUBSIM_EXE, "sweep", sweep.c_str(), "-o", out.c_str(), "-j", "2",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  while (records(out) < 2 && std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  REQUIRE(WIFSIGNALED(status));  // killed, not finished
  const int done = records(out);
  CAPTURE(done);
  REQUIRE(done >= 2);
  REQUIRE(done < 6);
  std::map<int, FileStamp> kept;
  for (int c = 0; c < 6; ++c)
    if (fs::exists(out + "/cases/" + case_name(c) + ".done"))
      kept[c] = stamp(out + "/cases/" + case_name(c) + ".done");
  std::string err;
  REQUIRE(shell(rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out) + " -j 2", nullptr,
                &err) == 0);
  CHECK_THAT(err, Contains("6 cases, " + std::to_string(done) + " done before, " +
                           std::to_string(6 - done) + " to run"));
  for (const auto& [c, s] : kept) CHECK(stamp(out + "/cases/" + case_name(c) + ".done") == s);
  CHECK(records(out) == 6);
  CHECK(summary_cases(out) == std::vector<int>({0, 1, 2, 3, 4, 5}));
  for (int c = 0; c < 6; ++c) CHECK(fs::exists(out + "/cases/" + case_name(c) + ".h5"));
}

#ifdef RUBSIM_TEST_MPIEXEC
TEST_CASE("rubsim sweep under mpirun -np 2: the same cases as six single runs, bit for bit",
          "[app][sweep][mpi]") {
  const std::string dir = fresh_dir("mpi");
  single_runs(dir, 0.25);
  const std::string sweep = setup_sweep(dir, sweep_2x3("base.yaml", 0.25));
  const std::string out = dir + "/out";
  std::string stdout_text, stderr_text;
#if defined(__SANITIZE_ADDRESS__)
  // Open MPI's own start-up allocations (libmpi and its plugins) are never freed; LeakSanitizer
  // reports them at exit. Not rubsim's: leak detection off for the MPI ranks only.
  const std::string env = "ASAN_OPTIONS=detect_leaks=0 ";
#else
  const std::string env;
#endif
  const int rc =
      shell(env + std::string(RUBSIM_TEST_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 " +
                rubsim_exe() + " sweep " + quoted(sweep) + " -o " + quoted(out),
            &stdout_text, &stderr_text);
  INFO(stderr_text);
  REQUIRE(rc == 0);
  CHECK_THAT(stderr_text, Contains("6 to run on 1 MPI worker rank\n"));
  CHECK_THAT(stdout_text, Contains("6 cases, 0 not ok"));
  for (int c = 0; c < 6; ++c)
    require_same_datasets(out + "/cases/" + case_name(c) + ".h5",
                          dir + "/single_" + std::to_string(c) + ".h5");
  CHECK(summary_cases(out) == std::vector<int>({0, 1, 2, 3, 4, 5}));
}
#endif
