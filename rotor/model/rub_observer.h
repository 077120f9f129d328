// The rub-state observer (engine/observer.h): the online rub-state classification of a run
// (rotor/rub_state.h RS1-RS10, rotor::RubClassifier) on the output rows of any model with a
// rotor-ring (circle-in-circle) contact (rotor::find_rub_recipe), streamed with the other series
// (docs/hdf5-layout.md, "Rub state"):
//   observers/rotor_phase  one row per output row: the rub sample (rub_sample) and its phase
//                          angles (RS1), spin angle (RS2)
//   observers/rub_state    one row per revolution, appended when the revolution closes (RS3, RS4)
// The scenario reader adds it to every scenario model (app/scenario.cpp); it does not apply (no
// series, no state) to a model without a rub contact. Its memory does not grow with the run.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/observer.h"
#include "rotor/model/rub_scenarios.h"
#include "rotor/rub_state.h"

namespace rubsim::rotor {

class RubStateObserver final : public Observer {
 public:
  /// The run state: the recipe, the classifier and the first classification error.
  struct State final : ObserverState {
    RubRecipe recipe;
    std::optional<RubClassifier> classifier;  ///< empty after a bad clearance (error)
    std::size_t samples = 0;                  ///< observed (also after an error)
    std::size_t revolutions_written = 0;      ///< rows of observers/rub_state so far
    std::string error;                        ///< the classification's first error, "" if none
  };

  std::string name() const override { return "rub_state"; }
  std::vector<ObserverSeries> series(const Model& model) const override;
  std::unique_ptr<ObserverState> make_state(const Model& model) const override;
  void observe(const Model& model, const Data& data, ObserverState& state,
               ObserverRows& rows) const override;
};

/// Column labels (after "time") of observers/rub_state and observers/rotor_phase.
std::vector<std::string> rub_state_labels();
std::vector<std::string> rotor_phase_labels();

/// (O1) the observer's two series for the clearance delta0 [m]: observers/rub_state (group
/// attributes `clearance [m]`, `State Names`), then observers/rotor_phase. `rubsim measured
/// --rubstate` writes a measured record's classification into the same series.
std::vector<ObserverSeries> rub_state_series(double delta0);

/// One observers/rub_state row: t_begin [s], t_end [s], state, contact fraction, impacts, whirl
/// ratio, peak force [N], mean force [N], max orbit radius [m].
std::array<double, 9> rub_state_row(const RevolutionStats& revolution);

/// The state of the model's rub-state observer in `data`; nullptr if the model has none or it
/// does not apply.
const RubStateObserver::State* find_rub_state(const Model& model, const Data& data);

}  // namespace rubsim::rotor
