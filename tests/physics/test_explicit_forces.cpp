// Where the Moreau-Jean theta scheme evaluates the explicit smooth forces of rigid bodies
// (theory (S1a), docs/decisions/0004): at q_h = q_k + theta dt T(q_k) u_k (kPredicted, default)
// or at q_k (kBeginOfStep, the evaluation before decision 0004).
//
// For a rigid body of mass m on a zero-length spring k (omega^2 = k / m, a = (omega dt)^2) one
// step maps (q, u) linearly:
//   kPredicted:    [[1 - theta a, dt (1 - theta^2 a)], [-omega^2 dt, 1 - theta a]],
//                  det = 1 + (1 - 2 theta) a      (1 at theta = 1/2: Stoermer-Verlet)
//   kBeginOfStep:  [[1 - theta a, dt], [-omega^2 dt, 1]],  det = 1 + (1 - theta) a
// At theta = 1/2 (trace 2 - a, det 1) the kPredicted step keeps the modified energy
//   E~ = 1/2 m u^2 + 1/2 k q^2 / (1 - a/4)
// exactly, so the energy E = 1/2 m u^2 + 1/2 k q^2 stays in [(1 - a/4) E~, E~]: its relative
// deviation from E0 is at most (a/4) / (1 - a/4), for any initial state, for ever; started at
// rest at q0 it sweeps exactly [E0, E0 / (1 - a/4)]. The kBeginOfStep step multiplies the
// invariant quadratic form of A / sqrt(det) by det each step: E_n ~ (1 + a/2)^n E0.
#include <Eigen/Geometry>
#include <catch2/catch.hpp>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

constexpr double kMass = 2.0;    // [kg]
constexpr double kOmega = 10.0;  // [rad/s]

/// Small numbers in failure messages (Catch prints doubles in fixed notation).
std::string sci(double v) {
  std::ostringstream s;
  s << std::scientific << std::setprecision(4) << v;
  return s.str();
}

Options theta_options(double dt, ExplicitForcesAt at, double theta = 0.5) {
  Options o;
  o.dt = dt;
  o.theta = theta;
  o.explicit_forces_at = at;
  o.output_interval = 0.0;
  return o;
}

// Planar body of mass m on a zero-length spring k = m omega^2 from the ground origin to its COM
// (the force is exactly -k (x, y): a linear isotropic oscillator).
Model planar_oscillator(const Options& o, const Eigen::Vector3d& q0, const Eigen::Vector3d& u0,
                        double omega = kOmega) {
  ModelBuilder b;
  b.options() = o;
  b.add_planar_body("mass", kMass, 0.1, q0, u0);
  SpringDamper s;
  s.name = "spring";
  s.frame1 = b.add_frame("anchor", -1, Eigen::Vector3d::Zero());
  s.frame2 = b.find_frame("mass");
  s.k = kMass * omega * omega;
  b.add_spring(s);
  return b.build();
}

double energy(const Model& model, const Data& data) {
  return kinetic_energy(model, data) + potential_energy(model, data);
}

struct EnergyRange {
  double E0 = 0.0;
  double max_rel = 0.0;            // max (E - E0) / E0
  double min_rel = 0.0;            // min (E - E0) / E0
  double end_rel = 0.0;            // E_n / E0 after the last step
  double first = 0.0, last = 0.0;  // max |E - E0| / E0 over the first and the last tenth
};

EnergyRange energy_range(const Model& model, long steps) {
  Data data = make_data(model);
  evaluate_frames(model, data);
  EnergyRange r;
  r.E0 = energy(model, data);
  for (long k = 0; k < steps; ++k) {
    step(model, data);
    const double rel = (energy(model, data) - r.E0) / r.E0;
    r.max_rel = std::max(r.max_rel, rel);
    r.min_rel = std::min(r.min_rel, rel);
    if (k < steps / 10) r.first = std::max(r.first, std::abs(rel));
    if (k >= steps - steps / 10) r.last = std::max(r.last, std::abs(rel));
  }
  r.end_rel = energy(model, data) / r.E0;
  return r;
}

