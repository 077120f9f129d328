// The uncontrolled rub scenarios of [T] as ready engine Models (target rubsim_rotor_element): the
// rig scenarios of rig_models.h with the auxiliary-bearing ring on its stiff, damped mount
// (RingSupport::kMounted, "without control": held concentric, yielding under the contact force
// [T 4.2.2]; a 3-DOF linear body, implicit in the theta scheme) and the excitation of each case
// switched on at t_load ([T]: 1.0 s; CI starts it early and runs short). Each scenario comes with
// its RubHistory recipe (which frames give the rotor centre relative to the ring centre, which
// contacts give the force, the clearance and the spin) and an observer (RunOptions::observer)
// that records the history.
//
// A scenario is a RubScenarioSpec: the rig (12 mm or 40 mm), the rig options (speed, ring and
// mount, contact law and friction, engine options) and a list of excitations. The four cases of
// [T] are presets (rub_scenario_spec); the YAML section `rub_scenario` of a scenario file
// (docs/scenario-format.md) fills the same struct, so that a file and its preset build the same
// Model. Excitations (each switched at t0):
//   (X1) synchronous load: F (cos Phi, sin Phi), Phi = order gamma + phase, at a disk (U3);
//        step at t0, or a linear ramp over T from t0 (ramp > 0)
//   (X2) pulse: a fixed-direction force F0 [N] during [t0, t0 + T) at a disk (a hammer tap, a
//        radial force pulse)
//   (X3) unbalance: m e [kg m] at phase, spin-locked, switched on at t0 (U1, U2)
//
// Chosen parameters (docs/rig-parameters.md, "Uncontrolled rub scenarios", gives the reasons and
// the measured results): friction mu = 0.5 on the 12 mm rig (dry steel, "no lubrication at all
// ... very high friction" [T 4.2.1, 4.2.5]), mu = 0.2 on the 40 mm rig; e = 0; ring 1 kg on
// k = 1.6e7 N/m, d = 5600 N s/m (zeta 0.7); dt = 1e-4 s (half the rig's 5 kHz sample period
// [T 3.4]), output and history every 2e-4 s (the rig's 5 kHz).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/data.h"
#include "engine/model.h"
#include "rotor/model/rig_models.h"
#include "rotor/rub_state.h"

namespace rubsim::rotor {

/// Which of the thesis' uncontrolled cases.
enum class RubScenarioKind {
  kRig12SynchronousLoad500rpm,  ///< (a) [T 4.2.2, Fig. 4.7 (a), 4.8 (a)]
  kRig12HammerImpact600rpm,     ///< (b) [T 4.2.5, Figs. 4.15, 4.16]
  kRig12RadialPulse11Hz,        ///< (c) [T 2.6.2, Figs. 2.21, 2.22]
  kRig40SynchronousLoad2233rpm, ///< (d) [T 4.1.1, Figs. 4.1, 4.2 (a)]
};

/// Where an excitation acts: one of the rig rotor's disks.
enum class RigLocation { kMagneticBearingDisk, kAuxiliaryBearingDisk, kBigDisk };

/// One excitation of a rub scenario, (X1)-(X3).
struct RubExcitation {
  enum class Kind { kSynchronousLoad, kPulse, kUnbalance } kind = Kind::kSynchronousLoad;
  std::string name;                          ///< force element / load name in the Model
  RigLocation at = RigLocation::kMagneticBearingDisk;
  double t0 = 1.0;      ///< switch-on [s]
  double force = 0.0;   ///< (X1) amplitude F [N], >= 0
  double order = 1.0;   ///< (X1) order k of Phi = k gamma + phase [-]
  double phase = 0.0;   ///< (X1), (X3) [rad]
  double ramp = 0.0;    ///< (X1) > 0: linear ramp over this time from t0 [s]; 0: a step
  Eigen::Vector2d F0 = Eigen::Vector2d::Zero();  ///< (X2) force in the x-y plane [N]
  double T = 0.0;       ///< (X2) duration [s], > 0
  double m_e = 0.0;     ///< (X3) unbalance [kg m], >= 0
};

/// A whole scenario: rig, options, excitations.
struct RubScenarioSpec {
  std::string name;         ///< e.g. "rig12_500rpm_uncontrolled"
  std::string description;  ///< case and [T] reference
  bool rig40 = false;       ///< false: "12 mm shaft" [T appendix C]; true: "40 mm shaft" [T B]
  RigModelOptions options;  ///< speed, ring, contact law, engine options
  std::vector<RubExcitation> excitations;
  double t_load = 1.0;      ///< start of the rub analysis [s] (the first excitation)
};

/// Scenario options of the presets: when the excitation starts and when the run ends.
struct RubScenarioOptions {
  double t_load = 1.0;  ///< excitation switch-on [s] ([T]: 1.0 s)
  double t_end = 0.0;   ///< end of the run [s]; <= 0: t_load + 0.6 s
  double dt = 1e-4;     ///< step [s]: half the rig's 5 kHz sample period [T 3.4]; the mounted
                        ///< ring is implicit (a linear body), so it does not limit dt
  /// Output interval [s] (and the history's sampling): the rig's 5 kHz [T 3.4]; a multiple of dt.
  double output_interval = 2e-4;
  /// Ring support; kMounted is the scenarios', kFixed the rigid ground ring for comparison.
  RingSupport ring_support = RingSupport::kMounted;
  RubContactLaw contact_law = RubContactLaw::kSetValued;  ///< set-valued or Hunt-Crossley
  double c_c = 1e10;    ///< Hunt-Crossley stiffness [N/m^(3/2)] (contact_law kHuntCrossley)
  double alpha = 0.0;   ///< Hunt-Crossley damping [s/m]
  double v_eps = 1e-3;  ///< smoothed Coulomb slip velocity [m/s]
  bool edge_planes = false;  ///< [T 5.4] contacts in the disk's edge planes too
  /// > 0: the rotor as Craig-Bampton with this many fixed-interface modes per plane
  /// (RigModelOptions::cb_bending; boundary nodes the magnetic- and auxiliary-bearing disks:
  /// a pulse needs a node frame, so one on the big disk is refused); 0: full FE.
  int cb_bending = 0;
};

/// How to sample a RubHistory from a run of the scenario.
struct RubRecipe {
  int disk_frame = -1;  ///< node frame of the auxiliary-bearing disk (rotor centre)
  int ring_frame = -1;  ///< ring's contact frame (its centre; moves with a mounted ring)
  std::vector<int> contacts;  ///< set-valued rub contacts: force sum of La_N / dt, flag: any
                              ///< active
  /// Hunt-Crossley rub contacts (force sum of F_N, flag: any closed).
  std::vector<const HuntCrossleyContact*> hunt_crossley;
  double delta0 = 0.0;  ///< nominal radial clearance [m]
  int spin_body = -1;   ///< body whose spin gives gamma: a spinning linear body (the integral
                        ///< of its prescribed Omega) or a planar body (its angle phi)
};

/// A ready scenario.
struct RubScenario {
  std::string name;         ///< e.g. "rig12_500rpm_uncontrolled"
  std::string description;  ///< case and [T] reference
  RigModel rig;             ///< the built model (rig.model), rotor, nodes, ring indices
  RubRecipe recipe;
  double t_load = 0.0;      ///< excitation switch-on [s]
};

/// The preset of a case ([T] parameters and the choices of docs/rig-parameters.md).
/// Throws std::invalid_argument for t_load < 0, dt <= 0, t_end <= t_load.
RubScenarioSpec rub_scenario_spec(RubScenarioKind kind, const RubScenarioOptions& options = {});

/// Adds the scenario to a builder (sets its options), so that callers can add their own elements
/// before build(); the result's rig.model stays empty. Throws std::invalid_argument naming the
/// excitation and the quantity.
RubScenario add_rub_scenario(ModelBuilder& b, const RubScenarioSpec& spec);

/// add_rub_scenario and build(), with the recipe completed.
RubScenario build_rub_scenario(const RubScenarioSpec& spec);

/// build_rub_scenario(rub_scenario_spec(kind, options)).
RubScenario make_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& options = {});

