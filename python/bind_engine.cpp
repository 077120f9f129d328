// Model, Data (numpy views), ModelBuilder, step, simulate, scenario files, the error types.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstddef>
#include <optional>
#include <type_traits>

#include "app/rotor_scenario.h"
#include "app/scenario.h"
#include "bindings.h"
#include "elements/signal_force.h"
#include "engine/element.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"
#include "engine/step.h"

namespace rubsim::python {

namespace {

/// A 1-D numpy view of n elements at p, keeping `owner` alive; read-only unless `writable`.
py::object view(const std::shared_ptr<Data>& owner, void* p, py::ssize_t n, const py::dtype& dt,
                bool writable) {
  const py::array::ShapeContainer shape{n};
  const py::array::StridesContainer strides{dt.itemsize()};
  py::array a;
  if (n == 0) {
    a = py::array(dt, shape, strides);
  } else {
    auto* keep = new std::shared_ptr<Data>(owner);
    py::capsule base(keep, [](void* v) { delete static_cast<std::shared_ptr<Data>*>(v); });
    a = py::array(dt, shape, strides, p, base);
  }
  if (!writable) py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(a);
}

/// The fields of StepStats as a numpy record (names, formats, byte offsets).
py::dtype step_stats_dtype() {
  static_assert(std::is_standard_layout_v<StepStats>, "offsetof needs a standard-layout type");
  static_assert(sizeof(SolveStatus) == sizeof(int), "status is read as int32");
  py::list names, formats, offsets;
  auto field = [&](const char* name, const char* format, std::size_t offset) {
    names.append(name);
    formats.append(format);
    offsets.append(offset);
  };
  const std::size_t s = offsetof(StepStats, solve), c = offsetof(StepStats, correction);
  field("status", "i4", s + offsetof(SolveStats, status));
  field("iterations", "i4", s + offsetof(SolveStats, iterations));
  field("residual", "f8", s + offsetof(SolveStats, residual));
  field("change", "f8", s + offsetof(SolveStats, change));
  field("correction_status", "i4", c + offsetof(SolveStats, status));
  field("correction_iterations", "i4", c + offsetof(SolveStats, iterations));
  field("correction_residual", "f8", c + offsetof(SolveStats, residual));
  field("active_contacts", "i4", offsetof(StepStats, active_contacts));
  field("max_penetration", "f8", offsetof(StepStats, max_penetration));
  field("max_joint_violation", "f8", offsetof(StepStats, max_joint_violation));
  field("retried", "?", offsetof(StepStats, retried));
  py::dict d;
  d["names"] = names;
  d["formats"] = formats;
  d["offsets"] = offsets;
  d["itemsize"] = sizeof(StepStats);
  return py::dtype::from_args(d);
}

void check_pair(const Model& model, const PyData& data) {
  if (data.model.get() != &model)
    throw py::value_error("data was made for another model (rubsim.Data(model) makes one for it)");
}

/// Everything a `rubsim run` prints after the run.
struct SimulateResult {
  RunSummary summary;
  std::string rub_summary;         ///< rub state per revolution ("" without a rotor-ring contact)
  std::string controller_summary;  ///< the controllers' summary lines
  std::string output;              ///< the HDF5 file ("" when none was written)
  std::string text() const {
    return format_summary(summary) + rub_summary + controller_summary +
           "output:                " + (output.empty() ? "none" : output) + "\n";
  }
};

ScenarioOverrides overrides(std::optional<double> t_end, std::optional<double> dt) {
  ScenarioOverrides o;
  o.t_end = t_end;
  o.dt = dt;
  return o;
}

std::shared_ptr<Model> shared(Model&& m) { return std::make_shared<Model>(std::move(m)); }

/// simulate() as `rubsim run` does it (app/main.cpp run_command): the rub state of a rotor-ring
/// model (the model's observer, streamed into the file), the GIL released while stepping; `progress(t, t_end)` at most
/// every `interval` wall seconds (and at the end); Ctrl-C stops the run at the next output row.
SimulateResult simulate_py(const std::shared_ptr<Model>& model, PyData* data_in,
                           const std::string& output, const py::object& progress,
                           double interval) {
  std::unique_ptr<PyData> own;
  PyData* d = data_in;
  if (d == nullptr) {
    own = make_py_data(model);
    d = own.get();
  }
  check_pair(*model, *d);
  if (!progress.is_none() && !PyCallable_Check(progress.ptr()))
    throw py::type_error("simulate: progress must be callable as progress(t, t_end), got " +
                         std::string(py::str(py::type::of(progress))));
  const bool writes = !output.empty() && model->output_every > 0;
  RunOptions run;
  run.output_path = writes ? output : "";
  using Clock = std::chrono::steady_clock;
  Clock::time_point last = Clock::now();
  const double t_end = model->options.t_end;
  run.observer = [&](const Model&, const Data& data) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (progress.is_none()) return;
    const Clock::time_point now = Clock::now();
    if (std::chrono::duration<double>(now - last).count() < interval && data.t < t_end) return;
    last = now;
    try {
      progress(data.t, t_end);
    } catch (py::error_already_set& e) {
      throw PythonCallbackError("simulate: the progress callback raised at t = " +
                                std::to_string(data.t) + " s:\n" + format_python_error(e));
    }
  };
  SimulateResult result;
  {
    py::gil_scoped_release release;
    result.summary = simulate(*model, *d->data, run);  // with the model's rub-state observer
    result.rub_summary = run_rub_summary(*model, *d->data);
  }
  for (std::size_t c = 0; c < model->controllers.size(); ++c)
    result.controller_summary +=
        model->controllers[c].controller->summary(*d->data->controllers[c].state);
  result.output = writes ? output : "";
  return result;
}

}  // namespace

