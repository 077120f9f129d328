#include "app/rotor_scenario.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <limits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "app/scenario_yaml.h"
#include "rotor/model/rub_scenarios.h"
#include "rotor/rigs.h"
#include "rotor/model/rub_observer.h"

namespace rubsim {

namespace scenario_yaml {

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;  ///< 1 rpm in rad/s

/// Node index of a disk or bearing: `node` (an index) or `z` [m] (a node position), exactly one.
int read_node(const MapReader& m, const std::vector<double>& z_nodes) {
  const int n_nodes = static_cast<int>(z_nodes.size());
  if (m.has("node") == m.has("z"))
    m.fail_here(std::string(m.has("node") ? "give either `node` or `z` [m], not both"
                                          : "missing required key 'node' (or 'z [m]')"));
  if (m.has("node")) {
    const int node = m.integer("node", -1);
    if (node < 0 || node >= n_nodes)
      m.fail("node", "", "node " + std::to_string(node) + " does not exist (the shaft has nodes 0.." +
                             std::to_string(n_nodes - 1) + ")");
    return node;
  }
  const double z = m.number("z", "m");
  try {
    return rotor::node_at(z_nodes, z, 1e-9 * (1.0 + std::abs(z_nodes.back())));
  } catch (const std::invalid_argument&) {
    std::ostringstream nodes;
    for (int i = 0; i < n_nodes && i < 24; ++i) nodes << (i ? ", " : "") << z_nodes[i];
    if (n_nodes > 24) nodes << ", ...";
    m.fail("z", "m", "no node at z = " + num(z) + " m (node positions: " + nodes.str() +
                         "; end a section there to make one)");
  }
}

rotor::ShaftSection read_section(const MapReader& m) {
  m.allow({"length", "outer_diameter", "inner_diameter", "E", "G", "rho", "eta", "beam",
           "shear_coefficient", "n_elements", "max_element_length"},
          "a shaft section");
  rotor::ShaftSection s;
  s.length = m.number("length", "m");
  s.outer_diameter = m.number("outer_diameter", "m");
  s.inner_diameter = m.number("inner_diameter", "m", s.inner_diameter);
  s.E = m.number("E", "Pa", s.E);
  s.G = m.number("G", "Pa", s.G);
  s.rho = m.number("rho", "kg/m^3", s.rho);
  s.eta = m.number("eta", "s", s.eta);
  const std::string beam =
      m.choice("beam", {"rayleigh", "euler-bernoulli", "timoshenko"}, "rayleigh");
  s.beam = beam == "timoshenko"        ? rotor::BeamTheory::kTimoshenko
           : beam == "euler-bernoulli" ? rotor::BeamTheory::kEulerBernoulli
                                       : rotor::BeamTheory::kRayleigh;
  if (m.has("shear_coefficient")) {
    if (s.beam != rotor::BeamTheory::kTimoshenko)
      m.fail("shear_coefficient", "",
             "needs 'beam: timoshenko' (the " + beam + " beam has no shear deformation)");
    s.shear_coefficient = m.number("shear_coefficient", "", s.shear_coefficient);
    if (!(s.shear_coefficient > 0.0 && s.shear_coefficient <= 1.0))
      m.fail("shear_coefficient", "",
             "must be in (0, 1], got " + num(s.shear_coefficient) +
                 " (leave it out for Cowper's formula)");
  }
  if (m.has("n_elements") && m.has("max_element_length"))
    m.fail("max_element_length", "m", "give either `n_elements` or `max_element_length`, not both");
  s.n_elements = m.integer("n_elements", s.n_elements);
  if (m.has("n_elements") && s.n_elements < 1)
    m.fail("n_elements", "", "must be >= 1, got " + std::to_string(s.n_elements));
  s.max_element_length = m.number("max_element_length", "m", s.max_element_length);
  if (m.has("max_element_length") && !(s.max_element_length > 0.0))
    m.fail("max_element_length", "m", "must be > 0 m, got " + num(s.max_element_length) + " m");
  return s;
}

rotor::Disk read_disk(const MapReader& m, const std::vector<double>& z_nodes) {
  m.allow({"node", "z", "mass", "J_p", "J_d", "eccentricity", "phase"}, "a disk");
  rotor::Disk d;
  d.node = read_node(m, z_nodes);
  d.m = m.number("mass", "kg");
  d.J_p = m.number("J_p", "kg m^2", 0.0);
  d.J_d = m.number("J_d", "kg m^2", 0.0);
  d.eccentricity = m.number("eccentricity", "m", 0.0);
  d.phase = m.number("phase", "rad", 0.0);
  return d;
}

rotor::Bearing read_bearing(const MapReader& m, const std::vector<double>& z_nodes) {
  m.allow({"node", "z", "k", "k_xx", "k_xy", "k_yx", "k_yy", "d", "d_xx", "d_xy", "d_yx", "d_yy",
           "k_tilt", "d_tilt", "k_phi", "d_phi"},
          "a bearing");
  rotor::Bearing b;
  b.node = read_node(m, z_nodes);
  // Isotropic `k` / `d`, or the matrix entries; not both.
  for (const char* iso : {"k", "d"}) {
    const std::string p(iso);
    for (const char* suffix : {"_xx", "_xy", "_yx", "_yy"})
      if (m.has(p) && m.has(p + suffix))
        m.fail(p + suffix, p == "k" ? "N/m" : "N s/m",
               "give either `" + p + "` (isotropic) or the entries " + p + "_xx, " + p + "_xy, " +
                   p + "_yx, " + p + "_yy, not both");
  }
  const double k = m.number("k", "N/m", 0.0), d = m.number("d", "N s/m", 0.0);
  b.k_xx = m.number("k_xx", "N/m", k);
  b.k_yy = m.number("k_yy", "N/m", k);
  b.k_xy = m.number("k_xy", "N/m", 0.0);
  b.k_yx = m.number("k_yx", "N/m", 0.0);
  b.d_xx = m.number("d_xx", "N s/m", d);
  b.d_yy = m.number("d_yy", "N s/m", d);
  b.d_xy = m.number("d_xy", "N s/m", 0.0);
  b.d_yx = m.number("d_yx", "N s/m", 0.0);
  b.k_tilt = m.number("k_tilt", "N m/rad", 0.0);
  b.d_tilt = m.number("d_tilt", "N m s/rad", 0.0);
  b.k_phi = m.number("k_phi", "N m/rad", 0.0);
  b.d_phi = m.number("d_phi", "N m s/rad", 0.0);
  return b;
}

/// `speed`: a number [rad/s] (constant), or a time function (keys of `loads: shape`) with
/// `unit: rad/s | rpm` (default rad/s) scaling its values `a` / `f`.
TimeFunction read_speed(const MapReader& rotor_map) {
  const YAML::Node& v = rotor_map.required("speed", "rad/s");
  if (v.IsScalar()) {
    TimeFunction f;
    f.a = rotor_map.to_number(v, "speed", "rad/s");
    return f;
  }
  const MapReader unit_map = rotor_map.sub("speed");
  const std::string unit = unit_map.has("unit") ? unit_map.choice("unit", {"rad/s", "rpm"}) : "rad/s";
  if (unit_map.has("file") && unit_map.has("unit"))
    unit_map.fail("unit", "", "a table read from a file takes its unit from the column "
                              "(`column: {column: NAME, unit: rpm}`, docs/measurement-format.md)");
  TimeFunction f = read_time_function(rotor_map, "speed", {"unit"}, Dimension::kSpeed);
  const double scale = unit == "rpm" && !unit_map.has("file") ? kRpm : 1.0;
  f.a *= scale;
  for (double& x : f.table_f) x *= scale;
  return f;
}

template <class Fn>
void for_each_item(const MapReader& m, const std::string& section, Fn fn) {
  if (!m.has(section)) return;
  const YAML::Node& list = m.required(section);
  if (list.IsNull()) return;
  if (!list.IsSequence())
    m.fail(section, "", "expected a list (items starting with '- '), got " + describe(list));
  std::size_t i = 0;
  for (const YAML::Node& item : list) {
    fn(MapReader(m.source(), item, m.where() + ": " + section + "[" + std::to_string(i) + "]"),
       i);
    ++i;
  }
}

rotor::RigLocation read_location(const MapReader& m) {
  const std::string at = m.choice("at", {"magnetic-bearing-disk", "auxiliary-bearing-disk",
                                         "big-disk"});
  return at == "big-disk"                 ? rotor::RigLocation::kBigDisk
         : at == "auxiliary-bearing-disk" ? rotor::RigLocation::kAuxiliaryBearingDisk
                                          : rotor::RigLocation::kMagneticBearingDisk;
}

/// One item of `excitations` (X1)-(X3).
rotor::RubExcitation read_excitation(const MapReader& m) {
  rotor::RubExcitation x;
  x.name = m.text("name");
  const std::string kind = m.choice("kind", {"synchronous-load", "pulse", "unbalance"});
  if (kind == "synchronous-load") {
    m.allow({"name", "kind", "at", "t0", "force", "order", "phase", "ramp"},
            "a synchronous-load excitation");
    x.kind = rotor::RubExcitation::Kind::kSynchronousLoad;
    x.force = m.number("force", "N");
    if (!(x.force >= 0.0)) m.fail("force", "N", "must be >= 0 N, got " + num(x.force) + " N");
    x.order = m.number("order", "-", 1.0);
    x.phase = m.number("phase", "rad", 0.0);
    x.ramp = m.number("ramp", "s", 0.0);
    if (!(x.ramp >= 0.0)) m.fail("ramp", "s", "must be >= 0 s, got " + num(x.ramp) + " s");
  } else if (kind == "pulse") {
    m.allow({"name", "kind", "at", "t0", "force", "T"}, "a pulse excitation");
    x.kind = rotor::RubExcitation::Kind::kPulse;
    const std::vector<double> F = m.numbers("force", "N", {2});
    x.F0 = Eigen::Vector2d(F[0], F[1]);
    x.T = m.number("T", "s");
    if (!(x.T > 0.0)) m.fail("T", "s", "must be > 0 s, got " + num(x.T) + " s");
  } else {
    m.allow({"name", "kind", "at", "t0", "m_e", "phase"}, "an unbalance excitation");
    x.kind = rotor::RubExcitation::Kind::kUnbalance;
    x.m_e = m.number("m_e", "kg m");
    if (!(x.m_e >= 0.0)) m.fail("m_e", "kg m", "must be >= 0 kg m, got " + num(x.m_e) + " kg m");
    x.phase = m.number("phase", "rad", 0.0);
  }
  x.at = read_location(m);
  x.t0 = m.number("t0", "s");
  return x;
}

void positive(const MapReader& m, const std::string& key, const std::string& unit, double value,
              bool allow_zero = false) {
  if (allow_zero ? value >= 0.0 : value > 0.0) return;
  m.fail(key, unit, std::string("must be ") + (allow_zero ? ">= 0" : "> 0") + " " + unit +
                        ", got " + num(value) + " " + unit);
}

}  // namespace

namespace {

// The keys of rub_scenario.active_bearing, by what they set (docs/scenario-format.md).

/// The actuator loop: law, period, poles, the current map, (C8a) and the model error.
void read_actuator_loop(const MapReader& m, rotor::ControlledScenarioOptions& o) {
  o.cascade.law = m.choice("law", {"feedback-linearisation", "pid"}, "feedback-linearisation") == "pid"
                      ? control::ActuatorLaw::kPid
                      : control::ActuatorLaw::kFeedbackLinearisation;
  o.cascade.T_c = m.number("T_c", "s", o.cascade.T_c);
  positive(m, "T_c", "s", o.cascade.T_c);
  o.current_compensation = m.boolean("current_compensation", o.current_compensation);
  o.cascade.disturbance_feedforward =
      m.boolean("disturbance_feedforward", o.cascade.disturbance_feedforward);
  // (C10), (C11): the pole pair of both actuators [T Table 2.4]; (C9a) the contact loop's.
  auto read_poles = [&](const char* key, std::array<control::PolePair, 2>& poles) {
    const MapReader pm = m.sub(key, std::string("rub_scenario.active_bearing.") + key);
    pm.allow({"a", "b", "real"}, "the actuator loop's poles");
    for (control::PolePair& pp : poles) {
      pp.a = pm.number("a", "1/s", pp.a);
      pp.b = pm.number("b", "1/s", pp.b);
      pp.real = pm.boolean("real", pp.real);
    }
    if (!(poles[0].a < 0.0))
      pm.fail("a", "1/s", "must be < 0 1/s (a stable loop), got " + num(poles[0].a));
    if (!(poles[0].b >= 0.0)) pm.fail("b", "1/s", "must be >= 0 1/s, got " + num(poles[0].b));
    if (poles[0].real && !(poles[0].a + poles[0].b < 0.0))
      pm.fail("b", "1/s", "a real pair a +- b needs a + b < 0, got a + b = " +
                              num(poles[0].a + poles[0].b));
  };
  if (m.has("poles")) read_poles("poles", o.cascade.poles);
  if (m.has("contact_poles")) {
    o.cascade.contact_gains = true;
    read_poles("contact_poles", o.cascade.contact_poles);
  }
  if (m.has("model_error")) {  // the controller's model detuned (perturb_bearing_model)
    const MapReader e = m.sub("model_error", "rub_scenario.active_bearing.model_error");
    e.allow({"mass", "damping", "stiffness", "gain"}, "the controller's model error");
    control::BearingModelPerturbation& p = o.model_error;
    p.mass = e.number("mass", "-", p.mass);
    p.damping = e.number("damping", "-", p.damping);
    p.stiffness = e.number("stiffness", "-", p.stiffness);
    p.gain = e.number("gain", "-", p.gain);
    for (const auto& [key, v] : {std::pair<const char*, double>{"mass", p.mass},
                                 {"damping", p.damping},
                                 {"stiffness", p.stiffness},
                                 {"gain", p.gain}})
      if (!(v > -1.0) || !std::isfinite(v))
        e.fail(key, "-", std::string("must be a finite relative error > -1, got ") + num(v));
  }
}

/// Activation and target trajectory (C15)-(C22), (C17a), (C20a), (C21a), (C21b), and the orbit
/// filter (C26).
void read_trajectory(const MapReader& m, control::CascadeOptions& c) {
  control::TrajectoryParams& t = c.trajectory;
  t.r_limit = m.number("r_limit", "m", t.r_limit);
  t.r_release = m.number("r_release", "m", t.r_release);
  t.f_perm = m.number("f_perm", "N", t.f_perm);
  t.k_perm = m.number("k_perm", "N/m", t.k_perm);
  t.A = m.number("A", "m/s", t.A);
  positive(m, "k_perm", "N/m", t.k_perm);
  positive(m, "f_perm", "N", t.f_perm, true);
  t.yield_compensation = m.boolean("yield_compensation", t.yield_compensation);
  t.orbit_rate_from_shaft_speed =
      m.boolean("orbit_rate_from_shaft_speed", t.orbit_rate_from_shaft_speed);
  t.target_rate_min = m.number("target_rate_min", "rad/s", t.target_rate_min);
  t.target_rate_max = m.number("target_rate_max", "rad/s", t.target_rate_max);
  if (!(t.target_rate_min <= 0.0))
    m.fail("target_rate_min", "rad/s", "must be <= 0 rad/s, got " + num(t.target_rate_min));
  if (!(t.target_rate_max >= 0.0))
    m.fail("target_rate_max", "rad/s", "must be >= 0 rad/s, got " + num(t.target_rate_max));
  t.t_release = m.number("t_release", "s", t.t_release);
  t.v_return = m.number("v_return", "m/s", t.v_return);
  t.v_target_max = m.number("v_target_max", "m/s", t.v_target_max);  // (C21b)
  positive(m, "v_target_max", "m/s", t.v_target_max);
  t.t_free = m.number("t_free", "s", t.t_free);  // (C17a)
  t.r_free = m.number("r_free", "m", t.r_free);
  positive(m, "t_release", "s", t.t_release, true);
  positive(m, "v_return", "m/s", t.v_return);
  positive(m, "t_free", "s", t.t_free, true);
  positive(m, "r_free", "m", t.r_free);
  // (C26) the synchronous orbit filter (docs/controller.md).
  c.orbit_filter = m.choice("orbit_filter", {"off", "synchronous"}, "off") == "synchronous"
                       ? control::OrbitFilter::kSynchronous
                       : control::OrbitFilter::kOff;
  control::SynchronousFilterParams& sf = c.synchronous_filter;
  sf.tau = m.number("orbit_filter_tau", "s", sf.tau);
  positive(m, "orbit_filter_tau", "s", sf.tau);
  sf.sections = m.integer("orbit_filter_sections", sf.sections);
  if (!(sf.sections >= 1 && sf.sections <= control::SynchronousFilterParams::kMaxSections))
    m.fail("orbit_filter_sections", "",
           "must lie in 1 ... " + std::to_string(control::SynchronousFilterParams::kMaxSections) +
               ", got " + std::to_string(sf.sections));
  if (c.orbit_filter == control::OrbitFilter::kOff &&
      (m.has("orbit_filter_tau") || m.has("orbit_filter_sections")))
    m.fail_here("orbit_filter_tau and orbit_filter_sections need 'orbit_filter: synchronous'");
}

/// The linkage's masses, damping and stops (docs/active-bearing.md).
void read_linkage(const MapReader& m, ActiveBearingParameters& lp) {
  for (auto [key, unit, value] : {std::tuple{"m_ActB", "kg", &lp.m_ActB},
                                  std::tuple{"I_ActB", "kg m^2", &lp.I_ActB},
                                  std::tuple{"m_ActT", "kg", &lp.m_ActT},
                                  std::tuple{"I_ActT", "kg m^2", &lp.I_ActT},
                                  std::tuple{"m_AuxB", "kg", &lp.m_AuxB},
                                  std::tuple{"I_AuxB", "kg m^2", &lp.I_AuxB}}) {
    *value = m.number(key, unit, *value);
    positive(m, key, unit, *value);
  }
  lp.d_membrane = m.number("d_membrane", "N s/m", lp.d_membrane);
  lp.d_A = m.number("d_A", "N m s", lp.d_A);
  lp.d_C = m.number("d_C", "N m s", lp.d_C);
  lp.stroke_stops = m.boolean("stroke_stops", lp.stroke_stops);
  positive(m, "d_membrane", "N s/m", lp.d_membrane, true);
  positive(m, "d_A", "N m s", lp.d_A, true);
  positive(m, "d_C", "N m s", lp.d_C, true);
}

/// Noise, resolution and latency of the sensors.
void read_sensors(const MapReader& m, rotor::SensorOptions& so) {
  so.displacement_noise = m.number("displacement_noise", "m", so.displacement_noise);
  so.displacement_quantum = m.number("displacement_quantum", "m", so.displacement_quantum);
  so.force_noise = m.number("force_noise", "N", so.force_noise);
  so.latency = m.number("latency", "s", so.latency);
  positive(m, "displacement_noise", "m", so.displacement_noise, true);
  positive(m, "displacement_quantum", "m", so.displacement_quantum, true);
  positive(m, "force_noise", "N", so.force_noise, true);
  positive(m, "latency", "s", so.latency, true);
  const int seed = m.integer("seed", 1);
  if (seed < 0) m.fail("seed", "", "must be >= 0, got " + std::to_string(seed));
  so.seed = static_cast<std::uint64_t>(seed);
}

}  // namespace

bool read_active_bearing_section(const MapReader& top, rotor::ControlledScenarioOptions& o) {
  const MapReader rs = top.sub("rub_scenario", "rub_scenario");
  if (!rs.has("active_bearing")) return false;
  const MapReader m = rs.sub("active_bearing", "rub_scenario.active_bearing");
  m.allow({"control", "law", "T_c", "poles", "contact_poles", "current_compensation",
           "disturbance_feedforward", "model_error",                      // actuator loop
           "r_limit", "r_release", "t_release", "f_perm", "k_perm", "A", "v_return",
           "yield_compensation", "orbit_rate_from_shaft_speed", "target_rate_min",
           "target_rate_max", "t_free", "r_free", "v_target_max", "orbit_filter",
           "orbit_filter_tau", "orbit_filter_sections",                   // trajectory
           "d_membrane", "d_A", "d_C", "stroke_stops", "m_ActB", "I_ActB", "m_ActT",
           "I_ActT", "m_AuxB", "I_AuxB",                                  // linkage
           "displacement_noise", "displacement_quantum", "force_noise", "latency", "seed"},
          "the active bearing");
  o.hold_concentric = m.choice("control", {"cascade", "hold-concentric"}, "cascade") == "hold-concentric";
  read_actuator_loop(m, o);
  read_trajectory(m, o.cascade);
  read_linkage(m, o.bearing);
  read_sensors(m, o.sensors);
  return true;
}

rotor::RubScenarioSpec read_rub_scenario_section(const MapReader& top) {
  const MapReader m = top.sub("rub_scenario", "rub_scenario");
  m.allow({"case", "rig", "speed", "t_load", "ring", "contact", "drive", "excitations",
           "active_bearing", "reduction"},
          "a rub scenario");
  rotor::RubScenarioSpec spec;
  const bool preset = m.has("case");
  if (preset) {
    Strings names;
    for (rotor::RubScenarioKind k : rotor::rub_scenario_kinds())
      names.push_back(rotor::to_string(k));
    const std::string name = m.choice("case", names);
    rotor::RubScenarioOptions so;
    so.t_load = m.number("t_load", "s", so.t_load);
    if (!(so.t_load >= 0.0)) m.fail("t_load", "s", "must be >= 0 s, got " + num(so.t_load));
    so.t_end = so.t_load + 1.0;
    spec = rotor::rub_scenario_spec(rotor::rub_scenario_kind(name), so);
    spec.options.options = Options{};  // the file's `options` rule
  } else {
    if (!m.has("rig"))
      m.fail_here("missing required key 'rig' (12mm or 40mm), or a preset 'case: NAME'");
    if (!m.has("speed")) m.fail_here("missing required key 'speed [rad/s]'");
    spec.name = "rub_scenario";
    spec.description = "rub scenario (scenario file)";
    spec.options.ring_support = rotor::RingSupport::kMounted;
  }
  if (m.has("rig")) spec.rig40 = m.choice("rig", {"12mm", "40mm"}) == "40mm";
  if (m.has("speed")) spec.options.Omega = read_speed(m);
  rotor::RigModelOptions& o = spec.options;
  if (m.has("ring")) {
    const MapReader r = m.sub("ring");
    r.allow({"support", "clearance", "mass", "inertia", "k", "d", "arm"}, "the ring");
    if (r.has("support")) {
      const std::string support = r.choice("support", {"fixed", "mounted", "mounted-springs"});
      o.ring_support = support == "fixed"     ? rotor::RingSupport::kFixed
                       : support == "mounted" ? rotor::RingSupport::kMounted
                                              : rotor::RingSupport::kMountedSprings;
    }
    o.clearance = r.number("clearance", "m", o.clearance);
    positive(r, "clearance", "m", o.clearance);
    o.ring_mass = r.number("mass", "kg", o.ring_mass);
    positive(r, "mass", "kg", o.ring_mass);
    o.ring_inertia = r.number("inertia", "kg m^2", o.ring_inertia);
    positive(r, "inertia", "kg m^2", o.ring_inertia);
    o.ring_k = r.number("k", "N/m", o.ring_k);
    positive(r, "k", "N/m", o.ring_k);
    o.ring_d = r.number("d", "N s/m", o.ring_d);
    positive(r, "d", "N s/m", o.ring_d, true);
    o.ring_mount_arm = r.number("arm", "m", o.ring_mount_arm);
    positive(r, "arm", "m", o.ring_mount_arm);
  }
  if (m.has("contact")) {
    const MapReader c = m.sub("contact");
    const std::string law = c.choice("law", {"set-valued", "hunt-crossley"}, "set-valued");
    if (law == "set-valued")
      c.allow({"law", "friction", "mu", "e", "edge_planes"}, "a set-valued rub contact");
    else
      c.allow({"law", "friction", "mu", "edge_planes", "c_c", "alpha", "v_eps", "slip"},
              "a Hunt-Crossley rub contact");
    o.contact_law = law == "set-valued" ? rotor::RubContactLaw::kSetValued
                                        : rotor::RubContactLaw::kHuntCrossley;
    if (c.has("friction")) {
      const std::string f = c.choice("friction", {"none", "planar", "spatial"});
      o.friction = f == "planar"    ? FrictionKind::kPlanar
                   : f == "spatial" ? FrictionKind::kSpatial
                                    : FrictionKind::kNone;
      if (f == "none" && c.has("mu"))
        c.fail("mu", "-", "has no effect with friction: none; set friction: planar or spatial, "
                          "or remove mu");
      if (f == "none") o.mu = 0.0;
    }
    o.mu = c.number("mu", "-", o.mu);
    positive(c, "mu", "-", o.mu, true);
    o.e = c.number("e", "-", o.e);
    if (!(o.e >= 0.0 && o.e <= 1.0)) c.fail("e", "-", "must be in [0, 1], got " + num(o.e));
    o.edge_planes = c.boolean("edge_planes", o.edge_planes);
    o.c_c = c.number("c_c", "N/m^(3/2)", o.c_c);
    positive(c, "c_c", "N/m^(3/2)", o.c_c);
    o.alpha = c.number("alpha", "s/m", o.alpha);
    positive(c, "alpha", "s/m", o.alpha, true);
    o.v_eps = c.number("v_eps", "m/s", o.v_eps);
    positive(c, "v_eps", "m/s", o.v_eps);
    if (c.has("slip"))  // (H3) or [T 2.75]'s rotation-only (H3a), elements/regularised.h
      o.friction_slip = c.choice("slip", {"contact-points", "spin"}) == "spin"
                            ? FrictionSlip::kSpin
                            : FrictionSlip::kContactPoints;
  }
  if (m.has("drive")) {
    const MapReader d = m.sub("drive");
    d.allow({"k", "d"}, "the drive coupling");
    o.k_drive = d.number("k", "N m/rad", o.k_drive);
    positive(d, "k", "N m/rad", o.k_drive, true);
    o.d_drive = d.number("d", "N m s/rad", o.d_drive);
    positive(d, "d", "N m s/rad", o.d_drive, true);
  }
  if (m.has("reduction")) {
    // The rotor in Craig-Bampton coordinates (rotor/linear_rotor.h (L2)): boundary nodes the
    // magnetic-bearing and auxiliary-bearing disks, so only their node frames exist.
    const MapReader r = m.sub("reduction");
    r.allow({"method", "bending_modes", "torsion_modes"}, "the rotor reduction");
    const std::string method = r.choice("method", {"none", "craig-bampton"}, "craig-bampton");
    if (method == "none") {
      if (r.has("bending_modes") || r.has("torsion_modes"))
        r.fail_here("method: none takes no bending_modes or torsion_modes");
      o.cb_bending = 0;
    } else {
      o.cb_bending = r.integer("bending_modes", 12);
      if (o.cb_bending < 1)
        r.fail("bending_modes", "", "must be >= 1 (fixed-interface modes per bending plane), got " +
                                        std::to_string(o.cb_bending));
      o.cb_torsion = r.integer("torsion_modes", o.cb_torsion);
      if (o.cb_torsion < 0)
        r.fail("torsion_modes", "", "must be >= 0, got " + std::to_string(o.cb_torsion));
    }
  }
  if (m.has("excitations")) {
    spec.excitations.clear();
    const YAML::Node& list = m.required("excitations");
    if (!list.IsNull() && !list.IsSequence())
      m.fail("excitations", "", "expected a list (items starting with '- '), got " +
                                    describe(list));
    std::size_t i = 0;
    for (const YAML::Node& item : list) {
      const MapReader x(m.source(), item,
                        m.where() + ": excitations[" + std::to_string(i++) + "]");
      spec.excitations.push_back(read_excitation(x));
      for (std::size_t j = 0; j + 1 < spec.excitations.size(); ++j)
        if (spec.excitations[j].name == spec.excitations.back().name)
          x.fail("name", "", "an excitation named '" + spec.excitations.back().name +
                                 "' exists already");
    }
  }
  if (!preset) {
    // The analysis starts at the first switch-on (steps and pulses; ramps start at once).
    double t_load = std::numeric_limits<double>::infinity();
    for (const rotor::RubExcitation& x : spec.excitations)
      if (x.ramp == 0.0) t_load = std::min(t_load, x.t0);
    spec.t_load = m.number("t_load", "s", std::isfinite(t_load) ? t_load : 0.0);
  }
  return spec;
}

RotorScenario read_rotor_section(const MapReader& top) {
  const MapReader m = top.sub("rotor", "rotor");
  RotorScenario r;
  const bool preset = m.has("rig");
  if (preset)
    m.allow({"name", "rig", "speed"}, "a rig rotor (a preset: no sections, disks or bearings)");
  else
    m.allow({"name", "rig", "sections", "disks", "bearings", "speed"}, "a rotor");
  if (m.has("name")) r.name = m.text("name");
  if (m.has("speed")) {
    r.speed = read_speed(m);
    r.has_speed = true;
  }
  std::vector<YAML::Mark> section_marks, disk_marks, bearing_marks;
  if (preset) {
    r.rig = m.choice("rig", {"12mm", "40mm"});
    try {
      r.definition = rotor::rig_definition(r.rig == "12mm" ? rotor::rig_12mm_shaft()
                                                           : rotor::rig_40mm_shaft());
    } catch (const std::invalid_argument& e) {
      m.fail("rig", "", e.what());
    }
  } else {
    if (!m.has("sections")) m.fail_here("missing required key 'sections' (or 'rig: 12mm | 40mm')");
    for_each_item(m, "sections", [&](const MapReader& s, std::size_t) {
      r.definition.sections.push_back(read_section(s));
      section_marks.push_back(s.mark());
    });
    if (r.definition.sections.empty()) m.fail("sections", "", "needs at least one section");
    std::vector<double> z_nodes;
    try {
      z_nodes = rotor::node_positions(r.definition.sections);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      std::smatch hit;
      std::size_t i = 0;
      if (std::regex_search(what, hit, std::regex("^shaft section ([0-9]+)")))
        i = std::stoul(hit[1].str());
      m.source().fail(i < section_marks.size() ? section_marks[i] : m.mark(),
                      "rotor '" + r.name + "': " + what);
    }
    for_each_item(m, "disks", [&](const MapReader& d, std::size_t) {
      r.definition.disks.push_back(read_disk(d, z_nodes));
      disk_marks.push_back(d.mark());
    });
    for_each_item(m, "bearings", [&](const MapReader& b, std::size_t) {
      r.definition.bearings.push_back(read_bearing(b, z_nodes));
      bearing_marks.push_back(b.mark());
    });
  }
  try {
    r.rotor = rotor::build_rotor(r.definition);
  } catch (const std::invalid_argument& e) {
    // build_rotor names "shaft section i", "disk i" or "bearing i": place it there.
    const std::string what = e.what();
    YAML::Mark mark = m.mark();
    std::smatch hit;
    if (std::regex_search(what, hit, std::regex("^(shaft section|disk|bearing) ([0-9]+)"))) {
      const std::size_t i = std::stoul(hit[2].str());
      const auto& marks = hit[1] == "disk"      ? disk_marks
                          : hit[1] == "bearing" ? bearing_marks
                                                : section_marks;
      if (i < marks.size()) mark = marks[i];
    }
    m.source().fail(mark, "rotor '" + r.name + "': " + what);
  }
  return r;
}

}  // namespace scenario_yaml

