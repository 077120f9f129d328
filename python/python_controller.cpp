// A Python controller as an engine Controller (engine/control.h): sample(t, y, u) takes the GIL,
// calls the object's sample(t, measurements) and copies the returned outputs into u. The engine
// does the rest as for a C++ controller: the sampling at T_c, the zero-order hold, the delay
// and the sensor models (C5).
#include <pybind11/numpy.h>

#include <cmath>

#include "bindings.h"
#include "base/format.h"
#include "engine/model_builder.h"

namespace rubsim::python {

namespace {

class PythonController final : public Controller {
 public:
  PythonController(py::object object, std::string name)
      : object_(std::move(object)), sample_(object_.attr("sample")), name_(std::move(name)) {}
  ~PythonController() override {
    if (!Py_IsInitialized()) return;  // at interpreter exit the objects are gone already
    py::gil_scoped_acquire gil;
    sample_ = py::object();
    object_ = py::object();
  }
  std::string name() const override { return name_; }

  /// Calls the object's reset() if it has one (a fresh run: make_data).
  std::unique_ptr<ControllerState> make_state() const override {
    py::gil_scoped_acquire gil;
    if (py::hasattr(object_, "reset")) {
      try {
        object_.attr("reset")();
      } catch (py::error_already_set& e) {
        throw PythonCallbackError("controller '" + name_ + "': reset() raised:\n" +
                                  format_python_error(e));
      }
    }
    return std::make_unique<ControllerState>();
  }

  void sample(double t, const double* y, int ny, double* u, int nu,
              ControllerState&) const override {
    py::gil_scoped_acquire gil;
    try {
      py::array_t<double> measurements(ny, y);  // a copy: the object may keep it
      py::object result = sample_(t, measurements);
      const auto out = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(result);
      if (!out) {
        PyErr_Clear();
        throw PythonCallbackError("controller '" + name_ + "' at t = " + num(t) +
                                  " s: sample() must return " + std::to_string(nu) +
                                  " numbers, got " + std::string(py::str(py::type::of(result))));
      }
      if (out.ndim() > 1 || out.size() != nu)
        throw PythonCallbackError("controller '" + name_ + "' at t = " + num(t) +
                                  " s: sample() returned " + std::to_string(out.size()) +
                                  " values, expected " + std::to_string(nu) + " (its outputs)");
      const double* v = out.data();
      for (int j = 0; j < nu; ++j) {
        if (!std::isfinite(v[j]))
          throw PythonCallbackError("controller '" + name_ + "' at t = " + num(t) +
                                    " s: output " + std::to_string(j) + " is not finite (" +
                                    num(v[j]) + ")");
        u[j] = v[j];
      }
    } catch (py::error_already_set& e) {
      throw PythonCallbackError("controller '" + name_ + "' at t = " + num(t) +
                                " s: sample() raised:\n" + format_python_error(e));
    }
  }

  void validate(const Model&, int ny, int nu, double period) const override {
    py::gil_scoped_acquire gil;
    if (!py::hasattr(object_, "validate")) return;
    try {
      object_.attr("validate")(ny, nu, period);
    } catch (py::error_already_set& e) {
      throw ModelError("controller '" + name_ + "': " + std::string(py::str(e.value())));
    }
  }

 private:
  py::object object_;
  py::object sample_;
  std::string name_;
};

}  // namespace

std::shared_ptr<const Controller> python_controller(py::object controller) {
  if (!py::hasattr(controller, "sample") || !PyCallable_Check(controller.attr("sample").ptr()))
    throw py::type_error("add_controller: a controller is a PidController or an object with a "
                         "method sample(t, measurements) -> outputs, got " +
                         std::string(py::str(py::type::of(controller))));
  std::string name;
  py::object n = py::getattr(controller, "name", py::none());
  if (PyCallable_Check(n.ptr())) n = n();
  name = n.is_none() ? std::string(py::str(py::type::of(controller).attr("__name__")))
                     : std::string(py::str(n));
  return std::make_shared<PythonController>(std::move(controller), std::move(name));
}

}  // namespace rubsim::python
