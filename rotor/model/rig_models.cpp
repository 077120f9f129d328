#include "rotor/model/rig_models.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "elements/contact_elements.h"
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

/// Splits the shaft sections of `def` at z_cut [m] (no-op at an existing boundary) and renumbers
/// the disks' and bearings' nodes by their positions.
void split_sections(RotorDefinition& def, double z_cut) {
  const std::vector<double> z_old = node_positions(def.sections);
  std::vector<double> z_disk, z_bearing;
  for (const Disk& d : def.disks) z_disk.push_back(z_old[static_cast<size_t>(d.node)]);
  for (const Bearing& b : def.bearings) z_bearing.push_back(z_old[static_cast<size_t>(b.node)]);
  std::vector<ShaftSection> out;
  double z0 = 0.0;
  for (const ShaftSection& sec : def.sections) {
    const double z1 = z0 + sec.length;
    if (z_cut > z0 + 1e-9 && z_cut < z1 - 1e-9) {
      ShaftSection a = sec, b = sec;
      a.length = z_cut - z0;
      b.length = z1 - z_cut;
      if (sec.n_elements > 0) {  // keep the element size
        a.n_elements =
            std::max(1, static_cast<int>(std::lround(sec.n_elements * a.length / sec.length)));
        b.n_elements = std::max(1, sec.n_elements - a.n_elements);
      }
      out.push_back(a);
      out.push_back(b);
    } else {
      out.push_back(sec);
    }
    z0 = z1;
  }
  def.sections = out;
  const std::vector<double> z_new = node_positions(def.sections);
  for (size_t i = 0; i < def.disks.size(); ++i) def.disks[i].node = node_at(z_new, z_disk[i], 1e-9);
  for (size_t i = 0; i < def.bearings.size(); ++i)
    def.bearings[i].node = node_at(z_new, z_bearing[i], 1e-9);
}

}  // namespace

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
  {
    const RigDisk& d = rig.auxiliary_bearing_disk;
    const double area = 0.25 * 3.14159265358979323846 *
                        (d.outer_diameter * d.outer_diameter - d.bore * d.bore);
    r.disk_width = d.m / (rig.rho * area);
  }
  const double z_disk = rig.auxiliary_bearing_disk.z;
  if (o.edge_planes) {
    // [T 5.4] edge planes: FE nodes at z_d -+ w/2, the hub between them rigid.
    split_sections(def, z_disk - 0.5 * r.disk_width);
    split_sections(def, z_disk + 0.5 * r.disk_width);
    double z0 = 0.0;
    for (ShaftSection& sec : def.sections) {
      const double zm = z0 + 0.5 * sec.length;
      if (std::abs(zm - z_disk) < 0.5 * r.disk_width) {
        sec.E *= kHubStiffening;
        sec.G *= kHubStiffening;
      }
      z0 += sec.length;
    }
  }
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

  // The preset as a rotor-model definition (rotor/model/rotor_model.h).
  RotorModelDefinition m;
  m.name = "rotor";
  m.rotor = def;
  m.speed = o.Omega;
  if (o.cb_bending > 0) {
    m.reduction.craig_bampton = true;
    m.reduction.boundary_nodes = {r.nodes.magnetic_bearing_disk, r.nodes.auxiliary_bearing_disk};
    m.reduction.n_bending = o.cb_bending;
    m.reduction.n_torsion = o.cb_torsion;
  }
  // The auxiliary bearing: a ring around the auxiliary-bearing disk, fixed or mounted.
  r.disk_radius = 0.5 * rig.auxiliary_bearing_disk.outer_diameter;
  r.ring_radius = r.disk_radius + o.clearance;
  const bool mounted =
      o.ring_support == RingSupport::kMounted || o.ring_support == RingSupport::kMountedSprings;
  if (o.ring && mounted) {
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
  }
  if (o.ring) {
    RubRing ring;
    ring.name = "ring";
    ring.contact = "rub";
    ring.node = r.nodes.auxiliary_bearing_disk;
    ring.z = z_disk;
    ring.disk_radius = r.disk_radius;
    ring.clearance = o.clearance;
    ring.law = rub_law(o);
    ring.mount = {o.ring_support, o.ring_mass, o.ring_inertia, o.ring_k, o.ring_d,
                  o.ring_mount_arm};
    if (o.edge_planes) {
      // [T 5.4]: the contacts in the disk's edge planes, on FE nodes at z_d -+ w/2.
      const char* side[2] = {"-", "+"};
      for (int k = 0; k < 2; ++k) {
        const double ze = z_disk + (k == 0 ? -0.5 : 0.5) * r.disk_width;
        r.edge_nodes[k] = node_at(r.rotor.z, ze, 1e-9);
        ring.planes.push_back({std::string("rub/edge") + side[k], r.edge_nodes[k],
                               std::string("ring/edge") + side[k], ze});
      }
    }
    m.rings.push_back(ring);
  }
  // The magnetic-bearing exciter (U3) and a sudden unbalance (U1, U2) at the big disk.
  if (o.load > 0.0)
    m.loads.push_back({"exciter", r.nodes.magnetic_bearing_disk, o.load, o.load_phase,
                       o.load_order, step_at(o.load_on)});
  if (o.unbalance > 0.0)
    m.unbalances.push_back(
        {"sudden unbalance", r.nodes.big_disk, o.unbalance, 0.0, step_at(o.unbalance_on)});

  RotorModel built = add_rotor_model(b, m);
  r.handle = std::move(built.handle);
  if (o.ring) {
    const RingHandle& ring = built.rings.front();
    r.ring_frame = ring.frame;
    r.ring_body = ring.body;
    r.contacts = ring.contacts;
    r.hunt_crossley = ring.hunt_crossley;
    if (!r.contacts.empty()) r.contact = r.contacts.front();
  }
  b.set_description("rig rotor (rotor/model/rig_models.h): shaft " +
                    std::to_string(rig.shaft_diameter * 1e3) + " mm");
  return r;
}

RubLaw rub_law(const RigModelOptions& o) {
  RubLaw law;
  law.law = o.contact_law;
  law.friction = o.friction;
  law.mu = o.mu;
  law.e = o.e;
  law.c_c = o.c_c;
  law.alpha = o.alpha;
  law.v_eps = o.v_eps;
  law.slip = o.friction_slip;
  return law;
}

void add_rub_contact(ModelBuilder& b, const RigModelOptions& o, const std::string& name,
                     int disk_frame, int ring_frame, RigModel& r) {
  RingHandle ring;
  ring.disk_radius = r.disk_radius;
  ring.ring_radius = r.ring_radius;
  add_rub_contact(b, rub_law(o), name, disk_frame, ring_frame, ring);
  r.contacts.insert(r.contacts.end(), ring.contacts.begin(), ring.contacts.end());
  r.hunt_crossley.insert(r.hunt_crossley.end(), ring.hunt_crossley.begin(),
                         ring.hunt_crossley.end());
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
