// The linkage of the active auxiliary bearing (elements/active_bearing.h) in the engine: layout
// [T Table A.1], closed-form kinematics (AB9, AB10) against the engine's joints, the linearised
// model (AB11) [T 2.67] against simulations of the same engine model (finite-difference J, static
// equilibria, free vibration frequencies and decay), energy conservation, closed-loop joints,
// stroke stops and saturation in the engine, the load-washer sensor, and parameter errors.
#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <memory>
#include <sstream>
#include <vector>

#include "elements/active_bearing.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/elements/active_bearing_tolerances.h"

using namespace rubsim;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Small numbers in failure messages (Catch prints doubles in fixed notation).
std::string sci(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(3) << v;
  return s.str();
}

struct Rig {
  Model model;
  ActiveBearing ab;
};

Rig rig(const ActiveBearingParameters& p,
        IntegratorKind integrator = IntegratorKind::kMoreauJeanTheta, double dt = 1e-4) {
  ModelBuilder b;
  b.options().dt = dt;
  b.options().integrator = integrator;
  b.options().output_interval = 0.0;
  Rig r;
  r.ab = add_active_bearing(b, p);
  r.model = b.build();
  return r;
}

/// The linkage without friction, actuators or stops: membranes only.
ActiveBearingParameters membranes_only() {
  ActiveBearingParameters p;
  p.name = "ab";
  p.actuators = false;
  p.stroke_stops = false;
  p.d_A = p.d_C = 0.0;
  return p;
}

/// Heavy joint friction so that static equilibria are reached within 0.5 s (both modes damped
/// to more than 60 1/s).
ActiveBearingParameters settling(const Eigen::Vector2d& i) {
  ActiveBearingParameters p;
  p.name = "ab";
  p.d_A = 100.0;
  p.d_C = 50.0;
  p.i_initial = i;
  return p;
}

struct Rest {
  Eigen::Vector2d x, r, F;  // actuator coordinates, ring centre - M0, actuator forces
  double speed = 0.0;       // |u|_inf at the end
  double max_violation = 0.0;
  long nonconverged = 0;
};

Rest settle(const ActiveBearingParameters& p, double t_end = 0.5) {
  const Rig r = rig(p);
  Data data = make_data(r.model);
  const long steps = std::lround(t_end / r.model.options.dt);
  for (long k = 0; k < steps; ++k) step(r.model, data);
  evaluate_frames(r.model, data);
  Rest rest;
  rest.x = actuator_coordinates(r.model, data, r.ab);
  rest.r = ring_centre(r.model, data, r.ab) - p.centre;
  for (int k = 0; k < 2; ++k) {
    double out[6];
    r.model.force_elements[static_cast<size_t>(r.ab.actuator[static_cast<size_t>(k)])]->output(
        r.model, data, out);
    rest.F(k) = out[Actuator::kForce];
  }
  rest.speed = data.u.cwiseAbs().maxCoeff();
  rest.max_violation = data.run_stats.max_joint_violation;
  rest.nonconverged = data.run_stats.nonconverged_steps;
  return rest;
}

double modal_frequency_from_crossings(const std::vector<double>& t,
                                      const std::vector<double>& eta) {
  std::vector<double> crossings;
  for (size_t k = 1; k < eta.size(); ++k)
    if ((eta[k - 1] < 0.0) != (eta[k] < 0.0))
      crossings.push_back(t[k - 1] + (t[k] - t[k - 1]) * eta[k - 1] / (eta[k - 1] - eta[k]));
  REQUIRE(crossings.size() >= 4);
  return 0.5 * static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
}

}  // namespace

