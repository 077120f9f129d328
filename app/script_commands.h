// `rubsim plot` and `rubsim compare` (docs/validation.md, scripts/README.md): thin dispatchers
// that replace the rubsim process with Debian's python3 running scripts/plot.py or
// scripts/compare.py, every argument after the subcommand passed through unchanged (so
// `rubsim plot --help` is the script's help, and its exit code is rubsim's).
//
//   rubsim plot RESULT.h5 --what orbit|force|deflection|phase|ring|rubstate|campbell ... -o PNG
//   rubsim compare A.h5 [B.h5] [--t-split T | --t-load T] [--json [FILE]] ...
//
// The interpreter: $RUBSIM_PYTHON if set (for other systems and the tests), else /usr/bin/python3.
// The scripts: the first folder holding the script of $RUBSIM_SCRIPTS_DIR, <folder of the rubsim
// executable>/../share/rubsim/scripts (an installed tree), the source tree's scripts/ (compiled
// in, RUBSIM_SCRIPTS_DIR). A missing interpreter or script is bad input (exit 1) with a message
// that says what to install; a missing python3 module (h5py, matplotlib, numpy) is reported by the
// script itself, also with exit code 1.
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace rubsim {

/// The two subcommands once registered (add_script_commands); null before.
struct ScriptArgs {
  CLI::App* plot = nullptr;
  CLI::App* compare = nullptr;
};

/// Registers `plot` and `compare` on the program's CLI11 app: no options of their own, every
/// argument kept for the script (prefix command, no help flag).
void add_script_commands(CLI::App& app, ScriptArgs& args);

/// Whether one of the two subcommands was given on the command line.
bool script_command_given(const ScriptArgs& args);

/// Runs the script of the given subcommand in place of this process (execv). Returns only on
/// failure, after printing the one-line `rubsim: error: ...` on stderr: 1 when the interpreter
/// or the script is missing (the message names it and what to install), 2 when execv itself
/// fails.
int script_command(const ScriptArgs& args);

/// The script file `name` (e.g. "plot.py") in the folders listed above; empty if none has it.
/// `exe_dir` is the folder of the running rubsim executable (empty: not known).
std::string find_script(const std::string& name, const std::string& exe_dir);

}  // namespace rubsim