/// Name of a kind, the example file's name: "rig12_500rpm_uncontrolled",
/// "rig12_600rpm_hammer_uncontrolled", "rig12_11Hz_pulse_uncontrolled",
/// "rig40_2233rpm_uncontrolled".
const char* to_string(RubScenarioKind kind);
/// The kind of a name of to_string; throws std::invalid_argument listing the names.
RubScenarioKind rub_scenario_kind(const std::string& name);
/// Every kind, in the order above.
std::vector<RubScenarioKind> rub_scenario_kinds();

/// Name of a location: "magnetic-bearing-disk", "auxiliary-bearing-disk", "big-disk".
const char* to_string(RigLocation location);

/// The rub recipe of any model with a circle-in-circle rub contact (set-valued or Hunt-Crossley)
/// whose disk frame sits on a spinning linear body (a rotor) or a planar body: the first such
/// contact gives the disk and ring frames and delta0 = radius2 - radius1; every circle-in-circle
/// contact on a frame of the same ring body (or ground) and with the disk on the same body counts
/// (edge planes). Returns false (and leaves `recipe` alone) if the model has none.
bool find_rub_recipe(const Model& model, RubRecipe& recipe);

/// Spin angle gamma [rad] at data's time: the integral of the spin body's prescribed Omega, or
/// the planar body's angle.
double spin_angle(const Model& model, const Data& data, const RubRecipe& recipe);

/// One sample of a rub history at data's time (what rub_recorder appends).
struct RubSample {
  double t = 0.0;           ///< [s]
  double x = 0.0, y = 0.0;  ///< centre of the disk frame relative to the ring frame [m]
  double gamma = 0.0;       ///< spin angle [rad] (spin_angle)
  bool contact = false;     ///< any rub contact closed
  double la_N = 0.0;        ///< normal force [N]: set-valued sum of La_N / dt, Hunt-Crossley F_N
};

/// The sample of data's state (for an online classification, rotor::RubClassifier).
RubSample rub_sample(const Model& model, const Data& data, const RubRecipe& recipe);

/// An observer for RunOptions::observer that appends one sample per output row to `history`
/// (sets history.delta0): centre of the disk frame relative to the ring frame, spin angle,
/// contact flag (any rub contact closed), normal force [N] (set-valued: sum of La_N / dt,
/// Hunt-Crossley: sum of F_N). `history` must outlive the run.
std::function<void(const Model&, const Data&)> rub_recorder(const RubRecipe& recipe,
                                                            RubHistory& history);

/// The part of a history from time t0 on (for classifying only after the load).
RubHistory history_from(const RubHistory& history, double t0);

}  // namespace rubsim::rotor