TEST_CASE("active bearing layout [T Fig. 2.3, Table A.1]", "[elements][active_bearing]") {
  const ActiveBearingParameters p;
  const LinkageGeometry g = linkage_geometry(p);
  CHECK((g.A - g.M0).norm() == Approx(0.283));
  CHECK((g.B - g.M0).norm() == Approx(0.283));
  CHECK((g.B - g.A).norm() == Approx(0.4065));
  CAPTURE(g.alpha0 * 180.0 / kPi);
  CHECK(std::abs(g.alpha0 * 180.0 / kPi - 90.0) < 2.0);  // "approx. 90 deg"
  CHECK((g.C0 - g.M0).norm() == Approx(p.CM));
  CHECK((g.C0 - g.A).norm() == Approx(p.b0 - p.CM));
  CHECK(g.A.y() < g.M0.y());  // orientation 0: the actuators below the ring
  CHECK(g.A.x() < g.B.x());   // 60 on the left, 61 on the right
}

TEST_CASE("active bearing kinematics: forward(inverse(r)) = r over the 1 mm range",
          "[elements][active_bearing]") {
  ActiveBearingParameters p;
  for (int layout = 0; layout < 2; ++layout) {
    if (layout == 1) {
      p.centre = Eigen::Vector2d(0.4, -0.1);
      p.orientation = 0.7;
    }
    double worst = 0.0, worst_x = 0.0;
    for (double rx = -1e-3; rx <= 1e-3 + 1e-12; rx += 1e-4)
      for (double ry = -1e-3; ry <= 1e-3 + 1e-12; ry += 1e-4) {
        const Eigen::Vector2d r(rx, ry);
        if (r.norm() > 1e-3 + 1e-12) continue;
        worst = std::max(worst, (forward_kinematics(p, inverse_kinematics(p, r)) - r).norm());
        const Eigen::Vector2d x = r;  // also actuator coordinates over the stroke
        worst_x = std::max(worst_x, (inverse_kinematics(p, forward_kinematics(p, x)) - x).norm());
      }
    CAPTURE(layout, sci(worst), sci(worst_x));
    CHECK(worst <= tol::kKinematicsRoundTrip);
    CHECK(worst_x <= tol::kKinematicsRoundTrip);
  }
  CHECK(forward_kinematics(p, Eigen::Vector2d::Zero()).norm() <= tol::kKinematicsRoundTrip);
}

TEST_CASE("active bearing kinematics: the closed form closes the engine's joints",
          "[elements][active_bearing]") {
  for (const Eigen::Vector2d& x : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(8e-4, -3e-4),
                                   Eigen::Vector2d(-1e-3, 1e-3), Eigen::Vector2d(-6e-4, -9e-4)}) {
    ActiveBearingParameters p;
    p.x_initial = x;
    p.orientation = 0.3;
    const Rig r = rig(p);
    Data data = make_data(r.model);
    Eigen::VectorXd g = Eigen::VectorXd::Zero(r.model.n_rows);
    constraint_positions(r.model, data, g);
    double worst = 0.0;
    for (size_t j = 0; j < r.model.joints.size(); ++j)
      for (int k = 0; k < r.model.joint_rows[j]; ++k)
        worst = std::max(worst, std::abs(g(r.model.joint_row[j] + k)));
    CAPTURE(x.transpose(), sci(worst), sci((actuator_coordinates(r.model, data, r.ab) - x).norm()),
            sci((ring_centre(r.model, data, r.ab) - p.centre - forward_kinematics(p, x)).norm()));
    CHECK(worst <= tol::kKinematicsJointClosure);
    CHECK((actuator_coordinates(r.model, data, r.ab) - x).norm() <= tol::kKinematicsJointClosure);
    CHECK((ring_centre(r.model, data, r.ab) - p.centre - forward_kinematics(p, x)).norm() <=
          tol::kKinematicsJointClosure);
    // the stops: gaps x_max -+ x
    CHECK(g(r.model.contact_row[static_cast<size_t>(r.ab.stop[0])]) ==
          Approx(p.actuator.x_max - x(0)).margin(1e-12));
    CHECK(g(r.model.contact_row[static_cast<size_t>(r.ab.stop[3])]) ==
          Approx(p.actuator.x_max + x(1)).margin(1e-12));
  }
}

