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
// RunRubAnalysis: the rub-state classification of a `rubsim run` (rotor/rub_state.h), online
// (rotor::RubClassifier) from an observer on the output rows of any model with a rotor-ring
// (circle-in-circle) contact (rotor::find_rub_recipe), written after the run into the run's HDF5
// file (docs/hdf5-layout.md, "Rub state": observers/rub_state per revolution,
// observers/rotor_phase per row) and printed; its memory does not grow with the simulated time.
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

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

/// The rub-state analysis of one run. Usage (app/main.cpp `rubsim run`):
///   RunRubAnalysis rub(model);                    // inactive without a rotor-ring contact
///   if (rub.active()) run.observer = rub.observer(run.observer);
///   simulate(model, data, run);
///   std::cout << rub.finish(output_path);         // "" when inactive
/// Memory does not grow with the simulated time: the observer classifies online
/// (rotor::RubClassifier) and spools the rows of observers/rotor_phase to an anonymous temporary
/// file, which finish() copies into the result file block by block.
class RunRubAnalysis {
 public:
  /// Finds the rub contact (rotor::find_rub_recipe); inactive if there is none.
  explicit RunRubAnalysis(const Model& model);
  bool active() const { return active_; }
  const rotor::RubRecipe& recipe() const { return recipe_; }
  /// An observer that classifies one sample per output row, then calls `next` (if any).
  std::function<void(const Model&, const Data&)> observer(
      std::function<void(const Model&, const Data&)> next = {});
  /// After the run: the classification of the samples (as rotor::classify_rub of the whole
  /// history, every complete revolution); writes observers/rub_state and observers/rotor_phase
  /// into the closed output file `h5_path` (none if empty, or when the classification failed);
  /// returns the lines for the run summary ("" when inactive or with fewer than two samples).
  /// Throws std::runtime_error naming the file for HDF5 or temporary-file trouble.
  std::string finish(const std::string& h5_path);
  /// The classification of the last finish() (empty before; no per-sample vectors).
  const rotor::RubClassification& classification() const { return classification_; }
  /// Samples observed.
  std::size_t samples() const;

  struct Stream;  ///< the online state (app/rotor_scenario.cpp)

 private:
  bool active_ = false;
  rotor::RubRecipe recipe_;
  std::shared_ptr<Stream> stream_;
  rotor::RubClassification classification_;
};

/// Writes the rub state of a classified history into an existing, closed HDF5 file (the output of
/// a run): observers/rub_state (one row per revolution: t_start [s], t_end [s], state [-] (codes
/// in the group's string table `State Names`), contact fraction [-], impacts [-], whirl ratio
/// [-], peak force [N], mean force [N], max orbit radius [m]) and observers/rotor_phase (one row
/// per sample: time, x [m], y [m], psi [rad], psi unwrapped [rad], gamma [rad], la_N [N],
/// contact [-]), in the h5plotserie layout (docs/hdf5-layout.md). Throws std::runtime_error naming
/// the file and group.
void write_rub_state(const std::string& h5_path, const rotor::RubHistory& history,
                     const rotor::RubClassification& classification);

/// The same from a source of rotor_phase rows: `rows(buffer, max_rows)` fills up to max_rows rows
/// of the 8 columns above (row-major) and returns how many; it is called until `samples` rows
/// have come. delta0 [m] is the clearance.
void write_rub_state(const std::string& h5_path, double delta0,
                     const std::vector<rotor::RevolutionStats>& revolutions, std::size_t samples,
                     const std::function<std::size_t(double*, std::size_t)>& rows);

/// The summary lines of a classification: from the first revolution with contact on (the
/// dominant and final state, the figures they rest on), or "no contact" for a run without.
std::string format_run_rub_summary(const rotor::RubClassification& classification,
                                   double delta0);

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
