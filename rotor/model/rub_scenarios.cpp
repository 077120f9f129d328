#include "rotor/model/rub_scenarios.h"

#include <Eigen/Core>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "elements/elements.h"
#include "engine/model_builder.h"

namespace rubsim::rotor {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// n [rpm] in rad/s with the arithmetic of the scenario reader (`speed: {unit: rpm, a: n}` is
/// a * (pi / 30)), so that a scenario file and its preset get the same Omega to the last bit.
double rpm_speed(double n) { return n * (kPi / 30.0); }

TimeFunction pulse_at(double t0, double T) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kPulse;
  f.a = 1.0;
  f.t0 = t0;
  f.T = T;
  return f;
}

TimeFunction switch_at(double t0, double ramp) {
  TimeFunction f;
  f.kind = ramp > 0.0 ? TimeFunctionKind::kRamp : TimeFunctionKind::kStep;
  f.a = 1.0;
  f.t0 = t0;
  f.T = ramp;
  return f;
}

// Common options of the uncontrolled cases.
RubScenarioSpec base_spec(double Omega, double mu, const RubScenarioOptions& s) {
  if (!(s.t_load >= 0.0)) throw std::invalid_argument("rub scenario: t_load must be >= 0 s");
  if (!(s.dt > 0.0)) throw std::invalid_argument("rub scenario: dt must be > 0 s");
  RubScenarioSpec spec;
  RigModelOptions& o = spec.options;
  o.Omega = constant_speed(Omega);
  o.mu = mu;
  o.e = 0.0;
  o.ring_support = s.ring_support;
  o.contact_law = s.contact_law;
  o.c_c = s.c_c;
  o.alpha = s.alpha;
  o.v_eps = s.v_eps;
  o.edge_planes = s.edge_planes;
  o.cb_bending = s.cb_bending;
  o.options.dt = s.dt;
  o.options.t_end = s.t_end > 0.0 ? s.t_end : s.t_load + 0.6;
  if (o.options.t_end <= s.t_load)
    throw std::invalid_argument("rub scenario: t_end must be after t_load");
  o.options.output_interval = s.output_interval;
  spec.t_load = s.t_load;
  return spec;
}

int node_of(const RigModel& rig, RigLocation at) {
  switch (at) {
    case RigLocation::kMagneticBearingDisk: return rig.nodes.magnetic_bearing_disk;
    case RigLocation::kAuxiliaryBearingDisk: return rig.nodes.auxiliary_bearing_disk;
    case RigLocation::kBigDisk: return rig.nodes.big_disk;
  }
  return -1;
}

void require(bool ok, const RubExcitation& x, const std::string& what, double got,
             const char* unit) {
  if (ok) return;
  std::ostringstream s;
  s << "rub scenario: excitation '" << x.name << "': " << what << ", got " << got << " " << unit;
  throw std::invalid_argument(s.str());
}

}  // namespace

const char* to_string(RubScenarioKind kind) {
  switch (kind) {
    case RubScenarioKind::kRig12SynchronousLoad500rpm: return "rig12_500rpm_uncontrolled";
    case RubScenarioKind::kRig12HammerImpact600rpm: return "rig12_600rpm_hammer_uncontrolled";
    case RubScenarioKind::kRig12RadialPulse11Hz: return "rig12_11Hz_pulse_uncontrolled";
    case RubScenarioKind::kRig40SynchronousLoad2233rpm: return "rig40_2233rpm_uncontrolled";
  }
  return "?";
}

std::vector<RubScenarioKind> rub_scenario_kinds() {
  return {RubScenarioKind::kRig12SynchronousLoad500rpm, RubScenarioKind::kRig12HammerImpact600rpm,
          RubScenarioKind::kRig12RadialPulse11Hz, RubScenarioKind::kRig40SynchronousLoad2233rpm};
}

RubScenarioKind rub_scenario_kind(const std::string& name) {
  std::string names;
  for (RubScenarioKind k : rub_scenario_kinds()) {
    if (name == to_string(k)) return k;
    names += (names.empty() ? "" : ", ") + std::string(to_string(k));
  }
  throw std::invalid_argument("unknown rub scenario '" + name + "'; cases: " + names);
}

const char* to_string(RigLocation location) {
  switch (location) {
    case RigLocation::kMagneticBearingDisk: return "magnetic-bearing-disk";
    case RigLocation::kAuxiliaryBearingDisk: return "auxiliary-bearing-disk";
    case RigLocation::kBigDisk: return "big-disk";
  }
  return "?";
}

