// Rub-state classification from sampled histories, revolution by revolution (design section 5,
// [T 1.1]): no contact, partial rub (intermittent impacts), synchronous full annular rub
// (permanent contact, forward whirl at 1x), backward whirl (permanent or near-permanent contact,
// whirl against the spin far from 1x: dry-friction whirl, rolling, whip). A pure kernel on plain
// arrays: it knows nothing of the engine's Model or Data, so it classifies simulated and measured
// orbits alike.
//
// Inputs at samples k = 0..n-1: time t_k, rotor centre (x_k, y_k) at the bearing plane relative to
// the ring centre, spin angle gamma_k (or speed Omega_k), contact flag c_k, normal force la_N,k.
//
//   (RS1) phase angle of the rotor centre [T Fig. 2.22 b]: psi_k = atan2(y_k, x_k) in (-pi, pi];
//         unwrapped: psi_k = psi_{k-1} + wrap(atan2(y_k, x_k) - psi_{k-1}), |steps| < pi
//   (RS2) spin angle from the speed when no angle is given (trapezoidal rule):
//         gamma_0 = 0,  gamma_k = gamma_{k-1} + (Omega_{k-1} + Omega_k) (t_k - t_{k-1}) / 2
//   (RS3) revolutions: sample k lies in revolution j = floor(|gamma_k - gamma_0| / 2 pi);
//         revolution j spans samples [a_j, a_{j+1}), and sample a_{j+1} closes it (incomplete
//         last revolutions are not classified). Sample k stands for the interval [t_k, t_{k+1}).
//   (RS4) per revolution, T_j = t(a_{j+1}) - t(a_j):
//         contact time fraction  f_c = sum_{k in j, c_k} (t_{k+1} - t_k) / T_j
//         impacts                n_i = #{k in j, k > 0 : c_{k-1} = 0, c_k = 1}
//         whirl-to-spin ratio    r_w = (psi(a_{j+1}) - psi(a_j)) / (gamma(a_{j+1}) - gamma(a_j))
//                                (> 0: whirl with the spin, forward; < 0: backward)
//         peak force             max_{k in j} la_N,k
//         mean force             sum_{k in j} la_N,k (t_{k+1} - t_k) / T_j   (over the revolution)
//         mean contact force     the same sum over the contact time instead of T_j
//   (RS5) no contact             f_c <= f_none and n_i = 0
//   (RS6) backward whirl         f_c >= f_backward and r_w <= -r_backward
//   (RS7) full annular rub       f_c >= f_permanent and |r_w - 1| <= tol_sync
//   (RS8) partial rub            otherwise, if f_c < f_permanent (intermittent contact)
//   (RS9) unclassified           otherwise: permanent contact whose whirl fits neither pattern
//         (forward non-synchronous rub, a rotor resting on the ring without whirl)
//   (RS10) run summary: histogram of the states, dominant state (most revolutions; ties go to the
//         more severe state, backward whirl > partial rub > unclassified > full annular rub > no
//         contact), final state (last complete revolution), peak force and time-mean force over
//         the classified revolutions, total impacts.
//
// Online: RubClassifier takes the samples one at a time and keeps only the previous sample, the
// open revolution's running sums and the closed revolutions (O(revolutions) memory, independent of
// the number of samples); classify_rub feeds it the whole history, so both give the same figures.
//
// The whirl ratio rests on the unwrapped phase (RS1): the sampling must resolve the whirl, less
// than pi of orbit angle between samples (more than 2 |r_w| samples per revolution; rolling
// backward whirl has |r_w| = R_d / delta0, e.g. 20 and more).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace rubsim::rotor {

enum class RubState { kNoContact, kPartialRub, kFullAnnularRub, kBackwardWhirl, kUnclassified };
constexpr int kRubStateCount = 5;

/// Direction of the whirl relative to the spin.
enum class WhirlDirection { kNone, kForward, kBackward };

/// Sampled histories, all of size n >= 2 unless said otherwise.
struct RubHistory {
  std::vector<double> t;               ///< sample times [s], strictly increasing
  std::vector<double> x, y;            ///< rotor centre relative to the ring centre [m]
  std::vector<double> gamma;           ///< spin angle [rad], monotonic; empty: from Omega (RS2)
  std::vector<double> Omega;           ///< spin speed [rad/s]; used only when gamma is empty
  std::vector<unsigned char> contact;  ///< contact closed at sample k; empty: la_N,k > threshold
  std::vector<double> la_N;            ///< normal contact force [N] (a force, not an impulse),
                                       ///< >= 0; empty: no force record (forces reported as 0)
  double delta0 = 0.0;                 ///< radial clearance [m], > 0 (normalises the radii)
};

