// `rubsim plot` and `rubsim compare`: exec python3 on scripts/plot.py or scripts/compare.py
// (app/script_commands.h).
#include "app/script_commands.h"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>
#include <sys/stat.h>
#include <vector>

#ifndef RUBSIM_SCRIPTS_DIR
#define RUBSIM_SCRIPTS_DIR ""
#endif

namespace rubsim {

namespace {

constexpr const char* kDefaultPython = "/usr/bin/python3";

bool is_file(const std::string& path) {
  struct stat st {};
  return !path.empty() && ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

/// The running executable (/proc/self/exe), empty if it cannot be read.
std::string executable_path() {
  std::vector<char> buf(4096);
  const ssize_t n = ::readlink("/proc/self/exe", buf.data(), buf.size() - 1);
  if (n <= 0) return "";
  return std::string(buf.data(), static_cast<std::size_t>(n));
}

/// Folder of the running executable, empty if it cannot be read.
std::string executable_dir() {
  const std::string path = executable_path();
  const std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? "" : path.substr(0, slash);
}

int fail(int code, const std::string& message) {
  std::cerr << "rubsim: error: " << message << std::endl;
  return code;
}

}  // namespace

void add_script_commands(CLI::App& app, ScriptArgs& args) {
  args.plot = app.add_subcommand(
      "plot",
      "thesis-style figures of a result file as PNG: runs scripts/plot.py with the arguments "
      "(rubsim plot --help shows its options)");
  args.compare = app.add_subcommand(
      "compare",
      "side-by-side summary of two runs: runs scripts/compare.py with the arguments "
      "(rubsim compare --help shows its options)");
  for (CLI::App* sub : {args.plot, args.compare}) {
    sub->prefix_command();  // every argument stays in remaining(), unparsed
    sub->set_help_flag();   // --help goes to the script
  }
}

bool script_command_given(const ScriptArgs& args) {
  return (args.plot != nullptr && args.plot->parsed()) ||
         (args.compare != nullptr && args.compare->parsed());
}

std::string find_script(const std::string& name, const std::string& exe_dir) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("RUBSIM_SCRIPTS_DIR"); env != nullptr && *env != '\0')
    dirs.emplace_back(env);
  if (!exe_dir.empty()) dirs.push_back(exe_dir + "/../share/rubsim/scripts");
  dirs.emplace_back(RUBSIM_SCRIPTS_DIR);
  for (const std::string& dir : dirs) {
    if (dir.empty()) continue;
    const std::string path = dir + "/" + name;
    if (is_file(path)) return path;
  }
  return "";
}

int script_command(const ScriptArgs& args) {
  const bool plot = args.plot != nullptr && args.plot->parsed();
  const CLI::App* sub = plot ? args.plot : args.compare;
  const std::string name = plot ? "plot.py" : "compare.py";
  const char* env = std::getenv("RUBSIM_PYTHON");
  const std::string python = env != nullptr && *env != '\0' ? env : kDefaultPython;
  if (::access(python.c_str(), X_OK) != 0)
    return fail(1, "rubsim " + sub->get_name() + " needs " + python +
                       " (not found or not executable: " + std::strerror(errno) +
                       "); install Debian's python3, python3-h5py, python3-matplotlib and "
                       "python3-numpy (scripts/setup), or set RUBSIM_PYTHON");
  const std::string script = find_script(name, executable_dir());
  if (script.empty())
    return fail(1, "rubsim " + sub->get_name() + ": cannot find scripts/" + name +
                       " (looked in $RUBSIM_SCRIPTS_DIR, <rubsim>/../share/rubsim/scripts and " +
                       std::string(RUBSIM_SCRIPTS_DIR) + "); set RUBSIM_SCRIPTS_DIR");
  std::vector<std::string> argv_text = {python, script};
  for (const std::string& a : sub->remaining()) argv_text.push_back(a);
  std::vector<char*> argv;
  for (std::string& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The scripts read measured records through this rubsim (`rubsim measured`, scripts/measured.py).
  if (const std::string exe = executable_path(); !exe.empty()) ::setenv("RUBSIM_EXE", exe.c_str(), 1);
  std::cout.flush();
  ::execv(python.c_str(), argv.data());
  return fail(2, "rubsim " + sub->get_name() + ": cannot run " + python + " " + script + ": " +
                     std::strerror(errno));
}

}  // namespace rubsim