// One step from (x, vx) = (q, u) of the planar oscillator: the new (x, vx).
Eigen::Vector2d one_step(const Options& o, double q, double u) {
  const Model model = planar_oscillator(o, {q, 0.0, 0.0}, {u, 0.0, 0.0});
  Data data = make_data(model);
  step(model, data);
  return {data.q(0), data.u(0)};
}

/// Two free planar bodies joined by a spring (damping d) at offset points: the spring also turns
/// them (a nonlinear system).
void add_two_bodies_on_a_spring(ModelBuilder& b, double d) {
  const int b1 = b.add_planar_body("one", 1.0, 0.01, {0.0, 0.0, 0.0}, {0.3, -0.2, 2.0});
  const int b2 = b.add_planar_body("two", 3.0, 0.05, {0.6, 0.1, 0.3}, {-0.1, 0.4, -1.0});
  SpringDamper s;
  s.name = "link";
  s.frame1 = b.add_frame("one-end", b1, {0.05, 0.0, 0.0});
  s.frame2 = b.add_frame("two-end", b2, {-0.05, 0.02, 0.0});
  s.k = 400.0;
  s.d = d;
  s.l0 = 0.5;
  b.add_spring(s);
}

}  // namespace

TEST_CASE("explicit forces: one step of a rigid oscillator is the closed-form matrix",
          "[physics][explicit_forces]") {
  const double dt = 0.02, a = kOmega * kOmega * dt * dt;  // omega dt = 0.2
  for (double theta : {0.5, 0.75, 1.0}) {
    for (ExplicitForcesAt at : {ExplicitForcesAt::kPredicted, ExplicitForcesAt::kBeginOfStep}) {
      CAPTURE(theta, to_string(at));
      const Options o = theta_options(dt, at, theta);
      // Columns of the step matrix: the images of (1, 0) and (0, 1) (the map is linear).
      Eigen::Matrix2d A;
      A.col(0) = one_step(o, 1.0, 0.0);
      A.col(1) = one_step(o, 0.0, 1.0);
      Eigen::Matrix2d expected;
      const bool predicted = at == ExplicitForcesAt::kPredicted;
      expected << 1.0 - theta * a, predicted ? dt * (1.0 - theta * theta * a) : dt,
          -kOmega * kOmega * dt, predicted ? 1.0 - theta * a : 1.0;
      CAPTURE(A, expected, sci((A - expected).norm()), sci(A.determinant() - 1.0));
      CHECK((A - expected).norm() <= tol::kStepMatrix * expected.norm());
      const double det = predicted ? 1.0 + (1.0 - 2.0 * theta) * a : 1.0 + (1.0 - theta) * a;
      CHECK(A.determinant() == Approx(det).epsilon(tol::kStepMatrix));
    }
  }
}

TEST_CASE(
    "explicit forces: a rigid body on a spring keeps its energy within the modified-energy "
    "bound (predicted) and gains (1 + (omega dt)^2 / 2)^n (begin of step)",
    "[physics][explicit_forces]") {
  for (double omega_dt : {0.2, 0.05}) {
    CAPTURE(omega_dt);
    const double dt = omega_dt / kOmega, a = omega_dt * omega_dt;
    // kPredicted, 1e5 steps from rest at x0: E sweeps [E0, E0 / (1 - a/4)].
    const EnergyRange p =
        energy_range(planar_oscillator(theta_options(dt, ExplicitForcesAt::kPredicted),
                                       {0.1, 0.0, 0.0}, Eigen::Vector3d::Zero()),
                     100000);
    const double bound = 0.25 * a / (1.0 - 0.25 * a);
    CAPTURE(sci(p.max_rel), sci(p.min_rel), sci(bound), sci(p.max_rel / bound - 1.0));
    CHECK(p.max_rel <= bound * (1.0 + tol::kModifiedEnergyRoundoff));
    CHECK(p.max_rel >= bound * (1.0 - tol::kModifiedEnergySampling));  // the bound is attained
    CHECK(p.min_rel >= -tol::kModifiedEnergyRoundoff);
    // kBeginOfStep: the per-step gain against (omega dt)^2 / 2. n such that the energy grows by
    // about e^12 (1e5 steps at omega dt = 0.2 would overflow: 1.02^1e5 = e^1980).
    const long n = std::lround(12.0 / std::log1p(0.5 * a));
    const EnergyRange b =
        energy_range(planar_oscillator(theta_options(dt, ExplicitForcesAt::kBeginOfStep),
                                       {0.1, 0.0, 0.0}, Eigen::Vector3d::Zero()),
                     n);
    const double gain = std::expm1(std::log(b.end_rel) / static_cast<double>(n));
    CAPTURE(n, b.end_rel, std::pow(1.0 + 0.5 * a, static_cast<double>(n)), gain, 0.5 * a);
    CHECK(gain == Approx(0.5 * a).epsilon(tol::kEnergyGainRate));
  }
}