TEST_CASE(
    "active bearing model: M_AB from the engine's joint rows equals the closed-form kinematics",
    "[elements][active_bearing]") {
  // Oracle: T = 1/2 q'^T M q' with the body velocities from finite differences of the closed-form
  // poses (AB9), against N from the engine's W_B (AB11).
  const ActiveBearingParameters p;
  const control::BearingModel bm = bearing_model(p);
  const double h = 1e-7;
  Eigen::Matrix<double, 15, 2> Jp;
  for (int k = 0; k < 2; ++k) {
    const LinkagePose a = linkage_pose(p, h * Eigen::Vector2d::Unit(k));
    const LinkagePose b = linkage_pose(p, -h * Eigen::Vector2d::Unit(k));
    const Eigen::Vector3d pa[5] = {a.stator60, a.armature60, a.stator61, a.armature61, a.ring};
    const Eigen::Vector3d pb[5] = {b.stator60, b.armature60, b.stator61, b.armature61, b.ring};
    for (int j = 0; j < 5; ++j) Jp.block<3, 1>(3 * j, k) = (pa[j] - pb[j]) / (2.0 * h);
  }
  Eigen::Matrix<double, 15, 15> Mb = Eigen::Matrix<double, 15, 15>::Zero();
  const double m[5] = {p.m_ActB, p.m_ActT, p.m_ActB, p.m_ActT, p.m_AuxB};
  const double I[5] = {p.I_ActB, p.I_ActT, p.I_ActB, p.I_ActT, p.I_AuxB};
  for (int j = 0; j < 5; ++j) {
    Mb(3 * j, 3 * j) = Mb(3 * j + 1, 3 * j + 1) = m[j];
    Mb(3 * j + 2, 3 * j + 2) = I[j];
  }
  const Eigen::Matrix2d M_kin = Jp.transpose() * Mb * Jp;
  CAPTURE(bm.M, M_kin, sci((bm.M - M_kin).norm() / bm.M.norm()), bm.C, bm.D);
  CHECK((bm.M - M_kin).norm() <= tol::kLinearisedFd * bm.M.norm());
  CHECK((bm.M - bm.M.transpose()).norm() <= tol::kLinearisedFd * bm.M.norm());
  CHECK((bm.D - bm.D.transpose()).norm() <= tol::kLinearisedFd * bm.D.norm());
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(bm.M).eigenvalues().minCoeff() > 0.0);
  CHECK(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(bm.D).eigenvalues().minCoeff() > 0.0);
  // the membranes act along the actuator coordinates: C_AB = diag(c60, c61) without gravity
  CHECK(bm.C(0, 0) == Approx(p.c60).epsilon(tol::kLinearisedFd));
  CHECK(bm.C(1, 1) == Approx(p.c61).epsilon(tol::kLinearisedFd));
  CHECK(std::abs(bm.C(0, 1)) <= tol::kLinearisedFd * p.c60);
  // J from the engine's frame Jacobian against central differences of the forward kinematics
  Eigen::Matrix2d J_fd;
  for (int k = 0; k < 2; ++k)
    J_fd.col(k) = (forward_kinematics(p, h * Eigen::Vector2d::Unit(k)) -
                   forward_kinematics(p, -h * Eigen::Vector2d::Unit(k))) /
                  (2.0 * h);
  CAPTURE(sci((bm.J - J_fd).norm()));
  CHECK((bm.J - J_fd).norm() <= tol::kLinearisedFd);
  CHECK(bm.k_i_lin == 190.0);
  CHECK(bm.i_max == 5.0);
  CHECK(bm.stroke == p.actuator.x_max);
  const Eigen::Vector2d r(2e-4, -1e-4);
  CHECK((bm.ring_centre(bm.actuator_coordinates(r)) - r).norm() <= tol::kKinematicsRoundTrip);
}

