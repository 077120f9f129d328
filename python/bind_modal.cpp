// Modal analysis, Campbell diagram and critical speeds as numpy arrays: the analysis of
// `rubsim modal` (app/modal_command.h analyse_modal), of a scenario's rotor or of a
// RotorDefinition, in the units and codes of its HDF5 file.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>

#include "app/modal_command.h"
#include "app/rotor_scenario.h"
#include "bindings.h"
#include "rotor/rigs.h"
#include "rotor/shaft.h"

namespace rubsim::python {

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

double whirl_code(rotor::Whirl w) {
  return w == rotor::Whirl::kForward ? 1.0 : (w == rotor::Whirl::kBackward ? -1.0 : 0.0);
}

/// The result as numpy arrays (copies: computed once).
struct PyModal {
  // standing modes (the table of `rubsim modal`, modal/standing)
  py::array_t<int> mode;                  ///< 1-based
  py::array_t<int> kind;                  ///< 0 bending x, 1 bending y, 2 torsion
  py::array_t<double> frequency;          ///< [Hz]
  py::array_t<double> omega;              ///< [rad/s]
  Eigen::MatrixXd shapes;                 ///< n_dofs x modes, mass-normalised
  // Campbell diagram (modal/campbell)
  py::array_t<double> speeds;             ///< Omega [rad/s]
  py::array_t<double> speeds_rpm;         ///< [rpm]
  Eigen::MatrixXd campbell_frequency;     ///< tracks x speeds [Hz] (NaN: lost)
  Eigen::MatrixXd campbell_zeta;          ///< tracks x speeds [-]
  Eigen::MatrixXd campbell_whirl;         ///< tracks x speeds: +1 F, -1 B, 0 none
  std::vector<std::string> track_labels;  ///< "1F", "2B", "3T", ...
  // critical speeds (modal/critical)
  py::array_t<double> critical_rpm;       ///< [rpm]
  py::array_t<double> critical_Omega;     ///< [rad/s]
  py::array_t<int> critical_track;        ///< 1-based
  py::array_t<double> critical_whirl;     ///< +1 F, -1 B, 0 none
};

PyModal to_py(const ModalResult& r) {
  PyModal p;
  const auto n = static_cast<py::ssize_t>(r.standing.size());
  p.mode = py::array_t<int>(n);
  p.kind = py::array_t<int>(n);
  p.frequency = py::array_t<double>(n);
  p.omega = py::array_t<double>(n);
  auto mode = p.mode.mutable_unchecked<1>();
  auto kind = p.kind.mutable_unchecked<1>();
  auto f = p.frequency.mutable_unchecked<1>();
  auto w = p.omega.mutable_unchecked<1>();
  const Eigen::Index n_dofs = n > 0 ? r.standing.front().shape.size() : 0;
  p.shapes.resize(n_dofs, n);
  for (py::ssize_t i = 0; i < n; ++i) {
    const rotor::Mode& mo = r.standing[static_cast<std::size_t>(i)];
    mode(i) = static_cast<int>(i + 1);
    kind(i) = static_cast<int>(mo.kind);
    f(i) = mo.omega / kTwoPi;
    w(i) = mo.omega;
    p.shapes.col(i) = mo.shape;
  }
  const rotor::CampbellDiagram& c = r.campbell;
  const auto ns = static_cast<py::ssize_t>(c.speeds.size());
  const auto nt = static_cast<Eigen::Index>(c.tracks.size());
  p.speeds = py::array_t<double>(ns);
  p.speeds_rpm = py::array_t<double>(ns);
  auto sp = p.speeds.mutable_unchecked<1>();
  auto sr = p.speeds_rpm.mutable_unchecked<1>();
  for (py::ssize_t s = 0; s < ns; ++s) {
    sp(s) = c.speeds[static_cast<std::size_t>(s)];
    sr(s) = c.speeds[static_cast<std::size_t>(s)] / rotor::rpm(1.0);
  }
  p.campbell_frequency.resize(nt, ns);
  p.campbell_zeta.resize(nt, ns);
  p.campbell_whirl.resize(nt, ns);
  for (Eigen::Index t = 0; t < nt; ++t)
    for (py::ssize_t s = 0; s < ns; ++s) {
      const rotor::CampbellTrack& tr = c.tracks[static_cast<std::size_t>(t)];
      p.campbell_frequency(t, s) = tr.omega[static_cast<std::size_t>(s)] / kTwoPi;
      p.campbell_zeta(t, s) = tr.zeta[static_cast<std::size_t>(s)];
      p.campbell_whirl(t, s) = whirl_code(tr.whirl[static_cast<std::size_t>(s)]);
    }
  p.track_labels = r.track_labels;
  const auto nc = static_cast<py::ssize_t>(r.critical.size());
  p.critical_rpm = py::array_t<double>(nc);
  p.critical_Omega = py::array_t<double>(nc);
  p.critical_track = py::array_t<int>(nc);
  p.critical_whirl = py::array_t<double>(nc);
  auto cr = p.critical_rpm.mutable_unchecked<1>();
  auto cO = p.critical_Omega.mutable_unchecked<1>();
  auto ct = p.critical_track.mutable_unchecked<1>();
  auto cw = p.critical_whirl.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < nc; ++i) {
    const rotor::CriticalSpeed& k = r.critical[static_cast<std::size_t>(i)];
    cr(i) = k.Omega / rotor::rpm(1.0);
    cO(i) = k.Omega;
    ct(i) = k.track + 1;
    cw(i) = whirl_code(k.whirl);
  }
  return p;
}

