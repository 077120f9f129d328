// `rubsim modal SCENARIO [-o FILE] [--speeds A:B:N] [--modes N] [--quiet]`: linear analysis of the
// scenario's rotor (app/rotor_scenario.h) with rotor/modal.h, no time simulation:
//   - standing eigenfrequencies (A1): the lowest `modes` of each group, bending x, bending y,
//     torsion (rigid-body modes at 0 Hz included and marked);
//   - Campbell diagram (A3-A5) over speeds A..B rpm in N points: per tracked mode its damped
//     frequency [Hz], whirl label F / B / - (torsion: T) and damping ratio;
//   - synchronous (1x) critical speeds (A6), root-found on the tracks;
//   - the notes and warnings of the analysis (removed eigenvalues, ambiguous tracking).
// Output: a table on stdout, the HDF5 file FILE (default "<scenario name>_modal.h5" in the current
// directory) and the CSV tables next to it, FILE with ".csv" (Campbell) and "_standing.csv".
//
// HDF5 layout (series as docs/hdf5-layout.md (H1-H4); the series writer requires column 0 to be
// labelled "time": in these groups it holds the abscissa named in the group's `abscissa`
// attribute, not a time):
//   modal                  attributes rotor, rig, n_nodes, n_dofs; root `rubsim model` = YAML
//   modal/standing/data    one row per mode: time = mode number (1-based), kind (0 bending x,
//                          1 bending y, 2 torsion), frequency [Hz], omega [rad/s]
//   modal/campbell/data    one row per speed: time = Omega [rad/s], speed [rpm], then per track
//                          j = 1..: frequency [Hz], damping ratio [-], whirl (+1 F, -1 B, 0 none)
//                          string array attribute `Track Label` ("1F", "2B", "3T", ...)
//   modal/critical/data    one row per 1x crossing: time = index, speed [rpm], Omega [rad/s],
//                          track (1-based), whirl (+1 F, -1 B, 0 none)
//   modal/shapes/data      one row per node: time = z [m], then per standing mode of the table
//                          its dominant displacement (u_x, u_y or phi) scaled to max |.| = 1
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "app/rotor_scenario.h"
#include "rotor/modal.h"

namespace rubsim {

struct ModalSettings {
  std::vector<double> speeds_rpm;  ///< Campbell speeds [rpm]; empty: 0 .. 1.5 x 60 f_max, 61
  int modes = 6;                   ///< standing modes per group and Campbell tracks
};

/// Everything `rubsim modal` prints and writes.
struct ModalResult {
  std::vector<rotor::Mode> standing;   ///< the modes of the table (per group, ascending)
  rotor::CampbellDiagram campbell;
  std::vector<rotor::CriticalSpeed> critical;
  std::vector<std::string> track_labels;  ///< "1F", "2B", "3T", "4-"
  std::vector<std::string> notes;         ///< expected removals (rigid-body eigenvalues)
  std::vector<std::string> warnings;      ///< unexpected removals, ambiguous tracking
};

/// Parses "A:B:N" (rpm, N >= 2; A = B allowed only with N = 1) into N equidistant speeds [rpm].
/// Throws std::invalid_argument naming the option.
std::vector<double> parse_speed_range(const std::string& text);

/// The analysis. Throws std::invalid_argument for bad settings, std::runtime_error from modal.h.
ModalResult analyse_modal(const RotorScenario& rotor, const ModalSettings& settings);

/// The stdout table.
void print_modal(std::ostream& out, const RotorScenario& rotor, const ModalResult& result);

/// HDF5 (layout above) and the two CSV files; `model_text` goes into the root `rubsim model`.
void write_modal(const std::string& h5_path, const RotorScenario& rotor, const ModalResult& result,
                 const std::string& model_text);

/// CSV paths next to an HDF5 path: "x.h5" -> "x.csv" (Campbell), "x_standing.csv".
std::string campbell_csv_path(const std::string& h5_path);
std::string standing_csv_path(const std::string& h5_path);

/// The default output of `rubsim modal`: "examples/rig12.yaml" -> "rig12_modal.h5".
std::string default_modal_output_path(const std::string& scenario_path);

}  // namespace rubsim
