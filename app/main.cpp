// rubsim: the command-line program. One function per subcommand; main() only parses and
// dispatches, and turns exceptions into the exit codes below.
//
//   rubsim run SCENARIO [-o FILE] [--t-end T] [--dt DT] [--twin TWIN.h5 [--twin-from T]] [--quiet]
//   rubsim modal SCENARIO [-o FILE] [--speeds A:B:N] [--modes N] [--quiet]
//   rubsim check FILE... [--t-end T] [--dt DT]    (scenario or sweep files: read and build only)
//   rubsim sweep SWEEP [-o DIR] [-j N] [--retry-failed] [--quiet]      (app/sweep_command.h)
//   rubsim runup RESULT [RUNDOWN] --rub SPEC [--bin-width W] [-o CSV]  (app/sweep_command.h)
//   rubsim plot RESULT --what WHAT -o PNG ... / rubsim compare A B ...  (app/script_commands.h)
//   rubsim measured MAP [-o OUT.h5] [--rubstate --clearance C ...]     (app/measured_command.h)
//   rubsim animate RESULT [-o OUT.xdmf] [--scale S] [--t-range A,B]     (app/animate_command.h)
//   rubsim --version
//
// Exit codes: 0 success; 1 bad input (command line, scenario file, model); 2 the run failed
// (solver failure under policy `stop`, non-finite state, output trouble during the run; for
// `sweep`: a case failed, the summary says which); 130 / 143 interrupted by SIGINT / SIGTERM
// (`run`, `sweep`: the file closed with the rows so far, app/interrupt.h).
// Errors are one line on stderr, "rubsim: error: ...".
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/measured_command.h"
#include "app/animate_command.h"
#include "app/interrupt.h"
#include "app/modal_command.h"
#include "app/rotor_scenario.h"
#include "app/rub_analysis.h"
#include "app/scenario.h"
#include "app/script_commands.h"
#include "app/sweep.h"
#include "app/sweep_command.h"
#include "base/format.h"
#include "base/version.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"
#include "rotor/model/rub_observer.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitBadInput = 1;
constexpr int kExitRunFailed = 2;

/// Bad input found by a subcommand (not by the scenario reader): exit code 1.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunArgs {
  std::string scenario;
  std::string output;           ///< empty: default_output_path(scenario)
  std::optional<double> t_end;  ///< [s]
  std::optional<double> dt;     ///< [s]
  std::string twin;             ///< result file of the uncontrolled twin (rub runs); empty: none
  std::optional<double> twin_from;  ///< [s]; default: the first contact of either run
  bool quiet = false;
};

void add_run_command(CLI::App& app, RunArgs& args) {
  CLI::App* run =
      app.add_subcommand("run", "simulate a scenario file and write its HDF5 time histories");
  run->add_option("SCENARIO", args.scenario, "scenario file (YAML, docs/scenario-format.md)")
      ->required();
  run->add_option(
      "-o,--output", args.output,
      "HDF5 output file (default: the scenario's file name with .h5, in the current directory)");
  run->add_option("--t-end", args.t_end, "end time [s], replaces options.t_end");
  run->add_option("--dt", args.dt,
                  "time step [s], replaces options.dt (must divide options.output_interval)");
  run->add_option("--twin", args.twin,
                  "result file of the uncontrolled twin: the summary adds the peak, mean and "
                  "after-the-first-revolution peak contact force of both runs and the reductions "
                  "in percent");
  run->add_option("--twin-from", args.twin_from,
                  "compare from this time [s] (default: the first contact of either run)");
  run->add_flag("-q,--quiet", args.quiet, "no progress lines and no summary");
}

