// The electromagnetic actuator of the active auxiliary bearing [T 3.3] (Oberbeck's differential
// actuator [T ref. 42]): a pot magnet with permanent-magnet bias flux and two control coils in
// differential mode pulling two pull-disks (the armature) on a shaft held by axial membranes.
// Equations as numbered in docs/active-bearing.md:
//
//   (AB1) F(i, x) = k_i(i, x) i + k_x(i, x) x                                           [T 3.1]
//   (AB2) k_i(i, x) = k_mu^2 4 k1 w Theta_PM [(2 R_PM + k2 x0) x0 + k2 x^2] / (k2 Delta^2) [T 3.2a]
//   (AB3) k_x(i, x) = k_mu^2 4 k1 [Theta_PM^2 k2 x0 + w^2 i^2 (2 R_PM + k2 x0)] / (k2 Delta^2)
//                                                                                        [T 3.2b]
//         Delta(x) = (2 R_PM + k2 x0) x0 - k2 x^2,   k_mu = 1 (no iron saturation, see the doc)
//   (AB4) i = sat(i_cmd) = max(-i_max, min(i_max, i_cmd))        (current limit of the amplifier)
//   (AB5) i = F / k_i,lin + i_c(F, x)                             (current-command map)  [T 3.3]
//   (AB6) i_c(F, x) = a + b x + c x^2 + d x^3 + F (e + f x + g x^2 + h x^3)
//                     + F^2 (i + j x + k x^2 + l x^3)                (polynomial surface) [T 2.79]
//   (AB7) V_PM(x) = 2 k1 Theta_PM^2 x0 / k2 (1 / Delta(0) - 1 / Delta(x))  (potential of F(0, x))
//
// x is the displacement of the armature along the actuator axis from the centre (x > 0 closes the
// first air gap x0 - x and opens the second x0 + x); F > 0 pushes the armature towards +x. With
// k_mu = 1, (AB1)-(AB3) is exactly the force k1 (Phi_1^2 - Phi_2^2) of the magnetic circuit "magnet
// (Theta_PM, R_PM) feeding two air gaps of reluctance k2 (x0 -+ x), each with a coil of w turns":
// F is quadratic in i, so the exact inverse of (AB1) has a closed form (actuator_current).
//
// The force element `Actuator` applies F along the actuator axis between a stator frame and an
// armature frame, reading its current command from a signal written by a sampled controller
// (engine/control.h). The membranes are springs of the linkage (elements/active_bearing.h), not
// part of this element.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "engine/model.h"

