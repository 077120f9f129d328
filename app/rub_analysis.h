// Rub analysis of rubsim result files: the rub-state history of a run read back from its HDF5
// output (docs/hdf5-layout.md), the figures a sweep summary lists per case, and the run-up /
// run-down analysis (rub state and contact force over speed, jumps, hysteresis). The
// classification itself is rotor/rub_state.h (RS1-RS10); this file only samples its inputs and
// condenses its results.
//
// History from a result file (RubSpec names the parts), at every output row k:
//   (RA1) rotor centre relative to the ring centre: (x_k, y_k) = r(disk_frame) - r(ring_frame),
//         world x-y components, the frames evaluated at the row's q (objects/<body>/data)
//   (RA2) contact force la_N,k = column "la_N (average force over the output interval)" of
//         links/<contact>/data (S11a) (a force [N], clipped at 0; files written before (S11a):
//         "la_N (average force La_N/dt)"), contact flag c_k = column "active"
//   (RA3) spin angle gamma_k: the angle phi of the planar body that carries disk_frame (or of
//         spin_body), the integral of the prescribed speed of a spinning linear body (a rotor),
//         or spin_speed t for a constant spin
//   Only rows with t_k >= t_from are used (the start's transient left out).
//
// Case figures (RubFigures), over the rows used:
//   peak force  max_k la_N,k [N];   mean force  sum_k la_N,k (t_{k+1} - t_k) / (t_n - t_0) [N]
//   peak deflection  max_k |(x_k, y_k)| [m] (rotor centre from the ring centre)
//   whirl ratio  r_w of the last complete revolution (RS4) [-]; NaN without one
//
// Run-up / run-down (RU1-RU4), on the revolutions of one history each:
//   (RU1) speed of revolution j: Omega_j = spin angle / duration [rad/s]
//   (RU2) jump between consecutive revolutions j-1, j: the settled state changes. A revolution's
//         state settles once it holds for two revolutions in a row (a single revolution of
//         another state is a flicker at a regime boundary); the settled state of a flicker is
//         that of the revolution before. Onto and off the ring are the jumps of the orbit
//         amplitude between the free branch and the contact branch.
//   (RU3) state over speed: bins of bin_width [rad/s] over the speeds both runs cover, each
//         holding the state of most revolutions of the run in the bin (ties: the more severe)
//   (RU4) hysteresis bands: maximal runs of neighbouring bins where run-up and run-down disagree,
//         [Omega_low, Omega_high] with the two states
#pragma once

#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "engine/model.h"
#include "rotor/rub_state.h"

