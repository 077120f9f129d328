// `rubsim animate` (docs/animation.md): a ParaView time series of a result file. The geometry is
// computed from the model the file was run with (the scenario stored in its root attribute
// `rubsim model`, rebuilt by the scenario reader) and the rows of its bodies' positions q:
//
//   (A1) frames      every frame evaluated by the engine's frame kinematics (S2) at the row's
//                    q, u, t: the same positions as the run had
//   (A2) nodes       u = T x of every rotor node (rotor/linear_rotor.h: T the selection of the
//                    full model (L1) or the Craig-Bampton basis [E 0; Psi Phi] (L2)), so the
//                    interior nodes of a reduced rotor are drawn too
//   (A3) scale       what is drawn is p_ref + S (p - p_ref), p_ref the position in the initial
//                    state q0 (a rotor node: (0, 0, z)); default S = kRotorScale for a model with
//                    a linear body (a rotor or a mounted ring), else 1
//   (A4) circles     a rotor disk: radius sqrt(2 J_p / m) (the solid disk of its mass and
//                    polar inertia) at its node; a circle-in-circle contact: the disk circle
//                    R_1 at frame 1 and the ring circle R_1 + S (R_2 - R_1) at frame 2, so that
//                    the drawn disk touches the drawn ring exactly when g_N = 0
//   (A5) contact     the contact point (contacts/geometry.h (K1), (K2), (K4) at the drawn
//                    frames) and the force on contour 1, la_N n + la_T1 t1 + la_T2 t2 [N], from
//                    the row's average forces over the output interval (S11a)
//   (A5') Hunt-Crossley  a regularised contact (elements/regularised.h, a force element) drawn as
//                    (A4), (A5): the point by the same kernels at the drawn frames, the force
//                    F_N n + F_T [N] of the element's state at the row (the values of its
//                    links/<name> columns: the force at the row's state, not an average)
//   (A6) sensors     a sensor on a frame (position, velocity, angle, angular velocity;
//                    engine/control.h) as a segment from its frame as drawn (A3) along its
//                    measured world axis (e_x, e_y, e_z; the angle: e_z), kSensorLength times
//                    the model's size long; the measured value from observers/sensors
//   (A7) actuators   an actuator (elements/actuator.h) as the segment stator frame - armature
//                    frame as drawn (A3), with its i, x and F from links/<name>
//
// Written: OUT.xdmf (XDMF 3, XML) and OUT.anim.h5 beside it (the computed geometry, one series per
// element in the h5plotserie layout of docs/hdf5-layout.md). The XDMF points into the result file
// itself for what it stores (the contacts' la_N, g_N and active per row), and into OUT.anim.h5
// for what had to be computed; nothing of the result is copied. (The Hunt-Crossley contacts'
// g_N, delta', F_N, |F_T|, closed, the sensors' measured values and the actuators' i, x, F the
// same way.)
//
//   rubsim animate RESULT.h5 [-o OUT.xdmf] [--scale S] [--t-range A,B] [--every N] [--quiet]
#pragma once

#include <optional>
#include <stdexcept>
#include <string>

namespace CLI {
class App;
}

namespace rubsim {

/// (A3) default magnification of a model with a linear body: a 0.3 mm orbit is drawn as 30 mm,
/// 5 % of a 0.6 m shaft.
constexpr double kRotorScale = 100.0;
/// Points of a drawn circle (A4).
constexpr int kCirclePoints = 48;
/// (A6) length of a sensor's axis segment: this fraction of the diagonal of the model's bounding
/// box in q0 (the frames and the rotor nodes; 37 mm on the 12 mm rig with its linkage) ...
constexpr double kSensorLength = 0.05;
/// ... or this [m] for a model of zero extent.
constexpr double kSensorLengthMin = 0.01;

/// Bad input to `rubsim animate` (exit code 1); what() names the file and the quantity.
class AnimateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// What to write.
struct AnimateOptions {
  double scale = 0.0;   ///< S of (A3) [-]; <= 0: the default
  double t_from = -1e300, t_to = 1e300;  ///< rows with t_from <= t <= t_to [s]
  int every = 1;        ///< every N-th of those rows, >= 1
};

/// What was written.
struct AnimateSummary {
  std::string xdmf, companion;  ///< the two files
  int frames = 0;               ///< time steps in the series
  double scale = 1.0;           ///< S used
  int rotors = 0, bodies = 0, contacts = 0, links = 0;  ///< elements drawn
  int sensors = 0, actuators = 0;                       ///< (A6), (A7)
};

/// Writes the animation of the result file `result` to `xdmf` and its companion (the name with
/// .xdmf replaced by .anim.h5). Throws AnimateError for a missing file, a file without a stored
/// scenario or without its bodies' rows, an empty time range, every < 1, and std::runtime_error
/// naming the file for HDF5 trouble.
AnimateSummary write_animation(const std::string& result, const std::string& xdmf,
                               const AnimateOptions& options);

/// The companion file of an XDMF file: "run.xdmf" -> "run.anim.h5".
std::string companion_path(const std::string& xdmf);

/// The arguments of `rubsim animate`.
struct AnimateArgs {
  std::string result;
  std::string output;    ///< empty: RESULT with .h5 replaced by .xdmf
  std::optional<double> scale;  ///< none: the default
  std::string t_range;   ///< "A,B" [s]; empty: every row
  int every = 1;
  bool quiet = false;
};

void add_animate_command(CLI::App& app, AnimateArgs& args);
/// Whether `animate` was given.
bool animate_command_given(const CLI::App& app);
/// `rubsim animate`: parses --t-range (AnimateError for text that is not A,B with A < B), writes,
/// prints one summary line. Returns 0.
int animate_command(const AnimateArgs& args);

}  // namespace rubsim
