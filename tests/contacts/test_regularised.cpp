// The regularised contact (elements/regularised.h): the law (H2), (H4) on plain inputs; a ball
// dropped on a plane restitutes close to the e that Hunt & Crossley's alpha = (1 - e) / v_in
// promises; a resting ball sinks in by (m g / c_c)^(2/3); the smoothed Coulomb force is mu F_N
// while sliding and proportional to the slip below v_eps; the friction moments of the ring contact
// come out of the lever arms [T 2.78]; [T 2.75]'s rotation-only slip (H3a) ignores the centre's
// motion (a rolling disk is braked); set-valued and regularised laws agree on a disk pressed
// into a ring.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "contacts/geometry.h"
#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "elements/regularised.h"
#include "engine/data.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/contacts/regularised_models.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
using Catch::Matchers::Contains;

namespace {

Options midpoint(double dt) {
  Options o;
  o.dt = dt;
  o.integrator = IntegratorKind::kMoreauMidpoint;
  return o;
}

struct Impact {
  double e = 0.0;                 ///< measured restitution v_out / v_in
  double max_delta = 0.0;         ///< [m]
  double max_F_N = 0.0;           ///< [N]
  double min_F_N_closed = 1e300;  ///< smallest force while closed [N] (>= 0: no adhesion)
};

// Ball without gravity hitting the plane at v_in; stepped until the contact opens again.
Impact drop(double e, double v_in, double c_c, double dt, IntegratorKind integrator) {
  Options o = midpoint(dt);
  o.integrator = integrator;
  const double alpha = e < 1.0 ? hunt_crossley_alpha(e, v_in) : 0.0;
  const Model model = test::hc_ball(1.0, 0.1, 0.0, 0.0, -v_in, 0.0, c_c, alpha, 0.0, 1e-3, o);
  Data data = make_data(model);
  const HuntCrossleyContact* contact = find_hunt_crossley_contact(model, "ball-plane");
  REQUIRE(contact != nullptr);
  Impact out;
  bool was_closed = false;
  for (long k = 0; k < 10000000; ++k) {
    step(model, data);
    const HuntCrossleyState s = contact->state(model, data);
    if (s.closed) {
      was_closed = true;
      out.max_delta = std::max(out.max_delta, s.delta);
      out.max_F_N = std::max(out.max_F_N, s.F_N);
      out.min_F_N_closed = std::min(out.min_F_N_closed, s.F_N);
    } else if (was_closed) {
      out.e = data.u(1) / v_in;
      return out;
    }
  }
  FAIL("the contact never opened");
  return out;
}

}  // namespace

TEST_CASE("Hunt-Crossley law: (H2) force, no adhesion, (H4) saturated and linear friction",
          "[contacts][regularised]") {
  const double c_c = 2e9, alpha = 0.3, mu = 0.25, v_eps = 2e-3;
  HuntCrossleyState s;
  // Open contact: no force whatever the velocities.
  hunt_crossley_law(c_c, alpha, mu, v_eps, 1e-6, -3.0, Eigen::Vector3d(1, 0, 0), s);
  CHECK_FALSE(s.closed);
  CHECK(s.F_N == 0.0);
  CHECK(s.F_T.norm() == 0.0);
  // Closing at 0.4 m/s with 1e-5 m penetration: c_c delta^(3/2) (1 + 3/2 alpha delta').
  const double delta = 1e-5, ddot = 0.4;
  const Eigen::Vector3d fast(0.0, 0.0, -0.5);  // slip 0.5 m/s >> v_eps
  hunt_crossley_law(c_c, alpha, mu, v_eps, -delta, -ddot, fast, s);
  const double F_N = c_c * std::pow(delta, 1.5) * (1.0 + 1.5 * alpha * ddot);
  CHECK(s.closed);
  CHECK(s.delta == delta);
  CHECK(s.delta_dot == ddot);
  CHECK(s.F_N == Approx(F_N).epsilon(tol::kRegularisedLaw));
  CHECK(s.F_T.norm() == Approx(mu * s.F_N).epsilon(tol::kRegularisedLaw));
  CHECK(s.F_T.normalized().dot(-fast.normalized()) == Approx(1.0).epsilon(tol::kRegularisedLaw));
  // Opening faster than 1 / (3/2 alpha): the damping term would pull; the force is clamped at 0.
  hunt_crossley_law(c_c, alpha, mu, v_eps, -delta, 1.0 / (1.5 * alpha) + 0.1, fast, s);
  CHECK(s.F_N == 0.0);
  CHECK(s.F_T.norm() == 0.0);
  // Below v_eps the friction force is linear in the slip: F_T = -mu F_N gd_T / v_eps.
  for (double slip : {0.0, 1e-4, 5e-4, 1.9e-3, 2e-3}) {
    const Eigen::Vector3d gd_T(slip * 0.6, slip * 0.8, 0.0);
    hunt_crossley_law(c_c, alpha, mu, v_eps, -delta, 0.0, gd_T, s);
    CAPTURE(slip);
    CHECK((s.F_T + mu * s.F_N * gd_T / v_eps).norm() <= tol::kRegularisedLaw * mu * s.F_N);
  }
  // Continuous at v_eps, saturated beyond.
  hunt_crossley_law(c_c, alpha, mu, v_eps, -delta, 0.0, Eigen::Vector3d(3 * v_eps, 0, 0), s);
  CHECK(s.F_T.norm() == Approx(mu * s.F_N).epsilon(tol::kRegularisedLaw));
}

