// Electromagnetic actuator: force law (AB1)-(AB4), its exact inverse, the current-command map
// (AB5), (AB6) and its least-squares fit, and the force element (docs/active-bearing.md).
#include "elements/actuator.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "base/format.h"
#include "engine/data.h"
#include "engine/element.h"
#include "engine/model_builder.h"

namespace rubsim {

namespace {


void require_positive(double v, const std::string& who, const std::string& quantity,
                      const std::string& unit) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw ModelError(who + ": " + quantity + " must be > 0 " + unit + ", got " + num(v) + " " +
                     unit);
}

// The three coefficients of F = beta x i^2 + k i + alpha x at x (AB1)-(AB3), k_mu = 1.
struct QuadraticLaw {
  double k = 0.0;      // k_i(., x) [N/A]
  double alpha = 0.0;  // k_x(0, x) [N/m]
  double beta = 0.0;   // (k_x(i, x) - k_x(0, x)) / i^2 [N/(m A^2)]
};

QuadraticLaw quadratic_law(const ActuatorParameters& p, double x) {
  const double Delta = actuator_delta(p, x);
  const double s = 2.0 * p.R_PM + p.k2 * p.x0;
  const double den = p.k2 * Delta * Delta;
  QuadraticLaw q;
  q.k = 4.0 * p.k1 * p.w * p.Theta_PM * (s * p.x0 + p.k2 * x * x) / den;  // (AB2)
  q.alpha = 4.0 * p.k1 * p.Theta_PM * p.Theta_PM * p.k2 * p.x0 / den;     // (AB3), i = 0
  q.beta = 4.0 * p.k1 * p.w * p.w * s / den;                              // (AB3), i^2 part
  return q;
}

}  // namespace

void validate(const ActuatorParameters& p, const std::string& who) {
  require_positive(p.k1, who, "force coefficient k1", "N/Wb^2");
  require_positive(p.k2, who, "reluctance coefficient k2", "1/(H m)");
  require_positive(p.w, who, "coil turns w", "");
  require_positive(p.x0, who, "air gap x0", "m");
  if (!(p.R_PM >= 0.0) || !std::isfinite(p.R_PM))
    throw ModelError(who + ": magnet reluctance R_PM must be >= 0 1/H, got " + num(p.R_PM) +
                     " 1/H");
  if (!(p.Theta_PM >= 0.0) || !std::isfinite(p.Theta_PM))
    throw ModelError(who + ": magnetomotive force Theta_PM must be >= 0 A, got " + num(p.Theta_PM) +
                     " A");
  require_positive(p.i_max, who, "current limit i_max", "A");
  require_positive(p.x_max, who, "stroke limit x_max", "m");
  if (!(p.x_max < p.x0))
    throw ModelError(who + ": stroke limit x_max must be < the air gap x0 = " + num(p.x0) +
                     " m, got " + num(p.x_max) + " m");
  require_positive(p.k_i_lin, who, "linear current gain k_i_lin", "N/A");
}

double actuator_delta(const ActuatorParameters& p, double x) {
  return (2.0 * p.R_PM + p.k2 * p.x0) * p.x0 - p.k2 * x * x;
}

double actuator_k_i(const ActuatorParameters& p, double i, double x) {
  (void)i;  // k_mu = 1: k_i depends on x only
  return quadratic_law(p, x).k;
}

double actuator_k_x(const ActuatorParameters& p, double i, double x) {
  const QuadraticLaw q = quadratic_law(p, x);
  return q.alpha + q.beta * i * i;
}

double actuator_force(const ActuatorParameters& p, double i, double x) {
  const QuadraticLaw q = quadratic_law(p, x);
  return q.k * i + (q.alpha + q.beta * i * i) * x;  // (AB1)
}

double actuator_potential(const ActuatorParameters& p, double x) {
  return 2.0 * p.k1 * p.Theta_PM * p.Theta_PM * p.x0 / p.k2 *
         (1.0 / actuator_delta(p, 0.0) - 1.0 / actuator_delta(p, x));  // (AB7)
}

double actuator_current(const ActuatorParameters& p, double F, double x, bool* reachable) {
  const QuadraticLaw q = quadratic_law(p, x);
  const double r = F - q.alpha * x;
  const double disc = q.k * q.k + 4.0 * q.beta * x * r;
  if (reachable) *reachable = disc >= 0.0;
  if (disc < 0.0) return -q.k / (2.0 * q.beta * x);  // the current of the peak force at this x
  return 2.0 * r / (q.k + std::sqrt(disc));          // root continuous with r / k at x = 0
}

double CurrentMap::compensation(double F, double x) const {
  const auto& c = coefficients;
  const double p0 = c[0] + x * (c[1] + x * (c[2] + x * c[3]));
  const double p1 = c[4] + x * (c[5] + x * (c[6] + x * c[7]));
  const double p2 = c[8] + x * (c[9] + x * (c[10] + x * c[11]));
  return p0 + F * (p1 + F * p2);  // (AB6)
}

