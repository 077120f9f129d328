// The `rotor` section of a scenario file (docs/scenario-format.md, "rotor"): a finite-element
// rotor (rotor/shaft.h) given either as one of the test-rig presets of rotor/rigs.h (`rig: 12mm`,
// `rig: 40mm`) or by explicit `sections`, `disks` and `bearings`, and its spin speed Omega(t).
//
// `rubsim run` adds it to the model with rotor::add_rotor (app/scenario.cpp: after the bodies and
// `ground`, before `frames`, so frames, springs, loads and contacts can use its node frames
// "<name>/node<i>"); `rubsim modal` (app/modal_command.h) analyses it without a time simulation.
// Errors follow the reader's one-line convention "<file>:<line>:<col>: rotor...: <key> [unit]:
// <what>"; rotor::build_rotor's checks are placed at the section, disk or bearing they name.
//
// The `rub_scenario` section (docs/scenario-format.md, "rub_scenario"): one of the test rigs with
// its auxiliary-bearing ring, rub contact and excitations (rotor/model/rub_scenarios.h RubScenarioSpec),
// optionally starting from a preset (`case: rig12_500rpm_uncontrolled`, ...); app/scenario.cpp
// adds it with rotor::add_rub_scenario in place of a `rotor` section.
//
// The rub state of a run is the model's rotor::RubStateObserver (rotor/model/rub_observer.h), streamed
// into the result file; format_run_rub_summary prints its classification.
#pragma once

#include <string>

#include "app/scenario.h"
#include "engine/data.h"
#include "engine/time_function.h"
#include "rotor/model/controlled_scenarios.h"
#include "rotor/model/rub_scenarios.h"
#include "rotor/linear_rotor.h"
#include "rotor/rub_state.h"
#include "rotor/shaft.h"

namespace rubsim {

namespace scenario_yaml {
class MapReader;
/// The map `rub_scenario` of the scenario's top-level map; the rig options' engine Options are
/// left at their defaults (the caller puts the file's `options` in). Throws ScenarioError.
rotor::RubScenarioSpec read_rub_scenario_section(const MapReader& top);
/// The optional map `rub_scenario.active_bearing`: the ring on the active auxiliary bearing with
/// the cascade controller (rotor/model/controlled_scenarios.h) instead of its mount. Returns false when
/// absent. Throws ScenarioError.
bool read_active_bearing_section(const MapReader& top, rotor::ControlledScenarioOptions& options);
}  // namespace scenario_yaml

/// The summary lines of a classification: from the first revolution with contact on (the
/// dominant and final state, the figures they rest on), or "no contact" for a run without.
std::string format_run_rub_summary(const rotor::RubClassification& classification,
                                   double delta0);

/// The run summary's rub-state lines from the model's rub-state observer in `data`: "" when it
/// does not apply or saw fewer than two samples, the classification error if there was one.
std::string run_rub_summary(const Model& model, const Data& data);

/// A rotor read from a scenario, built.
struct RotorScenario {
  std::string name = "rotor";          ///< body name; node frames "<name>/node<i>"
  std::string rig;                     ///< "12mm", "40mm", or "" for an explicit definition
  rotor::RotorDefinition definition;   ///< as given (or rotor::rig_definition of the preset)
  rotor::Rotor rotor;                  ///< rotor::build_rotor(definition)
  TimeFunction speed;                  ///< spin speed Omega(t) [rad/s]; default constant 0
  bool has_speed = false;              ///< `speed` was given
};

/// The rotor of the scenario text (the other sections are not read; their names are checked).
/// Throws ScenarioError for a scenario without a `rotor` section and for every bad rotor input.
RotorScenario parse_rotor_scenario(const std::string& text, const std::string& source);

/// As parse_rotor_scenario, from the file `path` (messages as read_scenario's).
RotorScenario read_rotor_scenario(const std::string& path);

/// A rotor as the scenario reader added it to the model (a `rotor` or `rub_scenario` section):
/// its FE model and its linear-body coordinates, for `rubsim animate` (app/animate_command.h),
/// which needs the physical DOFs q = T x of every node, reduced model or not.
struct ScenarioRotor {
  std::string name;             ///< body name
  int body = -1;                ///< index of the linear body in the Model
  rotor::Rotor rotor;           ///< node positions z [m], disks, matrices
  rotor::LinearRotor linear;    ///< q = T x (full: selection; Craig-Bampton: [E 0; Psi Phi])
};

/// As parse_scenario, with the rotors the reader added (in file order) in `rotors`.
Model parse_scenario(const std::string& text, const std::string& source,
                     std::vector<ScenarioRotor>& rotors);

/// The text of a scenario file (ScenarioError if it cannot be read), as read_scenario reads it.
std::string read_scenario_text(const std::string& path);

}  // namespace rubsim