namespace rubsim {

/// Which parts of a run give the rotor centre, the contact force and the spin (RA1-RA3).
struct RubSpec {
  std::string disk_frame;  ///< frame at the rotor centre (the disk of the rub contact)
  std::string ring_frame;  ///< frame at the ring centre (a ground frame or the ring body's)
  std::string contact;     ///< the rub contact: force la_N [N] and contact flag
  double clearance = 0.0;  ///< delta0 [m], > 0: normalises radii, jump_radius
  /// (RA3) where gamma comes from: the body's angle (kBody) or spin_speed t (kConstant).
  enum class Spin { kBody, kConstant } spin = Spin::kBody;
  std::string spin_body;    ///< kBody: the body; empty: the body that carries disk_frame
  double spin_speed = 0.0;  ///< kConstant: Omega [rad/s]
  double t_from = -std::numeric_limits<double>::infinity();  ///< first time used [s]
};

/// Checks the spec against a model: frames, contact and spin body exist, the spin body is planar
/// or a spinning linear body, clearance > 0. Throws std::invalid_argument naming the key
/// ("rub: disk_frame: unknown frame 'dsk'; frames: ...").
void check_rub_spec(const RubSpec& spec, const Model& model);

/// (RA1)-(RA3) the history of a result file written by `rubsim run` / `rubsim sweep` for `model`
/// (the model the file was written from). Throws std::runtime_error naming the file and group for
/// a missing group or column, rows that differ between groups, or no row at or after t_from;
/// std::invalid_argument from check_rub_spec.
rotor::RubHistory rub_history_from_h5(const std::string& path, const Model& model,
                                      const RubSpec& spec);

/// As above, with the model built from the scenario stored in the file (root attribute
/// `rubsim model`, app/scenario.h parse_scenario).
rotor::RubHistory rub_history_from_h5(const std::string& path, const RubSpec& spec);

/// Figures of one case for the sweep summary.
struct RubFigures {
  rotor::RubSummary summary;     ///< (RS10): states, contact fraction, impacts, whirl-ratio range
  double peak_force = 0.0;       ///< [N]
  double mean_force = 0.0;       ///< time mean over the rows used [N]
  double peak_deflection = 0.0;  ///< [m]
  double whirl_ratio = std::numeric_limits<double>::quiet_NaN();  ///< last revolution [-]
};

/// Classifies the history (rotor::classify_rub) and condenses it. Throws what classify_rub throws
/// (too few samples per revolution, ...).
RubFigures rub_figures(const rotor::RubHistory& history,
                       const rotor::RubStateOptions& options = {});

// ---- controlled run against its uncontrolled twin ------------------------------------------
//
// (RA4) over the samples k with t_k >= t_from of a run's rub history (observers/rotor_phase of
//       its result file: the same RubHistory the run summary classifies):
//         peak force  max_k la_N,k;  mean force  sum_k la_N,k (t_{k+1} - t_k) / (t_n - t_from)
//         peak after the first revolution  the same max over t_k >= t_1, where t_1 is the first
//         sample one spin revolution after t_from (gamma_k >= gamma(t_from) + 2 pi): leaves out
//         the first impact ([T 4.2.2] quotes the force after it)
//       and the reduction of a figure  1 - controlled / uncontrolled  [T 4.2.2: -96 %].

/// (RA4) figures of one run from t_from on.
struct RunForces {
  double t_from = 0.0;       ///< [s]
  double peak_force = 0.0;   ///< [N]
  double mean_force = 0.0;   ///< [N]
  double peak_after_first_revolution = 0.0;  ///< [N]; 0 if the run is shorter
  int samples = 0;           ///< samples used
  double row_interval = 0.0;  ///< spacing of the first two samples used [s] (0: one sample):
                              ///< the output interval the forces are averaged over (S11a)
};

/// (RA4) of a history. Throws std::invalid_argument if no sample lies at or after t_from.
RunForces run_forces(const rotor::RubHistory& history, double t_from);

/// The history observers/rotor_phase of a result file (t, x, y, gamma, la_N; the rest empty).
/// Throws std::runtime_error naming the file when the series is missing (not a rub run).
rotor::RubHistory rotor_phase_from_h5(const std::string& path);

/// The summary lines: both runs' figures from t_from and the reductions in percent.
std::string format_twin_comparison(const RunForces& controlled, const RunForces& uncontrolled,
                                   const std::string& twin_path);

// ---- run-up / run-down ---------------------------------------------------------------------

/// Settings of (RU3) and the classification.
struct RunUpOptions {
  double bin_width = 0.0;      ///< (RU3) [rad/s]; <= 0: 1/40 of the speed range both runs cover
  rotor::RubStateOptions rub;  ///< the classification's thresholds
};

/// One revolution at its speed (RU1).
struct RevolutionAtSpeed {
  double Omega = 0.0;  ///< [rad/s]
  rotor::RevolutionStats stats;
};

/// (RU2) a jump between two consecutive revolutions.
struct RubJump {
  double Omega_before = 0.0, Omega_after = 0.0;  ///< [rad/s]
  double t = 0.0;                                ///< start of the later revolution [s]
  rotor::RubState from = rotor::RubState::kNoContact, to = rotor::RubState::kNoContact;
  double radius_before = 0.0, radius_after = 0.0;  ///< mean orbit radius [m]
  double force_before = 0.0, force_after = 0.0;    ///< mean force [N]
};

/// One run (up or down): its revolutions in time order and its jumps.
struct SpeedCurve {
  std::vector<RevolutionAtSpeed> revolutions;
  std::vector<RubJump> jumps;
};

/// (RU4) speeds where run-up and run-down disagree.
struct HysteresisBand {
  double Omega_low = 0.0, Omega_high = 0.0;  ///< [rad/s]
  rotor::RubState up = rotor::RubState::kNoContact, down = rotor::RubState::kNoContact;
};

struct RunUpAnalysis {
  SpeedCurve up, down;
  std::vector<double> bin_Omega;  ///< (RU3) bin centres [rad/s]
  /// (RU3) state per bin; kUnclassified where a run has no revolution in the bin.
  std::vector<rotor::RubState> bin_up, bin_down;
  std::vector<HysteresisBand> bands;
};

/// (RU1), (RU2) for one history. Throws what classify_rub throws.
SpeedCurve speed_curve(const rotor::RubHistory& history, const RunUpOptions& options = {});

/// (RU1)-(RU4) for a run-up and a run-down. Throws std::invalid_argument if the two runs cover
/// no common speed, and what classify_rub throws.
RunUpAnalysis analyse_run_up(const rotor::RubHistory& up, const rotor::RubHistory& down,
                             const RunUpOptions& options = {});

/// Splits a history whose speed rises and then falls (one run up and down) at the sample of the
/// highest speed (Omega from the spin angle, central differences); the sample is in both halves.
/// Throws std::invalid_argument for fewer than 3 samples.
std::pair<rotor::RubHistory, rotor::RubHistory> split_at_top_speed(
    const rotor::RubHistory& history);

/// The analysis as text: revolutions over speed (up, then down), jumps, hysteresis bands.
std::string format_run_up(const RunUpAnalysis& analysis);

/// The revolutions of both runs as CSV: run (up/down), revolution, t_begin [s], Omega [rad/s],
/// state, contact fraction, impacts, whirl ratio, peak force [N], mean force [N],
/// mean radius [m].
std::string run_up_csv(const RunUpAnalysis& analysis);

}  // namespace rubsim