RubScenarioSpec rub_scenario_spec(RubScenarioKind kind, const RubScenarioOptions& s) {
  RubScenarioSpec spec;
  switch (kind) {
    case RubScenarioKind::kRig12SynchronousLoad500rpm: {
      // [T 4.2.2, Fig. 4.7 (a)] 12 mm rig, 500 rpm, dry: "At a time of t = 1.0 s, the magnetic
      // bearing applies a suddenly arising excitation ... a radial force, which rotates
      // synchronously with the angular velocity of the rotor shaft ... The simulated unbalance
      // leads to rubbing in the very destructive state of 'backward whirling'. The contact force
      // is very high, up to 5000 N." Exciter 50 N (the 12 mm magnetic bearing reaches 55 N
      // [T 3.2.2]), mu = 0.5 (no lubrication, "very high friction coefficient" [T 4.2.1]).
      spec = base_spec(rpm_speed(500.0), 0.5, s);
      RubExcitation x;
      x.kind = RubExcitation::Kind::kSynchronousLoad;
      x.name = "exciter";
      x.at = RigLocation::kMagneticBearingDisk;
      x.t0 = s.t_load;
      x.force = 50.0;
      spec.excitations.push_back(x);
      spec.description = "[T 4.2.2] 12 mm rig, 500 rpm, dry (mu 0.5), 50 N synchronous load";
      break;
    }
    case RubScenarioKind::kRig12HammerImpact600rpm: {
      // [T 4.2.5, Figs. 4.15, 4.16] 12 mm rig, 600 rpm, no lubrication: "At a time of t = 1.0 s
      // a sudden impact is applied on the big disc using a hammer ... the destructive 'backward
      // whirling' with a very high contact force occurs. The contact force is very high - up to
      // 3200 N. The deflection of the rotor goes up to 0.5 mm." Hammer: a 2 ms rectangular
      // pulse of 135 N (0.27 N s, a light hand-hammer tap) along x on the big disk: a blow that
      // brings the free rotor to 0.51 mm, inside the window in which a ring held at the gap can
      // catch it without whirl ([T 4.2.5] controlled: deflection 0.3 mm; the controlled twin's
      // header, examples/rig12_600rpm_hammer_controlled.yaml). Uncontrolled it whirls as 500 N did.
      spec = base_spec(rpm_speed(600.0), 0.5, s);
      RubExcitation x;
      x.kind = RubExcitation::Kind::kPulse;
      x.name = "hammer";
      x.at = RigLocation::kBigDisk;
      x.t0 = s.t_load;
      x.F0 = Eigen::Vector2d(135.0, 0.0);
      x.T = 2e-3;
      spec.excitations.push_back(x);
      spec.description =
          "[T 4.2.5] 12 mm rig, 600 rpm, dry (mu 0.5), hammer 135 N x 2 ms on the big disk";
      break;
    }
    case RubScenarioKind::kRig12RadialPulse11Hz: {
      // [T 2.6.2, Figs. 2.21, 2.22] simulation of the 12 mm rig: "The rotor runs at a constant
      // rotational frequency of about 11 Hz without contact. At a time of 1.0 s there is a
      // short-time excitation in form of a radial force, which leads to contact ... After the
      // first multiple impacts with up to 500 N, there is rubbing with forces up to 200 N."
      // Pulse: 300 N for 5 ms along x at the magnetic-bearing disk (the excitation plane);
      // [T] gives neither amplitude nor duration. mu = 0.5 as in the dry 12 mm experiments.
      spec = base_spec(rpm_speed(660.0), 0.5, s);  // 660 rpm = 11 Hz
      RubExcitation x;
      x.kind = RubExcitation::Kind::kPulse;
      x.name = "pulse";
      x.at = RigLocation::kMagneticBearingDisk;
      x.t0 = s.t_load;
      x.F0 = Eigen::Vector2d(300.0, 0.0);
      x.T = 5e-3;
      spec.excitations.push_back(x);
      spec.description = "[T 2.6.2] 12 mm rig, 11 Hz, mu 0.5, radial pulse 300 N x 5 ms";
      break;
    }
    case RubScenarioKind::kRig40SynchronousLoad2233rpm: {
      // [T 4.1.1, Fig. 4.1 (a), 4.2 (a)] 40 mm rig, 2233 rpm: "the magnetic bearing applies an
      // excitation which leads to a contact ... a radial force which rotates synchronously with
      // the angular velocity of the rotor shaft like an unbalance force ... Without control the
      // established rubbing state is partial rub with multiple impacts. The contact force is
      // very high with magnitudes up to 600 N"; deflection about the gap, 0.3 mm [Fig. 4.1 (b)].
      // The speed "is within a critical range" [T 4.1.1]: the 3rd order of the drive's
      // excitation meets the first bending mode [T 3.1.2], and the magnetic bearing alone "is not
      // powerful enough to induce rubbing" there [T 3.1.2]. Exciter 500 N (the 40 mm magnetic
      // bearing's maximum [T 3.1.3]) and the 3rd-order drive excitation, a spin-locked load of
      // order 3 lumped at the big disk, 90 N (free 3rd-order orbit 0.27 mm at the auxiliary
      // bearing, below the gap: no contact before the exciter [T 4.1.2]), ramped in over 0.5 s
      // from t = 0 so that its start-up transient (beat with the 108 Hz mode) has died out.
      // mu = 0.2 (lubrication not stated).
      spec = base_spec(rpm_speed(2233.0), 0.2, s);
      spec.rig40 = true;
      RubExcitation drive;
      drive.kind = RubExcitation::Kind::kSynchronousLoad;
      drive.name = "drive 3rd order";
      drive.at = RigLocation::kBigDisk;
      drive.t0 = 0.0;
      drive.force = 90.0;
      drive.order = 3.0;
      drive.ramp = 0.5;
      spec.excitations.push_back(drive);
      RubExcitation x;
      x.kind = RubExcitation::Kind::kSynchronousLoad;
      x.name = "exciter";
      x.at = RigLocation::kMagneticBearingDisk;
      x.t0 = s.t_load;
      x.force = 500.0;
      spec.excitations.push_back(x);
      spec.description =
          "[T 4.1.1] 40 mm rig, 2233 rpm, mu 0.2, 500 N synchronous load + 90 N 3rd-order drive "
          "excitation";
      break;
    }
  }
  spec.name = to_string(kind);
  return spec;
}