RotorScenario parse_rotor_scenario(const std::string& text, const std::string& source_name) {
  const scenario_yaml::Source source(source_name);
  const YAML::Node root = scenario_yaml::load_scenario(source, text, "a `rotor` section");
  const scenario_yaml::MapReader top(source, root, "scenario");
  top.allow(scenario_yaml::scenario_sections(), "a scenario (its sections)");
  if (!top.has("rotor"))
    top.fail_here("no `rotor` section: `rubsim modal` analyses the scenario's rotor "
                  "(docs/scenario-format.md, \"rotor\")");
  return scenario_yaml::read_rotor_section(top);
}

std::string read_scenario_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw ScenarioError("cannot open scenario file '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw ScenarioError("cannot open scenario file '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError("cannot open scenario file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError("cannot read scenario file '" + path + "'");
  return text.str();
}

RotorScenario read_rotor_scenario(const std::string& path) {
  return parse_rotor_scenario(read_scenario_text(path), path);
}

}  // namespace rubsim

// ---- rub-state analysis of a run ----------------------------------------------------------------

namespace rubsim {

std::string format_run_rub_summary(const rotor::RubClassification& c, double delta0) {
  std::ostringstream s;
  std::size_t first = 0;
  while (first < c.revolutions.size() && c.revolutions[first].state == rotor::RubState::kNoContact)
    ++first;
  if (c.revolutions.empty()) return "rub state:             no complete revolution\n";
  if (first == c.revolutions.size())
    return "rub state:             no contact in " + std::to_string(c.revolutions.size()) +
           " revolutions\n";
  const std::vector<rotor::RevolutionStats> from(c.revolutions.begin() +
                                                     static_cast<std::ptrdiff_t>(first),
                                                 c.revolutions.end());
  const rotor::RubSummary sum = rotor::summarize(from);
  const rotor::RevolutionStats& last = c.revolutions.back();
  s << "rub state:             from the first contact (t = " << from.front().t_begin << " s, "
    << sum.revolutions << " revolutions): dominant " << rotor::to_string(sum.dominant)
    << ", final " << rotor::to_string(sum.final_state) << "\n"
    << "  revolutions per state: ";
  for (int k = 0; k < rotor::kRubStateCount; ++k)
    s << (k ? ", " : "") << rotor::to_string(static_cast<rotor::RubState>(k)) << " "
      << sum.histogram[static_cast<std::size_t>(k)];
  s << "\n  last revolution:       contact fraction " << last.contact_fraction << ", impacts "
    << last.impacts << ", whirl/spin ratio " << last.whirl_ratio << " ("
    << rotor::to_string(last.whirl) << "), peak force " << last.peak_force << " N, mean force "
    << last.mean_force << " N, max orbit radius " << last.max_radius / delta0 << " clearances\n"
    << "  since first contact:   peak force " << sum.peak_force << " N, mean force "
    << sum.mean_force << " N, impacts " << sum.impacts << ", whirl/spin ratio "
    << sum.min_whirl_ratio << " .. " << sum.max_whirl_ratio << "\n";
  return s.str();
}

std::string run_rub_summary(const Model& model, const Data& data) {
  const rotor::RubStateObserver::State* s = rotor::find_rub_state(model, data);
  if (s == nullptr || s->samples < 2) return "";
  if (!s->error.empty()) {
    std::ostringstream m;
    m << "rub state:             not classified: " << s->error << "\n";
    if (s->revolutions_written > 0)
      m << "  observers/rub_state holds the " << s->revolutions_written
        << " revolutions classified before\n";
    return m.str();
  }
  return format_run_rub_summary(s->classifier->result(), s->recipe.delta0);
}

}  // namespace rubsim