TEST_CASE("active bearing: J matches finite differences of the simulated linkage",
          "[elements][active_bearing]") {
  // Static equilibria of the engine's linkage under +-currents on one actuator at a time: the
  // measured ring displacements against the measured actuator displacements.
  const ActiveBearingParameters p;
  const control::BearingModel bm = bearing_model(p);
  const double di = 0.05;  // [A]: about 10 N, x ~ 60 um
  Eigen::Matrix2d dX, dR;
  for (int k = 0; k < 2; ++k) {
    const Rest plus = settle(settling(di * Eigen::Vector2d::Unit(k)));
    const Rest minus = settle(settling(-di * Eigen::Vector2d::Unit(k)));
    CAPTURE(k, sci(plus.speed), sci(minus.speed), sci(plus.max_violation));
    CHECK(plus.speed <= tol::kRestSpeed);
    CHECK(minus.speed <= tol::kRestSpeed);
    CHECK(plus.max_violation <= tol::kLinkageJointDrift);
    CHECK(plus.nonconverged == 0);
    dX.col(k) = plus.x - minus.x;
    dR.col(k) = plus.r - minus.r;
  }
  const Eigen::Matrix2d J_sim = dR * dX.inverse();
  CAPTURE(J_sim, bm.J, dX, sci((J_sim - bm.J).norm() / bm.J.norm()));
  CHECK((J_sim - bm.J).norm() <= tol::kJacobianSimulated * bm.J.norm());
}

TEST_CASE("active bearing: static equilibrium under constant currents",
          "[elements][active_bearing]") {
  const ActiveBearingParameters p;
  const control::BearingModel bm = bearing_model(p);
  const Eigen::Vector2d i(0.1, -0.07);
  const Rest rest = settle(settling(i));
  CHECK(rest.speed <= tol::kRestSpeed);
  // (BM1) at rest: C q = F_act, so r_M = J C^-1 F_act with the measured actuator forces
  const Eigen::Vector2d r_lin = bm.J * bm.C.partialPivLu().solve(rest.F);
  CAPTURE(rest.r.transpose(), r_lin.transpose(), rest.x.transpose(), rest.F.transpose(),
          sci((rest.r - r_lin).norm() / rest.r.norm()), sci(rest.speed));
  CHECK((rest.r - r_lin).norm() <= tol::kStaticLinear * rest.r.norm());
  // and from the currents through the linearised actuator: (C - k_x I) q = k_i,lin i
  const ActuatorParameters& a = p.actuator;
  const Eigen::Matrix2d C_net = bm.C - actuator_k_x(a, 0.0, 0.0) * Eigen::Matrix2d::Identity();
  const Eigen::Vector2d x_lin = C_net.partialPivLu().solve(a.k_i_lin * i);
  CAPTURE(x_lin.transpose(), sci((rest.x - x_lin).norm() / rest.x.norm()),
          sci((rest.r - bm.J * x_lin).norm() / rest.r.norm()));
  CHECK((rest.x - x_lin).norm() <= tol::kStaticLinearActuator * rest.x.norm());
  CHECK((rest.r - bm.J * x_lin).norm() <= tol::kStaticLinearActuator * rest.r.norm());
}

namespace {

/// Free response of the engine's linkage started on mode `mode` of (M_AB, C_AB) with 20 um peak
/// actuator displacement: modal coordinates eta = phi^T M x of the excited and the other mode.
struct FreeResponse {
  std::vector<double> t, eta, other;
  double max_violation = 0.0;
  long nonconverged = 0;
};

FreeResponse free_response(const ActiveBearingParameters& p, const control::BearingModel& bm,
                           int mode, IntegratorKind integrator, int steps) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(bm.C, bm.M);
  const Eigen::Vector2d phi = modes.eigenvectors().col(mode);  // M-orthonormal
  const Eigen::Vector2d psi = modes.eigenvectors().col(1 - mode);
  ActiveBearingParameters q = p;
  q.x_initial = 2e-5 * phi / phi.cwiseAbs().maxCoeff();
  const Rig r = rig(q, integrator);
  Data data = make_data(r.model);
  FreeResponse out;
  for (int k = 0; k < steps; ++k) {
    step(r.model, data);
    const Eigen::Vector2d x = actuator_coordinates(r.model, data, r.ab);
    out.t.push_back(data.t);
    out.eta.push_back(phi.dot(bm.M * x));
    out.other.push_back(psi.dot(bm.M * x));
  }
  out.max_violation = data.run_stats.max_joint_violation;
  out.nonconverged = data.run_stats.nonconverged_steps;
  return out;
}

