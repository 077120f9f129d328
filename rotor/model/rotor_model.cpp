#include "rotor/model/rotor_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "base/format.h"
#include "elements/contact_elements.h"
#include "elements/elements.h"

namespace rubsim::rotor {
namespace {

/// "rotor model 'rotor': ring 0 ('ring'): clearance must be > 0 m, got -1".
[[noreturn]] void fail(const RotorModelDefinition& d, const std::string& item,
                       const std::string& what) {
  throw std::invalid_argument("rotor model '" + d.name + "': " + item + ": " + what);
}

void require(bool ok, const RotorModelDefinition& d, const std::string& item,
             const std::string& what, double got, const char* unit) {
  if (!ok) fail(d, item, what + ", got " + num(got) + " " + unit);
}

void check_node(const RotorModelDefinition& d, const Rotor& rotor, const std::string& item,
                int node) {
  if (node < 0 || node >= rotor.n_nodes)
    fail(d, item, "node " + std::to_string(node) + " is not a node of the rotor (0.." +
                      std::to_string(rotor.n_nodes - 1) + ")");
}

std::string ring_item(std::size_t i, const RubRing& r) {
  return "ring " + std::to_string(i) + " ('" + r.name + "')";
}

void check_law(const RotorModelDefinition& d, const std::string& item, const RubLaw& l) {
  require(l.mu >= 0.0 && std::isfinite(l.mu), d, item, "mu must be >= 0", l.mu, "");
  if (l.law == RubContactLaw::kSetValued) {
    require(l.e >= 0.0 && l.e <= 1.0, d, item, "restitution e must be in [0, 1]", l.e, "");
  } else {
    require(l.c_c > 0.0 && std::isfinite(l.c_c), d, item, "c_c must be > 0 N/m^(3/2)", l.c_c,
            "N/m^(3/2)");
    require(l.alpha >= 0.0 && std::isfinite(l.alpha), d, item, "alpha must be >= 0 s/m", l.alpha,
            "s/m");
    require(l.v_eps > 0.0 && std::isfinite(l.v_eps), d, item, "v_eps must be > 0 m/s", l.v_eps,
            "m/s");
  }
}

void check_mount(const RotorModelDefinition& d, const std::string& item, const RingMount& m) {
  if (m.support == RingSupport::kFixed) return;
  require(m.mass > 0.0 && std::isfinite(m.mass), d, item, "mount mass must be > 0 kg", m.mass,
          "kg");
  require(m.inertia > 0.0 && std::isfinite(m.inertia), d, item,
          "mount inertia must be > 0 kg m^2", m.inertia, "kg m^2");
  require(m.k > 0.0 && std::isfinite(m.k), d, item, "mount stiffness k must be > 0 N/m", m.k,
          "N/m");
  require(m.d >= 0.0 && std::isfinite(m.d), d, item, "mount damping d must be >= 0 N s/m", m.d,
          "N s/m");
  require(m.arm > 0.0 && std::isfinite(m.arm), d, item, "mount arm must be > 0 m", m.arm, "m");
}

Eigen::SparseMatrix<double> diagonal3(double a_x, double a_y, double a_theta) {
  Eigen::SparseMatrix<double> A(3, 3);
  A.insert(0, 0) = a_x;
  A.insert(1, 1) = a_y;
  A.insert(2, 2) = a_theta;
  A.makeCompressed();
  return A;
}

/// The ring's body and frames (RM1) or its ground frame, and the frames of its further planes.
RingHandle add_ring(ModelBuilder& b, const RubRing& r, double z) {
  RingHandle h;
  h.disk_radius = r.disk_radius;
  h.ring_radius = r.disk_radius + r.clearance;
  const RingMount& m = r.mount;
  const Eigen::Vector3d centre(0.0, 0.0, z);
  switch (m.support) {
    case RingSupport::kMounted: {
      const double k_theta = 2.0 * m.k * m.arm * m.arm, d_theta = 2.0 * m.d * m.arm * m.arm;
      h.body = b.add_linear_body(r.name, diagonal3(m.mass, m.mass, m.inertia),
                                 diagonal3(m.d, m.d, d_theta), diagonal3(m.k, m.k, k_theta),
                                 Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3),
                                 Eigen::VectorXd::Zero(3));
      h.frame = b.add_node_frame(r.name + "/plane", h.body, centre, {0, 1, -1}, {-1, -1, 2});
      break;
    }
    case RingSupport::kMountedSprings: {
      const double a = m.arm;
      const double L = 1.0;  // unstretched spring length [m]: (a small) linear x / y springs
      h.body = b.add_planar_body(r.name, m.mass, m.inertia, Eigen::Vector3d::Zero());
      b.set_body_gravity(h.body, false);
      h.frame = b.add_frame(r.name + "/plane", h.body, centre);
      struct Mount {
        const char* side;
        Eigen::Vector3d on_ring, on_ground;
      };
      const Mount mounts[] = {
          {"x+", {0.0, a, z}, {L, a, z}},
          {"x-", {0.0, -a, z}, {L, -a, z}},
          {"y+", {a, 0.0, z}, {a, L, z}},
          {"y-", {-a, 0.0, z}, {-a, L, z}},
      };
      for (const Mount& mt : mounts) {
        const std::string name = r.name + "/mount " + mt.side;
        const int on_ring = b.add_frame(name + "/ring", h.body, mt.on_ring);
        const int on_ground = b.add_frame(name + "/ground", -1, mt.on_ground);
        add_spring_damper(b, name, on_ground, on_ring, 0.5 * m.k, 0.5 * m.d, L);
      }
      break;
    }
    case RingSupport::kFixed:
      h.frame = b.add_frame(r.name, -1, centre);
      break;
  }
  for (const RubPlane& p : r.planes) {
    const Eigen::Vector3d at(0.0, 0.0, p.z);
    int frame = -1;
    if (h.body < 0)
      frame = b.add_frame(p.ring_frame, -1, at);
    else if (m.support == RingSupport::kMounted)
      frame = b.add_node_frame(p.ring_frame, h.body, at, {0, 1, -1}, {-1, -1, 2});
    else
      frame = b.add_frame(p.ring_frame, h.body, at);
    h.plane_frames.push_back(frame);
  }
  return h;
}

/// The nodes a Craig-Bampton model keeps physical when none are given: those the definition's
/// rings, loads and sensors act on, ascending.
std::vector<int> used_nodes(const RotorModelDefinition& d) {
  std::vector<int> nodes;
  for (const RubRing& r : d.rings) {
    nodes.push_back(r.node);
    for (const RubPlane& p : r.planes) nodes.push_back(p.node);
  }
  for (const RotatingLoad& l : d.loads) nodes.push_back(l.node);
  for (const RotorUnbalance& u : d.unbalances) nodes.push_back(u.node);
  for (const RotorSensor& s : d.sensors) nodes.push_back(s.node);
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  return nodes;
}

}  // namespace

