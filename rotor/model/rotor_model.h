// Rotor models in C++: the one entry header for users (docs/user-guide.md, "Your first rotor
// model in C++"). A RotorModelDefinition is plain data: the finite-element rotor (shaft sections,
// disks with their unbalance, bearings; rotor/shaft.h), its spin speed, optional Craig-Bampton
// reduction and drive, rings or stators with their rub contact, extra unbalances and rotating
// loads, and sensors on nodes. add_rotor_model adds all of it to a ModelBuilder, so that the
// caller can add further elements (controllers, loads on the node frames) before build(). The
// thesis rigs (rotor/model/rig_models.h) are presets that fill such a definition.
//
// Names in the Model, for a definition named "rotor" and a ring named "ring":
//   body "rotor", node frames "rotor/node<i>" (physical nodes), force element "rotor/unbalance"
//   (disks with m e > 0); ring kFixed: ground frame "ring"; kMounted: linear body "ring" with its
//   contact frame "ring/plane"; kMountedSprings: planar body "ring", frame "ring/plane" and the
//   spring-dampers "ring/mount x+", "ring/mount x-", "ring/mount y+", "ring/mount y-"; the rub
//   contact RubRing::contact (set-valued: an engine contact; Hunt-Crossley: a force element of
//   that name), further planes as named in RubPlane; loads, unbalances and sensors as named.
//
// Equations: the rotor (R1) and unbalance (U1, U2) in rotor/shaft.h, the rotating load (U3) in
// rotor/model/rotor_element.h, the ring contact in elements/contact_elements.h (set-valued) and
// elements/regularised.h (Hunt-Crossley (H1)-(H6)), the mounted ring (RM1) in
// rotor/model/rig_models.h, the drive (D1)-(D3) in rotor/model/drive.h.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "elements/regularised.h"
#include "engine/control.h"
#include "engine/model.h"
#include "engine/model_builder.h"
#include "engine/time_function.h"
#include "rotor/linear_rotor.h"
#include "rotor/model/drive.h"
#include "rotor/model/rotor_element.h"
#include "rotor/rigs.h"
#include "rotor/shaft.h"

