#include "app/scenario.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <utility>
#include <vector>

#include "app/rotor_scenario.h"
#include "app/scenario_yaml.h"
#include "engine/model_builder.h"
#include "rotor/model/rotor_element.h"
#include "rotor/model/rub_observer.h"
#include "rotor/model/rub_scenarios.h"

namespace rubsim {

namespace {

using Vec3 = Eigen::Vector3d;
using Strings = std::vector<std::string>;

constexpr const char* kGround = "ground";
/// Largest deviation of a given quaternion's norm from 1 that is taken for rounding [-].
constexpr double kQuaternionNormTolerance = 1e-3;
using namespace scenario_yaml;  // Source, MapReader, num, join, suggestion, ...

/// Where an element was declared, to place the ModelErrors of ModelBuilder::build: `pattern` is
/// how build() names the element ("body 'ball'").
struct Place {
  std::string pattern;
  YAML::Mark mark;
};

/// The reader proper: one pass over the sections, in the order of scenario.h.
class ScenarioReader {
 public:
  ScenarioReader(const std::string& text, const std::string& source,
                 const ScenarioOverrides& overrides, std::vector<ScenarioRotor>* rotors = nullptr)
      : text_(text), source_(source), overrides_(overrides), rotors_(rotors) {}

  Model read() {
    const YAML::Node root = load_scenario(source_, text_, "at least a `bodies` section");
    const MapReader top(source_, root, "scenario");
    top.allow(scenario_sections(), "a scenario (its sections)");
    read_options(top);
    for_each(top, "bodies", [&](const MapReader& m) { read_body(m); });
    add_frame_name(kGround, YAML::Mark::null_mark());
    builder_.add_frame(kGround, -1, Vec3::Zero());
    if (top.has("rotor") && top.has("rub_scenario"))
      top.fail("rub_scenario", "",
               "a scenario has either a `rotor` or a `rub_scenario` (which brings its rig's "
               "rotor), not both");
    if (top.has("rotor")) read_rotor(top);
    if (top.has("rub_scenario")) read_rub_scenario(top);
    for_each(top, "frames", [&](const MapReader& m) { read_frame(m); });
    for_each(top, "springs", [&](const MapReader& m) { read_spring(m); });
    for_each(top, "loads", [&](const MapReader& m) { read_load(m); });
    for_each(top, "joints", [&](const MapReader& m) { read_joint(m); });
    for_each(top, "contacts", [&](const MapReader& m) { read_contact(m); });
    builder_.set_description(text_);
    // The rub state of rotor-ring models (observers/rub_state, observers/rotor_phase); it does
    // not apply to a model without a rub contact.
    builder_.add_observer(std::make_shared<rotor::RubStateObserver>());
    try {
      return builder_.build();
    } catch (const std::invalid_argument& e) {  // ModelError and time-function errors
      throw ScenarioError(source_.at(place_of(e.what())) + ": " + e.what());
    }
  }

 private:
  template <class Fn>
  void for_each(const MapReader& top, const std::string& section, Fn fn) {
    if (!top.has(section)) return;
    const YAML::Node& list = top.required(section);
    if (list.IsNull()) return;
    if (!list.IsSequence())
      top.fail(
          section, "",
          "expected a list of " + section + " (items starting with '- '), got " + describe(list));
    size_t i = 0;
    for (const YAML::Node& item : list)
      fn(MapReader(source_, item, section + "[" + std::to_string(i++) + "]"));
  }

  /// The element's name; unique within its section and not the reserved `ground`.
  std::string element_name(const MapReader& m, std::set<std::string>& used,
                           const std::string& kind) {
    const std::string name = m.text("name");
    if (name == kGround) m.fail("name", "", "'ground' is reserved for the world frame");
    if (!used.insert(name).second)
      m.fail("name", "", "a " + kind + " named '" + name + "' exists already");
    return name;
  }

  void add_frame_name(const std::string& name, const YAML::Mark& mark) {
    frame_names_.push_back(name);
    places_.push_back({"frame '" + name + "'", mark});
  }

