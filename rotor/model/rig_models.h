// The test-rig scenarios of [T 3, 4] as engine Models in C++ (for examples/, benchmarks, tests and
// the scenario reader): a rig rotor (rigs.h) spinning at a prescribed speed, driven through a
// torsional coupling, with the auxiliary bearing as a fixed ring around the auxiliary-bearing
// disk (circle-in-circle contact, clearance 0.3 mm [T 3.1]) and the magnetic-bearing exciter as a
// spin-locked rotating load at the magnetic-bearing disk (U3), optionally a sudden unbalance.
// "Without control" in [T 4]: the ring is held concentric, either fixed to ground (RingSupport::
// kFixed, the default) or as a ring body on a stiff, damped mount to ground (RingSupport::kMounted:
// [T 4.2.2] "the rotor deflection is extraordinary high because of the high contact force
// compared to the stiffness of the auxiliary bearing in this assembly", so the ring yields; a
// 3-DOF linear body, implicit in the theta scheme). The rub contact is set-valued or regularised
// (Hunt-Crossley), in the disk's mid-plane and optionally its two edge planes [T 5.4].
// Parameters [T] does not give (friction, restitution, drive coupling, exciter amplitude, ring
// mass and mount) are chosen in docs/rig-parameters.md.
//
// Names in the Model: body "rotor", node frames "rotor/node<i>", ring frame "ring" (ground) or,
// mounted, body "ring" with its contact frame "ring/plane" (kMountedSprings: also the four mount
// spring-dampers "ring/mount x+", "ring/mount x-", "ring/mount y+", "ring/mount y-"), contact
// "rub" (edge planes: also "rub/edge-", "rub/edge+" with ring frames "ring/edge-", "ring/edge+"),
// force elements "rotor/unbalance" (disks), "exciter", "sudden unbalance".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "elements/regularised.h"
#include "engine/model.h"
#include "engine/model_builder.h"
#include "engine/time_function.h"
#include "rotor/model/rotor_element.h"
#include "rotor/model/rotor_model.h"
#include "rotor/rigs.h"
#include "rotor/shaft.h"