TEST_CASE("explicit forces: two free rigid bodies on a spring keep energy and momentum",
          "[physics][explicit_forces]") {
  // Offset attachment points: the spring also turns the bodies (a nonlinear system).
  auto build = [](ExplicitForcesAt at) {
    ModelBuilder b;
    b.options() = theta_options(2e-3, at);
    add_two_bodies_on_a_spring(b, 0.0);
    return b.build();
  };
  const long steps = 100000;  // 200 s, ~800 periods of the stretch mode
  // Upper estimate of the stiffest mode: omega^2 <= k (1/m1 + 1/m2 + |s1|^2/J1 + |s2|^2/J2),
  // omega dt <= 0.052; its modified-energy bound (a/4) / (1 - a/4).
  const double a =
      400.0 * (1.0 + 1.0 / 3.0 + 0.05 * 0.05 / 0.01 + (0.05 * 0.05 + 0.02 * 0.02) / 0.05) * 4e-6;
  const double bound = 0.25 * a / (1.0 - 0.25 * a);
  for (ExplicitForcesAt at : {ExplicitForcesAt::kPredicted, ExplicitForcesAt::kBeginOfStep}) {
    CAPTURE(to_string(at));
    const Model model = build(at);
    Data data = make_data(model);
    evaluate_frames(model, data);
    auto momentum = [&]() {
      return Eigen::Vector2d(1.0 * data.u.segment<2>(0) + 3.0 * data.u.segment<2>(3));
    };
    auto angular_momentum = [&]() {  // about the origin, z
      double L = 0.01 * data.u(2) + 0.05 * data.u(5);
      for (int i : {0, 3}) {
        const double m = i == 0 ? 1.0 : 3.0;
        L += m * (data.q(i) * data.u(i + 1) - data.q(i + 1) * data.u(i));
      }
      return L;
    };
    const double E0 = energy(model, data), L0 = angular_momentum();
    const Eigen::Vector2d P0 = momentum();
    double max_dE = 0.0, max_dP = 0.0, max_dL = 0.0, max_dE_first = 0.0, max_dE_last = 0.0;
    for (long k = 0; k < steps; ++k) {
      step(model, data);
      if (!data.q.allFinite()) break;
      const double dE = std::abs(energy(model, data) - E0) / E0;
      max_dE = std::max(max_dE, dE);
      if (k < steps / 10) max_dE_first = std::max(max_dE_first, dE);
      if (k >= steps - steps / 10) max_dE_last = std::max(max_dE_last, dE);
      max_dP = std::max(max_dP, (momentum() - P0).norm());
      max_dL = std::max(max_dL, std::abs(angular_momentum() - L0));
    }
    CAPTURE(E0, sci(max_dE), sci(max_dE_first), sci(max_dE_last), sci(bound), sci(max_dP),
            sci(max_dL), P0.norm(), L0);
    if (at == ExplicitForcesAt::kPredicted) {
      CHECK(max_dE <= bound);
      CHECK(max_dE_last <= (1.0 + tol::kNoEnergyDrift) * max_dE_first);  // no secular drift
      // equal and opposite forces at the same positions: momentum to round-off; the central
      // force and the drift-kick-drift split keep the angular momentum too
      CHECK(max_dP <= tol::kMomentumRoundoff * P0.norm());
      CHECK(max_dL <= tol::kMomentumRoundoff * std::abs(L0));
    } else {
      CHECK(max_dE > 100.0 * bound);  // the old evaluation gains energy
    }
  }
}