  /// The index of the frame named by `key`.
  int frame_ref(const MapReader& m, const std::string& key) {
    const std::string name = m.text(key);
    const int index = builder_.find_frame(name);
    if (index < 0)
      m.fail(key, "",
             "unknown frame '" + name + "'" + suggestion(name, frame_names_) +
                 "; frames are the bodies' own frames, 'ground' and those of `frames`: " +
                 join(frame_names_));
    return index;
  }

  /// An orientation: an angle about z [rad] (planar convenience), a unit quaternion
  /// [w, x, y, z], or {axis: [x, y, z], angle: rad}. Kept in the form given, so that the model gets
  /// the same numbers as one built in C++ from that form.
  struct Orientation {
    bool is_quaternion = false;
    Eigen::Quaterniond p = Eigen::Quaterniond::Identity();
    Eigen::AngleAxisd aa = Eigen::AngleAxisd(0.0, Vec3::UnitZ());
    Eigen::Matrix3d matrix() const {
      return is_quaternion ? p.toRotationMatrix() : aa.toRotationMatrix();
    }
    Eigen::Quaterniond quaternion() const { return is_quaternion ? p : Eigen::Quaterniond(aa); }
  };

  Orientation orientation(const MapReader& m, const std::string& key) {
    const YAML::Node& v = m.required(key);
    Orientation o;
    if (v.IsScalar()) {
      o.aa = Eigen::AngleAxisd(m.to_number(v, key, "rad"), Vec3::UnitZ());
    } else if (v.IsSequence()) {
      o.is_quaternion = true;
      o.p = quaternion(m, m.to_numbers(v, key, "quaternion w, x, y, z", {4}), v, key);
    } else {
      const MapReader aa(source_, v, m.where() + ": " + key);
      aa.allow({"axis", "angle"}, "an axis-angle orientation");
      const std::vector<double> a = aa.numbers("axis", "-", {3});
      const Vec3 axis(a[0], a[1], a[2]);
      if (!(axis.norm() > 0.0)) aa.fail("axis", "-", "must be a non-zero vector");
      o.aa = Eigen::AngleAxisd(aa.number("angle", "rad"), axis.normalized());
    }
    return o;
  }

  /// The unit quaternion p[offset..offset+3] = (w, x, y, z), normalised after a check of its norm.
  Eigen::Quaterniond quaternion(const MapReader& m, const std::vector<double>& v,
                                const YAML::Node& at, const std::string& key, size_t offset = 0) {
    const Eigen::Quaterniond p(v[offset], v[offset + 1], v[offset + 2], v[offset + 3]);
    if (std::abs(p.norm() - 1.0) > kQuaternionNormTolerance)
      m.fail_at(at, key, "",
                "the quaternion (w, x, y, z) must have unit norm (within " +
                    num(kQuaternionNormTolerance) + "), got |p| = " + num(p.norm()));
    return p.normalized();
  }