namespace rubsim::rotor {

/// Stiffening factor of the shaft inside the auxiliary-bearing disk's hub for edge_planes [-]:
/// large enough that the hub is rigid against the shaft (1e3: the hub's bending compliance is
/// 1e-3 of the shaft's over the same length), small enough to keep Mhat well conditioned.
constexpr double kHubStiffening = 1e3;

/// Options of the rig scenarios. Defaults: 500 rpm, fixed ring, no excitation.
struct RigModelOptions {
  Options options;  ///< engine options (dt = 1e-4 s, t_end, solver, output)
  TimeFunction Omega = constant_speed(rpm(500.0));  ///< spin speed profile [rad/s]
  bool ring = true;           ///< add the auxiliary-bearing ring and the rub contact
  double clearance = 0.3e-3;  ///< radial gap ring - disk [m] [T 3.1]
  double mu = 0.2;            ///< Coulomb coefficient ring - disk [-] (chosen, dry steel)
  double e = 0.0;             ///< Newton restitution [-] (chosen)
  FrictionKind friction = FrictionKind::kPlanar;  ///< circumferential friction (planar) or + axial
  double load = 0.0;          ///< exciter amplitude F [N] at the magnetic-bearing disk
                              ///< (12 mm rig: up to 55 N, 40 mm: 500 N [T 3.1.3, 3.2.2])
  double load_on = 1.0;       ///< exciter switch-on time [s] ([T 4]: 1.0 s)
  double load_phase = 0.0;    ///< [rad]
  double load_order = 1.0;    ///< Phi = order gamma + phase (1: synchronous)
  double unbalance = 0.0;     ///< sudden unbalance m e [kg m] at the big disk
  double unbalance_on = 1.0;  ///< its switch-on time [s]
  /// Ring support. kMounted: the ring body "ring" of mass ring_mass, inertia ring_inertia (about
  /// its axis), q = (x, y, theta) [m, m, rad], as a linear body
  ///   (RM1) diag(m, m, J) q'' + diag(d, d, d_theta) q' + diag(k, k, k_theta) q = f_contact
  /// with k = ring_k, d = ring_d, k_theta = 2 k a^2, d_theta = 2 d a^2 (a = ring_mount_arm: the
  /// housing is clamped, the friction torque turns it only elastically), which the theta scheme
  /// treats implicitly (Mhat = M + theta dt D + theta^2 dt^2 K). kMountedSprings: the same mount
  /// to first order as a planar rigid body on four spring-dampers to ground in the ring plane, two
  /// along x attached at (0, +-a) and two along y at (+-a, 0) of the ring, each k/2, d/2 and
  /// unstretched at 1 m length (explicit in h).
  RingSupport ring_support = RingSupport::kFixed;
  double ring_mass = 1.0;        ///< [kg] ring + housing (chosen: the steel ring 80.6/110 mm
                                 ///< x 20 mm is 0.69 kg, plus 0.3 kg of housing;
                                 ///< docs/rig-parameters.md)
  double ring_inertia = 2.3e-3;  ///< [kg m^2] m (R_i^2 + R_o^2) / 2 of that ring
  double ring_k = 1.6e7;         ///< mount stiffness [N/m] ([T 4.2.5]: 0.5 mm deflection at
                                 ///< 3200 N with a 0.3 mm gap: k = 3200 N / 0.2 mm)
  double ring_d = 5600.0;        ///< mount damping [N s/m] (zeta = 0.7 with ring_mass:
                                 ///< 2 zeta sqrt(k m); calibrated on [T 4.2.5],
                                 ///< docs/rig-parameters.md)
  double ring_mount_arm = 0.04;  ///< a [m], attachment radius of the mount springs
  /// Contact law of the rub contact(s): set-valued (Signorini, Newton e, Coulomb mu; the
  /// default) or regularised (Hunt-Crossley c_c delta^(3/2) (1 + 3/2 alpha delta') with
  /// smoothed Coulomb friction [T 2.74, 2.77], elements/regularised.h, on the same geometry).
  RubContactLaw contact_law = RubContactLaw::kSetValued;
  double c_c = 1e10;     ///< Hunt-Crossley stiffness [N/m^(3/2)]
  double alpha = 0.0;    ///< Hunt-Crossley damping [s/m]
  double v_eps = 1e-3;   ///< smoothed-Coulomb slip velocity [m/s]
  /// Hunt-Crossley only: the slip the friction acts on, (H3) of the contact points (default) or
  /// [T 2.75]'s rotation-only slip (H3a) of its SIMULINK model (elements/regularised.h)
  FrictionSlip friction_slip = FrictionSlip::kContactPoints;
  /// [T 5.4] edge planes: besides the mid-plane, the auxiliary-bearing disk meets the ring in its
  /// two edge planes z_d -+ w/2 (w: disk thickness), so that a tilted disk touches first with the
  /// edge that leans out. The shaft inside the disk's hub (z_d - w/2 .. z_d + w/2) becomes two
  /// rigid sections (E, G x kHubStiffening) ending in FE nodes at the edge planes, whose node
  /// frames carry the contacts "rub/edge-" and "rub/edge+" (same law, ring and clearance; the
  /// ring frames "ring/edge-", "ring/edge+" in those planes). Off by default: the hub stiffening
  /// shifts the rig frequencies slightly (rotor/README.md).
  bool edge_planes = false;
  double k_drive = 5000.0;    ///< drive coupling stiffness c_K [N m/rad] (chosen)
  double d_drive = 2.0;       ///< drive coupling damping d_K [N m s/rad] (chosen)
  int cb_bending = 0;         ///< > 0: Craig-Bampton model with this many
                              ///< fixed-interface modes per plane; 0: full FE
  int cb_torsion = 2;         ///< fixed-interface torsion modes of the CB model
};

/// A rig scenario and the indices to read it.
struct RigModel {
  Model model;  ///< empty after add_rig (the builder holds the elements)
  Rotor rotor;  ///< the FE rotor (with the drive coupling as a torsion bearing)
  RigNodes nodes;
  RotorHandle handle;        ///< body "rotor", node frames, coordinates
  int ring_frame = -1;       ///< contact frame of the ring (ground or on the ring body), -1
                             ///< without ring
  int ring_body = -1;        ///< the ring body (kMounted), else -1
  int contact = -1;          ///< the rub contact (mid-plane, set-valued), -1 without ring or
                             ///< with the Hunt-Crossley law
  std::vector<int> contacts;  ///< every set-valued rub contact: mid-plane, then the edge planes
  /// The Hunt-Crossley rub contacts (kHuntCrossley): mid-plane, then the edge planes.
  std::vector<std::shared_ptr<const HuntCrossleyContact>> hunt_crossley;
  int edge_nodes[2] = {-1, -1};  ///< FE nodes of the edge planes z_d - w/2, z_d + w/2 (edge_planes)
  double disk_width = 0.0;   ///< auxiliary-bearing disk thickness w [m]
  double disk_radius = 0.0;  ///< auxiliary-bearing disk radius [m]
  double ring_radius = 0.0;  ///< ring inner radius [m]
};

/// Adds the scenario of a rig rotor to a builder (and sets its options) through the public rotor
/// model (add_rotor_model: the preset fills a RotorModelDefinition), so that callers can add
/// their own elements (loads on node frames, sensors, controllers) before build(); `model` of the
/// result stays empty. The drive coupling is a torsion spring-damper (Bearing k_phi, d_phi) at
/// the drive-end bearing node to the motor, which follows Omega(t) exactly (an ideal speed loop).
/// Throws std::invalid_argument naming the quantity.
RigModel add_rig(ModelBuilder& b, const RigData& rig, const RigModelOptions& options);

/// The rub law of the options (contact_law, friction, mu, e, c_c, alpha, v_eps, friction_slip).
RubLaw rub_law(const RigModelOptions& options);

/// One rub contact `name` between the disk frame and the ring frame of `r` (radii
/// r.disk_radius, r.ring_radius) with the law of `o`: set-valued (friction, mu, e; added to
/// r.contacts) or Hunt-Crossley (c_c, alpha, mu, v_eps, friction_slip; added to r.hunt_crossley).
void add_rub_contact(ModelBuilder& b, const RigModelOptions& o, const std::string& name,
                     int disk_frame, int ring_frame, RigModel& r);

/// add_rig and build(). Throws std::invalid_argument / ModelError naming the quantity.
RigModel rig_model(const RigData& rig, const RigModelOptions& options);

/// [T appendix C] "12 mm shaft" (rig_12mm_shaft()).
RigModel rig12_model(const RigModelOptions& options = {});
/// [T appendix B] "40 mm shaft" (rig_40mm_shaft()).
RigModel rig40_model(const RigModelOptions& options = {});

}  // namespace rubsim::rotor