CurrentMapFit fit_current_map(const ActuatorParameters& p, double F_range, double x_range, int n) {
  validate(p, "current map");
  if (x_range <= 0.0) x_range = p.x_max;
  if (!(F_range > 0.0) || !std::isfinite(F_range))
    throw ModelError("current map: force range must be > 0 N, got " + num(F_range) + " N");
  if (!(x_range < p.x0))
    throw ModelError("current map: displacement range must be < x0 = " + num(p.x0) + " m, got " +
                     num(x_range) + " m");
  if (n < 4) throw ModelError("current map: grid size must be >= 4, got " + std::to_string(n));
  // Sample the exact inverse on the grid (scaled variables phi = F / F_range, xi = x / x_range).
  std::vector<double> phi, xi, ic, i_exact;
  int unreachable = 0;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const double f = -1.0 + 2.0 * a / (n - 1), s = -1.0 + 2.0 * b / (n - 1);
      bool ok = true;
      const double i = actuator_current(p, f * F_range, s * x_range, &ok);
      if (!ok) {
        ++unreachable;
        continue;
      }
      phi.push_back(f);
      xi.push_back(s);
      i_exact.push_back(i);
      ic.push_back(i - f * F_range / p.k_i_lin);
    }
  }
  const int m = static_cast<int>(ic.size());
  if (m < 12) throw ModelError("current map: fewer than 12 reachable grid points");
  Eigen::MatrixXd A(m, 12);
  Eigen::VectorXd y(m);
  for (int r = 0; r < m; ++r) {
    const size_t k = static_cast<size_t>(r);
    for (int e = 0; e < 3; ++e)
      for (int d = 0; d < 4; ++d) A(r, 4 * e + d) = std::pow(phi[k], e) * std::pow(xi[k], d);
    y(r) = ic[k];
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(y);
  CurrentMapFit fit;
  fit.map.k_i_lin = p.k_i_lin;
  for (int e = 0; e < 3; ++e)
    for (int d = 0; d < 4; ++d)
      fit.map.coefficients[static_cast<size_t>(4 * e + d)] =
          c(4 * e + d) / (std::pow(F_range, e) * std::pow(x_range, d));
  fit.F_range = F_range;
  fit.x_range = x_range;
  fit.points = m;
  fit.unreachable = unreachable;
  double sum2 = 0.0;
  for (int r = 0; r < m; ++r) {
    const size_t k = static_cast<size_t>(r);
    const double F = phi[k] * F_range, x = xi[k] * x_range;
    const double i = fit.map.current(F, x);
    const double di = std::abs(i - i_exact[k]);
    sum2 += di * di;
    fit.max_current_error = std::max(fit.max_current_error, di);
    fit.max_force_error = std::max(fit.max_force_error, std::abs(actuator_force(p, i, x) - F));
  }
  fit.rms_current_error = std::sqrt(sum2 / m);
  return fit;
}

Actuator::Actuator(std::string name, int stator_frame, int armature_frame, int current_signal,
                   double s0, const ActuatorParameters& parameters)
    : name_(std::move(name)),
      stator_frame_(stator_frame),
      armature_frame_(armature_frame),
      current_signal_(current_signal),
      s0_(s0),
      p_(parameters) {}

double Actuator::displacement(const Data& data) const {
  const FrameState& S = data.frames[static_cast<size_t>(stator_frame_)];
  const FrameState& A = data.frames[static_cast<size_t>(armature_frame_)];
  return S.R.col(0).dot(A.r - S.r) - s0_;
}

void Actuator::add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const {
  (void)model;
  const FrameState& S = data.frames[static_cast<size_t>(stator_frame_)];
  const FrameState& A = data.frames[static_cast<size_t>(armature_frame_)];
  const Eigen::Vector3d e = S.R.col(0);
  const double x = std::clamp(e.dot(A.r - S.r) - s0_, -p_.x0, p_.x0);
  const double i = std::clamp(data.signals(current_signal_), -p_.i_max, p_.i_max);  // (AB4)
  const double F = actuator_force(p_, i, x);                                        // (AB1)
  add_frame_wrench(A, F * e, Eigen::Vector3d::Zero(), h);
  add_frame_wrench(S, -F * e, Eigen::Vector3d::Zero(), h);
}

void Actuator::validate(const Model& model) const {
  const std::string who = "actuator '" + name_ + "'";
  const int nf = static_cast<int>(model.frames.size());
  if (stator_frame_ < 0 || stator_frame_ >= nf)
    throw ModelError(who + ": stator frame index " + std::to_string(stator_frame_) +
                     " does not name a frame");
  if (armature_frame_ < 0 || armature_frame_ >= nf)
    throw ModelError(who + ": armature frame index " + std::to_string(armature_frame_) +
                     " does not name a frame");
  if (model.frames[static_cast<size_t>(stator_frame_)].body ==
      model.frames[static_cast<size_t>(armature_frame_)].body)
    throw ModelError(who + ": stator and armature frames are on the same body");
  if (current_signal_ < 0 || current_signal_ >= static_cast<int>(model.signals.size()))
    throw ModelError(who + ": current signal index " + std::to_string(current_signal_) +
                     " does not name a signal");
  if (!(s0_ >= 0.0) || !std::isfinite(s0_))
    throw ModelError(who + ": nominal length s0 must be >= 0 m, got " + num(s0_) + " m");
  rubsim::validate(p_, who);
}

std::vector<std::string> Actuator::output_labels() const {
  return {"current command i_cmd [A]", "current i [A]",      "displacement x [m]", "force F [N]",
          "current saturated [-]",     "at stroke limit [-]"};
}

void Actuator::output(const Model& model, const Data& data, double* values) const {
  (void)model;
  const double i_cmd = data.signals(current_signal_);
  const double i = std::clamp(i_cmd, -p_.i_max, p_.i_max);
  const double x_true = displacement(data);
  const double x = std::clamp(x_true, -p_.x0, p_.x0);
  values[kCurrentCommand] = i_cmd;
  values[kCurrent] = i;
  values[kDisplacement] = x_true;
  values[kForce] = actuator_force(p_, i, x);
  values[kSaturated] = std::abs(i_cmd) > p_.i_max ? 1.0 : 0.0;
  values[kStrokeLimit] = std::abs(x_true) >= p_.x_max - kStrokeFlagTolerance ? 1.0 : 0.0;
}

}  // namespace rubsim