  void read_options(const MapReader& top) {
    Options& o = builder_.options();
    YAML::Mark options_mark = YAML::Mark::null_mark();
    if (top.has("options") && !top.required("options").IsNull()) {
      const MapReader m = top.sub("options", "options");
      options_mark = m.mark();
      m.allow({"dt", "t_end", "t0", "integrator", "theta", "explicit_forces_at", "gamma",
               "delassus", "solver", "policy", "position_correction", "gap_stabilisation", "g_tol",
               "gravity", "output_interval", "flush_interval", "refactor_tolerance",
               "dump_unconverged", "max_dumps"},
              "options");
      o.dt = m.number("dt", "s", o.dt);
      o.t_end = m.number("t_end", "s", o.t_end);
      o.t0 = m.number("t0", "s", o.t0);
      const std::string integrator =
          m.choice("integrator", {"moreau-jean-theta", "moreau-midpoint", "half-explicit"},
                   "moreau-jean-theta");
      o.integrator = integrator == "moreau-midpoint" ? IntegratorKind::kMoreauMidpoint
                     : integrator == "half-explicit" ? IntegratorKind::kHalfExplicit
                                                     : IntegratorKind::kMoreauJeanTheta;
      o.theta = m.number("theta", "-", o.theta);
      o.explicit_forces_at =
          m.choice("explicit_forces_at", {"predicted", "begin-of-step"}, "predicted") ==
                  "begin-of-step"
              ? ExplicitForcesAt::kBeginOfStep
              : ExplicitForcesAt::kPredicted;
      o.gamma = m.number("gamma", "-", o.gamma);
      o.delassus = m.choice("delassus", {"sparse", "dense"}, "sparse") == "dense"
                       ? DelassusMethod::kDense
                       : DelassusMethod::kSparse;
      if (m.has("solver")) {
        const MapReader s = m.sub("solver");
        s.allow({"method", "alpha", "tol_La", "tol_residual", "max_iterations", "local_iterations",
                 "tol_fclib"},
                "solver options");
        ProxOptions& p = o.prox;
        p.method = s.choice("method", {"gauss-seidel", "jacobi"}, "gauss-seidel") == "jacobi"
                       ? ProxMethod::kJacobi
                       : ProxMethod::kGaussSeidel;
        p.alpha = s.number("alpha", "-", p.alpha);
        p.tol_La = s.number("tol_La", "N s", p.tol_La);
        p.tol_residual = s.number("tol_residual", "m/s", p.tol_residual);
        p.max_iterations = s.integer("max_iterations", p.max_iterations);
        p.local_iterations = s.integer("local_iterations", p.local_iterations);
        p.tol_fclib = s.number("tol_fclib", "-", p.tol_fclib);
      }
      const std::string policy = m.choice("policy", {"warn", "retry", "stop"}, "warn");
      o.policy = policy == "retry"  ? NonConvergencePolicy::kRetry
                 : policy == "stop" ? NonConvergencePolicy::kStop
                                    : NonConvergencePolicy::kWarn;
      o.position_correction = m.boolean("position_correction", o.position_correction);
      o.gap_stabilisation = m.number("gap_stabilisation", "-", o.gap_stabilisation);
      o.gravity = m.vector3("gravity", "m/s^2", o.gravity);
      o.output_interval = m.number("output_interval", "s", o.output_interval);
      o.flush_interval = m.number("flush_interval", "s", o.flush_interval);
      o.g_tol = m.number("g_tol", "m", o.g_tol);
      o.refactor_tolerance = m.number("refactor_tolerance", "-", o.refactor_tolerance);
      if (m.has("dump_unconverged")) o.dump_unconverged = m.text("dump_unconverged");
      o.max_dumps = m.integer("max_dumps", o.max_dumps);
      dt_mark_ = m.key_mark("dt");
      output_mark_ = m.has("output_interval") ? m.key_mark("output_interval") : dt_mark_;
    }
    std::string from_flags;
    if (overrides_.t_end) {
      o.t_end = *overrides_.t_end;
      from_flags += " (t_end = " + num(o.t_end) + " s from the command line)";
    }
    if (overrides_.dt) {
      o.dt = *overrides_.dt;
      from_flags += " (dt = " + num(o.dt) + " s from the command line)";
    }
    if (!(o.dt > 0.0))
      source_.fail(dt_mark_, "options: dt [s]: must be > 0, got " + num(o.dt) + from_flags);
    if (o.output_interval > 0.0) {
      const double n = o.output_interval / o.dt;
      if (std::abs(n - std::round(n)) > 1e-6 * n || std::round(n) < 1.0)
        source_.fail(output_mark_, "options: output_interval [s]: " + num(o.output_interval) +
                                       " s is not an integer multiple of the step dt = " +
                                       num(o.dt) + " s" + from_flags);
      if (o.output_interval > o.t_end - o.t0)
        source_.fail(output_mark_, "options: output_interval [s]: " + num(o.output_interval) +
                                       " s is longer than the run, t_end - t0 = " +
                                       num(o.t_end - o.t0) + " s" + from_flags);
    }
    try {
      validate(o);
    } catch (const std::invalid_argument& e) {
      source_.fail(options_mark, e.what() + from_flags);
    }
  }