namespace rubsim {

/// Vacuum permeability [H/m] (the classical 4 pi 1e-7).
constexpr double kMu0 = 4.0e-7 * 3.14159265358979323846;

/// Parameters of (AB1)-(AB4). [T] gives only the form of the law, k_i,lin = 190 N/A, 950 N at
/// 5 A and a stroke up to 1 mm; the magnetic circuit below is chosen to meet these numbers
/// (docs/active-bearing.md, section "Chosen parameters"): pole area A_pole = 20 cm^2 per air gap,
/// magnets as thick as 6 mm of air (R_PM = 3 k2 x0 / 2), 440 turns per coil, nominal air gap 4 mm.
/// The defaults are derived from one another for these numbers: change R_PM and Theta_PM with x0,
/// k2 or w.
struct ActuatorParameters {
  /// Reluctance of an air gap per unit length 1/(mu0 A_pole), A_pole = 20 cm^2 [1/(H m)].
  double k2 = 1.0 / (kMu0 * 2.0e-3);
  double k1 = 0.5 * k2;             ///< force per squared flux of one gap 1/(2 mu0 A_pole) [N/Wb^2]
  double w = 440.0;                 ///< turns of each control coil [-]
  double x0 = 4.0e-3;               ///< nominal air gap [m]
  double R_PM = 1.5 * k2 * 4.0e-3;  ///< reluctance of the permanent magnets [1/H]
  /// Magnetomotive force of the permanent magnets [A]: chosen so that k_i(0, 0) = 190 N/A,
  /// Theta_PM = 190 N/A * k2 (2 R_PM + k2 x0) x0 / (4 k1 w) (about 5498 A, 12.5 A of coil current).
  double Theta_PM = 190.0 * k2 * (2.0 * R_PM + k2 * x0) * x0 / (4.0 * k1 * w);
  double i_max = 5.0;      ///< current limit |i| <= i_max [A] [T 3.3]
  double x_max = 1.0e-3;   ///< stroke limit |x| <= x_max [m] (the stops), 0 < x_max < x0 [T 3.3]
  double k_i_lin = 190.0;  ///< gain of the current map (AB5), |F|_max / |i|_max [N/A] [T 3.4]
};

/// Throws ModelError "<who>: <quantity> must be ..., got ..." for inadmissible parameters.
void validate(const ActuatorParameters& p, const std::string& who);

/// Delta(x) = (2 R_PM + k2 x0) x0 - k2 x^2 of (AB2), (AB3) [m/H].
double actuator_delta(const ActuatorParameters& p, double x);
/// (AB2) force-current coefficient k_i(i, x) [N/A].
double actuator_k_i(const ActuatorParameters& p, double i, double x);
/// (AB3) negative stiffness k_x(i, x) [N/m] (> 0: the force grows with x).
double actuator_k_x(const ActuatorParameters& p, double i, double x);
/// (AB1) actuator force F(i, x) [N] for the current i [A] (not limited here) at x [m], |x| < x0.
double actuator_force(const ActuatorParameters& p, double i, double x);
/// (AB7) potential of the zero-current force, F(0, x) = -dV_PM/dx [J]; V_PM(0) = 0.
double actuator_potential(const ActuatorParameters& p, double x);

/// Exact inverse of (AB1): the current that produces the force F [N] at x [m] (the root of the
/// quadratic F = beta x i^2 + k_i(0, x) i + alpha x continuous with F / k_i at x = 0). Where no
/// current produces F (beyond the peak force at this x), returns the current of the peak and sets
/// *reachable = false (if given).
double actuator_current(const ActuatorParameters& p, double F, double x, bool* reachable = nullptr);

/// (AB5), (AB6): the current-command map of [T 3.3] with the compensation i_c as the polynomial
/// surface of [T 2.79]. Coefficients a..l in SI units (i_c [A] for F [N], x [m]).
struct CurrentMap {
  double k_i_lin = 190.0;                  ///< [N/A]
  std::array<double, 12> coefficients{};   ///< a, b, c, d, e, f, g, h, i, j, k, l of (AB6)
  /// (AB6) compensating current i_c(F, x) [A].
  double compensation(double F, double x) const;
  /// (AB5) current command i(F, x) [A] for the desired actuator force F [N] at x [m].
  double current(double F, double x) const { return F / k_i_lin + compensation(F, x); }
};

/// A least-squares fit of the map to the force law, and how well it inverts it.
struct CurrentMapFit {
  CurrentMap map;
  double F_range = 0.0;          ///< fitted over |F| <= F_range [N]
  double x_range = 0.0;          ///< and |x| <= x_range [m]
  int points = 0;                ///< grid points used (reachable ones)
  int unreachable = 0;           ///< grid points no current reaches (left out)
  double rms_current_error = 0.0;  ///< of map.current against the exact inverse [A]
  double max_current_error = 0.0;  ///< [A]
  double max_force_error = 0.0;    ///< max |F(map.current(F, x), x) - F| over the grid [N]
};

/// Fits the 12 coefficients of (AB6) by linear least squares (Eigen, scaled variables, column-
/// pivoting QR) to i_c = actuator_current(F, x) - F / k_i,lin on an n x n grid over |F| <= F_range,
/// |x| <= x_range (x_range <= 0: p.x_max). Throws ModelError for bad ranges or n < 4.
CurrentMapFit fit_current_map(const ActuatorParameters& p, double F_range = 950.0,
                              double x_range = 0.0, int n = 41);

/// Electromagnetic actuator force element, (AB1)-(AB4), acting along the x axis of the stator
/// frame: with e = R_stator e_x (world) and
///   x = e . (r_armature - r_stator) - s0,
/// it adds +F e at the armature frame and -F e at the stator frame (the armature frame lies on the
/// axis through the stator frame, e.g. by a prismatic joint, so the pair has no moment). The
/// current command is the value of signal `current_signal` [A]; the force law is evaluated at x
/// limited to |x| <= x0 (beyond it the air gap would be closed: the stops prevent that).
///
/// Output columns ("load washer" measurements for a Sensor of kind kElementOutput):
///   0 i_cmd [A], 1 i [A] (saturated, AB4), 2 x [m], 3 F [N],
///   4 saturated (1 when |i_cmd| > i_max, else 0),
///   5 at stroke limit (1 when |x| >= x_max - 1e-6 m).
/// The counts of saturated / stroke-limited rows are sums of columns 4 and 5.
class Actuator : public ForceElement {
 public:
  enum Column { kCurrentCommand, kCurrent, kDisplacement, kForce, kSaturated, kStrokeLimit };
  /// Flag tolerance of column 5: within this distance of the stop counts as at the stop [m].
  static constexpr double kStrokeFlagTolerance = 1e-6;

  Actuator(std::string name, int stator_frame, int armature_frame, int current_signal, double s0,
           const ActuatorParameters& parameters);
  std::string name() const override { return name_; }
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override;
  void validate(const Model& model) const override;
  /// The stator and armature frames (ForceElement::frames_read, decision 0005).
  bool frames_read(std::vector<int>& frames) const override {
    frames.push_back(stator_frame_);
    frames.push_back(armature_frame_);
    return true;
  }
  std::vector<std::string> output_labels() const override;
  void output(const Model& model, const Data& data, double* values) const override;

  const ActuatorParameters& parameters() const { return p_; }
  int stator_frame() const { return stator_frame_; }      ///< Model::frames index
  int armature_frame() const { return armature_frame_; }  ///< Model::frames index
  /// Actuator displacement x [m] at the state of `data` (after the frames are evaluated).
  double displacement(const Data& data) const;

 private:
  std::string name_;
  int stator_frame_, armature_frame_, current_signal_;
  double s0_;
  ActuatorParameters p_;
};

}  // namespace rubsim
