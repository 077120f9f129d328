#include "rotor/rub_scenarios.h"

#include <Eigen/Core>
#include <stdexcept>

#include "elements/elements.h"
#include "engine/model_builder.h"

namespace rubsim::rotor {
namespace {

TimeFunction pulse_at(double t0, double T) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kPulse;
  f.a = 1.0;
  f.t0 = t0;
  f.T = T;
  return f;
}

// Common options of the uncontrolled cases.
RigModelOptions base_options(double Omega, double mu, const RubScenarioOptions& s) {
  if (!(s.t_load >= 0.0)) throw std::invalid_argument("rub scenario: t_load must be >= 0 s");
  if (!(s.dt > 0.0)) throw std::invalid_argument("rub scenario: dt must be > 0 s");
  RigModelOptions o;
  o.Omega = constant_speed(Omega);
  o.mu = mu;
  o.e = 0.0;
  o.ring_support = s.ring_support;
  o.options.dt = s.dt;
  o.options.t_end = s.t_end > 0.0 ? s.t_end : s.t_load + 1.0;
  if (o.options.t_end <= s.t_load)
    throw std::invalid_argument("rub scenario: t_end must be after t_load");
  o.options.output_interval = s.dt;  // every step: resolves fast backward whirl
  return o;
}

}  // namespace

const char* to_string(RubScenarioKind kind) {
  switch (kind) {
    case RubScenarioKind::kRig12SynchronousLoad500rpm: return "rig12_500rpm_sync_load";
    case RubScenarioKind::kRig12HammerImpact600rpm: return "rig12_600rpm_hammer";
    case RubScenarioKind::kRig12RadialPulse11Hz: return "rig12_11Hz_pulse";
    case RubScenarioKind::kRig40SynchronousLoad2233rpm: return "rig40_2233rpm_sync_load";
  }
  return "?";
}