  void read_body(const MapReader& m) {
    const std::string name = element_name(m, body_names_, "body");
    const std::string type = m.choice("type", {"planar", "spatial"});
    m.allow(type == "planar" ? Strings{"name", "type", "mass", "inertia", "position", "angle",
                                       "velocity", "q0", "u0", "gravity"}
                             : Strings{"name", "type", "mass", "inertia", "position", "orientation",
                                       "velocity", "angular_velocity", "q0", "u0", "gravity"},
            "a " + type + " body");
    const double mass = m.number("mass", "kg");
    auto exclusive = [&](const std::string& a, const Strings& others) {
      for (const std::string& b : others)
        if (m.has(a) && m.has(b)) m.fail(a, "", "give either '" + a + "' or '" + b + "', not both");
    };
    int index = -1;
    if (type == "planar") {
      const YAML::Node& Jn = m.required("inertia", "kg m^2");
      if (!Jn.IsScalar())
        m.fail(
            "inertia", "kg m^2",
            "a planar body takes one number, the moment of inertia about z, got " + describe(Jn));
      const double J = m.to_number(Jn, "inertia", "kg m^2");
      exclusive("q0", {"position", "angle"});
      exclusive("u0", {"velocity"});
      Vec3 q0 = Vec3::Zero(), u0 = Vec3::Zero();
      if (m.has("q0")) {
        const auto v = m.numbers("q0", "m, m, rad", {3});
        q0 = Vec3(v[0], v[1], v[2]);
      } else {
        if (m.has("position")) {
          const auto v = m.numbers("position", "m", {2});
          q0.head<2>() << v[0], v[1];
        }
        q0(2) = m.number("angle", "rad", 0.0);
      }
      const std::string u_key = m.has("u0") ? "u0" : "velocity";
      if (m.has(u_key)) {
        const auto v = m.numbers(u_key, "m/s, m/s, rad/s", {3});
        u0 = Vec3(v[0], v[1], v[2]);
      }
      index = builder_.add_planar_body(name, mass, J, q0, u0);
    } else {
      const YAML::Node& In = m.required("inertia", "kg m^2");
      Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
      if (In.IsSequence() && In.size() == 3 && In[0].IsSequence()) {
        for (int r = 0; r < 3; ++r) {
          const auto row = m.to_numbers(In[r], "inertia", "kg m^2", {3});
          for (int c = 0; c < 3; ++c) I(r, c) = row[static_cast<size_t>(c)];
        }
      } else {
        const auto d =
            m.to_numbers(In, "inertia", "kg m^2 (3 principal moments or 3 rows of 3)", {3});
        I.diagonal() << d[0], d[1], d[2];
      }
      exclusive("q0", {"position", "orientation"});
      exclusive("u0", {"velocity", "angular_velocity"});
      Vec3 r0 = Vec3::Zero(), v0 = Vec3::Zero(), omega0 = Vec3::Zero();
      Eigen::Quaterniond R0 = Eigen::Quaterniond::Identity();
      if (m.has("q0")) {
        const auto v = m.numbers("q0", "m, m, m, -, -, -, -", {7});
        r0 << v[0], v[1], v[2];
        R0 = quaternion(m, v, m.required("q0"), "q0", 3);
      } else {
        r0 = m.vector3("position", "m", r0);
        if (m.has("orientation")) R0 = orientation(m, "orientation").quaternion();
      }
      if (m.has("u0")) {
        const auto v = m.numbers("u0", "m/s, m/s, m/s, rad/s, rad/s, rad/s", {6});
        v0 << v[0], v[1], v[2];
        omega0 << v[3], v[4], v[5];
      } else {
        v0 = m.vector3("velocity", "m/s", v0);
        omega0 = m.vector3("angular_velocity", "rad/s", omega0);
      }
      index = builder_.add_spatial_body(name, mass, I, r0, R0, v0, omega0);
    }
    if (!m.boolean("gravity", true)) builder_.set_body_gravity(index, false);
    places_.push_back({"body '" + name + "'", m.mark()});
    add_frame_name(name, m.mark());
  }