TEST_CASE(
    "explicit forces: at theta = 1/2 the predicted step is Moreau's midpoint step on "
    "unconstrained planar bodies",
    "[physics][explicit_forces]") {
  // q_h = q_k + dt/2 u_k is the midpoint's q_M, and q_k + dt/2 (u_k + u_{k+1}) equals
  // q_M + dt/2 u_{k+1}: the same step up to the order of the additions (the two bodies above).
  auto run = [](IntegratorKind integrator) {
    ModelBuilder b;
    b.options() = theta_options(2e-3, ExplicitForcesAt::kPredicted);
    b.options().integrator = integrator;
    add_two_bodies_on_a_spring(b, 0.5);
    const Model model = b.build();
    Data data = make_data(model);
    for (int k = 0; k < 1000; ++k) step(model, data);
    Eigen::VectorXd x(model.nq + model.nu);
    x << data.q, data.u;
    return x;
  };
  const Eigen::VectorXd theta = run(IntegratorKind::kMoreauJeanTheta);
  const Eigen::VectorXd midpoint = run(IntegratorKind::kMoreauMidpoint);
  CAPTURE(sci((theta - midpoint).lpNorm<Eigen::Infinity>()));
  CHECK((theta - midpoint).lpNorm<Eigen::Infinity>() <= tol::kSchemeEquivalence);
}

TEST_CASE("explicit forces: second order in dt against the exact harmonic solution",
          "[physics][explicit_forces]") {
  // Started at rest at x0, the kPredicted discrete solution is x_n = x0 cos(n phi) with
  // cos(phi) = 1 - (omega dt)^2 / 2 exactly (trace 2 - a, det 1); phi = omega dt (1 + a / 24 + ...)
  // gives the second-order phase error against x0 cos(omega t).
  const double x0 = 0.1, T = 2.0;
  auto max_error = [&](double dt, ExplicitForcesAt at, double* discrete_error) {
    const Model model =
        planar_oscillator(theta_options(dt, at), {x0, 0.0, 0.0}, Eigen::Vector3d::Zero());
    Data data = make_data(model);
    const double phi = std::acos(1.0 - 0.5 * kOmega * kOmega * dt * dt);
    double e = 0.0, e_discrete = 0.0;
    const long n = std::lround(T / dt);
    for (long k = 1; k <= n; ++k) {
      step(model, data);
      e = std::max(e, std::abs(data.q(0) - x0 * std::cos(kOmega * data.t)));
      const double x_discrete = x0 * std::cos(phi * static_cast<double>(k));
      e_discrete = std::max(e_discrete, std::abs(data.q(0) - x_discrete));
    }
    if (discrete_error) *discrete_error = e_discrete;
    return e;
  };
  std::vector<double> e_predicted, e_begin;
  for (double dt : {4e-3, 2e-3, 1e-3}) {
    double discrete = 0.0;
    e_predicted.push_back(max_error(dt, ExplicitForcesAt::kPredicted, &discrete));
    e_begin.push_back(max_error(dt, ExplicitForcesAt::kBeginOfStep, nullptr));
    CAPTURE(dt, sci(discrete));
    CHECK(discrete <= tol::kDiscreteHarmonic * x0);
  }
  for (size_t i = 0; i + 1 < e_predicted.size(); ++i) {
    const double order = std::log2(e_predicted[i] / e_predicted[i + 1]);
    const double order_begin = std::log2(e_begin[i] / e_begin[i + 1]);
    CAPTURE(i, e_predicted[i], e_predicted[i + 1], order, e_begin[i], order_begin);
    CHECK(order == Approx(2.0).margin(tol::kSecondOrder));
    CHECK(order_begin < 1.5);  // the old evaluation is first order (its energy gain ~ dt)
  }
}