RubScenario make_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& s) {
  RubScenario sc;
  sc.name = to_string(kind);
  sc.t_load = s.t_load;
  ModelBuilder b;
  double Omega = 0.0;
  switch (kind) {
    case RubScenarioKind::kRig12SynchronousLoad500rpm: {
      // [T 4.2.2, Fig. 4.7 (a)] 12 mm rig, 500 rpm, dry: "At a time of t = 1.0 s, the magnetic
      // bearing applies a suddenly arising excitation ... a radial force, which rotates
      // synchronously with the angular velocity of the rotor shaft ... The simulated unbalance
      // leads to rubbing in the very destructive state of 'backward whirling'. The contact force
      // is very high, up to 5000 N." Exciter 50 N (the 12 mm magnetic bearing reaches 55 N
      // [T 3.2.2]), mu = 0.3 (no lubrication, "very high friction coefficient" [T 4.2.1]).
      Omega = rpm(500.0);
      RigModelOptions o = base_options(Omega, 0.3, s);
      o.load = 50.0;
      o.load_on = s.t_load;
      sc.rig = add_rig(b, rig_12mm_shaft(), o);
      sc.description = "[T 4.2.2] 12 mm rig, 500 rpm, dry (mu 0.3), 50 N synchronous load";
      break;
    }
    case RubScenarioKind::kRig12HammerImpact600rpm: {
      // [T 4.2.5, Figs. 4.15, 4.16] 12 mm rig, 600 rpm, no lubrication: "At a time of t = 1.0 s
      // a sudden impact is applied on the big disc using a hammer ... the destructive 'backward
      // whirling' with a very high contact force occurs. The contact force is very high - up to
      // 3200 N. The deflection of the rotor goes up to 0.5 mm." Hammer: a 2 ms half-width
      // rectangular pulse of 500 N (1 N s, a light hand-hammer tap) along x on the big disk.
      Omega = rpm(600.0);
      RigModelOptions o = base_options(Omega, 0.3, s);
      sc.rig = add_rig(b, rig_12mm_shaft(), o);
      add_force(b, "hammer", node_frame(sc.rig.handle, sc.rig.nodes.big_disk),
                Eigen::Vector3d(500.0, 0.0, 0.0), Eigen::Vector3d::Zero(),
                pulse_at(s.t_load, 2e-3));
      sc.description = "[T 4.2.5] 12 mm rig, 600 rpm, dry (mu 0.3), hammer 500 N x 2 ms on the big disk";
      break;
    }
    case RubScenarioKind::kRig12RadialPulse11Hz: {
      // [T 2.6.2, Figs. 2.21, 2.22] simulation of the 12 mm rig: "The rotor runs at a constant
      // rotational frequency of about 11 Hz without contact. At a time of 1.0 s there is a
      // short-time excitation in form of a radial force, which leads to contact ... After the
      // first multiple impacts with up to 500 N, there is rubbing with forces up to 200 N."
      // Pulse: 300 N for 5 ms along x at the magnetic-bearing disk (the excitation plane);
      // [T] gives neither amplitude nor duration. mu = 0.3 as in the 12 mm experiments.
      Omega = 2.0 * 3.14159265358979323846 * 11.0;
      RigModelOptions o = base_options(Omega, 0.3, s);
      sc.rig = add_rig(b, rig_12mm_shaft(), o);
      add_force(b, "pulse", node_frame(sc.rig.handle, sc.rig.nodes.magnetic_bearing_disk),
                Eigen::Vector3d(300.0, 0.0, 0.0), Eigen::Vector3d::Zero(),
                pulse_at(s.t_load, 5e-3));
      sc.description = "[T 2.6.2] 12 mm rig, 11 Hz, mu 0.3, radial pulse 300 N x 5 ms";
      break;
    }
    case RubScenarioKind::kRig40SynchronousLoad2233rpm: {
      // [T 4.1.1, Fig. 4.1 (a), 4.2 (a)] 40 mm rig, 2233 rpm: "the magnetic bearing applies an
      // excitation which leads to a contact ... a radial force which rotates synchronously with
      // the angular velocity of the rotor shaft like an unbalance force ... Without control the
      // established rubbing state is partial rub with multiple impacts. The contact force is
      // very high with magnitudes up to 600 N"; deflection about the gap, 0.3 mm [Fig. 4.1 (b)].
      // Exciter 500 N (the 40 mm magnetic bearing's maximum [T 3.1.3]), mu = 0.2 (lubrication
      // not stated).
      Omega = rpm(2233.0);
      RigModelOptions o = base_options(Omega, 0.2, s);
      o.load = 500.0;
      o.load_on = s.t_load;
      sc.rig = add_rig(b, rig_40mm_shaft(), o);
      sc.description = "[T 4.1.1] 40 mm rig, 2233 rpm, mu 0.2, 500 N synchronous load";
      break;
    }
  }
  b.set_description("rotor/rub_scenarios.h: " + sc.name + ": " + sc.description);
  sc.rig.model = b.build();
  sc.recipe.disk_frame = node_frame(sc.rig.handle, sc.rig.nodes.auxiliary_bearing_disk);
  sc.recipe.ring_frame = sc.rig.ring_frame;
  sc.recipe.contact = sc.rig.contact;
  sc.recipe.delta0 = sc.rig.ring_radius - sc.rig.disk_radius;
  sc.recipe.Omega = Omega;
  return sc;
}

std::function<void(const Model&, const Data&)> rub_recorder(const RubRecipe& recipe,
                                                            RubHistory& history) {
  history.delta0 = recipe.delta0;
  return [recipe, &history](const Model& m, const Data& d) {
    const Eigen::Vector3d r = d.frames[static_cast<std::size_t>(recipe.disk_frame)].r -
                              d.frames[static_cast<std::size_t>(recipe.ring_frame)].r;
    const int row = m.contact_row[static_cast<std::size_t>(recipe.contact)];
    history.t.push_back(d.t);
    history.x.push_back(r.x());
    history.y.push_back(r.y());
    history.gamma.push_back(recipe.Omega * d.t);
    history.contact.push_back(d.active[static_cast<std::size_t>(recipe.contact)] ? 1 : 0);
    const double la = d.La(row) / m.options.dt;
    history.la_N.push_back(la > 0.0 ? la : 0.0);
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
