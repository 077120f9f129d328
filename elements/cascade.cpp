#include "elements/cascade.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

#include "base/format.h"
#include "engine/model_builder.h"

namespace rubsim::control {

std::array<PidGains, 2> pid_gains_table_2_3() {
  std::array<PidGains, 2> g{};
  g[0].K_P = 600e3;   // 600 N/mm
  g[0].K_I = 1000e3;  // 1000 N/(mm s)
  g[0].K_D = 1.2e3;   // 1.2 N s/mm
  g[1].K_P = 1200e3;
  g[1].K_I = 1000e3;
  g[1].K_D = 2.4e3;
  return g;
}

namespace {

void validate_model(const BearingModel& m, const std::string& who) {
  auto fail = [&](const std::string& what) {
    throw std::invalid_argument(who + ": bearing model: " + what);
  };
  if (!m.M.allFinite() || !m.D.allFinite() || !m.C.allFinite() || !m.J.allFinite())
    fail("M, D, C, J must be finite");
  if (!(m.M.determinant() > 0.0) || !(m.M(0, 0) > 0.0))
    fail("mass matrix M must be positive definite");
  if (!(std::abs(m.J.determinant()) > 1e-12)) fail("Jacobian J must be invertible");
  if (!(m.k_i_lin > 0.0)) fail("k_i_lin must be > 0 N/A, got " + num(m.k_i_lin));
  if (!(m.i_max > 0.0)) fail("i_max must be > 0 A, got " + num(m.i_max));
  if (!(m.stroke > 0.0)) fail("stroke must be > 0 m, got " + num(m.stroke));
}

}  // namespace

CascadeController::CascadeController(CascadeOptions options) : o_(std::move(options)) {
  const std::string who = "controller '" + o_.name + "'";
  if (!(o_.T_c > 0.0))
    throw std::invalid_argument(who + ": T_c must be > 0 s, got " + num(o_.T_c) + " s");
  validate_model(o_.model, who);
  if (o_.disturbance_feedforward && o_.law != ActuatorLaw::kFeedbackLinearisation)
    throw std::invalid_argument(who + ": disturbance_feedforward (C8a) needs feedback linearisation");
  control::validate(o_.trajectory, who);
  if (o_.orbit_filter == OrbitFilter::kSynchronous) control::validate(o_.synchronous_filter, who);
  control::validate(o_.estimator, who);
  for (size_t j = 0; j < 2; ++j) {
    o_.pid[j].T_c = o_.T_c;
    rubsim::validate(o_.pid[j], (who + " PID " + (j == 0 ? "60" : "61")).c_str());
    const std::string actuator = std::string("actuator ") + (j == 0 ? "60" : "61");
    try {
      gains_[j] = pd_gains(o_.poles[j], o_.T_c, o_.gain_design);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(who + ": " + actuator + ": " + e.what());
    }
    try {  // (C9a)
      contact_gains_[j] =
          o_.contact_gains ? pd_gains(o_.contact_poles[j], o_.T_c, o_.gain_design) : gains_[j];
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(who + ": " + actuator + ": contact_poles: " + e.what());
    }
  }
  J_inv_ = o_.model.J.inverse();
  // (C21a) static compliance of the closed actuator loop seen at the ring: a ring force F loads
  // the actuator coordinates with J^T F, which the loop balances with the stiffness K_q
  // (feedback linearisation cancels the model and leaves M diag(k0), k0 of the contact loop
  // (C9a) where (C21a) acts; the PID adds diag(K_P) to the membranes C; its integral part is held
  // in contact), so the ring yields J K_q^-1 J^T F.
  Eigen::Matrix2d K_q = o_.model.C;
  if (o_.law == ActuatorLaw::kFeedbackLinearisation)
    K_q = o_.model.M * Eigen::Vector2d(contact_gains_[0].k0, contact_gains_[1].k0).asDiagonal();
  else
    for (int j = 0; j < 2; ++j) K_q(j, j) += o_.pid[static_cast<size_t>(j)].K_P;
  // A loop without static stiffness (a PID with K_P = 0 on a model without membranes) has no
  // finite yield to compensate: (C21a) then acts as if off.
  const bool invertible = std::abs(K_q.determinant()) > 1e-12 * K_q.squaredNorm();
  yield_compliance_ = invertible
                          ? Eigen::Matrix2d(o_.model.J * K_q.inverse() * o_.model.J.transpose())
                          : Eigen::Matrix2d::Zero();
  // (C8a) cancels the (estimated) ring force: no static yield to compensate.
  if (o_.disturbance_feedforward) yield_compliance_.setZero();
}

std::unique_ptr<ControllerState> CascadeController::make_state() const {
  return std::make_unique<CascadeState>();
}

void CascadeController::validate(const Model& model, int ny, int nu, double period) const {
  (void)model;
  const std::string who = "controller '" + o_.name + "'";
  if (ny != CascadeInput::kCount)
    throw ModelError(who + ": needs " + std::to_string(CascadeInput::kCount) +
                     " sensors (rotor y, z, ring y, z, x60, x61, F60, F61, shaft speed), got " +
                     std::to_string(ny));
  if (nu != CascadeOutput::kCount)
    throw ModelError(who + ": needs 2 output signals (i60, i61), got " + std::to_string(nu));
  if (std::abs(period - o_.T_c) > 1e-9 * o_.T_c)
    throw ModelError(who + ": period " + std::to_string(period) +
                     " s differs from options T_c = " + num(o_.T_c) + " s");
}

void CascadeController::sample(double t, const double* y, int ny, double* u, int nu,
                               ControllerState& state) const {
  (void)ny;
  (void)nu;
  auto& s = static_cast<CascadeState&>(state);
  const BearingModel& m = o_.model;
  const double T = o_.T_c;
  using In = CascadeInput;
  // 1. Actuator coordinates and (C12).
  const Eigen::Vector2d r_r(y[In::kRotorY], y[In::kRotorZ]), r_a(y[In::kRingY], y[In::kRingZ]);
  const Eigen::Vector2d q = o_.coordinates == ActuatorCoordinates::kFromRing
                                ? m.actuator_coordinates(r_a)
                                : Eigen::Vector2d(y[In::kX60], y[In::kX61]);
  s.qd = s.started ? Eigen::Vector2d((q - s.q) / T) : Eigen::Vector2d::Zero();  // (C12)
  s.q = q;
  s.started = true;
  s.Omega = y[In::kShaftSpeed];
  s.r_measured = r_r.norm();

  // 2. (C26) the synchronous component of the orbit, then the target trajectory (C15)-(C22), or
  // the prescribed target.
  const bool filtered = o_.orbit_filter == OrbitFilter::kSynchronous;
  if (filtered) synchronous_filter_update(o_.synchronous_filter, T, r_r, s.Omega, s.orbit_filter);
  if (o_.prescribed_target) {
    s.target = o_.prescribed_target(t);
  } else {
    TrajectoryMeasurement meas;
    meas.r_r = filtered ? s.orbit_filter.r_1x : r_r;
    meas.r_a = r_a;
    meas.Omega = s.Omega;
    if (s.estimator.valid) meas.r_yield = yield_compliance_ * s.estimator.F_c;  // (C21a)
    trajectory_update(o_.trajectory, T, t, meas, s.trajectory, s.target);
    if (s.trajectory.clamped_gap) ++s.gap_clamp_samples;
  }

  // 3. (C23) actuator target, clamped to the stroke.
  s.q_d = m.actuator_coordinates(s.target.r);
  s.qd_d = J_inv_ * s.target.v;
  s.qdd_d = J_inv_ * s.target.a;
  for (int j = 0; j < 2; ++j) {
    const size_t k = static_cast<size_t>(j);
    s.stroke_clamped[k] = std::abs(s.q_d(j)) > m.stroke;
    if (s.stroke_clamped[k]) {
      s.q_d(j) = std::copysign(m.stroke, s.q_d(j));
      s.qd_d(j) = 0.0;
      s.qdd_d(j) = 0.0;
    }
  }
  if (s.stroke_clamped[0] || s.stroke_clamped[1]) ++s.stroke_clamp_samples;

  // 4. Actuator forces.
  if (o_.law == ActuatorLaw::kFeedbackLinearisation) {
    const bool in_contact = !o_.prescribed_target && s.trajectory.phase == Phase::kContact;
    s.F = feedback_linearisation(m, in_contact ? contact_gains_ : gains_, q, s.qd, s.q_d, s.qd_d,
                                 s.qdd_d,
                                 o_.acceleration_feedforward);
    if (o_.disturbance_feedforward && s.estimator.valid)
      s.F.noalias() -= m.J.transpose() * s.estimator.F_c;  // (C8a)
  } else {
    const bool in_contact = !o_.prescribed_target && s.trajectory.phase == Phase::kContact;
    for (int j = 0; j < 2; ++j)
      s.F(j) =
          pid_update(o_.pid[static_cast<size_t>(j)], s.q_d(j), q(j), s.pid[static_cast<size_t>(j)],
                     in_contact);  // (C13)
  }

  // 5. (C14) current commands.
  const CurrentCommand cmd = current_command(m, o_.current_compensation, s.F, q);
  s.i = cmd.i;
  s.saturated = cmd.saturated;
  for (size_t j = 0; j < 2; ++j)
    if (s.saturated[j]) ++s.saturated_samples[j];
  u[CascadeOutput::kI60] = s.i(0);
  u[CascadeOutput::kI61] = s.i(1);

  // 6. (C24), (C25) contact-force estimate.
  estimate_contact_force(m, o_.estimator, T, q, Eigen::Vector2d(y[In::kF60], y[In::kF61]),
                         s.estimator);
  ++s.samples;
}

std::vector<std::string> CascadeController::output_labels() const {
  std::vector<std::string> labels{"phase [-]",
                                  "active [-]",
                                  "r_r [m]",
                                  "r_N [m]",
                                  "r_Nd [m]",
                                  "r_a,d y [m]",
                                  "r_a,d z [m]",
                                  "x60_d [m]",
                                  "x61_d [m]",
                                  "e60 [m]",
                                  "e61 [m]",
                                  "F_c,y est [N]",
                                  "F_c,z est [N]",
                                  "|F_c| est [N]",
                                  "F60 cmd [N]",
                                  "F61 cmd [N]",
                                  "i60 [A]",
                                  "i61 [A]",
                                  "sat60 [-]",
                                  "sat61 [-]",
                                  "gap clamp [-]",
                                  "stroke clamp [-]",
                                  "orbit rate [rad/s]",
                                  "Omega [rad/s]"};
  // (C26): r_r above is then |r_1x|; the measured deflection and r_1x follow.
  if (o_.orbit_filter == OrbitFilter::kSynchronous)
    labels.insert(labels.end(), {"|r_r| measured [m]", "r_1x y [m]", "r_1x z [m]"});
  return labels;
}

std::string CascadeController::summary(const ControllerState& state) const {
  const auto& s = static_cast<const CascadeState&>(state);
  const TrajectoryState& tr = s.trajectory;
  auto time = [](double t) { return std::isnan(t) ? std::string("never") : std::to_string(t) + " s"; };
  std::string out = "controller '" + o_.name + "': " + std::to_string(tr.activations) +
                    " activation(s), last on " + time(tr.t_on) + ", last off " + time(tr.t_off) +
                    ", phase at the end " + to_string(tr.phase) + "\n";
  out += "  samples " + std::to_string(s.samples) + ": current limit 60/61 " +
         std::to_string(s.saturated_samples[0]) + "/" + std::to_string(s.saturated_samples[1]) +
         ", stroke clamp " + std::to_string(s.stroke_clamp_samples) + ", gap clamp " +
         std::to_string(s.gap_clamp_samples) + "\n";
  return out;
}

void CascadeController::output(const ControllerState& state, double* v) const {
  const auto& s = static_cast<const CascadeState&>(state);
  const TrajectoryState& tr = s.trajectory;
  const bool prescribed = static_cast<bool>(o_.prescribed_target);
  v[0] = static_cast<double>(static_cast<int>(tr.phase));
  v[1] = prescribed || tr.phase != Phase::kInactive ? 1.0 : 0.0;
  v[2] = tr.r;
  v[3] = tr.r_N;
  v[4] = tr.r_Nd;
  v[5] = s.target.r(0);
  v[6] = s.target.r(1);
  v[7] = s.q_d(0);
  v[8] = s.q_d(1);
  v[9] = s.q_d(0) - s.q(0);
  v[10] = s.q_d(1) - s.q(1);
  v[11] = s.estimator.F_c(0);
  v[12] = s.estimator.F_c(1);
  v[13] = s.estimator.F_c.norm();
  v[14] = s.F(0);
  v[15] = s.F(1);
  v[16] = s.i(0);
  v[17] = s.i(1);
  v[18] = s.saturated[0] ? 1.0 : 0.0;
  v[19] = s.saturated[1] ? 1.0 : 0.0;
  v[20] = tr.clamped_gap ? 1.0 : 0.0;
  v[21] = s.stroke_clamped[0] || s.stroke_clamped[1] ? 1.0 : 0.0;
  v[22] = tr.phi_dot;
  v[23] = s.Omega;
  if (o_.orbit_filter == OrbitFilter::kSynchronous) {
    v[24] = s.r_measured;
    v[25] = s.orbit_filter.r_1x(0);
    v[26] = s.orbit_filter.r_1x(1);
  }
}

}  // namespace rubsim::control