RubScenario add_rub_scenario(ModelBuilder& b, const RubScenarioSpec& spec) {
  RubScenario sc;
  sc.name = spec.name;
  sc.description = spec.description;
  sc.t_load = spec.t_load;
  sc.rig = add_rig(b, spec.rig40 ? rig_40mm_shaft() : rig_12mm_shaft(), spec.options);
  for (const RubExcitation& x : spec.excitations) {
    require(std::isfinite(x.t0), x, "t0 must be finite", x.t0, "s");
    const int node = node_of(sc.rig, x.at);
    switch (x.kind) {
      case RubExcitation::Kind::kSynchronousLoad:
        require(x.force >= 0.0 && std::isfinite(x.force), x, "force must be >= 0 N", x.force, "N");
        require(x.ramp >= 0.0 && std::isfinite(x.ramp), x, "ramp must be >= 0 s", x.ramp, "s");
        add_synchronous_load(b, sc.rig.handle, x.name, node, x.force, x.phase, x.order,
                             switch_at(x.t0, x.ramp));
        break;
      case RubExcitation::Kind::kPulse:
        require(x.T > 0.0 && std::isfinite(x.T), x, "pulse duration T must be > 0 s", x.T, "s");
        add_force(b, x.name, node_frame(sc.rig.handle, node),
                  Eigen::Vector3d(x.F0.x(), x.F0.y(), 0.0), Eigen::Vector3d::Zero(),
                  pulse_at(x.t0, x.T));
        break;
      case RubExcitation::Kind::kUnbalance:
        require(x.m_e >= 0.0 && std::isfinite(x.m_e), x, "unbalance m e must be >= 0 kg m", x.m_e,
                "kg m");
        add_unbalance(b, sc.rig.handle, x.name, node, x.m_e, x.phase, switch_at(x.t0, 0.0));
        break;
    }
  }
  b.set_description("rotor/model/rub_scenarios.h: " + sc.name + ": " + sc.description);
  return sc;
}

RubScenario build_rub_scenario(const RubScenarioSpec& spec) {
  ModelBuilder b;
  RubScenario sc = add_rub_scenario(b, spec);
  sc.rig.model = b.build();
  find_rub_recipe(sc.rig.model, sc.recipe);
  return sc;
}

RubScenario make_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& options) {
  return build_rub_scenario(rub_scenario_spec(kind, options));
}