/// Decay rate sigma of |eta| [1/s]: least-squares line through log |eta| at its peaks.
double decay_rate(const FreeResponse& f) {
  double s1 = 0, st = 0, sy = 0, stt = 0, sty = 0;
  for (size_t k = 1; k + 1 < f.eta.size(); ++k) {
    const double a = std::abs(f.eta[k]);
    if (a >= std::abs(f.eta[k - 1]) && a > std::abs(f.eta[k + 1])) {
      s1 += 1;
      st += f.t[k];
      sy += std::log(a);
      stt += f.t[k] * f.t[k];
      sty += f.t[k] * std::log(a);
    }
  }
  return -(s1 * sty - st * sy) / (s1 * stt - st * st);
}

/// -Re(lambda) of the eigenvalue of (M, D, C) whose frequency is nearest that of `mode`.
double linear_decay_rate(const control::BearingModel& bm, int mode) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(bm.C, bm.M);
  const double w_mode = std::sqrt(modes.eigenvalues()(mode));
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  A.topRightCorner<2, 2>().setIdentity();
  A.bottomLeftCorner<2, 2>() = -bm.M.inverse() * bm.C;
  A.bottomRightCorner<2, 2>() = -bm.M.inverse() * bm.D;
  const Eigen::Vector4cd lambda = Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues();
  double sigma = 0.0, best = 1e300;
  for (int k = 0; k < 4; ++k)
    if (std::abs(std::abs(lambda(k).imag()) - w_mode) < best) {
      best = std::abs(std::abs(lambda(k).imag()) - w_mode);
      sigma = -lambda(k).real();
    }
  return sigma;
}

double peak(const std::vector<double>& v) {
  double a = 0.0;
  for (double x : v) a = std::max(a, std::abs(x));
  return a;
}

/// Total energy of the linkage: kinetic, membranes and the actuators' zero-current potential (AB7).
double linkage_energy(const Rig& r, Data& data, const ActuatorParameters& a) {
  evaluate_frames(r.model, data);
  const Eigen::Vector2d x = actuator_coordinates(r.model, data, r.ab);
  return kinetic_energy(r.model, data) + potential_energy(r.model, data) +
         actuator_potential(a, x(0)) + actuator_potential(a, x(1));
}

struct EnergyRun {
  double E0 = 0.0, worst = 0.0, x_peak = 0.0, max_violation = 0.0;
  long nonconverged = 0;
};

/// 1 s of the frictionless linkage at zero current from a displaced, moving start.
EnergyRun energy_run(IntegratorKind integrator, double theta) {
  ActiveBearingParameters p;
  p.name = "ab";
  p.d_A = p.d_C = 0.0;
  p.x_initial = Eigen::Vector2d(2e-4, -1e-4);
  p.v_initial = Eigen::Vector2d(0.01, 0.02);
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.options().output_interval = 0.0;
  b.options().integrator = integrator;
  b.options().theta = theta;
  Rig r;
  r.ab = add_active_bearing(b, p);
  r.model = b.build();
  Data data = make_data(r.model);
  EnergyRun e;
  e.E0 = linkage_energy(r, data, p.actuator);
  for (int k = 0; k < 10000; ++k) {
    step(r.model, data);
    e.worst = std::max(e.worst, std::abs(linkage_energy(r, data, p.actuator) - e.E0));
    e.x_peak = std::max(e.x_peak, actuator_coordinates(r.model, data, r.ab).cwiseAbs().maxCoeff());
  }
  e.max_violation = data.run_stats.max_joint_violation;
  e.nonconverged = data.run_stats.nonconverged_steps;
  return e;
}

}  // namespace

