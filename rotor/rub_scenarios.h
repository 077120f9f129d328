// The uncontrolled rub scenarios of [T] as ready engine Models (target rubsim_rotor_element): the
// rig scenarios of rig_models.h with the auxiliary-bearing ring on its stiff, damped mount
// (RingSupport::kMounted, "without control": held concentric, yielding under the contact force
// [T 4.2.2]) and the excitation of each case switched on at t_load ([T]: 1.0 s; CI starts it
// early and runs short). Each scenario comes with its RubHistory recipe: which frames give the
// rotor centre relative to the ring centre, which contact gives the force, the clearance and
// the spin speed, and an observer (RunOptions::observer) that records the history.
//
// Chosen parameters (rotor/README.md, "Uncontrolled rub scenarios", gives the reasons):
//   friction mu = 0.3 on the 12 mm rig (dry, "no lubrication at all ... very high friction"
//   [T 4.2.1, 4.2.5]), mu = 0.2 on the 40 mm rig (RigModelOptions default); e = 0; ring mount
//   k = 1.6e7 N/m, d = 570 N s/m, ring 2 kg; dt = 1e-5 s, output (and history) every step.
#pragma once

#include <functional>
#include <string>

#include "engine/data.h"
#include "engine/model.h"
#include "rotor/rig_models.h"
#include "rotor/rub_state.h"

namespace rubsim::rotor {

/// Which of the thesis' uncontrolled cases.
enum class RubScenarioKind {
  kRig12SynchronousLoad500rpm,  ///< (a) [T 4.2.2, Fig. 4.7 (a), 4.8 (a)]
  kRig12HammerImpact600rpm,     ///< (b) [T 4.2.5, Figs. 4.15, 4.16]
  kRig12RadialPulse11Hz,        ///< (c) [T 2.6.2, Figs. 2.21, 2.22]
  kRig40SynchronousLoad2233rpm, ///< (d) [T 4.1.1, Figs. 4.1, 4.2 (a)]
};

/// Scenario options: when the excitation starts and when the run ends.
struct RubScenarioOptions {
  double t_load = 1.0;  ///< excitation switch-on [s] ([T]: 1.0 s)
  double t_end = 0.0;   ///< end of the run [s]; <= 0: t_load + 1.0 s
  double dt = 1e-5;     ///< step [s]: 1e-4 s makes the mounted ring unstable (the mount
                        ///< springs are explicit in the scheme; ring rotation mode 530 Hz)
  /// Ring support; kMounted is the scenario's, kFixed the rigid ground ring for comparison.
  RingSupport ring_support = RingSupport::kMounted;
};

/// How to sample a RubHistory from a run of the scenario.
struct RubRecipe {
  int disk_frame = -1;  ///< node frame of the auxiliary-bearing disk (rotor centre)
  int ring_frame = -1;  ///< ring's contact frame (its centre; moves with a mounted ring)
  int contact = -1;     ///< the rub contact (force La_N / dt, flag Data::active)
  double delta0 = 0.0;  ///< nominal radial clearance [m]
  double Omega = 0.0;   ///< constant spin speed [rad/s]: gamma = Omega t
};

/// A ready scenario.
struct RubScenario {
  std::string name;         ///< e.g. "rig12_500rpm_sync_load"
  std::string description;  ///< case and [T] reference
  RigModel rig;             ///< the built model (rig.model), rotor, nodes, ring indices
  RubRecipe recipe;
  double t_load = 0.0;      ///< excitation switch-on [s]
};

/// Builds the scenario. Throws std::invalid_argument / ModelError naming the quantity.
RubScenario make_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& options = {});

/// Short name of a kind ("rig12_500rpm_sync_load", ...).
const char* to_string(RubScenarioKind kind);

/// An observer for RunOptions::observer that appends one sample per output row to `history`
/// (sets history.delta0): centre of the disk frame relative to the ring frame, gamma = Omega t,
/// contact flag, normal force La_N / dt [N]. `history` must outlive the run.
std::function<void(const Model&, const Data&)> rub_recorder(const RubRecipe& recipe,
                                                            RubHistory& history);

/// The part of a history from time t0 on (for classifying only after the load).
RubHistory history_from(const RubHistory& history, double t0);

}  // namespace rubsim::rotor