bool find_rub_recipe(const Model& model, RubRecipe& recipe) {
  // Candidate contacts: set-valued circle-in-circle, then Hunt-Crossley circle-in-circle.
  struct Candidate {
    int frame1, frame2;
    double radius1, radius2;
    int contact;                      // set-valued index or -1
    const HuntCrossleyContact* hc;    // or nullptr
  };
  std::vector<Candidate> all;
  for (size_t i = 0; i < model.contacts.size(); ++i) {
    const Contact& c = model.contacts[i];
    if (c.kind == ContactKind::kCircleInCircle)
      all.push_back({c.frame1, c.frame2, c.radius1, c.radius2, static_cast<int>(i), nullptr});
  }
  for (const auto& element : model.force_elements) {
    const auto* hc = dynamic_cast<const HuntCrossleyContact*>(element.get());
    if (hc && hc->parameters().kind == ContactKind::kCircleInCircle) {
      const HuntCrossleyParameters& p = hc->parameters();
      all.push_back({p.frame1, p.frame2, p.radius1, p.radius2, -1, hc});
    }
  }
  auto body_of = [&](int frame) { return model.frames[static_cast<size_t>(frame)].body; };
  auto spin_ok = [&](int body) {
    if (body < 0) return false;
    const Body& b = model.bodies[static_cast<size_t>(body)];
    return b.kind == BodyKind::kPlanar || (b.kind == BodyKind::kLinear && b.spins);
  };
  for (const Candidate& first : all) {
    const int disk_body = body_of(first.frame1);
    if (!spin_ok(disk_body)) continue;
    RubRecipe r;
    r.disk_frame = first.frame1;
    r.ring_frame = first.frame2;
    r.delta0 = first.radius2 - first.radius1;
    r.spin_body = disk_body;
    const int ring_body = body_of(first.frame2);
    for (const Candidate& c : all) {
      if (body_of(c.frame1) != disk_body || body_of(c.frame2) != ring_body) continue;
      if (c.contact >= 0) r.contacts.push_back(c.contact);
      if (c.hc) r.hunt_crossley.push_back(c.hc);
    }
    recipe = r;
    return true;
  }
  return false;
}

double spin_angle(const Model& model, const Data& data, const RubRecipe& recipe) {
  const Body& b = model.bodies[static_cast<size_t>(recipe.spin_body)];
  if (b.kind == BodyKind::kPlanar) return data.q(b.q_offset + 2);
  return b.spin.integral(data.t);
}

RubSample rub_sample(const Model& m, const Data& d, const RubRecipe& recipe) {
  const Eigen::Vector3d r = d.frames[static_cast<std::size_t>(recipe.disk_frame)].r -
                            d.frames[static_cast<std::size_t>(recipe.ring_frame)].r;
  RubSample s;
  for (int c : recipe.contacts) {
    const int row = m.contact_row[static_cast<std::size_t>(c)];
    // (S11a) over the output interval: impacts between rows count, and la_N does not grow as 1/dt
    s.contact = s.contact || d.active[static_cast<std::size_t>(c)] ||
                d.interval_stats.active[static_cast<std::size_t>(c)];
    s.la_N += std::max(0.0, average_force(m, d, row));
  }
  for (const HuntCrossleyContact* hc : recipe.hunt_crossley) {
    const HuntCrossleyState h = hc->state(m, d);
    s.contact = s.contact || h.closed;
    s.la_N += h.F_N;
  }
  s.t = d.t;
  s.x = r.x();
  s.y = r.y();
  s.gamma = spin_angle(m, d, recipe);
  return s;
}

std::function<void(const Model&, const Data&)> rub_recorder(const RubRecipe& recipe,
                                                            RubHistory& history) {
  history.delta0 = recipe.delta0;
  return [recipe, &history](const Model& m, const Data& d) {
    const RubSample s = rub_sample(m, d, recipe);
    history.t.push_back(s.t);
    history.x.push_back(s.x);
    history.y.push_back(s.y);
    history.gamma.push_back(s.gamma);
    history.contact.push_back(s.contact ? 1 : 0);
    history.la_N.push_back(s.la_N);
  };
}

RubHistory history_from(const RubHistory& h, double t0) {
  RubHistory out;
  out.delta0 = h.delta0;
  for (std::size_t k = 0; k < h.t.size(); ++k) {
    if (h.t[k] < t0) continue;
    out.t.push_back(h.t[k]);
    out.x.push_back(h.x[k]);
    out.y.push_back(h.y[k]);
    if (!h.gamma.empty()) out.gamma.push_back(h.gamma[k]);
    if (!h.Omega.empty()) out.Omega.push_back(h.Omega[k]);
    if (!h.contact.empty()) out.contact.push_back(h.contact[k]);
    if (!h.la_N.empty()) out.la_N.push_back(h.la_N[k]);
  }
  return out;
}

}  // namespace rubsim::rotor