namespace rubsim::rotor {

/// Constant speed profile Omega(t) = Omega [rad/s].
TimeFunction constant_speed(double Omega);

/// Contact law of a rotor-ring rub.
enum class RubContactLaw {
  kSetValued,     ///< Signorini + Newton impact + Coulomb (engine contact, design section 4)
  kHuntCrossley,  ///< regularised force element (elements/regularised.h) [T 2.74, 2.77]
};

/// The law of a rub contact and its parameters.
struct RubLaw {
  RubContactLaw law = RubContactLaw::kSetValued;
  FrictionKind friction = FrictionKind::kPlanar;  ///< set-valued: circumferential (planar) or
                                                  ///< + axial (spatial) or none
  double mu = 0.2;       ///< Coulomb coefficient [-], >= 0
  double e = 0.0;        ///< set-valued: Newton restitution [-], in [0, 1]
  double c_c = 1e10;     ///< Hunt-Crossley stiffness [N/m^(3/2)], > 0
  double alpha = 0.0;    ///< Hunt-Crossley damping [s/m], >= 0
  double v_eps = 1e-3;   ///< Hunt-Crossley smoothed-Coulomb slip velocity [m/s], > 0
  FrictionSlip slip = FrictionSlip::kContactPoints;  ///< Hunt-Crossley: (H3) or (H3a)
};

/// Support of a ring.
enum class RingSupport {
  kFixed,           ///< ground frame (rigid, held concentric)
  kMounted,         ///< ring body (x, y, rotation) on a stiff, damped isotropic mount to ground,
                    ///< a 3-DOF linear body (RM1): implicit in the Moreau-Jean theta scheme
  kMountedSprings,  ///< the same mount as a planar rigid body on four spring-dampers (explicit
                    ///< in h; diverges at dt = 1e-4 s on the rigs, rotor/README.md)
};

/// The mount of a ring that is not fixed (RM1): diag(m, m, J) q'' + diag(d, d, d_theta) q' +
/// diag(k, k, k_theta) q = f_contact, q = (x, y, theta) [m, m, rad], k_theta = 2 k a^2,
/// d_theta = 2 d a^2. kMountedSprings: two springs along x attached at (0, +-a), two along y at
/// (+-a, 0) of the ring, each k/2, d/2, unstretched at 1 m.
struct RingMount {
  RingSupport support = RingSupport::kFixed;
  double mass = 1.0;        ///< ring + housing [kg], > 0
  double inertia = 2.3e-3;  ///< about the ring axis [kg m^2], > 0
  double k = 1.6e7;         ///< mount stiffness [N/m], > 0
  double d = 5600.0;        ///< mount damping [N s/m], >= 0
  double arm = 0.04;        ///< attachment radius a of the mount [m], > 0
};

/// A further contact plane of a ring (e.g. the edge planes of a disk [T 5.4]): the contact
/// `contact` between the node frame of `node` and a ring frame `ring_frame` at axial position z.
struct RubPlane {
  std::string contact;     ///< contact name
  int node = -1;           ///< rotor node (a physical node)
  std::string ring_frame;  ///< name of the ring frame in this plane
  double z = 0.0;          ///< axial position of the plane [m]
};

/// A ring (auxiliary bearing, stator, seal) around a rotor node, with its rub contact: the disk
/// of radius disk_radius at the node's frame inside the ring of inner radius disk_radius +
/// clearance.
struct RubRing {
  std::string name = "ring";    ///< ring frame (kFixed) or ring body (mounted)
  std::string contact = "rub";  ///< name of the contact in the ring's plane
  int node = -1;                ///< rotor node in the ring's plane
  double z = std::numeric_limits<double>::quiet_NaN();  ///< the plane's axial position [m];
                                                         ///< NaN: the node's position
  double disk_radius = 0.0;     ///< rotor contour radius at the node [m], > 0
  double clearance = 0.0;       ///< radial gap [m], > 0
  RubLaw law;
  RingMount mount;
  std::vector<RubPlane> planes;  ///< further contact planes on the same ring (same law, radii)
};

/// An unbalance in addition to the disks' own (U1, U2): m e [kg m] at phase [rad] on a node,
/// switched by shape (e.g. a sudden unbalance: a step).
struct RotorUnbalance {
  std::string name;
  int node = -1;
  double m_e = 0.0;     ///< [kg m], >= 0
  double phase = 0.0;   ///< [rad]
  TimeFunction shape;   ///< s(t); default constant 1
};

/// A load of amplitude F [N] rotating with order * gamma + phase on a node (U3), switched by
/// shape (the magnetic-bearing exciter of the rigs).
struct RotatingLoad {
  std::string name;
  int node = -1;
  double F = 0.0;       ///< [N], >= 0
  double phase = 0.0;   ///< [rad]
  double order = 1.0;   ///< 1: synchronous
  TimeFunction shape;   ///< s(t); default constant 1
};

/// A sensor on a rotor node: the engine Sensor (engine/control.h: kind, axis, noise, latency,
/// quantisation) with its frame set to the node's frame.
struct RotorSensor {
  int node = -1;
  Sensor sensor;  ///< `frame` is filled in; `relative_to` may name another frame index
};

/// Optional Craig-Bampton reduction (rotor/linear_rotor.h (L2)).
struct RotorReduction {
  bool craig_bampton = false;
  int n_bending = 4;  ///< fixed-interface bending modes per plane, >= 0
  int n_torsion = 2;  ///< fixed-interface torsion modes, >= 0
  /// Nodes kept physical; empty: the nodes of the rings (and their planes), loads, unbalances
  /// and sensors, ascending.
  std::vector<int> boundary_nodes;
};

/// Everything add_rotor_model builds. Plain data.
struct RotorModelDefinition {
  std::string name = "rotor";      ///< body name; node frames "<name>/node<i>"
  RotorDefinition rotor;           ///< shaft sections, disks, bearings (rotor/shaft.h)
  TimeFunction speed;              ///< spin speed Omega(t) [rad/s] (constant_speed(Omega))
  RotorElementOptions element;     ///< fixed DOFs, initial state, gravity, frames, disk unbalance
  RotorReduction reduction;
  std::optional<DriveParameters> drive;  ///< a motor with its coupling and speed PID; none: the
                                         ///< spin follows `speed` (torsion DOFs free, or held
                                         ///< by a bearing's k_phi)
  std::vector<RubRing> rings;
  std::vector<RotatingLoad> loads;
  std::vector<RotorUnbalance> unbalances;
  std::vector<RotorSensor> sensors;
};

/// A ring as built.
struct RingHandle {
  int body = -1;   ///< the ring body (mounted), else -1
  int frame = -1;  ///< the ring's contact frame in its plane
  std::vector<int> contacts;  ///< set-valued rub contacts (Model::contacts indices): the ring's
                              ///< plane, then `planes`
  std::vector<std::shared_ptr<const HuntCrossleyContact>> hunt_crossley;  ///< the same, Hunt-
                                                                          ///< Crossley law
  std::vector<int> plane_frames;  ///< ring frames of `planes`
  double disk_radius = 0.0, ring_radius = 0.0;  ///< [m]
};

/// What add_rotor_model built.
struct RotorModel {
  Rotor rotor;                    ///< the assembled FE rotor
  RotorHandle handle;             ///< body, node frames, coordinates
  std::optional<DriveHandle> drive;
  std::vector<RingHandle> rings;  ///< per RubRing
  std::vector<int> sensors;       ///< per RotorSensor: Model::sensors index
};

/// Builds the definition into the builder (the engine options are the builder's). Throws
/// std::invalid_argument naming the rotor model, the item (ring, load, sensor, index) and the
/// quantity; the shaft, disks and bearings are checked by build_rotor.
RotorModel add_rotor_model(ModelBuilder& b, const RotorModelDefinition& definition);

/// One rub contact `name` between a disk frame and a ring frame with the law `law` (radii [m]):
/// set-valued (added to ring.contacts) or Hunt-Crossley (added to ring.hunt_crossley).
void add_rub_contact(ModelBuilder& b, const RubLaw& law, const std::string& name, int disk_frame,
                     int ring_frame, RingHandle& ring);

}  // namespace rubsim::rotor