  void read_frame(const MapReader& m) {
    std::set<std::string> unused;
    const std::string name = element_name(m, unused, "frame");
    m.allow({"name", "body", "position", "orientation"}, "a frame");
    if (builder_.find_frame(name) >= 0)
      m.fail("name", "",
             "frame '" + name + "' exists already" +
                 (builder_.find_body(name) >= 0 ? " (the own frame of body '" + name + "')" : ""));
    const std::string body_name = m.text("body");
    int body = -1;
    if (body_name != kGround) {
      body = builder_.find_body(body_name);
      if (body < 0) {
        const Strings bodies(body_names_.begin(), body_names_.end());
        m.fail("body", "",
               "unknown body '" + body_name + "'" + suggestion(body_name, bodies) +
                   "; bodies: " + join(bodies) + ", or 'ground'");
      }
    }
    Vec3 r = Vec3::Zero();
    if (m.has("position")) {
      const auto v = m.numbers("position", "m", {2, 3});
      r << v[0], v[1], v.size() == 3 ? v[2] : 0.0;
    }
    const Eigen::Matrix3d R =
        m.has("orientation") ? orientation(m, "orientation").matrix() : Eigen::Matrix3d::Identity();
    builder_.add_frame(name, body, r, R);
    add_frame_name(name, m.mark());
  }

  void read_spring(const MapReader& m) {
    SpringDamper s;
    s.name = element_name(m, spring_names_, "spring");
    m.allow({"name", "frame1", "frame2", "k", "d", "l0"}, "a spring-damper");
    s.frame1 = frame_ref(m, "frame1");
    s.frame2 = frame_ref(m, "frame2");
    s.k = m.number("k", "N/m");
    s.d = m.number("d", "N s/m", 0.0);
    s.l0 = m.number("l0", "m", 0.0);
    builder_.add_spring(s);
    places_.push_back({"spring-damper '" + s.name + "'", m.mark()});
  }

  /// The `rotor` section (app/rotor_scenario.h) as a spinning linear body with its node frames.
  void read_rotor(const MapReader& top) {
    const RotorScenario r = read_rotor_section(top);
    const YAML::Mark mark = top.required("rotor").Mark();
    if (body_names_.count(r.name) || r.name == kGround)
      source_.fail(mark, "rotor '" + r.name + "': name: a body or frame named '" + r.name +
                             "' exists already");
    body_names_.insert(r.name);
    try {
      const rotor::RotorHandle h = rotor::add_rotor(builder_, r.name, r.rotor, r.speed);
      if (rotors_ != nullptr) rotors_->push_back({r.name, h.body, r.rotor, h.linear});
    } catch (const std::invalid_argument& e) {
      source_.fail(mark, e.what());
    }
    for (int i = 0; i < r.rotor.n_nodes; ++i)
      add_frame_name(r.name + "/node" + std::to_string(i), mark);
    places_.push_back({"'" + r.name + "'", mark});
  }

