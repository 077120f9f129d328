// rubsim._rubsim: the compiled part of the Python package `rubsim` (python/README.md).
#include "bindings.h"

#include "base/version.h"

PYBIND11_MODULE(_rubsim, m) {
  namespace rp = rubsim::python;
  m.doc() = "rubsim's C++ engine (use the package `rubsim`, which re-exports these names)";
  m.attr("__version__") = rubsim::kVersion;
  m.attr("commit") = rubsim::kGitCommit;
  rp::bind_errors(m);
  rp::bind_engine(m);
  rp::bind_control(m);
  rp::bind_rotor(m);
  rp::bind_modal(m);
}