TEST_CASE("explicit forces: a spatial body turned by an offset spring stays energy-bounded",
          "[physics][explicit_forces][spatial]") {
  // Isotropic inertia: the gyroscopic term omega x I omega vanishes, so the only explicit force is
  // the spring's (its torque turns the body about all three axes). The largest frequency is that
  // of the translation across the arm s with the rotation it drives.
  auto build = [](ExplicitForcesAt at) {
    ModelBuilder b;
    b.options() = theta_options(5e-3, at);
    const int body =
        b.add_spatial_body("body", 1.0, 0.01 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(),
                           Eigen::Quaterniond::Identity(), Eigen::Vector3d(0.0, 0.1, 0.05),
                           Eigen::Vector3d(1.0, 2.0, 3.0));
    SpringDamper s;
    s.name = "spring";
    s.frame1 = b.add_frame("anchor", -1, {0.1, 0.0, 0.0});
    s.frame2 = b.add_frame("arm", body, {0.1, 0.0, 0.0});
    s.k = 100.0;
    b.add_spring(s);
    return b.build();
  };
  const long steps = 100000;  // 500 s
  const EnergyRange p = energy_range(build(ExplicitForcesAt::kPredicted), steps);
  const EnergyRange b = energy_range(build(ExplicitForcesAt::kBeginOfStep), steps / 10);
  // omega^2 = k (1/m + |s|^2 / J) = 200 1/s^2, omega dt = 0.071: the modified-energy bound.
  const double a = 100.0 * (1.0 + 0.1 * 0.1 / 0.01) * 5e-3 * 5e-3;
  const double bound = 0.25 * a / (1.0 - 0.25 * a);
  CAPTURE(p.E0, sci(p.max_rel), sci(p.min_rel), sci(p.first), sci(p.last), sci(bound),
          sci(b.max_rel));
  CHECK(p.max_rel <= bound);  // never gains more than the modified-energy bound allows
  // (S8) moves the quaternion by one exponential map of dt (u_k + u_{k+1}) / 2 instead of the
  // split q_h, then dt/2 u_{k+1}: an O(dt^3) difference per step that slowly loses energy.
  CHECK(-p.min_rel <= tol::kSpatialSpringLoss);
  CHECK(b.max_rel > 100.0 * bound);  // the old evaluation gains energy
}

