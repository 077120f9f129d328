// `rubsim measured`: a measured record read through its column map (app/measurement.h,
// docs/measurement-format.md), reported, written to HDF5 in the result-file layout, and
// classified revolution by revolution with the simulation's rub-state classifier
// (rotor/rub_state.h, RS1-RS10).
//
//   rubsim measured MAP [--file DATA] [--time-shift S] [-o OUT.h5] [--rubstate --clearance C
//                   [--contact-force F | --contact-radius R] [--t-range A,B]] [--quiet]
//
// OUT.h5 (docs/measurement-format.md "The HDF5 export"): measured/data (time [s], then one column
// per quantity, "<quantity> [<SI unit>]"), root attributes naming the record and its map; with
// --rubstate also observers/rub_state and observers/rotor_phase exactly as a run writes them
// (rotor/model/rub_observer.h rub_state_series, the series a run's observer writes), so scripts/plot.py and scripts/compare.py read both
// alike. The history classified at the kept rows (RS1-RS3 inputs):
//   (MR1) rotor centre (x_k, y_k) = quantities x, y [m] (relative to the ring centre)
//   (MR2) spin angle gamma_k = quantity angle [rad], else from speed Omega_k [rad/s] (RS2)
//   (MR3) contact force la_N,k = max(0, force_k) [N] (force, else |(force_x, force_y)|); contact
//         where the quantity contact > 0.5 (a rub detector's flag), else where la_N,k > F
//         (--contact-force); without either: contact where |(x_k, y_k)| >= R (--contact-radius),
//         no force record
#pragma once

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace rubsim {

struct MeasuredArgs {
  std::string map;                    ///< column-map file, or an inline YAML map '{...}'
  std::string file;                   ///< replaces the map's `file` (relative to the cwd)
  double time_shift = 0.0;            ///< [s] added to the map's time_offset (an alignment)
  std::string output;                 ///< HDF5 export; empty: none
  bool rubstate = false;              ///< classify (RS1-RS10)
  std::optional<double> clearance;    ///< delta0 [m]
  double contact_force = 0.0;         ///< F of (MR3) [N]
  std::optional<double> contact_radius;  ///< R of (MR3) [m]
  std::string t_range;                ///< "A,B" [s]: rows with A <= t <= B; empty: all
  bool quiet = false;
};

void add_measured_command(CLI::App& app, MeasuredArgs& args);

/// Reads, reports, exports, classifies. Throws MeasurementError (a ScenarioError: exit 1) for bad
/// input, std::runtime_error for HDF5 trouble writing the export.
int measured_command(const MeasuredArgs& args);

}  // namespace rubsim