/// The --twin lines of the run summary (RA4, app/rub_analysis.h): the run as written to `output`
/// (observers/rotor_phase, the same history and spin angle as the twin's) against `twin`.
std::string twin_lines(const RunArgs& args, const rubsim::rotor::RubHistory& twin,
                       const std::string& output) {
  const rubsim::rotor::RubHistory run = rubsim::rotor_phase_from_h5(output);
  auto first_contact = [](const rubsim::rotor::RubHistory& h) {
    for (size_t k = 0; k < h.t.size(); ++k)
      if (!h.la_N.empty() && h.la_N[k] > 0.0) return h.t[k];
    return std::numeric_limits<double>::infinity();
  };
  double t_from = args.twin_from.value_or(
      std::min(first_contact(run), first_contact(twin)));
  if (!std::isfinite(t_from)) t_from = 0.0;
  return rubsim::format_twin_comparison(rubsim::run_forces(run, t_from),
                                        rubsim::run_forces(twin, t_from), args.twin);
}

/// `rubsim run`: read, build, simulate, summarise. Throws ScenarioError / InputError (exit 1) and
/// the run's errors (exit 2).
int run_command(const RunArgs& args) {
  rubsim::ScenarioOverrides overrides;
  overrides.t_end = args.t_end;
  overrides.dt = args.dt;
  const rubsim::Model model = rubsim::read_scenario(args.scenario, overrides);
  const std::string output =
      args.output.empty() ? rubsim::default_output_path(args.scenario) : args.output;
  const bool writes = model.output_every > 0;
  if (writes) {
    // Refuse an unwritable output path as bad input, before the run (HDF5 truncates it anyway).
    std::ofstream probe(output, std::ios::app | std::ios::binary);
    if (!probe) throw InputError("cannot write the output file '" + output + "'");
  }
  // Rotor-ring models: the rub-state observer (observers/rub_state) and the summary.
  rubsim::Data data = rubsim::make_data(model);
  const bool rub = rubsim::rotor::find_rub_state(model, data) != nullptr;
  rubsim::rotor::RubHistory twin_history;  // --twin: read (and refused as bad input) before the run
  if (!args.twin.empty()) {
    if (!rub) throw InputError("--twin: the scenario has no rotor-ring rub contact");
    if (!writes) throw InputError("--twin: the run writes no output (output_interval: 0)");
    try {
      twin_history = rubsim::rotor_phase_from_h5(args.twin);
    } catch (const std::exception& e) {
      throw InputError(std::string("--twin: ") + e.what());
    }
  }
  rubsim::RunOptions run;
  run.output_path = writes ? output : "";
  run.progress = !args.quiet;
  run.stop = rubsim::install_interrupt_handlers();
  const rubsim::RunSummary summary = rubsim::simulate(model, data, run);
  const std::string rub_summary = rubsim::run_rub_summary(model, data);
  const std::string twin = args.twin.empty() || summary.interrupted
                               ? ""
                               : twin_lines(args, twin_history, output);
  if (!args.quiet) {
    std::string controllers;
    for (size_t c = 0; c < model.controllers.size(); ++c)
      controllers += model.controllers[c].controller->summary(*data.controllers[c].state);
    std::cout << rubsim::format_summary(summary) << rub_summary << controllers << twin
              << "output:                "
              << (writes ? output : "none (output_interval: 0)") << "\n";
  }
  if (summary.interrupted) {
    std::ostringstream m;
    m << "rubsim: interrupted at t = " << rubsim::num(summary.t_end) << " s (" << summary.steps
      << " steps); ";
    if (writes)
      m << "file complete up to t = " << rubsim::num(summary.t_last_row) << " s: " << output;
    else
      m << "no output file";
    std::cout << std::flush;
    std::cerr << m.str() << std::endl;
    return rubsim::interrupt_exit_code();
  }
  return kExitOk;
}

struct CheckArgs {
  std::vector<std::string> files;
  std::optional<double> t_end;  ///< [s]
  std::optional<double> dt;     ///< [s]
};

void add_check_command(CLI::App& app, CheckArgs& args) {
  CLI::App* check = app.add_subcommand(
      "check", "read and build scenario or sweep files without running them: the model's sizes, "
               "step count and output, or every case of a sweep");
  check->add_option("FILE", args.files, "scenario files, or sweep files (a `base` and `parameters`)")
      ->required();
  check->add_option("--t-end", args.t_end, "end time [s], replaces options.t_end (scenarios)");
  check->add_option("--dt", args.dt, "time step [s], replaces options.dt (scenarios)");
}