std::unique_ptr<PyData> make_py_data(std::shared_ptr<const Model> model) {
  auto d = std::make_unique<PyData>();
  d->data = std::make_shared<Data>(make_data(*model));
  d->model = std::move(model);
  Data& x = *d->data;
  const py::dtype f8 = py::dtype::of<double>(), b1("bool");
  d->q = view(d->data, x.q.data(), x.q.size(), f8, true);
  d->u = view(d->data, x.u.data(), x.u.size(), f8, true);
  d->La = view(d->data, x.La.data(), x.La.size(), f8, false);
  d->active = view(d->data, x.active.data(), static_cast<py::ssize_t>(x.active.size()), b1, false);
  d->signals = view(d->data, x.signals.data(), x.signals.size(), f8, false);
  {
    auto* keep = new std::shared_ptr<Data>(d->data);
    py::capsule base(keep, [](void* v) { delete static_cast<std::shared_ptr<Data>*>(v); });
    py::array a(step_stats_dtype(), py::array::ShapeContainer{}, py::array::StridesContainer{},
                &x.step_stats, base);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    d->step_stats = std::move(a);
  }
  return d;
}

std::string format_python_error(const py::error_already_set& e) {
  py::object lines =
      py::module_::import("traceback").attr("format_exception")(e.type(), e.value(), e.trace());
  std::string text = py::str(py::str("").attr("join")(lines));
  while (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

void bind_errors(py::module_& m) {
  (void)m;
  // Raised as the classes of rubsim/errors.py (ScenarioError carries file, line, column).
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise = [](const char* cls, const char* what) {
      py::object type = py::module_::import("rubsim.errors").attr(cls);
      PyErr_SetObject(type.ptr(), type(what).ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      raise("ScenarioError", e.what());
    } catch (const ModelError& e) {
      raise("ModelError", e.what());
    } catch (const SolverError& e) {
      raise("SolverError", e.what());
    } catch (const PythonCallbackError& e) {
      raise("ControllerError", e.what());
    }
  });
}

void bind_engine(py::module_& m) {
  py::class_<Options>(m, "Options", "Engine options (engine/model.h): units in brackets.")
      .def(py::init<>())
      .def_readwrite("dt", &Options::dt, "step [s]")
      .def_readwrite("t_end", &Options::t_end, "end time [s]")
      .def_readwrite("t0", &Options::t0, "start time [s]")
      .def_readwrite("theta", &Options::theta, "Moreau-Jean theta in [0.5, 1]")
      .def_readwrite("gamma", &Options::gamma, "activation look-ahead in [0, 1]")
      .def_readwrite("g_tol", &Options::g_tol, "activation tolerance [m]")
      .def_readwrite("position_correction", &Options::position_correction, "(S9) on/off")
      .def_readwrite("gravity", &Options::gravity, "gravity (3,) [m/s^2]")
      .def_readwrite("output_interval", &Options::output_interval,
                     "[s], a multiple of dt; 0: no output")
      .def_readwrite("flush_interval", &Options::flush_interval, "[s] of simulated time");

  py::class_<Model, std::shared_ptr<Model>>(
      m, "Model",
      "A built model (immutable; engine/model.h). Made by read_scenario, parse_scenario or "
      "ModelBuilder.build().")
      .def_property_readonly("nq", [](const Model& x) { return x.nq; }, "number of positions q")
      .def_property_readonly("nu", [](const Model& x) { return x.nu; }, "number of velocities u")
      .def_property_readonly("n_rows", [](const Model& x) { return x.n_rows; },
                             "constraint rows m (size of La)")
      .def_property_readonly("options", [](const Model& x) { return x.options; },
                             "the engine options (a copy)")
      .def_property_readonly("output_every", [](const Model& x) { return x.output_every; },
                             "steps per output row (0: no output)")
      .def_property_readonly("description", [](const Model& x) { return x.description; })
      .def_property_readonly("bodies", [](const Model& x) {
        std::vector<std::string> n;
        for (const Body& b : x.bodies) n.push_back(b.name);
        return n;
      }, "body names, in index order")
      .def_property_readonly("frames", [](const Model& x) {
        std::vector<std::string> n;
        for (const Frame& f : x.frames) n.push_back(f.name);
        return n;
      }, "frame names, in index order")
      .def_property_readonly("contacts", [](const Model& x) {
        std::vector<std::string> n;
        for (const Contact& c : x.contacts) n.push_back(c.name);
        return n;
      }, "contact names (the order of Data.active)")
      .def_property_readonly("contact_row", [](const Model& x) { return x.contact_row; },
                             "first row of each contact in La")
      .def_property_readonly("signals", [](const Model& x) {
        std::vector<std::string> n;
        for (const Signal& s : x.signals) n.push_back(s.name);
        return n;
      }, "signal names (the order of Data.signals)")
      .def_property_readonly("sensors", [](const Model& x) {
        std::vector<std::string> n;
        for (const Sensor& s : x.sensors) n.push_back(s.name);
        return n;
      }, "sensor names")
      .def_property_readonly("controllers", [](const Model& x) {
        std::vector<std::string> n;
        for (const ControllerSlot& c : x.controllers) n.push_back(c.controller->name());
        return n;
      }, "controller names")
      .def("find_frame", &Model::find_frame, "frame index by name, -1 if absent")
      .def("find_body", &Model::find_body, "body index by name, -1 if absent")
      .def("find_signal", &Model::find_signal, "signal index by name, -1 if absent")
      .def("find_sensor", &Model::find_sensor, "sensor index by name, -1 if absent");

  py::class_<RunStats>(m, "RunStats", "Totals of the run so far (engine/data.h); live.")
      .def_readonly("steps", &RunStats::steps)
      .def_readonly("solver_iterations", &RunStats::solver_iterations)
      .def_readonly("max_solver_iterations", &RunStats::max_solver_iterations)
      .def_readonly("nonconverged_steps", &RunStats::nonconverged_steps)
      .def_readonly("factorisations", &RunStats::factorisations)
      .def_readonly("max_penetration", &RunStats::max_penetration, "[m]");

  py::class_<PyData>(
      m, "Data",
      "The state of a run of one model (engine/data.h). q, u, La, active and signals are numpy "
      "views on the C++ storage: the same array objects for the whole life of the Data, updated "
      "in place by step() and simulate(). q and u are writable (set a state between steps); La "
      "[N s], active (per contact) and signals are read-only.")
      .def(py::init([](std::shared_ptr<Model> model) { return make_py_data(std::move(model)); }),
           py::arg("model"), "sized for the model, at its initial state (make_data)")
      .def_property_readonly("model", [](const PyData& d) { return std::const_pointer_cast<Model>(d.model); })
      .def_property_readonly("t", [](const PyData& d) { return d.data->t; }, "time [s]")
      .def_property_readonly("q", [](const PyData& d) { return d.q; }, "positions (nq,) [m, rad]")
      .def_property_readonly("u", [](const PyData& d) { return d.u; },
                             "velocities (nu,) [m/s, rad/s]")
      .def_property_readonly("La", [](const PyData& d) { return d.La; },
                             "impulses of the last step (n_rows,) [N s], read-only")
      .def_property_readonly("active", [](const PyData& d) { return d.active; },
                             "per contact: active in the last step (bool), read-only")
      .def_property_readonly("signals", [](const PyData& d) { return d.signals; },
                             "held signal values, read-only")
      .def_property_readonly("step_stats", [](const PyData& d) { return d.step_stats; },
                             "statistics of the last step: a read-only 0-d numpy record on "
                             "Data's StepStats (fields status (0 converged, 1 max iterations, "
                             "2 diverged), iterations, residual, change [N s], "
                             "correction_status, correction_iterations, correction_residual, "
                             "active_contacts, max_penetration [m], max_joint_violation, retried)")
      .def_property_readonly("run_stats", [](const PyData& d) -> const RunStats& {
        return d.data->run_stats;
      }, py::return_value_policy::reference_internal, "totals so far")
      .def("frame_position", [](const PyData& d, int frame) {
        if (frame < 0 || frame >= static_cast<int>(d.data->frames.size()))
          throw py::index_error("frame_position: no frame " + std::to_string(frame));
        return Eigen::Vector3d(d.data->frames[static_cast<std::size_t>(frame)].r);
      }, py::arg("frame"), "position (3,) [m] of a frame at the last step (a copy)")
      .def("average_force", [](const PyData& d, int row) {
        if (row < 0 || row >= d.model->n_rows)
          throw py::index_error("average_force: no constraint row " + std::to_string(row));
        return average_force(*d.model, *d.data, row);
      }, py::arg("row"), "(S11a) average force of a row over the output interval so far [N]");

  m.def("step", [](const Model& model, PyData& data) {
    check_pair(model, data);
    py::gil_scoped_release release;
    step(model, *data.data);
  }, py::arg("model"), py::arg("data"),
        "Advances data by one step of model.options.dt (engine/step.h); the GIL is released "
        "(Python controllers take it back for their samples).");

  py::class_<RunSummary>(m, "RunSummary", "Totals of a run (engine/simulate.h).")
      .def_readonly("steps", &RunSummary::steps)
      .def_readonly("t_end", &RunSummary::t_end, "simulated time reached [s]")
      .def_readonly("wall_time", &RunSummary::wall_time, "[s]")
      .def_readonly("solver_iterations", &RunSummary::solver_iterations)
      .def_readonly("max_solver_iterations", &RunSummary::max_solver_iterations)
      .def_readonly("nonconverged_steps", &RunSummary::nonconverged_steps)
      .def_readonly("factorisations", &RunSummary::factorisations)
      .def_readonly("max_penetration", &RunSummary::max_penetration, "[m]")
      .def_readonly("max_joint_violation", &RunSummary::max_joint_violation, "[m or rad]")
      .def_readonly("output_rows", &RunSummary::output_rows);
  py::class_<SimulateResult>(m, "SimulateResult", "What simulate() returns.")
      .def_readonly("summary", &SimulateResult::summary)
      .def_readonly("rub_summary", &SimulateResult::rub_summary,
                    "rub state per revolution ('' without a rotor-ring contact)")
      .def_readonly("controller_summary", &SimulateResult::controller_summary)
      .def_readonly("output", &SimulateResult::output, "the HDF5 file, '' if none")
      .def("__str__", &SimulateResult::text);

  m.def("simulate", &simulate_py, py::arg("model"), py::arg("data") = nullptr,
        py::arg("output") = "", py::arg("progress") = py::none(),
        py::arg("progress_interval") = 1.0,
        "Runs model from data's state (a fresh Data if None) to options.t_end, writing the HDF5 "
        "file `output` (docs/hdf5-layout.md; '' none) as `rubsim run` does, with the rub state of "
        "a rotor-ring model. progress(t, t_end) is called at most every progress_interval wall "
        "seconds. The GIL is released while stepping. Raises SolverError, ControllerError (a "
        "Python controller or callback raised; the message holds its traceback) and "
        "RuntimeError; the file keeps the rows written before.");

  m.def("read_scenario", [](const std::string& path, std::optional<double> t_end,
                            std::optional<double> dt) {
    return shared(read_scenario(path, overrides(t_end, dt)));
  }, py::arg("path"), py::arg("t_end") = py::none(), py::arg("dt") = py::none(),
        "Reads and builds a scenario file (docs/scenario-format.md). Raises ScenarioError with "
        "file, line and column.");
  m.def("parse_scenario", [](const std::string& text, const std::string& source,
                             std::optional<double> t_end, std::optional<double> dt) {
    return shared(parse_scenario(text, source, overrides(t_end, dt)));
  }, py::arg("text"), py::arg("source") = "<text>", py::arg("t_end") = py::none(),
        py::arg("dt") = py::none(),
        "As read_scenario, from YAML text; `source` names it in messages.");
  m.def("read_scenario_text", &read_scenario_text, py::arg("path"),
        "The text of a scenario file (ScenarioError if it cannot be read).");

  py::class_<ModelBuilder>(m, "ModelBuilder",
                           "Assembles a Model (engine/model_builder.h); build() validates it.")
      .def(py::init<>())
      .def_property_readonly("options", [](ModelBuilder& b) -> Options& { return b.options(); },
                             py::return_value_policy::reference_internal,
                             "the engine options of the model (edit in place)")
      .def("set_gravity", &ModelBuilder::set_gravity, py::arg("g"), "gravity (3,) [m/s^2]")
      .def("set_description", &ModelBuilder::set_description, py::arg("text"))
      .def("add_signal", &ModelBuilder::add_signal, py::arg("name"), py::arg("initial") = 0.0,
           py::arg("unit") = "-",
           "a signal (held controller output) with its unit (its output column label); returns "
           "its index")
      .def("add_sensor", &ModelBuilder::add_sensor, py::arg("sensor"),
           "a Sensor (engine/control.h (C5)); returns its index")
      .def("add_signal_force", [](ModelBuilder& b, const std::string& name, int frame,
                                  std::array<int, 3> force_signals, int torque_signal) {
        b.add_force_element(
            std::make_shared<SignalForce>(name, frame, force_signals, torque_signal));
      }, py::arg("name"), py::arg("frame"), py::arg("force_signals"), py::arg("torque_signal") = -1,
           "(E1) a force on `frame` along world x, y, z from three signals (-1: none)")
      .def("add_controller", [](ModelBuilder& b, py::object controller, double period,
                                const std::vector<int>& sensors, const std::vector<int>& outputs,
                                bool delay) {
        std::shared_ptr<const Controller> c;
        if (py::isinstance<Controller>(controller))
          c = controller.cast<std::shared_ptr<Controller>>();
        else
          c = python_controller(controller);
        return b.add_controller(c, period, sensors, outputs, delay);
      }, py::arg("controller"), py::arg("period"), py::arg("sensors"), py::arg("outputs"),
           py::arg("delay") = false,
           "A sampled controller at period T_c [s] (a multiple of dt): a C++ one (PidController) "
           "or a Python object with sample(t, measurements) -> outputs (rubsim.Controller). It "
           "reads the sensors in order and writes the signals `outputs`, held between samples; "
           "delay: one period of computation delay. Returns its index.")
      .def("find_frame", &ModelBuilder::find_frame, py::arg("name"))
      .def("find_body", &ModelBuilder::find_body, py::arg("name"))
      .def("find_signal", &ModelBuilder::find_signal, py::arg("name"))
      .def("find_sensor", &ModelBuilder::find_sensor, py::arg("name"))
      .def("build", [](ModelBuilder& b) { return shared(b.build()); },
           "Validates and returns the Model (raises ModelError naming the element); the builder "
           "is left empty.");
}

}  // namespace rubsim::python