  /// The `rub_scenario` section (app/rotor_scenario.h): a test rig with its ring, rub contact and
  /// excitations (rotor::add_rub_scenario), with the file's engine options.
  void read_rub_scenario(const MapReader& top) {
    rotor::RubScenarioSpec spec = read_rub_scenario_section(top);
    spec.options.options = builder_.options();
    const YAML::Mark mark = top.required("rub_scenario").Mark();
    for (const char* name : {"rotor", "ring"})
      if (body_names_.count(name))
        source_.fail(mark, std::string("rub_scenario: a body named '") + name +
                               "' exists already (the rig brings bodies 'rotor' and 'ring')");
    rotor::ControlledScenarioOptions active;
    const bool controlled = read_active_bearing_section(top, active);
    rotor::RubScenario sc;
    try {
      if (controlled)
        sc = rotor::add_controlled_rub_scenario(builder_, spec, active).scenario;
      else
        sc = rotor::add_rub_scenario(builder_, spec);
    } catch (const std::invalid_argument& e) {
      source_.fail(mark, std::string("rub_scenario: ") + e.what());
    }
    body_names_.insert("rotor");
    if (rotors_ != nullptr)
      rotors_->push_back({"rotor", sc.rig.handle.body, sc.rig.rotor, sc.rig.handle.linear});
    for (int i = 0; i < sc.rig.rotor.n_nodes; ++i)
      if (sc.rig.handle.node_frame[static_cast<size_t>(i)] >= 0)
        add_frame_name("rotor/node" + std::to_string(i), mark);
    if (sc.rig.ring_body >= 0) body_names_.insert("ring");
    for (const char* f : {"ring", "ring/plane", "ring/edge-", "ring/edge+"})
      if (builder_.find_frame(f) >= 0) add_frame_name(f, mark);
    places_.push_back({"'rotor'", mark});
    places_.push_back({"rub", mark});
  }

  TimeFunction read_shape(const MapReader& load) { return read_time_function(load, "shape"); }

  void read_load(const MapReader& m) {
    ExternalLoad l;
    l.name = element_name(m, load_names_, "load");
    m.allow({"name", "frame", "force", "torque", "shape", "rotating"}, "a load");
    l.frame = frame_ref(m, "frame");
    l.F0 = m.vector3("force", "N", Vec3::Zero());
    if (m.has("torque")) {
      const YAML::Node& t = m.required("torque");
      l.M0 = t.IsScalar() ? Vec3(0.0, 0.0, m.to_number(t, "torque", "N m"))
                          : m.vector3("torque", "N m", l.M0);
    }
    if (!m.has("force") && !m.has("torque")) m.fail_here("needs a `force` [N] or a `torque` [N m]");
    if (m.has("shape")) l.shape = read_shape(m);
    if (m.has("rotating")) {
      const MapReader r = m.sub("rotating");
      r.allow({"speed", "phase"}, "a rotating load");
      l.rotating = true;
      l.Omega_F = r.number("speed", "rad/s");
      l.phase_F = r.number("phase", "rad", 0.0);
    }
    builder_.add_load(l);
    places_.push_back({"load '" + l.name + "'", m.mark()});
  }

  void read_joint(const MapReader& m) {
    Joint j;
    j.name = element_name(m, joint_names_, "joint");
    m.allow({"name", "type", "frame1", "frame2", "viscous"}, "a joint");
    const std::string type =
        m.choice("type", {"revolute", "prismatic", "fixed-planar", "spherical", "fixed"});
    j.kind = type == "revolute"       ? JointKind::kRevolutePlanar
             : type == "prismatic"    ? JointKind::kPrismaticPlanar
             : type == "fixed-planar" ? JointKind::kFixedPlanar
             : type == "spherical"    ? JointKind::kSpherical
                                      : JointKind::kFixedSpatial;
    j.frame1 = frame_ref(m, "frame1");
    j.frame2 = frame_ref(m, "frame2");
    j.d_viscous = m.number("viscous", type == "prismatic" ? "N s/m" : "N m s", 0.0);
    builder_.add_joint(j);
    places_.push_back({"joint '" + j.name + "'", m.mark()});
  }