/// One paragraph on a built model: what it holds, how long the run is and what it writes.
std::string describe_model(const rubsim::Model& m) {
  const rubsim::Options& o = m.options;
  std::ostringstream s;
  s << "  bodies " << m.bodies.size() << " (nq " << m.nq << ", nu " << m.nu << "), joints "
    << m.joints.size() << ", contacts " << m.contacts.size() << " (" << m.n_rows
    << " constraint rows), springs " << m.springs.size() << ", loads " << m.loads.size()
    << ", force elements " << m.force_elements.size() << "\n";
  if (!m.controllers.empty()) {
    s << "  controllers";
    for (const rubsim::ControllerSlot& c : m.controllers)
      s << " '" << c.controller->name() << "' (T_c " << rubsim::num(c.period) << " s, " << c.every
        << " steps)";
    s << ", sensors " << m.sensors.size() << "\n";
  }
  const long steps = std::lround((o.t_end - o.t0) / o.dt);
  s << "  " << rubsim::to_string(o.integrator) << ", dt " << rubsim::num(o.dt) << " s, t = "
    << rubsim::num(o.t0) << " .. " << rubsim::num(o.t_end) << " s: " << steps << " steps; ";
  if (m.output_every > 0)
    s << "an output row every " << m.output_every << " steps (" << steps / m.output_every + 1
      << " rows)\n";
  else
    s << "no output (output_interval: 0)\n";
  return s.str();
}

/// `rubsim check`: each file read and built as `run` / `sweep` would (exit 1 at the first that
/// cannot be), nothing simulated or written.
int check_command(const CheckArgs& args) {
  rubsim::ScenarioOverrides overrides;
  overrides.t_end = args.t_end;
  overrides.dt = args.dt;
  for (const std::string& file : args.files) {
    const std::string text = rubsim::read_scenario_text(file);
    if (rubsim::is_sweep_text(text)) {
      if (overrides.t_end || overrides.dt)
        throw InputError(file + ": --t-end and --dt apply to scenario files, not to sweeps");
      const rubsim::SweepSpec spec = rubsim::parse_sweep(text, file);
      const std::vector<rubsim::SweepCase> cases = rubsim::sweep_cases(spec);
      for (const rubsim::SweepCase& c : cases) {
        try {
          (void)rubsim::make_data(rubsim::case_model(spec, c));  // as `rubsim sweep` builds it
        } catch (const std::exception& e) {
          throw InputError(file + ": " + rubsim::case_name(c.index) + " (" + c.label + "): " +
                           e.what());
        }
      }
      std::cout << file << ": sweep of " << cases.size() << " cases; every case builds\n";
    } else {
      const rubsim::Model model = rubsim::parse_scenario(text, file, overrides);
      (void)rubsim::make_data(model);
      std::cout << file << ": the model builds\n" << describe_model(model);
    }
  }
  return kExitOk;
}

struct ModalArgs {
  std::string scenario;
  std::string output;  ///< empty: default_modal_output_path(scenario)
  std::string speeds;  ///< "A:B:N" [rpm]; empty: the default range (modal_command.h)
  int modes = 6;
  bool quiet = false;
};

void add_modal_command(CLI::App& app, ModalArgs& args) {
  CLI::App* modal = app.add_subcommand(
      "modal",
      "eigenfrequencies, Campbell diagram and critical speeds of the scenario's rotor");
  modal->add_option("SCENARIO", args.scenario, "scenario file with a `rotor` section")->required();
  modal->add_option("-o,--output", args.output,
                    "HDF5 output file (default: <scenario name>_modal.h5 in the current "
                    "directory); CSV tables next to it");
  modal->add_option("--speeds", args.speeds,
                    "Campbell speeds A:B:N [rpm] (default 0 .. 1.5 x the highest tracked "
                    "standing frequency, 61 points)");
  modal->add_option("--modes", args.modes,
                    "standing modes per group (bending x, bending y, torsion) and Campbell "
                    "tracks (default 6)");
  modal->add_flag("-q,--quiet", args.quiet, "no tables on stdout");
}