TEST_CASE("active bearing: the linearised model predicts the simulated free vibration",
          "[elements][active_bearing]") {
  SECTION("membranes only, no friction: eigenfrequencies of M^-1 C, both mode shapes") {
    const ActiveBearingParameters p = membranes_only();
    const control::BearingModel bm = bearing_model(p);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(bm.C, bm.M);
    for (IntegratorKind integrator :
         {IntegratorKind::kMoreauJeanTheta, IntegratorKind::kMoreauMidpoint}) {
      for (int mode = 0; mode < 2; ++mode) {
        const double f_lin = std::sqrt(modes.eigenvalues()(mode)) / (2.0 * kPi);
        const FreeResponse f = free_response(p, bm, mode, integrator, 3000);
        const double f_sim = modal_frequency_from_crossings(f.t, f.eta);
        CAPTURE(to_string(integrator), mode, f_lin, f_sim, sci(f_sim / f_lin - 1.0),
                sci(peak(f.other) / peak(f.eta)), sci(f.max_violation));
        CHECK(f_sim == Approx(f_lin).epsilon(tol::kFreeVibrationFrequency));
        CHECK(peak(f.other) <= tol::kModeShapeLeak * peak(f.eta));  // the mode shapes of M, C hold
        CHECK(f.max_violation <= tol::kLinkageJointDrift);
        CHECK(f.nonconverged == 0);
      }
    }
  }
  SECTION("with joint friction: decay rates of (M, D, C), Moreau midpoint") {
    ActiveBearingParameters p = membranes_only();
    p.d_A = 3.0;
    p.d_C = 1.5;
    const control::BearingModel bm = bearing_model(p);
    for (int mode = 0; mode < 2; ++mode) {
      const double sigma = linear_decay_rate(bm, mode);
      const FreeResponse f = free_response(p, bm, mode, IntegratorKind::kMoreauMidpoint, 4000);
      CAPTURE(mode, sigma, decay_rate(f), sci(decay_rate(f) / sigma - 1.0));
      CHECK(decay_rate(f) == Approx(sigma).epsilon(tol::kFreeVibrationDecay));
    }
  }
}

TEST_CASE("active bearing: energy is conserved without friction and currents (Moreau midpoint)",
          "[elements][active_bearing]") {
  const EnergyRun e = energy_run(IntegratorKind::kMoreauMidpoint, 0.5);
  CAPTURE(e.E0, sci(e.worst / e.E0), e.x_peak, sci(e.max_violation));
  CHECK(e.x_peak < ActuatorParameters().x_max);  // the stops stay open
  CHECK(e.worst <= tol::kLinkageEnergy * e.E0);
  CHECK(e.max_violation <= tol::kLinkageJointDrift);
  CHECK(e.nonconverged == 0);
}

// The Moreau-Jean theta scheme evaluated the explicit part of h at q_k until decision 0004: a
// spring between rigid bodies at theta = 0.5 then maps (q, u) by
// [[1 - (w dt)^2 / 2, dt], [-w^2 dt, 1]], whose determinant is 1 + (w dt)^2 / 2, and the membrane
// modes grew at w^2 dt / 4 per second (3.1 1/s for the 56 Hz mode at dt = 1e-4 s, more than its
// joint damping; energy x19 in 1 s without friction). At the predicted positions (S1a, the
// default) the step has determinant 1 and the linkage keeps its energy and decay like the midpoint
// scheme: measured energy within 1.3e-4 over 1 s, decay 22.83 and 7.148 1/s against 22.38 and
// 7.142 1/s.
TEST_CASE("active bearing: energy and decay at theta = 0.5",
          "[elements][active_bearing]") {
  const EnergyRun e = energy_run(IntegratorKind::kMoreauJeanTheta, 0.5);
  CAPTURE(e.E0, e.worst / e.E0, e.x_peak);
  CHECK(e.worst <= tol::kLinkageEnergy * e.E0);
  ActiveBearingParameters p = membranes_only();
  p.d_A = 3.0;
  p.d_C = 1.5;
  const control::BearingModel bm = bearing_model(p);
  for (int mode = 0; mode < 2; ++mode) {
    const FreeResponse f = free_response(p, bm, mode, IntegratorKind::kMoreauJeanTheta, 4000);
    CAPTURE(mode, linear_decay_rate(bm, mode), decay_rate(f));
    CHECK(decay_rate(f) == Approx(linear_decay_rate(bm, mode)).epsilon(tol::kFreeVibrationDecay));
  }
}