/// Thresholds of (RS5)-(RS9), each with its reason.
struct RubStateOptions {
  /// f_none [-]: contact fraction at or below which a revolution without impacts has no contact.
  /// 0: a single contact sample makes it a rub.
  double no_contact_fraction = 0.0;
  /// f_permanent [-]: contact fraction from which contact counts as permanent. Slightly below 1 so
  /// that an isolated sample of lift-off (a regularised contact's penetration passing zero, a
  /// measurement glitch) does not turn full annular rub into partial rub.
  double permanent_fraction = 0.98;
  /// f_backward [-]: "near-permanent" contact for backward whirl; dry-friction whirl is often
  /// established with a few short lift-offs per revolution (whip, bouncing at its onset).
  double backward_fraction = 0.8;
  /// tol_sync [-]: |r_w - 1| up to which the whirl is synchronous; 5 % admits the slip between
  /// whirl and spin of a real rig (speed ripple, the orbit's small non-circularity).
  double synchronous_tolerance = 0.05;
  /// r_backward [-]: backward whirl needs r_w <= -r_backward, whirl against the spin at half the
  /// spin frequency or more; slower backward drift is a precessing contact point, not whirl.
  double backward_ratio = 0.5;
  /// [-]: |r_w| below which the whirl direction is kNone (a standing orbit).
  double stationary_ratio = 0.05;
  /// [N]: la_N above which a sample counts as contact when no flags are given.
  double contact_force_threshold = 0.0;
  /// [-]: fewer samples per revolution throw (the whirl ratio could not be resolved).
  int min_samples_per_revolution = 8;
  /// [rad]: slack on the revolution boundaries of (RS3), so that a sample at exactly j 2 pi in
  /// floating point opens revolution j.
  double revolution_tolerance = 1e-9;
};

/// Figures of one complete revolution (RS4) and its state.
struct RevolutionStats {
  int index = 0;                      ///< revolution number, 0 from the first sample
  int first_sample = 0;               ///< a_j
  int end_sample = 0;                 ///< a_{j+1} (closes the revolution, belongs to the next)
  double t_begin = 0.0, t_end = 0.0;  ///< [s]
  double contact_fraction = 0.0;      ///< f_c [-]
  int impacts = 0;                    ///< open -> closed transitions
  double whirl_angle = 0.0;           ///< psi change over the revolution [rad]
  double spin_angle = 0.0;            ///< gamma change over the revolution [rad] (about +-2 pi)
  double whirl_ratio = 0.0;           ///< r_w [-], > 0 forward
  WhirlDirection whirl = WhirlDirection::kNone;
  double peak_force = 0.0;          ///< [N]
  double mean_force = 0.0;          ///< time mean over the revolution [N]
  double mean_contact_force = 0.0;  ///< mean over the contact time [N] (0 without contact)
  double max_radius = 0.0;          ///< max |(x, y)| [m]
  double mean_radius = 0.0;         ///< time mean of |(x, y)| [m]
  double max_radius_ratio = 0.0;    ///< max_radius / delta0 [-]
  RubState state = RubState::kNoContact;
};

/// (RS10) the whole run.
struct RubSummary {
  int revolutions = 0;                          ///< complete revolutions classified
  std::array<int, kRubStateCount> histogram{};  ///< revolutions per state, indexed by RubState
  RubState dominant = RubState::kUnclassified;  ///< kUnclassified when no revolution is complete
  RubState final_state = RubState::kUnclassified;
  double contact_fraction = 0.0;  ///< over the classified revolutions [-]
  int impacts = 0;
  double peak_force = 0.0;  ///< [N]
  double mean_force = 0.0;  ///< time mean over the classified revolutions [N]
  double max_radius = 0.0;  ///< [m]
  double min_whirl_ratio = 0.0, max_whirl_ratio = 0.0;  ///< range of r_w over the revolutions [-]
};

struct RubClassification {
  std::vector<RevolutionStats> revolutions;
  RubSummary summary;
  std::vector<double> phase;            ///< (RS1) psi_k in (-pi, pi] [rad], size n
  std::vector<double> phase_unwrapped;  ///< (RS1) unwrapped psi_k [rad], size n
  std::vector<double> gamma;            ///< the spin angle used (given or from (RS2)) [rad]
};

/// (RS1) phase angle of the rotor centre, wrapped to (-pi, pi] and unwrapped. Throws
/// std::invalid_argument if the sizes differ.
std::vector<double> phase_angle(const std::vector<double>& x, const std::vector<double>& y);
std::vector<double> unwrapped_phase_angle(const std::vector<double>& x,
                                          const std::vector<double>& y);

