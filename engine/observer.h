// Observers (design section 8): model elements that derive quantities from the state at the
// output rows (a rub-state classifier, a rotor's phase angle) and write them as series of the
// one Output layer (engine/output.h), row by row with the rest of the file: nothing is spooled,
// nothing is written after the run, a SWMR reader sees their rows up to the last flush.
//
//   (O1) series(model): the series the observer writes for this model (group, description,
//        column labels after "time" with units, group attributes); empty: the observer does
//        not apply to the model (it writes nothing and has no state)
//   (O2) make_state(model): its run state in Data::observers (nullptr exactly when (O1) is empty)
//   (O3) observe(model, data, state, rows): at t0 and after every output row, with every frame
//        evaluated at the row's state; appends zero or more rows to each of its series
//        (a rub-state row per completed revolution, a phase row per output row)
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rubsim {

class Model;
struct Data;

/// An observer's mutable run state (derive from it; one per Data, Observer::make_state).
class ObserverState {
 public:
  virtual ~ObserverState() = default;
};

/// One series an observer writes (O1).
struct ObserverSeries {
  std::string group;                ///< e.g. "observers/rub_state"
  std::string description;          ///< the group's Description
  std::vector<std::string> labels;  ///< column labels after "time", "<quantity> [<unit>]"
  /// Group attributes: numbers (a unit in the name) and string tables (element i names code i).
  std::vector<std::pair<std::string, double>> numbers;
  std::vector<std::pair<std::string, std::vector<std::string>>> string_tables;
};

/// Where an observer's rows go: the Output layer's series of this observer, or nowhere when the
/// run writes no file.
class ObserverRows {
 public:
  virtual ~ObserverRows() = default;
  /// Appends one row of n = labels.size() + 1 values (time first) to the observer's series
  /// `series` (index into Observer::series). Never allocates.
  virtual void append(int series, const double* row, int n) = 0;
};

/// User-extensible observer (one level of virtual interface, as ForceElement).
class Observer {
 public:
  virtual ~Observer() = default;
  virtual std::string name() const = 0;
  /// (O1) the series for this model; empty: not applicable.
  virtual std::vector<ObserverSeries> series(const Model& model) const = 0;
  /// (O2) the run state; nullptr exactly when series(model) is empty.
  virtual std::unique_ptr<ObserverState> make_state(const Model& model) const = 0;
  /// (O3) one output row: update the state, append rows. Must not throw for bad samples (keep
  /// the error in the state); rows.append throws only for output trouble.
  virtual void observe(const Model& model, const Data& data, ObserverState& state,
                       ObserverRows& rows) const = 0;
};

}  // namespace rubsim
