// Sampled control (engine/control.h): sensors, the Controller base, the C++ PID controller.
#include <pybind11/stl.h>

#include "bindings.h"
#include "elements/pid_controller.h"
#include "engine/control.h"
#include "kwargs.h"

namespace rubsim::python {

void bind_control(py::module_& m) {
  py::enum_<SensorKind>(m, "SensorKind", "What a sensor measures (engine/control.h).")
      .value("POSITION", SensorKind::kPosition, "frame position component `axis` [m]")
      .value("VELOCITY", SensorKind::kVelocity, "frame velocity component `axis` [m/s]")
      .value("ANGLE", SensorKind::kAngle, "rotation about world z [rad]")
      .value("ANGULAR_VELOCITY", SensorKind::kAngularVelocity, "component `axis` [rad/s]")
      .value("CONTACT_FORCE", SensorKind::kContactForce, "la = La/dt of `contact` [N]")
      .value("ELEMENT_OUTPUT", SensorKind::kElementOutput, "column of a force element's output")
      .value("SIGNAL", SensorKind::kSignal, "the value of `signal`");

  py::class_<Sensor>(m, "Sensor",
                     "A measured scalar (engine/control.h (C5)): y = Q(s(t - L) + n). Keyword "
                     "construction: Sensor(name='x', kind=SensorKind.POSITION, frame=f, axis=0).")
      .def(kwargs_init<Sensor>())
      .def_readwrite("name", &Sensor::name)
      .def_readwrite("kind", &Sensor::kind)
      .def_readwrite("frame", &Sensor::frame, "frame index (position, velocity, angle kinds)")
      .def_readwrite("relative_to", &Sensor::relative_to, "frame subtracted (-1: none)")
      .def_readwrite("axis", &Sensor::axis, "world component 0, 1, 2")
      .def_readwrite("contact", &Sensor::contact, "CONTACT_FORCE: contact index")
      .def_readwrite("component", &Sensor::component, "CONTACT_FORCE: 0 normal, 1, 2 tangents")
      .def_readwrite("element", &Sensor::element, "ELEMENT_OUTPUT: force element index")
      .def_readwrite("column", &Sensor::column, "ELEMENT_OUTPUT: column")
      .def_readwrite("signal", &Sensor::signal, "SIGNAL: signal index")
      .def_readwrite("noise_std", &Sensor::noise_std, "white noise sigma [unit]")
      .def_readwrite("seed", &Sensor::seed, "noise seed")
      .def_readwrite("latency", &Sensor::latency, "L [s], a multiple of dt")
      .def_readwrite("quantum", &Sensor::quantum, "resolution [unit], 0: none");

  py::class_<Controller, std::shared_ptr<Controller>>(
      m, "CppController", "A controller implemented in C++ (engine/control.h).")
      .def_property_readonly("name", &Controller::name);

  py::class_<PidGains>(m, "PidGains", "Gains of the discrete PID (controller/pid.h (C1)-(C4)).")
      .def(kwargs_init<PidGains>())
      .def_readwrite("K_P", &PidGains::K_P, "[output/input]")
      .def_readwrite("K_I", &PidGains::K_I, "[output/(input s)]")
      .def_readwrite("K_D", &PidGains::K_D, "[output s/input]")
      .def_readwrite("v_max", &PidGains::v_max, "output limit [output]")
      .def_readwrite("T_c", &PidGains::T_c, "sample period [s]");

  py::class_<PidController, Controller, std::shared_ptr<PidController>>(
      m, "PidController",
      "(PC1) one discrete PID per measurement with reference 0 (elements/pid_controller.h): "
      "u_j = clamp(K_P e + K_I I + K_D (e - e_prev)/T_c), e = -y_j; the first sample has no "
      "derivative part.")
      .def(py::init<std::string, const PidGains&>(), py::arg("name"), py::arg("gains"))
      .def_property_readonly("gains", &PidController::gains);
}

}  // namespace rubsim::python