TEST_CASE("active bearing: stroke limit and current saturation are respected and reported",
          "[elements][active_bearing]") {
  // 60 commanded beyond the current limit, 61 at full current the other way: the net stiffness
  // c - k_x cannot hold 950 N within 1 mm, so both armatures run into their stops.
  ActiveBearingParameters p;
  p.name = "ab";
  p.i_initial = Eigen::Vector2d(8.0, -5.0);
  const Rig r = rig(p);
  Data data = make_data(r.model);
  long saturated = 0, limited60 = 0, limited61 = 0;
  double x_worst = 0.0;
  double out60[6], out61[6];
  const ForceElement& a60 = *r.model.force_elements[static_cast<size_t>(r.ab.actuator[0])];
  const ForceElement& a61 = *r.model.force_elements[static_cast<size_t>(r.ab.actuator[1])];
  for (int k = 0; k < 2000; ++k) {
    step(r.model, data);
    evaluate_frames(r.model, data);
    a60.output(r.model, data, out60);
    a61.output(r.model, data, out61);
    saturated += static_cast<long>(out60[Actuator::kSaturated] + out61[Actuator::kSaturated]);
    limited60 += static_cast<long>(out60[Actuator::kStrokeLimit]);
    limited61 += static_cast<long>(out61[Actuator::kStrokeLimit]);
    x_worst = std::max(x_worst, actuator_coordinates(r.model, data, r.ab).cwiseAbs().maxCoeff());
  }
  CAPTURE(saturated, limited60, limited61, sci(x_worst - p.actuator.x_max));
  CHECK(saturated == 2000);  // 60 saturated every step, 61 (exactly 5 A) never
  CHECK(out60[Actuator::kCurrent] == 5.0);
  CHECK(out61[Actuator::kSaturated] == 0.0);
  CHECK(limited60 > 1000);
  CHECK(limited61 > 1000);
  CHECK(x_worst <= p.actuator.x_max + tol::kStopPenetration);
  const Eigen::Vector2d x = actuator_coordinates(r.model, data, r.ab);
  CHECK(x(0) == Approx(p.actuator.x_max).margin(tol::kStopPenetration));
  CHECK(x(1) == Approx(-p.actuator.x_max).margin(tol::kStopPenetration));
  // the stops carry the force: 60+ and 61- closed with positive impulses
  const double La60 = data.La(r.model.contact_row[static_cast<size_t>(r.ab.stop[0])]);
  const double La61 = data.La(r.model.contact_row[static_cast<size_t>(r.ab.stop[3])]);
  CAPTURE(La60 / r.model.options.dt, La61 / r.model.options.dt,
          sci(data.run_stats.max_joint_violation));
  CHECK(La60 > 0.0);
  CHECK(La61 > 0.0);
  // with both coordinates at their stops the linkage cannot move: each stop carries its own
  // actuator's net force, F(i, +-x_max) against the membrane c x_max
  const double F_stop =
      actuator_force(p.actuator, p.actuator.i_max, p.actuator.x_max) - p.c60 * p.actuator.x_max;
  CHECK(La60 / r.model.options.dt == Approx(F_stop).epsilon(1e-6));
  CHECK(La61 / r.model.options.dt == Approx(F_stop).epsilon(1e-6));
  CHECK(data.run_stats.max_joint_violation <= tol::kLinkageJointDriftImpact);
  CHECK(data.run_stats.nonconverged_steps == 0);

  // without stops the limit is only detected: the armature runs past it, and the flag says so
  ActiveBearingParameters q = p;
  q.stroke_stops = false;
  const Rig r2 = rig(q);
  Data d2 = make_data(r2.model);
  for (int k = 0; k < 200; ++k) step(r2.model, d2);
  evaluate_frames(r2.model, d2);
  r2.model.force_elements[0]->output(r2.model, d2, out60);
  CHECK(out60[Actuator::kDisplacement] > q.actuator.x_max);
  CHECK(out60[Actuator::kStrokeLimit] == 1.0);
}