/// `rubsim modal`: read the rotor, analyse, print, write HDF5 and CSV.
int modal_command(const ModalArgs& args) {
  rubsim::ModalSettings settings;
  settings.modes = args.modes;
  if (args.modes < 1) throw InputError("--modes must be >= 1, got " + std::to_string(args.modes));
  if (!args.speeds.empty()) {
    try {
      settings.speeds_rpm = rubsim::parse_speed_range(args.speeds);
    } catch (const std::invalid_argument& e) {
      throw InputError(e.what());
    }
  }
  const std::string text = rubsim::read_scenario_text(args.scenario);
  const rubsim::RotorScenario rotor = rubsim::parse_rotor_scenario(text, args.scenario);
  const std::string output =
      args.output.empty() ? rubsim::default_modal_output_path(args.scenario) : args.output;
  {
    std::ofstream probe(output, std::ios::app | std::ios::binary);
    if (!probe) throw InputError("cannot write the output file '" + output + "'");
  }
  const rubsim::ModalResult result = rubsim::analyse_modal(rotor, settings);
  if (!args.quiet) rubsim::print_modal(std::cout, rotor, result);
  rubsim::write_modal(output, rotor, result, text);
  if (!args.quiet)
    std::cout << "\noutput: " << output << ", " << rubsim::campbell_csv_path(output) << ", "
              << rubsim::standing_csv_path(output) << "\n";
  return kExitOk;
}

int fail(int code, const std::string& message) {
  std::cerr << "rubsim: error: " << message << std::endl;
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"rubsim: non-smooth multibody simulation (Moreau time stepping) of rubbing rotors"};
  app.set_version_flag("--version", std::string("rubsim ") + rubsim::kVersion + " (commit " +
                                        rubsim::kGitCommit + ")");
  app.require_subcommand(1);
  RunArgs run_args;
  add_run_command(app, run_args);
  ModalArgs modal_args;
  add_modal_command(app, modal_args);
  CheckArgs check_args;
  add_check_command(app, check_args);
  rubsim::SweepArgs sweep_args;
  rubsim::add_sweep_command(app, sweep_args);
  rubsim::RunUpArgs runup_args;
  rubsim::add_runup_command(app, runup_args);
  rubsim::ScriptArgs script_args;
  rubsim::add_script_commands(app, script_args);
  rubsim::MeasuredArgs measured_args;
  rubsim::add_measured_command(app, measured_args);
  rubsim::AnimateArgs animate_args;
  rubsim::add_animate_command(app, animate_args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return fail(kExitBadInput, std::string(e.what()) + " (see rubsim --help)");
  }
  try {
    if (app.got_subcommand("run")) return run_command(run_args);
    if (app.got_subcommand("modal")) return modal_command(modal_args);
    if (app.got_subcommand("check")) return check_command(check_args);
    if (app.got_subcommand("sweep")) return rubsim::sweep_command(sweep_args);
    if (app.got_subcommand("runup")) return rubsim::runup_command(runup_args);
    if (app.got_subcommand("measured")) return rubsim::measured_command(measured_args);
    if (rubsim::script_command_given(script_args)) return rubsim::script_command(script_args);
    if (rubsim::animate_command_given(app)) return rubsim::animate_command(animate_args);
  } catch (const rubsim::ScenarioError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const InputError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const rubsim::AnimateError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const rubsim::ModelError& e) {
    return fail(kExitBadInput, e.what());
  } catch (const std::exception& e) {
    return fail(kExitRunFailed, std::string("the run failed: ") + e.what());
  }
  return fail(kExitBadInput, "no subcommand (see rubsim --help)");
}