ModalSettings settings(std::optional<std::vector<double>> speeds_rpm, int modes) {
  if (modes < 1) throw py::value_error("modal: modes must be >= 1, got " + std::to_string(modes));
  ModalSettings s;
  s.modes = modes;
  if (speeds_rpm) s.speeds_rpm = *speeds_rpm;
  return s;
}

}  // namespace

void bind_modal(py::module_& m) {
  py::class_<PyModal>(
      m, "ModalResult",
      "Standing modes, Campbell diagram and critical speeds (rotor/modal.h (A1)-(A6)), the "
      "numbers of `rubsim modal` (app/modal_command.h) as numpy arrays.")
      .def_readonly("mode", &PyModal::mode, "standing mode number (1-based)")
      .def_readonly("kind", &PyModal::kind, "0 bending x, 1 bending y, 2 torsion")
      .def_readonly("frequency", &PyModal::frequency, "standing frequency [Hz]")
      .def_readonly("omega", &PyModal::omega, "standing frequency [rad/s]")
      .def_readonly("shapes", &PyModal::shapes, "(n_dofs, modes) mass-normalised shapes")
      .def_readonly("speeds", &PyModal::speeds, "Campbell spin speeds Omega [rad/s]")
      .def_readonly("speeds_rpm", &PyModal::speeds_rpm, "Campbell spin speeds [rpm]")
      .def_readonly("campbell_frequency", &PyModal::campbell_frequency,
                    "(tracks, speeds) damped frequency [Hz], NaN where a track is lost")
      .def_readonly("campbell_zeta", &PyModal::campbell_zeta, "(tracks, speeds) damping ratio")
      .def_readonly("campbell_whirl", &PyModal::campbell_whirl,
                    "(tracks, speeds) +1 forward, -1 backward, 0 none")
      .def_readonly("track_labels", &PyModal::track_labels, "'1F', '2B', '3T', ...")
      .def_readonly("critical_rpm", &PyModal::critical_rpm, "1x critical speeds [rpm]")
      .def_readonly("critical_Omega", &PyModal::critical_Omega, "[rad/s]")
      .def_readonly("critical_track", &PyModal::critical_track, "track (1-based)")
      .def_readonly("critical_whirl", &PyModal::critical_whirl, "+1 F, -1 B, 0 none");

  m.def("modal_scenario", [](const std::string& text, const std::string& source,
                             std::optional<std::vector<double>> speeds_rpm, int modes) {
    const RotorScenario rotor = parse_rotor_scenario(text, source);
    return to_py(analyse_modal(rotor, settings(std::move(speeds_rpm), modes)));
  }, py::arg("text"), py::arg("source"), py::arg("speeds_rpm") = py::none(), py::arg("modes") = 6,
        "`rubsim modal` of a scenario's text (rubsim.modal takes a path, text or definition)");
  m.def("modal_definition", [](const rotor::RotorDefinition& definition,
                               std::optional<std::vector<double>> speeds_rpm, int modes) {
    RotorScenario rotor;
    rotor.definition = definition;
    rotor.rotor = rotor::build_rotor(definition);
    return to_py(analyse_modal(rotor, settings(std::move(speeds_rpm), modes)));
  }, py::arg("definition"), py::arg("speeds_rpm") = py::none(), py::arg("modes") = 6,
        "the same analysis of a RotorDefinition");
}

}  // namespace rubsim::python
