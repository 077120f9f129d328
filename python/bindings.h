// The extension module rubsim._rubsim (python/README.md): one bind_* function per part of the
// public C++ API, called in this order by module.cpp.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "engine/data.h"
#include "engine/model.h"

namespace rubsim::python {

namespace py = pybind11;

/// A Data with the Model it was made for, and numpy views on its storage (python/README.md,
/// "Views"): created once, the same array objects on every access, never reallocated (Data is
/// sized once by make_data). The views keep the Data alive through a capsule holding `data`.
struct PyData {
  std::shared_ptr<const Model> model;
  std::shared_ptr<Data> data;
  py::object q, u, La, active, signals;  ///< numpy views (q, u writable; the rest read-only)
  py::object step_stats;                 ///< read-only 0-d structured view of Data::step_stats
};

/// A PyData for the model (make_data; a Python controller's reset() is called here).
std::unique_ptr<PyData> make_py_data(std::shared_ptr<const Model> model);

/// Raised from C++ callbacks (controllers, progress) when Python raised: the message holds the
/// formatted Python traceback. Translated to RuntimeError.
class PythonCallbackError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The formatted traceback of the Python exception `e` (call with the GIL held).
std::string format_python_error(const py::error_already_set& e);

/// A Python object with sample(t, measurements) -> outputs as an engine Controller.
std::shared_ptr<const Controller> python_controller(py::object controller);

void bind_errors(py::module_& m);
void bind_engine(py::module_& m);
void bind_control(py::module_& m);
void bind_rotor(py::module_& m);
void bind_modal(py::module_& m);

}  // namespace rubsim::python
