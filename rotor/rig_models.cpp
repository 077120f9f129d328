#include "rotor/rig_models.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "contacts/contact_elements.h"
#include "elements/elements.h"
#include "engine/model_builder.h"

namespace rubsim::rotor {
namespace {

void require(bool ok, const std::string& what, double got, const char* unit) {
  if (ok) return;
  std::ostringstream s;
  s << "rig model: " << what << ", got " << got << " " << unit;
  throw std::invalid_argument(s.str());
}

TimeFunction step_at(double t0) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kStep;
  f.a = 1.0;
  f.t0 = t0;
  return f;
}

}  // namespace

TimeFunction constant_speed(double Omega) {
  TimeFunction f;
  f.kind = TimeFunctionKind::kConstant;
  f.a = Omega;
  return f;
}

RigModel add_rig(ModelBuilder& b, const RigData& rig, const RigModelOptions& o) {
  require(o.clearance > 0.0 && std::isfinite(o.clearance), "ring clearance must be > 0 m",
          o.clearance, "m");
  require(o.k_drive >= 0.0 && std::isfinite(o.k_drive), "drive coupling c_K must be >= 0 N m/rad",
          o.k_drive, "N m/rad");
  require(o.d_drive >= 0.0 && std::isfinite(o.d_drive), "drive coupling d_K must be >= 0 N m s/rad",
          o.d_drive, "N m s/rad");
  require(o.load >= 0.0 && std::isfinite(o.load), "exciter amplitude must be >= 0 N", o.load, "N");
  require(o.unbalance >= 0.0 && std::isfinite(o.unbalance), "unbalance must be >= 0 kg m",
          o.unbalance, "kg m");

  RigModel r;
  // Rotor: the rig definition plus the drive coupling at the drive-end bearing [T 2.68, 2.69]
  // (motor side held at the prescribed spin: a torsion spring-damper to the reference).
  RotorDefinition def = rig_definition(rig);
  const std::vector<double> z = node_positions(def.sections);
  const int drive_node = node_at(z, rig.z_bearing_drive, 1e-6);
  for (Bearing& bearing : def.bearings)
    if (bearing.node == drive_node) {
      bearing.k_phi = o.k_drive;
      bearing.d_phi = o.d_drive;
    }
  r.rotor = build_rotor(def);
  r.nodes = rig_nodes(rig, r.rotor);

  b.options() = o.options;
  if (o.cb_bending > 0) {
    CraigBamptonOptions cb;
    cb.boundary_nodes = {r.nodes.magnetic_bearing_disk, r.nodes.auxiliary_bearing_disk};
    cb.n_bending = o.cb_bending;
    cb.n_torsion = o.cb_torsion;
    r.handle = add_rotor(b, "rotor", r.rotor, craig_bampton(r.rotor, cb), o.Omega);
  } else {
    r.handle = add_rotor(b, "rotor", r.rotor, o.Omega);
  }

  // The auxiliary bearing: a fixed ring around the auxiliary-bearing disk.
  r.disk_radius = 0.5 * rig.auxiliary_bearing_disk.outer_diameter;
  r.ring_radius = r.disk_radius + o.clearance;
  if (o.ring && o.ring_support == RingSupport::kMounted) {
    require(o.ring_mass > 0.0 && std::isfinite(o.ring_mass), "ring mass must be > 0 kg",
            o.ring_mass, "kg");
    require(o.ring_inertia > 0.0 && std::isfinite(o.ring_inertia), "ring inertia must be > 0 kg m^2",
            o.ring_inertia, "kg m^2");
    require(o.ring_k > 0.0 && std::isfinite(o.ring_k), "ring mount stiffness must be > 0 N/m",
            o.ring_k, "N/m");
    require(o.ring_d >= 0.0 && std::isfinite(o.ring_d), "ring mount damping must be >= 0 N s/m",
            o.ring_d, "N s/m");
    require(o.ring_mount_arm > 0.0 && std::isfinite(o.ring_mount_arm),
            "ring mount arm must be > 0 m", o.ring_mount_arm, "m");
    const double zr = rig.auxiliary_bearing_disk.z;
    const double a = o.ring_mount_arm;
    const double L = 1.0;  // unstretched spring length [m]: (a small) linear x / y springs
    r.ring_body = b.add_planar_body("ring", o.ring_mass, o.ring_inertia, Eigen::Vector3d::Zero());
    b.set_body_gravity(r.ring_body, false);
    r.ring_frame = b.add_frame("ring/plane", r.ring_body, Eigen::Vector3d(0.0, 0.0, zr));
    struct Mount {
      const char* name;
      Eigen::Vector3d on_ring, on_ground;
    };
    const Mount mounts[] = {
        {"ring/mount x+", {0.0, a, zr}, {L, a, zr}},
        {"ring/mount x-", {0.0, -a, zr}, {L, -a, zr}},
        {"ring/mount y+", {a, 0.0, zr}, {a, L, zr}},
        {"ring/mount y-", {-a, 0.0, zr}, {-a, L, zr}},
    };
    for (const Mount& m : mounts) {
      const int on_ring = b.add_frame(std::string(m.name) + "/ring", r.ring_body, m.on_ring);
      const int on_ground = b.add_frame(std::string(m.name) + "/ground", -1, m.on_ground);
      add_spring_damper(b, m.name, on_ground, on_ring, 0.5 * o.ring_k, 0.5 * o.ring_d, L);
    }
  } else if (o.ring) {
    r.ring_frame = b.add_frame("ring", -1, Eigen::Vector3d(0.0, 0.0, rig.auxiliary_bearing_disk.z));
  }
  if (o.ring) {
    r.contact = add_ring_contact(b, "rub", node_frame(r.handle, r.nodes.auxiliary_bearing_disk),
                                 r.ring_frame, r.disk_radius, r.ring_radius, o.friction, o.mu, o.e);
  }
  // The magnetic-bearing exciter (U3) and a sudden unbalance (U1, U2) at the big disk.
  if (o.load > 0.0)
    add_synchronous_load(b, r.handle, "exciter", r.nodes.magnetic_bearing_disk, o.load,
                         o.load_phase, o.load_order, step_at(o.load_on));
  if (o.unbalance > 0.0)
    add_unbalance(b, r.handle, "sudden unbalance", r.nodes.big_disk, o.unbalance, 0.0,
                  step_at(o.unbalance_on));
  b.set_description("rig rotor (rotor/rig_models.h): shaft " +
                    std::to_string(rig.shaft_diameter * 1e3) + " mm");
  return r;
}

RigModel rig_model(const RigData& rig, const RigModelOptions& options) {
  ModelBuilder b;
  RigModel r = add_rig(b, rig, options);
  r.model = b.build();
  return r;
}

RigModel rig12_model(const RigModelOptions& options) {
  return rig_model(rig_12mm_shaft(), options);
}
RigModel rig40_model(const RigModelOptions& options) {
  return rig_model(rig_40mm_shaft(), options);
}

}  // namespace rubsim::rotor
