// The rotor-model definition (rotor/model/rotor_model.h) and its parts (rotor/shaft.h), time
// functions, and the thesis rigs as presets (rotor/model/rig_models.h).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "engine/model_builder.h"
#include "kwargs.h"
#include "rotor/model/rig_models.h"
#include "rotor/model/rotor_model.h"
#include "rotor/rigs.h"
#include "rotor/shaft.h"

namespace rubsim::python {

void bind_rotor(py::module_& m) {
  namespace rr = rubsim::rotor;

  py::enum_<TimeFunctionKind>(m, "TimeFunctionKind", "Shapes of engine/time_function.h (F1-F6).")
      .value("CONSTANT", TimeFunctionKind::kConstant)
      .value("STEP", TimeFunctionKind::kStep)
      .value("RAMP", TimeFunctionKind::kRamp)
      .value("SINE", TimeFunctionKind::kSine)
      .value("PULSE", TimeFunctionKind::kPulse)
      .value("TABLE", TimeFunctionKind::kTable);
  py::class_<TimeFunction>(m, "TimeFunction",
                           "f(t) of engine/time_function.h; keyword construction, e.g. "
                           "TimeFunction(kind=TimeFunctionKind.STEP, t0=0.2).")
      .def(kwargs_init<TimeFunction>())
      .def_readwrite("kind", &TimeFunction::kind)
      .def_readwrite("a", &TimeFunction::a, "amplitude [unit of the shaped quantity]")
      .def_readwrite("t0", &TimeFunction::t0, "switch-on time [s]")
      .def_readwrite("T", &TimeFunction::T, "duration (ramp, pulse) [s]")
      .def_readwrite("frequency", &TimeFunction::frequency, "sine frequency [Hz]")
      .def_readwrite("phase", &TimeFunction::phase, "sine phase [rad]")
      .def_readwrite("table_t", &TimeFunction::table_t, "table times [s]")
      .def_readwrite("table_f", &TimeFunction::table_f, "table values")
      .def("__call__", &TimeFunction::operator(), py::arg("t"));
  m.def("constant_speed", &rr::constant_speed, py::arg("Omega"),
        "constant speed profile Omega(t) = Omega [rad/s]");
  m.def("rpm", &rr::rpm, py::arg("n"), "n [rpm] in rad/s");

  py::class_<rr::ShaftSection>(m, "ShaftSection", "A uniform shaft section (rotor/shaft.h).")
      .def(kwargs_init<rr::ShaftSection>())
      .def_readwrite("length", &rr::ShaftSection::length, "[m] > 0")
      .def_readwrite("outer_diameter", &rr::ShaftSection::outer_diameter, "[m] > 0")
      .def_readwrite("inner_diameter", &rr::ShaftSection::inner_diameter, "bore [m]")
      .def_readwrite("E", &rr::ShaftSection::E, "Young's modulus [Pa]")
      .def_readwrite("G", &rr::ShaftSection::G, "shear modulus [Pa]")
      .def_readwrite("rho", &rr::ShaftSection::rho, "density [kg/m^3]")
      .def_readwrite("eta", &rr::ShaftSection::eta, "Kelvin-Voigt damping time [s]")
      .def_readwrite("n_elements", &rr::ShaftSection::n_elements, "0: max_element_length")
      .def_readwrite("max_element_length", &rr::ShaftSection::max_element_length, "[m]");
  py::class_<rr::Disk>(m, "Disk", "A rigid disk on a node (rotor/shaft.h).")
      .def(kwargs_init<rr::Disk>())
      .def_readwrite("node", &rr::Disk::node)
      .def_readwrite("m", &rr::Disk::m, "mass [kg]")
      .def_readwrite("J_p", &rr::Disk::J_p, "polar inertia [kg m^2]")
      .def_readwrite("J_d", &rr::Disk::J_d, "diametral inertia [kg m^2]")
      .def_readwrite("eccentricity", &rr::Disk::eccentricity, "unbalance eccentricity [m]")
      .def_readwrite("phase", &rr::Disk::phase, "[rad]");
  m.def("disk_from_geometry", &rr::disk_from_geometry, py::arg("node"), py::arg("outer_diameter"),
        py::arg("bore"), py::arg("thickness"), py::arg("rho"),
        "a steel-like disk from its geometry [m] and density [kg/m^3]");
  py::class_<rr::Bearing>(m, "Bearing", "A linear bearing on a node (rotor/shaft.h).")
      .def(kwargs_init<rr::Bearing>())
      .def_readwrite("node", &rr::Bearing::node)
      .def_readwrite("k_xx", &rr::Bearing::k_xx, "[N/m]")
      .def_readwrite("k_xy", &rr::Bearing::k_xy, "[N/m]")
      .def_readwrite("k_yx", &rr::Bearing::k_yx, "[N/m]")
      .def_readwrite("k_yy", &rr::Bearing::k_yy, "[N/m]")
      .def_readwrite("d_xx", &rr::Bearing::d_xx, "[N s/m]")
      .def_readwrite("d_xy", &rr::Bearing::d_xy, "[N s/m]")
      .def_readwrite("d_yx", &rr::Bearing::d_yx, "[N s/m]")
      .def_readwrite("d_yy", &rr::Bearing::d_yy, "[N s/m]")
      .def_readwrite("k_tilt", &rr::Bearing::k_tilt, "[N m/rad]")
      .def_readwrite("d_tilt", &rr::Bearing::d_tilt, "[N m s/rad]")
      .def_readwrite("k_phi", &rr::Bearing::k_phi, "torsion to ground [N m/rad]")
      .def_readwrite("d_phi", &rr::Bearing::d_phi, "[N m s/rad]");
  m.def("isotropic_bearing", &rr::isotropic_bearing, py::arg("node"), py::arg("k"), py::arg("d"),
        "k_xx = k_yy = k [N/m], d_xx = d_yy = d [N s/m]");
  py::class_<rr::RotorDefinition>(m, "RotorDefinition",
                                  "Shaft sections, disks and bearings (rotor/shaft.h). The lists "
                                  "are copied: assign whole lists (d.sections = [s]).")
      .def(kwargs_init<rr::RotorDefinition>())
      .def_readwrite("sections", &rr::RotorDefinition::sections)
      .def_readwrite("disks", &rr::RotorDefinition::disks)
      .def_readwrite("bearings", &rr::RotorDefinition::bearings);
  py::class_<rr::Rotor>(m, "Rotor", "An assembled FE rotor (rotor/shaft.h build_rotor).")
      .def_readonly("n_nodes", &rr::Rotor::n_nodes)
      .def_readonly("n_dofs", &rr::Rotor::n_dofs)
      .def_property_readonly("z", [](const rr::Rotor& r) { return r.z; }, "node positions [m]")
      .def_readonly("definition", &rr::Rotor::definition);
  m.def("build_rotor", &rr::build_rotor, py::arg("definition"),
        "assembles and validates a RotorDefinition (ValueError naming the part)");

  py::class_<rr::RotorElementOptions>(m, "RotorElementOptions",
                                      "Options of the rotor body (rotor/model/rotor_element.h).")
      .def(kwargs_init<rr::RotorElementOptions>())
      .def_readwrite("fixed_dofs", &rr::RotorElementOptions::fixed_dofs)
      .def_readwrite("q0", &rr::RotorElementOptions::q0, "initial displacements (n_dofs,) [m, rad]")
      .def_readwrite("u0", &rr::RotorElementOptions::u0, "initial velocities (n_dofs,)")
      .def_readwrite("disk_unbalance", &rr::RotorElementOptions::disk_unbalance)
      .def_readwrite("unbalance_shape", &rr::RotorElementOptions::unbalance_shape)
      .def_readwrite("frame_nodes", &rr::RotorElementOptions::frame_nodes,
                     "nodes with a frame; empty: all");
  py::class_<rr::RotorReduction>(m, "RotorReduction", "Craig-Bampton reduction (L2).")
      .def(kwargs_init<rr::RotorReduction>())
      .def_readwrite("craig_bampton", &rr::RotorReduction::craig_bampton)
      .def_readwrite("n_bending", &rr::RotorReduction::n_bending)
      .def_readwrite("n_torsion", &rr::RotorReduction::n_torsion)
      .def_readwrite("boundary_nodes", &rr::RotorReduction::boundary_nodes);
  py::class_<rr::DriveParameters>(m, "DriveParameters", "Motor, coupling, speed PID (D1-D3).")
      .def(kwargs_init<rr::DriveParameters>())
      .def_readwrite("node", &rr::DriveParameters::node)
      .def_readwrite("J_M", &rr::DriveParameters::J_M, "motor inertia [kg m^2]")
      .def_readwrite("c_K", &rr::DriveParameters::c_K, "coupling stiffness [N m/rad]")
      .def_readwrite("d_K", &rr::DriveParameters::d_K, "coupling damping [N m s/rad]")
      .def_readwrite("pid", &rr::DriveParameters::pid, "speed PID (PidGains)")
      .def_readwrite("controlled", &rr::DriveParameters::controlled);

  py::enum_<FrictionKind>(m, "FrictionKind")
      .value("NONE", FrictionKind::kNone)
      .value("PLANAR", FrictionKind::kPlanar)
      .value("SPATIAL", FrictionKind::kSpatial);
  py::enum_<FrictionSlip>(m, "FrictionSlip")
      .value("CONTACT_POINTS", FrictionSlip::kContactPoints, "(H3)")
      .value("SPIN", FrictionSlip::kSpin, "(H3a)");
  py::enum_<rr::RubContactLaw>(m, "RubContactLaw")
      .value("SET_VALUED", rr::RubContactLaw::kSetValued, "Signorini, Newton, Coulomb")
      .value("HUNT_CROSSLEY", rr::RubContactLaw::kHuntCrossley, "regularised (H1)-(H4)");
  py::class_<rr::RubLaw>(m, "RubLaw", "Law of a rub contact (rotor/model/rotor_model.h).")
      .def(kwargs_init<rr::RubLaw>())
      .def_readwrite("law", &rr::RubLaw::law)
      .def_readwrite("friction", &rr::RubLaw::friction)
      .def_readwrite("mu", &rr::RubLaw::mu, "Coulomb coefficient [-]")
      .def_readwrite("e", &rr::RubLaw::e, "Newton restitution [-]")
      .def_readwrite("c_c", &rr::RubLaw::c_c, "Hunt-Crossley stiffness [N/m^(3/2)]")
      .def_readwrite("alpha", &rr::RubLaw::alpha, "Hunt-Crossley damping [s/m]")
      .def_readwrite("v_eps", &rr::RubLaw::v_eps, "smoothed-Coulomb slip velocity [m/s]")
      .def_readwrite("slip", &rr::RubLaw::slip);
  py::enum_<rr::RingSupport>(m, "RingSupport")
      .value("FIXED", rr::RingSupport::kFixed)
      .value("MOUNTED", rr::RingSupport::kMounted, "(RM1) linear ring body")
      .value("MOUNTED_SPRINGS", rr::RingSupport::kMountedSprings);
  py::class_<rr::RingMount>(m, "RingMount", "(RM1) the mount of a ring.")
      .def(kwargs_init<rr::RingMount>())
      .def_readwrite("support", &rr::RingMount::support)
      .def_readwrite("mass", &rr::RingMount::mass, "[kg]")
      .def_readwrite("inertia", &rr::RingMount::inertia, "[kg m^2]")
      .def_readwrite("k", &rr::RingMount::k, "[N/m]")
      .def_readwrite("d", &rr::RingMount::d, "[N s/m]")
      .def_readwrite("arm", &rr::RingMount::arm, "[m]");
  py::class_<rr::RubPlane>(m, "RubPlane", "A further contact plane of a ring.")
      .def(kwargs_init<rr::RubPlane>())
      .def_readwrite("contact", &rr::RubPlane::contact)
      .def_readwrite("node", &rr::RubPlane::node)
      .def_readwrite("ring_frame", &rr::RubPlane::ring_frame)
      .def_readwrite("z", &rr::RubPlane::z, "[m]");
  py::class_<rr::RubRing>(m, "RubRing", "A ring around a rotor node with its rub contact.")
      .def(kwargs_init<rr::RubRing>())
      .def_readwrite("name", &rr::RubRing::name)
      .def_readwrite("contact", &rr::RubRing::contact)
      .def_readwrite("node", &rr::RubRing::node)
      .def_readwrite("z", &rr::RubRing::z, "axial position [m]; NaN: the node's")
      .def_readwrite("disk_radius", &rr::RubRing::disk_radius, "[m] > 0")
      .def_readwrite("clearance", &rr::RubRing::clearance, "radial gap [m] > 0")
      .def_readwrite("law", &rr::RubRing::law)
      .def_readwrite("mount", &rr::RubRing::mount)
      .def_readwrite("planes", &rr::RubRing::planes);
  py::class_<rr::RotorUnbalance>(m, "RotorUnbalance", "(U1, U2) m e [kg m] on a node.")
      .def(kwargs_init<rr::RotorUnbalance>())
      .def_readwrite("name", &rr::RotorUnbalance::name)
      .def_readwrite("node", &rr::RotorUnbalance::node)
      .def_readwrite("m_e", &rr::RotorUnbalance::m_e, "[kg m]")
      .def_readwrite("phase", &rr::RotorUnbalance::phase, "[rad]")
      .def_readwrite("shape", &rr::RotorUnbalance::shape, "s(t)");
  py::class_<rr::RotatingLoad>(m, "RotatingLoad", "(U3) a rotating load F [N] on a node.")
      .def(kwargs_init<rr::RotatingLoad>())
      .def_readwrite("name", &rr::RotatingLoad::name)
      .def_readwrite("node", &rr::RotatingLoad::node)
      .def_readwrite("F", &rr::RotatingLoad::F, "[N]")
      .def_readwrite("phase", &rr::RotatingLoad::phase, "[rad]")
      .def_readwrite("order", &rr::RotatingLoad::order)
      .def_readwrite("shape", &rr::RotatingLoad::shape, "s(t)");
  py::class_<rr::RotorSensor>(m, "RotorSensor", "A Sensor on a rotor node (its frame is set).")
      .def(kwargs_init<rr::RotorSensor>())
      .def_readwrite("node", &rr::RotorSensor::node)
      .def_readwrite("sensor", &rr::RotorSensor::sensor);
  py::class_<rr::RotorModelDefinition>(
      m, "RotorModelDefinition",
      "Everything add_rotor_model builds (rotor/model/rotor_model.h): plain data. Lists are "
      "copied on access: assign whole lists (d.rings = [ring]).")
      .def(kwargs_init<rr::RotorModelDefinition>())
      .def_readwrite("name", &rr::RotorModelDefinition::name, "body name")
      .def_readwrite("rotor", &rr::RotorModelDefinition::rotor)
      .def_readwrite("speed", &rr::RotorModelDefinition::speed, "Omega(t) [rad/s]")
      .def_readwrite("element", &rr::RotorModelDefinition::element)
      .def_readwrite("reduction", &rr::RotorModelDefinition::reduction)
      .def_readwrite("drive", &rr::RotorModelDefinition::drive, "DriveParameters or None")
      .def_readwrite("rings", &rr::RotorModelDefinition::rings)
      .def_readwrite("loads", &rr::RotorModelDefinition::loads)
      .def_readwrite("unbalances", &rr::RotorModelDefinition::unbalances)
      .def_readwrite("sensors", &rr::RotorModelDefinition::sensors);

  py::class_<rr::RotorHandle>(m, "RotorHandle", "The rotor body as built.")
      .def_readonly("name", &rr::RotorHandle::name)
      .def_readonly("body", &rr::RotorHandle::body)
      .def_readonly("node_frame", &rr::RotorHandle::node_frame, "frame per node, -1: none");
  py::class_<rr::RingHandle>(m, "RingHandle", "A ring as built.")
      .def_readonly("body", &rr::RingHandle::body)
      .def_readonly("frame", &rr::RingHandle::frame)
      .def_readonly("contacts", &rr::RingHandle::contacts)
      .def_readonly("disk_radius", &rr::RingHandle::disk_radius)
      .def_readonly("ring_radius", &rr::RingHandle::ring_radius);
  py::class_<rr::RotorModel>(m, "RotorModel", "What add_rotor_model built.")
      .def_readonly("rotor", &rr::RotorModel::rotor)
      .def_readonly("handle", &rr::RotorModel::handle)
      .def_readonly("rings", &rr::RotorModel::rings)
      .def_readonly("sensors", &rr::RotorModel::sensors, "Model sensor index per RotorSensor")
      .def("node_frame", [](const rr::RotorModel& r, int node) {
        return rr::node_frame(r.handle, node);
      }, py::arg("node"), "frame index of a node");
  m.def("add_rotor_model", &rr::add_rotor_model, py::arg("builder"), py::arg("definition"),
        "Adds a RotorModelDefinition to a ModelBuilder (ValueError naming the item and "
        "quantity); add controllers and loads, then builder.build().");

  // The thesis rigs as presets.
  py::class_<rr::RigData>(m, "RigData", "A test rig of [T] (rotor/rigs.h).")
      .def_readonly("shaft_diameter", &rr::RigData::shaft_diameter, "[m]")
      .def_readonly("shaft_length", &rr::RigData::shaft_length, "[m]");
  m.def("rig12", &rr::rig_12mm_shaft, "[T appendix C] the 12 mm shaft rig");
  m.def("rig40", &rr::rig_40mm_shaft, "[T appendix B] the 40 mm shaft rig");
  py::class_<rr::RigNodes>(m, "RigNodes", "FE nodes of a rig's bearings and disks.")
      .def_readonly("bearing_drive", &rr::RigNodes::bearing_drive)
      .def_readonly("bearing_open", &rr::RigNodes::bearing_open)
      .def_readonly("magnetic_bearing_disk", &rr::RigNodes::magnetic_bearing_disk)
      .def_readonly("big_disk", &rr::RigNodes::big_disk)
      .def_readonly("auxiliary_bearing_disk", &rr::RigNodes::auxiliary_bearing_disk);
  py::class_<rr::RigModelOptions>(m, "RigModelOptions",
                                  "Options of the rig presets (rotor/model/rig_models.h).")
      .def(kwargs_init<rr::RigModelOptions>())
      .def_readwrite("options", &rr::RigModelOptions::options, "engine Options")
      .def_readwrite("Omega", &rr::RigModelOptions::Omega, "spin speed profile [rad/s]")
      .def_readwrite("ring", &rr::RigModelOptions::ring, "add the auxiliary-bearing ring")
      .def_readwrite("clearance", &rr::RigModelOptions::clearance, "[m]")
      .def_readwrite("mu", &rr::RigModelOptions::mu, "[-]")
      .def_readwrite("e", &rr::RigModelOptions::e, "[-]")
      .def_readwrite("load", &rr::RigModelOptions::load, "exciter amplitude [N]")
      .def_readwrite("load_on", &rr::RigModelOptions::load_on, "[s]")
      .def_readwrite("unbalance", &rr::RigModelOptions::unbalance, "sudden unbalance [kg m]")
      .def_readwrite("unbalance_on", &rr::RigModelOptions::unbalance_on, "[s]")
      .def_readwrite("contact_law", &rr::RigModelOptions::contact_law)
      .def_readwrite("cb_bending", &rr::RigModelOptions::cb_bending, "> 0: Craig-Bampton");
  py::class_<rr::RigModel>(m, "RigModel", "What add_rig built.")
      .def_readonly("rotor", &rr::RigModel::rotor)
      .def_readonly("nodes", &rr::RigModel::nodes)
      .def_readonly("handle", &rr::RigModel::handle)
      .def_readonly("ring_frame", &rr::RigModel::ring_frame)
      .def_readonly("contact", &rr::RigModel::contact)
      .def("node_frame", [](const rr::RigModel& r, int node) {
        return rr::node_frame(r.handle, node);
      }, py::arg("node"), "frame index of a node");
  m.def("add_rig", [](ModelBuilder& b, const rr::RigData& rig, const rr::RigModelOptions& o) {
    rr::RigModel r = rr::add_rig(b, rig, o);
    r.model = Model();
    return r;
  }, py::arg("builder"), py::arg("rig"), py::arg("options") = rr::RigModelOptions{},
        "Adds a rig preset (its rotor, ring, rub contact, exciter) to a ModelBuilder and sets "
        "the builder's options from options.options.");
}

}  // namespace rubsim::python