TEST_CASE(
    "explicit forces: a ball on a spring hitting a plane (e = 0) keeps the contact law and "
    "dissipates",
    "[physics][explicit_forces][contact]") {
  // Ball (radius R) dropped onto the plane y = 0 under gravity, pulled by a zero-length spring
  // towards an anchor at (0, R - d): after the plastic impact it rests on the plane with
  // la_N = m g + k d and oscillates along x at omega = sqrt(k / m) without friction. (Moreau's
  // activation may stop the ball a few mm above the plane at this step, 2.9 m/s dt = 15 mm; it
  // then falls the rest of the way: the law is the velocity-level one of the active set.)
  const double m = 1.0, R = 0.05, k = 100.0, d = 0.02, g = 9.81, dt = 5e-3;  // omega dt = 0.05
  const double h0 = 0.2, x0 = 0.1, t_rest = 0.2;  // drop height [m], spring stretch along x [m]
  ModelBuilder b;
  b.options() = theta_options(dt, ExplicitForcesAt::kPredicted);
  b.set_gravity({0.0, -g, 0.0});
  b.add_planar_body("ball", m, 0.4 * m * R * R, {x0, R + h0, 0.0});
  SpringDamper s;
  s.name = "spring";
  s.frame1 = b.add_frame("anchor", -1, {0.0, R - d, 0.0});
  s.frame2 = b.find_frame("ball");
  s.k = k;
  b.add_spring(s);
  Contact c;
  c.name = "floor";
  c.kind = ContactKind::kSpherePlane;
  c.frame1 = b.find_frame("ball");
  c.frame2 = b.add_frame("plane", -1, Eigen::Vector3d::Zero());
  c.radius1 = R;
  c.normal = Eigen::Vector3d::UnitY();
  c.e = 0.0;
  b.add_contact(c);
  const Model model = b.build();
  Data data = make_data(model);
  evaluate_frames(model, data);
  // Spring and gravity pull towards r* = (0, R - d - m g / k); started at rest, the modified
  // energy exceeds E0 by bound E_osc0 with E_osc0 = 1/2 k |r0 - r*|^2, and the contact only takes
  // energy out: E <= E0 + bound E_osc0 at every step.
  const double E0 = energy(model, data);
  const double a = k / m * dt * dt, bound = 0.25 * a / (1.0 - 0.25 * a);
  const double dy0 = R + h0 - (R - d - m * g / k);
  const double E_osc0 = 0.5 * k * (x0 * x0 + dy0 * dy0);
  double E_max = E0, max_penetration = 0.0, min_La = 0.0, max_gd = 0.0, max_la_error = 0.0;
  double Ex_rest = -1.0, Ex_max_rel = 0.0;  // horizontal oscillation energy while resting
  long law_violations = 0, open_steps_at_rest = 0;
  for (long n = 0; n < 20000; ++n) {  // 100 s
    step(model, data);
    const double gN = data.q(1) - R, gd_N = data.u(1), La_N = data.La(model.contact_row[0]);
    max_penetration = std::max(max_penetration, -gN);
    if (data.active[0]) {
      // 0 <= La_N  _|_  gd_N+ >= 0 (Newton, e = 0) on the active set
      min_La = std::min(min_La, La_N);
      max_gd = std::max(max_gd, std::abs(La_N * gd_N) / (m * std::abs(gd_N) + La_N + 1e-300));
      if (gd_N < -tol::kSpringContactVelocity) ++law_violations;
    } else if (La_N != 0.0) {
      ++law_violations;  // an impulse on an inactive contact
    }
    if (data.t > t_rest) {
      const double Ex = 0.5 * m * data.u(0) * data.u(0) + 0.5 * k * data.q(0) * data.q(0);
      if (Ex_rest < 0.0) Ex_rest = Ex;
      Ex_max_rel = std::max(Ex_max_rel, std::abs(Ex - Ex_rest) / Ex_rest);
      if (La_N > 0.0)
        max_la_error = std::max(max_la_error, std::abs(La_N / dt - (m * g + k * d)));
      else
        ++open_steps_at_rest;
    }
    E_max = std::max(E_max, energy(model, data));
  }
  // Energy of the fall (gravity and the spring's y part): what the plastic impact takes out.
  const double E_fall = m * g * h0 + 0.5 * k * ((h0 + d) * (h0 + d) - d * d);
  const double E_end = energy(model, data);
  CAPTURE(E0, E_end, E_max, E_osc0, bound, sci(max_penetration), sci(min_La), sci(max_gd),
          sci(max_la_error), sci(Ex_max_rel), law_violations, open_steps_at_rest);
  CHECK(law_violations == 0);
  CHECK(min_La >= 0.0);                          // compressive impulses only
  CHECK(max_gd <= tol::kSpringContactVelocity);  // complementarity, relative
  CHECK(max_penetration <= tol::kRestPenetration);
  CHECK(open_steps_at_rest == 0);  // plastic: it stays on the plane
  CHECK(max_la_error <= tol::kSpringContactForce * (m * g + k * d));
  CHECK(E_max <= E0 + bound * E_osc0 + tol::kEnergyRoundoff);
  CHECK(std::abs(E_end - (E0 - E_fall)) <= bound * E_osc0);  // the impact took the fall's energy
  CHECK(Ex_max_rel <= bound * (1.0 + tol::kModifiedEnergyRoundoff));  // then bounded sliding
}

TEST_CASE(
    "explicit forces: the option is validated, and the models without position-dependent "
    "rigid forces skip the prediction",
    "[physics][explicit_forces][model]") {
  ModelBuilder b;
  b.add_planar_body("wheel", 1.0, 1.0, Eigen::Vector3d::Zero());
  b.options().explicit_forces_at = static_cast<ExplicitForcesAt>(7);
  REQUIRE_THROWS_WITH(b.build(), Catch::Matchers::Contains("explicit_forces_at"));
  // gravity only: nothing to predict
  ModelBuilder g;
  g.set_gravity({0.0, -9.81, 0.0});
  g.add_planar_body("ball", 1.0, 1.0, Eigen::Vector3d::Zero());
  CHECK_FALSE(g.build().rigid_position_forces);
  // a spring on a rigid body: predicted
  CHECK(
      planar_oscillator(Options(), {0.1, 0.0, 0.0}, Eigen::Vector3d::Zero()).rigid_position_forces);
}