TimeFunction constant_speed(double Omega) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kConstant;
  f.a = Omega;
  return f;
}

void add_rub_contact(ModelBuilder& b, const RubLaw& law, const std::string& name, int disk_frame,
                     int ring_frame, RingHandle& ring) {
  if (law.law == RubContactLaw::kSetValued) {
    ring.contacts.push_back(add_ring_contact(b, name, disk_frame, ring_frame, ring.disk_radius,
                                             ring.ring_radius, law.friction, law.mu, law.e));
    return;
  }
  HuntCrossleyParameters hc;
  hc.name = name;
  hc.kind = ContactKind::kCircleInCircle;
  hc.frame1 = disk_frame;
  hc.frame2 = ring_frame;
  hc.radius1 = ring.disk_radius;
  hc.radius2 = ring.ring_radius;
  hc.c_c = law.c_c;
  hc.alpha = law.alpha;
  hc.mu = law.mu;
  hc.v_eps = law.v_eps;
  hc.slip = law.slip;
  ring.hunt_crossley.push_back(add_hunt_crossley_contact(b, std::move(hc)));
}

RotorModel add_rotor_model(ModelBuilder& b, const RotorModelDefinition& d) {
  RotorModel out;
  try {
    out.rotor = build_rotor(d.rotor);
  } catch (const std::invalid_argument& e) {
    fail(d, "rotor", e.what());
  }
  const Rotor& rotor = out.rotor;

  // Checks of everything that refers to nodes, before anything is added to the builder.
  for (std::size_t i = 0; i < d.rings.size(); ++i) {
    const RubRing& r = d.rings[i];
    const std::string item = ring_item(i, r);
    check_node(d, rotor, item, r.node);
    for (const RubPlane& p : r.planes) check_node(d, rotor, item + ", plane '" + p.contact + "'",
                                                  p.node);
    require(r.disk_radius > 0.0 && std::isfinite(r.disk_radius), d, item,
            "disk radius must be > 0 m", r.disk_radius, "m");
    require(r.clearance > 0.0 && std::isfinite(r.clearance), d, item,
            "clearance must be > 0 m", r.clearance, "m");
    check_law(d, item, r.law);
    check_mount(d, item, r.mount);
  }
  for (std::size_t i = 0; i < d.loads.size(); ++i) {
    const RotatingLoad& l = d.loads[i];
    const std::string item = "load " + std::to_string(i) + " ('" + l.name + "')";
    check_node(d, rotor, item, l.node);
    require(l.F >= 0.0 && std::isfinite(l.F), d, item, "amplitude F must be >= 0 N", l.F, "N");
  }
  for (std::size_t i = 0; i < d.unbalances.size(); ++i) {
    const RotorUnbalance& u = d.unbalances[i];
    const std::string item = "unbalance " + std::to_string(i) + " ('" + u.name + "')";
    check_node(d, rotor, item, u.node);
    require(u.m_e >= 0.0 && std::isfinite(u.m_e), d, item, "m e must be >= 0 kg m", u.m_e,
            "kg m");
  }
  for (std::size_t i = 0; i < d.sensors.size(); ++i)
    check_node(d, rotor, "sensor " + std::to_string(i) + " ('" + d.sensors[i].sensor.name + "')",
               d.sensors[i].node);

  // The rotor body in its coordinates: full (fixed DOFs eliminated) or Craig-Bampton, with the
  // drive's motor coordinate appended.
  LinearRotor linear;
  RotorElementOptions element = d.element;
  try {
    if (d.reduction.craig_bampton) {
      CraigBamptonOptions cb;
      cb.boundary_nodes =
          d.reduction.boundary_nodes.empty() ? used_nodes(d) : d.reduction.boundary_nodes;
      cb.n_bending = d.reduction.n_bending;
      cb.n_torsion = d.reduction.n_torsion;
      cb.fixed_dofs = element.fixed_dofs;
      linear = craig_bampton(rotor, cb);
    } else {
      linear = constrained_rotor(rotor, element.fixed_dofs);
    }
  } catch (const std::exception& e) {
    fail(d, d.reduction.craig_bampton ? "Craig-Bampton reduction" : "fixed DOFs", e.what());
  }
  element.fixed_dofs.clear();
  if (d.drive) linear = with_drive(linear, *d.drive);
  out.handle = add_rotor(b, d.name, rotor, linear, d.speed, element);
  if (d.drive) out.drive = add_drive(b, out.handle, d.name + "/drive", *d.drive);

  // Rings: body or frame, further plane frames, then the contacts.
  for (std::size_t i = 0; i < d.rings.size(); ++i) {
    const RubRing& r = d.rings[i];
    const double z = std::isnan(r.z) ? rotor.z[static_cast<std::size_t>(r.node)] : r.z;
    RingHandle h;
    try {
      h = add_ring(b, r, z);
      add_rub_contact(b, r.law, r.contact, node_frame(out.handle, r.node), h.frame, h);
      for (std::size_t k = 0; k < r.planes.size(); ++k)
        add_rub_contact(b, r.law, r.planes[k].contact, node_frame(out.handle, r.planes[k].node),
                        h.plane_frames[k], h);
    } catch (const std::invalid_argument& e) {
      fail(d, ring_item(i, r), e.what());
    }
    out.rings.push_back(std::move(h));
  }
  for (const RotatingLoad& l : d.loads)
    add_synchronous_load(b, out.handle, l.name, l.node, l.F, l.phase, l.order, l.shape);
  for (const RotorUnbalance& u : d.unbalances)
    add_unbalance(b, out.handle, u.name, u.node, u.m_e, u.phase, u.shape);
  for (const RotorSensor& s : d.sensors) {
    Sensor sensor = s.sensor;
    sensor.frame = node_frame(out.handle, s.node);
    out.sensors.push_back(b.add_sensor(sensor));
  }
  return out;
}

}  // namespace rubsim::rotor