  void read_contact(const MapReader& m) {
    Contact c;
    c.name = element_name(m, contact_names_, "contact");
    const std::string type =
        m.choice("type", {"sphere-plane", "circle-in-circle", "sphere-sphere"});
    Strings allowed{"name", "type", "frame1", "frame2", "radius1", "friction", "mu", "e"};
    allowed.push_back(type == "sphere-plane" ? "normal" : "radius2");
    m.allow(allowed, "a " + type + " contact");
    c.frame1 = frame_ref(m, "frame1");
    c.frame2 = frame_ref(m, "frame2");
    if (type == "sphere-plane") {
      c.kind = ContactKind::kSpherePlane;
      c.radius1 = m.number("radius1", "m", 0.0);
      c.normal = m.vector3("normal", "-", Vec3::UnitY());
    } else {
      c.kind =
          type == "circle-in-circle" ? ContactKind::kCircleInCircle : ContactKind::kSphereSphere;
      c.radius1 = m.number("radius1", "m");
      c.radius2 = m.number("radius2", "m");
    }
    const std::string friction = m.choice("friction", {"none", "planar", "spatial"}, "none");
    c.friction = friction == "planar"    ? FrictionKind::kPlanar
                 : friction == "spatial" ? FrictionKind::kSpatial
                                         : FrictionKind::kNone;
    if (c.friction == FrictionKind::kNone && m.has("mu"))
      m.fail("mu", "-",
             "has no effect with friction: none; set friction: planar or spatial, or remove mu");
    if (c.friction != FrictionKind::kNone) c.mu = m.number("mu", "-");
    c.e = m.number("e", "-", 0.0);
    builder_.add_contact(c);
    places_.push_back({"contact '" + c.name + "'", m.mark()});
  }

  /// The declaration of the element a build() message names (longest match), or no position.
  YAML::Mark place_of(const std::string& message) const {
    const Place* best = nullptr;
    for (const Place& p : places_)
      if (message.find(p.pattern) != std::string::npos &&
          (!best || p.pattern.size() > best->pattern.size()))
        best = &p;
    return best ? best->mark : YAML::Mark::null_mark();
  }