/// The whirl direction of a revolution from its whirl-to-spin ratio: none below
/// options.stationary_ratio in magnitude, else its sign.
WhirlDirection whirl_direction(double whirl_ratio, const RubStateOptions& options = {});

/// (RS5)-(RS9) the state of one revolution from its figures.
RubState classify_revolution(double contact_fraction, int impacts, double whirl_ratio,
                             const RubStateOptions& options = {});

/// (RS1)-(RS10) the whole classification. Throws std::invalid_argument naming the quantity for
/// inconsistent sizes, non-finite or non-increasing times, a non-monotonic spin angle, a
/// non-positive clearance, negative forces, or fewer than min_samples_per_revolution samples in a
/// revolution.
RubClassification classify_rub(const RubHistory& history, const RubStateOptions& options = {});

/// Which inputs a RubClassifier gets per sample (the optional vectors of a RubHistory).
struct RubInputs {
  bool spin_speed = false;    ///< push()'s spin is Omega [rad/s] (RS2); false: gamma [rad]
  bool contact_flags = true;  ///< push()'s contact flag is given; false: la_N > threshold
  bool forces = true;         ///< push()'s la_N is given; false: no force record (0 N)
};

/// (RS1)-(RS10) online: one sample at a time, in time order. Keeps the previous sample, the open
/// revolution's running sums and the closed revolutions' figures; memory does not grow with the
/// number of samples, only with the revolutions. The figures are those of classify_rub on the
/// same samples (classify_rub feeds this class).
class RubClassifier {
 public:
  /// Throws std::invalid_argument for a non-positive clearance delta0 [m] or
  /// min_samples_per_revolution < 2.
  explicit RubClassifier(double delta0, const RubStateOptions& options = {},
                         const RubInputs& inputs = {});
  /// Sample k: time t [s], rotor centre (x, y) [m], spin angle gamma [rad] (or speed Omega
  /// [rad/s], inputs.spin_speed), contact flag (ignored without inputs.contact_flags), normal
  /// force la_N [N] (ignored without inputs.forces). Closes the open revolution when the sample
  /// opens the next (RS3). Throws std::invalid_argument naming the quantity and the sample for a
  /// non-finite value, a time not after the previous, a spin angle turning back, a negative force,
  /// or a closed revolution with fewer than min_samples_per_revolution samples; the classifier is
  /// then unusable.
  void push(double t, double x, double y, double spin, bool contact, double la_N);
  /// Samples pushed.
  std::size_t samples() const { return n_; }
  /// (RS1) of the last sample: psi in (-pi, pi] and unwrapped [rad]; (RS2) its spin angle [rad].
  double phase() const { return psi_wrapped_; }
  double phase_unwrapped() const { return psi_; }
  double gamma() const { return gamma_; }
  /// The complete revolutions so far (RS4).
  const std::vector<RevolutionStats>& revolutions() const { return revolutions_; }
  /// (RS10) of the complete revolutions so far.
  RubSummary summary() const;
  /// revolutions() and summary(); the per-sample vectors (phase, gamma) stay empty.
  RubClassification result() const;

 private:
  RubStateOptions o_;
  RubInputs in_;
  double delta0_;
  std::size_t n_ = 0;  // samples pushed
  // previous sample (k - 1)
  double t_ = 0.0, x_ = 0.0, y_ = 0.0, f_ = 0.0, Omega_ = 0.0;
  bool closed_ = false, closed_before_ = false;  // c_{k-1}, c_{k-2}
  double psi_ = 0.0, psi_wrapped_ = 0.0, gamma_ = 0.0;
  double gamma0_ = 0.0, direction_ = 1.0;
  bool direction_known_ = false;
  // open revolution j (RS3): samples [a, k), running sums of (RS4)
  long j_ = 0;
  std::size_t a_ = 0;
  double t_a_ = 0.0, psi_a_ = 0.0, gamma_a_ = 0.0;
  RevolutionStats open_;
  double contact_time_ = 0.0, impulse_ = 0.0, contact_impulse_ = 0.0, radius_time_ = 0.0;
  std::vector<RevolutionStats> revolutions_;
};

/// (RS10) summary of classified revolutions.
RubSummary summarize(const std::vector<RevolutionStats>& revolutions);

/// Severity rank used for ties (0: no contact ... 4: backward whirl).
int severity(RubState state);

const char* to_string(RubState state);
const char* to_string(WhirlDirection direction);

/// A few lines for the run summary: states with their revolution counts, dominant and final state,
/// contact fraction, impacts, whirl ratio range, peak and mean force.
std::string format_rub_summary(const RubSummary& summary);

}  // namespace rubsim::rotor