namespace {

/// Writes constant current commands at every sample and keeps the last load-washer readings.
struct HoldState : ControllerState {
  double F60 = 0.0, F61 = 0.0;
  long samples = 0;
};
class Hold : public Controller {
 public:
  std::string name() const override { return "hold"; }
  std::unique_ptr<ControllerState> make_state() const override {
    return std::make_unique<HoldState>();
  }
  void sample(double, const double* y, int, double* u, int, ControllerState& s) const override {
    auto& h = static_cast<HoldState&>(s);
    h.F60 = y[0];
    h.F61 = y[1];
    ++h.samples;
    u[0] = 0.3;
    u[1] = -0.2;
  }
};

}  // namespace

TEST_CASE("active bearing: a sampled controller drives the actuators and reads the load washers",
          "[elements][active_bearing]") {
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.options().output_interval = 0.0;
  ActiveBearingParameters p = settling(Eigen::Vector2d::Zero());
  const ActiveBearing ab = add_active_bearing(b, p);
  std::vector<int> sensors;
  for (int k = 0; k < 2; ++k) {
    Sensor s;
    s.name = k == 0 ? "load washer 60" : "load washer 61";
    s.kind = SensorKind::kElementOutput;
    s.element = ab.actuator[static_cast<size_t>(k)];
    s.column = Actuator::kForce;
    sensors.push_back(b.add_sensor(s));
  }
  b.add_controller(std::make_shared<Hold>(), 2e-4, sensors, {ab.current[0], ab.current[1]});
  const Model model = b.build();
  Data data = make_data(model);
  for (int k = 0; k < 5000; ++k) step(model, data);
  evaluate_frames(model, data);
  const Eigen::Vector2d x = actuator_coordinates(model, data, ab);
  const auto& state = static_cast<const HoldState&>(*data.controllers[0].state);
  CHECK(state.samples == 2501);  // t0 and every 2e-4 s over 0.5 s
  CHECK(data.signals(ab.current[0]) == 0.3);
  CHECK(state.F60 == Approx(actuator_force(p.actuator, 0.3, x(0))).epsilon(1e-6));
  CHECK(state.F61 == Approx(actuator_force(p.actuator, -0.2, x(1))).epsilon(1e-6));
}

TEST_CASE("active bearing: bad parameters give a ModelError naming the bearing and the quantity",
          "[elements][active_bearing]") {
  auto message = [](const ActiveBearingParameters& p) {
    try {
      ModelBuilder b;
      add_active_bearing(b, p);
      b.build();
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ActiveBearingParameters p;
  p.name = "aux";
  p.c = 0.6;
  CHECK_THAT(message(p), Catch::Contains("active bearing 'aux'") && Catch::Contains("distance c"));
  p = ActiveBearingParameters();
  p.name = "aux";
  p.m_AuxB = -1.0;
  CHECK_THAT(message(p),
             Catch::Contains("active bearing 'aux'") && Catch::Contains("ring mass m_AuxB"));
  p = ActiveBearingParameters();
  p.name = "aux";
  p.c61 = std::nan("");
  CHECK_THAT(message(p), Catch::Contains("membrane stiffness c61"));
  p = ActiveBearingParameters();
  p.name = "aux";
  p.actuator.x0 = 0.5e-3;
  CHECK_THAT(message(p), Catch::Contains("active bearing 'aux': actuator") &&
                             Catch::Contains("stroke limit x_max"));
  p = ActiveBearingParameters();
  p.name = "aux";
  p.x_initial = Eigen::Vector2d(0.0, 2e-3);
  CHECK_THAT(message(p), Catch::Contains("initial displacement x61"));
  p = ActiveBearingParameters();
  p.name = "aux";
  p.CM = 0.3;
  CHECK_THAT(message(p), Catch::Contains("distance CM"));
}