  const std::string& text_;
  Source source_;
  ScenarioOverrides overrides_;
  std::vector<ScenarioRotor>* rotors_;  ///< where the rotors added go (null: nowhere)
  ModelBuilder builder_;
  YAML::Mark dt_mark_ = YAML::Mark::null_mark(), output_mark_ = YAML::Mark::null_mark();
  std::set<std::string> body_names_, spring_names_, load_names_, joint_names_, contact_names_;
  Strings frame_names_;
  std::vector<Place> places_;
};

}  // namespace

Model parse_scenario(const std::string& text, const std::string& source,
                     const ScenarioOverrides& overrides) {
  return ScenarioReader(text, source, overrides).read();
}

Model parse_scenario(const std::string& text, const std::string& source,
                     std::vector<ScenarioRotor>& rotors) {
  rotors.clear();
  return ScenarioReader(text, source, {}, &rotors).read();
}

Model read_scenario(const std::string& path, const ScenarioOverrides& overrides) {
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
  return parse_scenario(text.str(), path, overrides);
}

std::string default_output_path(const std::string& scenario_path) {
  return std::filesystem::path(scenario_path).filename().replace_extension(".h5").string();
}

namespace scenario_yaml {

namespace {

/// The keys of a `table` read from a file: a column map's (docs/measurement-format.md) with one
/// `column`.
Strings table_file_keys() {
  return {"kind", "file", "column", "format", "delimiter", "decimal", "comment", "time", "rate",
          "start", "time_offset", "nan"};
}

/// (F6) from a measured record: `file` is a column map (.yaml, .yml; `column` names one of its
/// quantities) or the data file itself (CSV or HDF5; `column` is a column of the map's format).
/// Paths are relative to the scenario file's folder. The record's rows, in SI units, are the
/// table's points.
void read_table_file(const MapReader& m, Dimension dimension, TimeFunction& f) {
  const std::string base = std::filesystem::path(m.source().name()).parent_path().string();
  const std::string file = m.text("file");
  const bool is_map = file.size() > 5 && (file.rfind(".yaml") == file.size() - 5 ||
                                          file.rfind(".yml") == file.size() - 4);
  ColumnMap map;
  try {
    if (is_map) {
      for (const std::string& key : table_file_keys())
        if (key != "kind" && key != "file" && key != "column" && m.has(key))
          m.fail(key, "", "belongs in the column map '" + file + "' (`file` names a map)");
      const std::string quantity = m.text("column");
      std::string path = file;
      if (!std::filesystem::path(file).is_absolute() && !base.empty())
        path = (std::filesystem::path(base) / file).lexically_normal().string();
      map = read_column_map(path);
      const ColumnSpec* c = map.find(quantity);
      if (c == nullptr) {
        std::string names;
        for (const ColumnSpec& q : map.columns) names += (names.empty() ? "" : ", ") + q.quantity;
        m.fail("column", "", "the column map '" + file + "' has no quantity '" + quantity +
                                 "'; quantities: " + names);
      }
      if (dimension != Dimension::kAny && c->dimension != dimension)
        m.fail("column", "", "quantity '" + quantity + "' of '" + file + "' is not " +
                                 "in units of " + si_unit(dimension) + " (its unit: " +
                                 (c->unit.empty() ? si_unit(c->dimension) : c->unit) + ")");
      const ColumnSpec keep = *c;
      map.columns = {keep};
    } else {
      map = read_column_map(m, base, false, dimension, "value");
    }
    const MeasuredRecord rec = read_measured(map);
    f.table_t = rec.t;
    f.table_f = rec.columns.front().v;
  } catch (const MeasurementError& e) {
    m.fail("file", "", e.what());
  }
}

}  // namespace

TimeFunction read_time_function(const MapReader& owner, const std::string& key,
                                const Strings& extra_keys, Dimension dimension) {
  const MapReader m = owner.sub(key);
  TimeFunction f;
  const std::string kind =
      m.choice("kind", {"constant", "step", "ramp", "sine", "pulse", "table"}, "constant");
  const Strings keys = kind == "constant" ? Strings{"kind", "a"}
                       : kind == "step"   ? Strings{"kind", "a", "t0"}
                       : kind == "ramp"   ? Strings{"kind", "a", "t0", "T"}
                       : kind == "sine"   ? Strings{"kind", "a", "t0", "frequency", "phase"}
                       : kind == "pulse"  ? Strings{"kind", "a", "t0", "T"}
                       : m.has("file")    ? table_file_keys()
                                          : Strings{"kind", "t", "f"};
  Strings allowed = keys;
  allowed.insert(allowed.end(), extra_keys.begin(), extra_keys.end());
  m.allow(allowed, "a " + kind + " time function");
  f.a = m.number("a", "-", 1.0);
  f.t0 = m.number("t0", "s", 0.0);
  if (kind == "constant") f.kind = TimeFunctionKind::kConstant;
  if (kind == "step") f.kind = TimeFunctionKind::kStep;
  if (kind == "ramp" || kind == "pulse") {
    f.kind = kind == "ramp" ? TimeFunctionKind::kRamp : TimeFunctionKind::kPulse;
    f.T = m.number("T", "s");
  }
  if (kind == "sine") {
    f.kind = TimeFunctionKind::kSine;
    f.frequency = m.number("frequency", "Hz");
    f.phase = m.number("phase", "rad", 0.0);
  }
  if (kind == "table" && m.has("file")) {
    f.kind = TimeFunctionKind::kTable;
    read_table_file(m, dimension, f);
  } else if (kind == "table") {
    f.kind = TimeFunctionKind::kTable;
    f.table_t = m.numbers("t", "s", {});
    f.table_f = m.numbers("f", "-", {});
    if (f.table_f.size() != f.table_t.size())
      m.fail("f", "-",
             "needs as many values as `t` has times (" + std::to_string(f.table_t.size()) +
                 "), got " + std::to_string(f.table_f.size()));
  }
  try {
    validate(f, m.where());
  } catch (const std::invalid_argument& e) {
    m.source().fail(m.mark(), e.what());
  }
  return f;
}

}  // namespace scenario_yaml

}  // namespace rubsim
