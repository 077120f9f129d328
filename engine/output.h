// (S11) HDF5 time histories in the h5plotserie layout (docs/hdf5-layout.md).
//
//   objects/<body>      time, q, u                              per output row
//   links/<contact>     time, g_N, gd (after the step), La (impulse over the last step) [N s],
//                       la (S11a): average force over the output interval [N], active (in any
//                       step of the interval)
//   links/<joint>       time, g_B, La_B [N s], la_B [N]
//   links/<element>     time, the force element's own columns (ForceElement::output_labels)
//   observers/signals   time, every signal (engine/control.h), as held at the row
//   observers/sensors   time, every sensor's last measured value
//   controllers/<name>  time, the controller's own columns (Controller::output_labels)
//   observers/energy    time, kinetic, potential, total [J]
//   solver              time, iterations, residual, change, status, active contacts,
//                       max penetration, max joint violation, correction iterations, retried
//   <observer series>   the groups each observer declares (engine/observer.h (O1)), e.g.
//                       observers/rub_state, observers/rotor_phase
// The root carries the model description (e.g. the scenario text) and the options.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/model.h"

namespace rubsim {

class Output {
 public:
  /// Creates the file and every series (allocates). Throws std::runtime_error naming the file.
  Output(const Model& model, const std::string& path);
  /// One row per element at the current state (no allocation).
  void write(const Model& model, Data& data);
  /// (O3) the observers' rows at the current state (every frame evaluated); call after write().
  void observe(const Model& model, Data& data);
  /// Time of the last row written by write() [s]; NaN before the first.
  double last_row_time() const { return last_row_time_; }
  void flush() { writer_.flush(); }
  void close() { writer_.close(); }
  const std::string& path() const { return writer_.path(); }

 private:
  H5Writer writer_;
  std::vector<int> body_series_, contact_series_, joint_series_, element_series_;
  std::vector<int> controller_series_;
  std::vector<std::vector<int>> observer_series_;  ///< per observer: its series ids (O1)
  double last_row_time_;
  int energy_series_ = -1, solver_series_ = -1, signal_series_ = -1, sensor_series_ = -1;
  std::vector<double> row_;
};

}  // namespace rubsim
