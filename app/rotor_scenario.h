// The `rotor` section of a scenario file (docs/scenario-format.md, "rotor"): a finite-element
// rotor (rotor/shaft.h) given either as one of the test-rig presets of rotor/rigs.h (`rig: 12mm`,
// `rig: 40mm`) or by explicit `sections`, `disks` and `bearings`, and its spin speed Omega(t).
//
// `rubsim run` adds it to the model with rotor::add_rotor (app/scenario.cpp: after the bodies and
// `ground`, before `frames`, so frames, springs, loads and contacts can use its node frames
// "<name>/node<i>"); `rubsim modal` (app/modal_command.h) analyses it without a time simulation.
// Errors follow the reader's one-line convention "<file>:<line>:<col>: rotor...: <key> [unit]:
// <what>"; rotor::build_rotor's checks are placed at the section, disk or bearing they name.
#pragma once

#include <string>

#include "app/scenario.h"
#include "engine/time_function.h"
#include "rotor/shaft.h"

namespace rubsim {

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

/// The text of a scenario file (ScenarioError if it cannot be read), as read_scenario reads it.
std::string read_scenario_text(const std::string& path);

}  // namespace rubsim