TEST_CASE("Hunt-Crossley element: parameters are validated with the element's name",
          "[contacts][regularised]") {
  ModelBuilder b;
  b.add_planar_body("disk", 1.0, 1e-3, {0, 0, 0});
  const int f_disk = b.find_frame("disk");
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  const Eigen::Vector3d n = Eigen::Vector3d::UnitY();
  auto throws_with = [&](const std::string& what, auto&& f) {
    CAPTURE(what);
    try {
      f();
      FAIL("no exception");
    } catch (const ModelError& error) {
      const std::string message = error.what();
      CHECK(message.find("'rub'") != std::string::npos);
      CHECK(message.find(what) != std::string::npos);
    }
  };
  const auto K = ContactKind::kCircleInCircle;
  throws_with("c_c", [&] {
    add_hunt_crossley_contact(b, "rub", K, f_disk, ring, {0.05, 0.051}, n, 0.0, 0.1, 0.1, 1e-3);
  });
  throws_with("alpha", [&] {
    add_hunt_crossley_contact(b, "rub", K, f_disk, ring, {0.05, 0.051}, n, 1e9, -1.0, 0.1, 1e-3);
  });
  throws_with("mu", [&] {
    add_hunt_crossley_contact(b, "rub", K, f_disk, ring, {0.05, 0.051}, n, 1e9, 0.1, -0.1, 1e-3);
  });
  throws_with("v_eps", [&] {
    add_hunt_crossley_contact(b, "rub", K, f_disk, ring, {0.05, 0.051}, n, 1e9, 0.1, 0.1, 0.0);
  });
  throws_with("clearance", [&] {
    add_hunt_crossley_contact(b, "rub", K, f_disk, ring, {0.05, 0.05}, n, 1e9, 0.1, 0.1, 1e-3);
  });
  throws_with("same frame", [&] {
    add_hunt_crossley_contact(b, "rub", K, ring, ring, {0.05, 0.051}, n, 1e9, 0.1, 0.1, 1e-3);
  });
  throws_with("normal", [&] {
    add_hunt_crossley_contact(b, "rub", ContactKind::kSpherePlane, f_disk, ring, {0.05, 0.0},
                              Eigen::Vector3d::Zero(), 1e9, 0.1, 0.1, 1e-3);
  });
  CHECK_THROWS_AS(hunt_crossley_alpha(0.0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(hunt_crossley_alpha(0.5, 0.0), std::invalid_argument);
  // A frame index beyond the model is caught when the model is built (ForceElement::validate).
  add_hunt_crossley_contact(b, "rub", K, f_disk, 7, {0.05, 0.051}, n, 1e9, 0.1, 0.1, 1e-3);
  REQUIRE_THROWS_WITH(b.build(), Catch::Matchers::Contains("rub") &&
                                     Catch::Matchers::Contains("frame index 7"));
}

TEST_CASE("Hunt-Crossley (H6): a contour pressed deeper than its size stops the run",
          "[contacts][regularised][errors]") {
  // A ball of radius 0.1 m at 10 m/s into a plane of c_c = 100 N/m^1.5: the force cannot stop
  // it before it is through (0.5 m v^2 = 50 J against c_c delta^2.5 / 2.5 = 0.8 J at 0.1 m).
  // The run must stop with the element's name, not carry on to 1e200.
  const Model model =
      test::hc_ball(1.0, 0.1, 0.0, 0.0, -10.0, 0.0, 100.0, 0.0, 0.0, 1e-3, midpoint(1e-4));
  Data data = make_data(model);
  REQUIRE_THROWS_WITH([&] { for (int k = 0; k < 1000; ++k) step(model, data); }(),
                      Contains("contact 'ball-plane'") && Contains("exceeds 0.1 m") &&
                          Contains("blown up") && Contains("dt = 0.0001 s"));
  CHECK(data.t == Approx(0.01).margin(2e-4));  // through at 0.1 m / 10 m/s
  // A point contact (radius 0) has no size: no limit.
  const Model point = test::hc_point_block(1.0, 0.0, 0.0, -10.0, 0.0, 100.0, 0.0, 0.0, 1e-3,
                                           midpoint(1e-4));
  Data dp = make_data(point);
  for (int k = 0; k < 1000; ++k) step(point, dp);
  CHECK(dp.q(1) < -0.5);
}

TEST_CASE("Hunt-Crossley ball drop: restitution close to e for alpha = (1 - e) / v_in",
          "[contacts][regularised]") {
  const double v_in = 1.0, c_c = 1e9, dt = 1e-6;
  // Undamped: the midpoint scheme is symplectic on the elastic contact, the ball leaves at v_in;
  // Hertz: delta_max = (5 m v^2 / (4 c_c))^(2/5).
  const Impact elastic = drop(1.0, v_in, c_c, dt, IntegratorKind::kMoreauMidpoint);
  CHECK(elastic.e == Approx(1.0).margin(tol::kRegularisedElastic));
  CHECK(elastic.max_delta == Approx(std::pow(5.0 * v_in * v_in / (4.0 * c_c), 0.4)).epsilon(1e-3));
  for (double e : {0.9, 0.7}) {
    CAPTURE(e);
    const Impact impact = drop(e, v_in, c_c, dt, IntegratorKind::kMoreauMidpoint);
    CHECK(impact.min_F_N_closed >= 0.0);
    CHECK(impact.e == Approx(e).margin(e > 0.8 ? tol::kHuntCrossleyRestitution09
                                               : tol::kHuntCrossleyRestitution07));
    // The relation errs on the elastic side (less dissipation than asked for), as known for
    // Hunt & Crossley's linearised derivation.
    CHECK(impact.e > e);
    // Scaling delta by delta_max and t by delta_max / v_in leaves alpha v_in = 1 - e as the only
    // parameter: the restitution does not depend on v_in or c_c.
    const Impact scaled = drop(e, 0.2, 1e10, dt, IntegratorKind::kMoreauMidpoint);
    CHECK(scaled.e == Approx(impact.e).margin(tol::kHuntCrossleyScaling));
  }
}

TEST_CASE("Hunt-Crossley resting ball: static penetration (m g / c_c)^(2/3)",
          "[contacts][regularised]") {
  const double m = 2.0, R = 0.05, c_c = 1e8, alpha = 50.0;
  const double delta_s = std::pow(m * test::kG / c_c, 2.0 / 3.0);
  // Released touching, at rest; the contact damping settles the bounce.
  const Model model =
      test::hc_ball(m, R, 0.0, 0.0, 0.0, test::kG, c_c, alpha, 0.3, 1e-3, midpoint(1e-5));
  Data data = make_data(model);
  for (int k = 0; k < 20000; ++k) step(model, data);
  const HuntCrossleyState s = hunt_crossley_state(model, data, "ball-plane");
  CHECK(s.delta == Approx(delta_s).epsilon(tol::kRegularisedStatic));
  CHECK(s.F_N == Approx(m * test::kG).epsilon(tol::kRegularisedStatic));
  CHECK(std::abs(data.u(1)) <= 1e-9);
}

TEST_CASE("smoothed Coulomb: mu F_N while sliding, proportional to the slip below v_eps",
          "[contacts][regularised]") {
  const double m = 1.0, mu = 0.3, v0 = 1.0, v_eps = 1e-3, c_c = 1e8, dt = 1e-5;
  const double g = test::kG;
  const double delta_s = std::pow(m * g / c_c, 2.0 / 3.0);
  // Block on a point contact, started at its static penetration and sliding at v0.
  const Model model =
      test::hc_point_block(m, -delta_s, v0, 0.0, g, c_c, 20.0, mu, v_eps, midpoint(dt));
  Data data = make_data(model);
  const HuntCrossleyContact* contact = find_hunt_crossley_contact(model, "block-plane");
  REQUIRE(contact != nullptr);
  double max_sliding_error = 0.0, max_creep_error = 0.0, max_speed_error = 0.0, min_v = v0;
  int sliding_steps = 0, creep_steps = 0, aiding_steps = 0;
  const double t_stop = v0 / (mu * g);
  for (int k = 0; k < static_cast<int>(1.2 * t_stop / dt); ++k) {
    const HuntCrossleyState s = contact->state(model, data);  // the force of the coming step
    const double slip = s.gd_T.norm();
    if (slip > v_eps) {
      ++sliding_steps;
      max_sliding_error =
          std::max(max_sliding_error, std::abs(s.F_T.norm() - mu * s.F_N) / (mu * s.F_N));
      if (!(s.F_T.dot(s.gd_T) < 0.0)) ++aiding_steps;
    } else if (slip > 0.0) {
      ++creep_steps;
      max_creep_error =
          std::max(max_creep_error, (s.F_T + mu * s.F_N * s.gd_T / v_eps).norm() / (mu * s.F_N));
    }
    step(model, data);
    min_v = std::min(min_v, data.u(0));
    if (data.u(0) > 10 * v_eps)  // constant deceleration mu g while sliding fast
      max_speed_error = std::max(max_speed_error, std::abs(data.u(0) - (v0 - mu * g * data.t)));
  }
  CHECK(sliding_steps > 30000);
  CHECK(creep_steps > 100);
  CHECK(aiding_steps == 0);  // friction opposes the slip
  CHECK(max_sliding_error <= tol::kRegularisedLaw);
  CHECK(max_creep_error <= tol::kRegularisedLaw);
  CHECK(max_speed_error <= tol::kRegularisedSlideSpeed);
  CHECK(min_v >= 0.0);  // the creep decays without reversing (dt mu g / v_eps < 1)
  // Sliding distance: (v0^2 - v_eps^2) / (2 mu g) at constant deceleration down to v_eps, then
  // the exponential creep v_eps e^(-t / tau), tau = v_eps / (mu g), adds v_eps tau:
  //   x_stop = (v0^2 + v_eps^2) / (2 mu g)   (the regularisation's share here: 1e-6 of x_stop)
  CHECK(data.q(0) ==
        Approx((v0 * v0 + v_eps * v_eps) / (2 * mu * g)).epsilon(tol::kRegularisedSlideDistance));
}

TEST_CASE("Hunt-Crossley ring contact: friction moments from the lever arms [T 2.78]",
          "[contacts][regularised]") {
  // Disk (spin omega_d) pressed 1e-5 m into a free ring body (spin omega_r) at the +x wall.
  const double R_d = 0.05, R_r = 0.051, c_c = 1e9, mu = 0.2, v_eps = 1e-3, delta = 1e-5;
  auto h_of = [&](double omega_d, double omega_r) {
    ModelBuilder b;
    b.add_planar_body("disk", 1.0, 1e-3, {R_r - R_d + delta, 0.0, 0.0}, {0.0, 0.0, omega_d});
    b.add_planar_body("ring", 5.0, 1e-2, {0.0, 0.0, 0.0}, {0.0, 0.0, omega_r});
    add_hunt_crossley_contact(b, "rub", ContactKind::kCircleInCircle, b.find_frame("disk"),
                              b.find_frame("ring"), {R_d, R_r}, Eigen::Vector3d::UnitZ(), c_c, 0.0,
                              mu, v_eps);
    const Model model = b.build();
    Data data = make_data(model);
    evaluate_frames(model, data);
    compute_h(model, data);
    return Eigen::VectorXd(data.h);
  };
  const double F_N = c_c * std::pow(delta, 1.5);
  // Spinning disk, ring at rest: slip +R_d omega_d along +y; friction -mu F_N on the disk.
  const Eigen::VectorXd h = h_of(100.0, 0.0);
  CHECK(h(0) == Approx(-F_N).epsilon(tol::kRegularisedLaw));             // normal, inward
  CHECK(h(1) == Approx(-mu * F_N).epsilon(tol::kRegularisedLaw));        // friction on the disk
  CHECK(h(2) == Approx(-R_d * mu * F_N).epsilon(tol::kRegularisedLaw));  // brakes the spin
  CHECK(h(3) == Approx(F_N).epsilon(tol::kRegularisedLaw));              // actio = reactio
  CHECK(h(4) == Approx(mu * F_N).epsilon(tol::kRegularisedLaw));
  CHECK(h(5) == Approx(R_r * mu * F_N).epsilon(tol::kRegularisedLaw));  // (d_F / 2) |F_T|
  // Ring surface moving with the rim (omega_r R_r = omega_d R_d): no slip, no friction.
  const Eigen::VectorXd h0 = h_of(100.0, 100.0 * R_d / R_r);
  CHECK(std::abs(h0(1)) <= tol::kRegularisedLaw * F_N);
  CHECK(std::abs(h0(5)) <= tol::kRegularisedLaw * F_N * R_r);
}

TEST_CASE("Hunt-Crossley ring contact: [T 2.75]'s rotation-only slip (H3a) ignores the centre",
          "[contacts][regularised]") {
  // Disk pressed 1e-5 m into a ring at rest at the +x wall; contact point p = c + R_d e_x, so
  // its material velocity is v_c + omega_d R_d e_y. (H3) sees all of it, (H3a) only the spin.
  const double R_d = 0.05, R_r = 0.051, c_c = 1e9, mu = 0.2, v_eps = 1e-3, delta = 1e-5;
  const double F_N = c_c * std::pow(delta, 1.5);
  auto h_of = [&](FrictionSlip slip, double v_y, double omega_d) {
    ModelBuilder b;
    b.add_planar_body("disk", 1.0, 1e-3, {R_r - R_d + delta, 0.0, 0.0}, {0.0, v_y, omega_d});
    b.add_planar_body("ring", 5.0, 1e-2, {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    HuntCrossleyParameters p;
    p.name = "rub";
    p.kind = ContactKind::kCircleInCircle;
    p.frame1 = b.find_frame("disk");
    p.frame2 = b.find_frame("ring");
    p.radius1 = R_d;
    p.radius2 = R_r;
    p.c_c = c_c;
    p.mu = mu;
    p.v_eps = v_eps;
    p.slip = slip;
    add_hunt_crossley_contact(b, std::move(p));
    const Model model = b.build();
    Data data = make_data(model);
    evaluate_frames(model, data);
    compute_h(model, data);
    return Eigen::VectorXd(data.h);
  };
  const FrictionSlip points = FrictionSlip::kContactPoints, spin = FrictionSlip::kSpin;
  // Spin only, centre at rest: both slips are R_d omega_d e_y, the same forces.
  CHECK((h_of(spin, 0.0, 100.0) - h_of(points, 0.0, 100.0)).norm() <= tol::kRegularisedLaw * F_N);
  // Centre sliding along the wall, no spin: (H3) brakes it with mu F_N, (H3a) has no slip.
  CHECK(h_of(points, 0.5, 0.0)(1) == Approx(-mu * F_N).epsilon(tol::kRegularisedLaw));
  CHECK(std::abs(h_of(spin, 0.5, 0.0)(1)) <= tol::kRegularisedLaw * F_N);
  // Rolling on the wall (v_c = -omega_d R_d e_y, the contact point at rest): no friction under
  // (H3); under (H3a) the full mu F_N against the spin, on the disk and on the ring.
  const double omega = 100.0;
  const Eigen::VectorXd rolling_points = h_of(points, -omega * R_d, omega);
  const Eigen::VectorXd rolling_spin = h_of(spin, -omega * R_d, omega);
  CHECK(std::abs(rolling_points(1)) <= tol::kRegularisedLaw * F_N);
  CHECK(rolling_spin(1) == Approx(-mu * F_N).epsilon(tol::kRegularisedLaw));
  CHECK(rolling_spin(2) == Approx(-R_d * mu * F_N).epsilon(tol::kRegularisedLaw));
  CHECK(rolling_spin(4) == Approx(mu * F_N).epsilon(tol::kRegularisedLaw));
  CHECK(rolling_spin(0) == Approx(-F_N).epsilon(tol::kRegularisedLaw));  // the normal force alike
}

TEST_CASE("set-valued and regularised contact agree: disk pressed into a ring by a constant force",
          "[contacts][regularised]") {
  // A spinning disk (spin held by a large polar inertia) pressed by F along +x against the ring
  // wall slides (slip R_d omega >> v_eps) and settles where N n + F_T balances F:
  //   psi = -atan(mu) (contact angle),  N = F / sqrt(1 + mu^2),  |F_T| = mu N.
  const double m = 1.0, R_d = 0.05, c = 1e-3, F = 100.0, mu = 0.3, omega = 50.0;
  const double N = F / std::sqrt(1.0 + mu * mu), psi = -std::atan(mu);
  auto model_of = [&](bool regularised, double dt) {
    ModelBuilder b;
    b.options().dt = dt;
    if (regularised) b.options().integrator = IntegratorKind::kMoreauMidpoint;
    b.add_planar_body("disk", m, 1e6, {c * std::cos(psi), c * std::sin(psi), 0.0},
                      {0.0, 0.0, omega});
    const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
    const int disk = b.find_frame("disk");
    if (regularised)
      add_hunt_crossley_contact(b, "rub", ContactKind::kCircleInCircle, disk, ring, {R_d, R_d + c},
                                Eigen::Vector3d::UnitZ(), 1e9, 10.0, mu, 1e-3);
    else
      add_ring_contact(b, "rub", disk, ring, R_d, R_d + c, FrictionKind::kPlanar, mu, 0.0);
    add_force(b, "press", disk, {F, 0.0, 0.0});
    return b.build();
  };
  // Set-valued: La / dt along n and t1 of the ring contact.
  const double dt_s = 1e-4;
  const Model ms = model_of(false, dt_s);
  Data ds = make_data(ms);
  for (int k = 0; k < 1000; ++k) step(ms, ds);
  const ContactGeometry geo =
      circle_in_circle(ds.frames[0].r, R_d, Eigen::Vector3d::Zero(), R_d + c,
                       Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  ContactGeometry tangents = geo;
  planar_tangents(Eigen::Vector3d::UnitZ(), tangents);
  const double N_set = ds.La(0) / dt_s;
  const Eigen::Vector3d F_T_set = ds.La(1) / dt_s * tangents.t1;
  // Regularised: time mean over the last 0.05 s (the contact damping settles the start).
  const double dt_r = 1e-5;
  const Model mr = model_of(true, dt_r);
  Data dr = make_data(mr);
  double N_reg = 0.0, delta_reg = 0.0;
  Eigen::Vector3d F_T_reg = Eigen::Vector3d::Zero();
  int samples = 0;
  for (int k = 0; k < 10000; ++k) {
    step(mr, dr);
    if (k >= 5000) {
      const HuntCrossleyState s = hunt_crossley_state(mr, dr, "rub");
      N_reg += s.F_N;
      F_T_reg += s.F_T;
      delta_reg += s.delta;
      ++samples;
    }
  }
  N_reg /= samples;
  F_T_reg /= samples;
  delta_reg /= samples;
  CAPTURE(N, N_set, N_reg, delta_reg);
  CHECK(N_set == Approx(N).epsilon(tol::kRingPressSetValued));
  CHECK(F_T_set.norm() == Approx(mu * N).epsilon(tol::kRingPressSetValued));
  CHECK(N_reg == Approx(N).epsilon(tol::kRingPressRegularised));
  CHECK(F_T_reg.norm() == Approx(mu * N).epsilon(tol::kRingPressRegularised));
  CHECK(delta_reg == Approx(std::pow(N / 1e9, 2.0 / 3.0)).epsilon(tol::kRingPressRegularised));
  // Same friction direction: against the rim's slip, along -(-sin psi, cos psi).
  const Eigen::Vector3d expected = -Eigen::Vector3d(-std::sin(psi), std::cos(psi), 0.0);
  CHECK(F_T_set.normalized().dot(expected) == Approx(1.0).epsilon(1e-6));
  CHECK(F_T_reg.normalized().dot(F_T_set.normalized()) == Approx(1.0).epsilon(1e-6));
}
