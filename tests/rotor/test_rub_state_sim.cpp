// Rub-state classification of real simulations (planar disk in a fixed ring, no mocks), with the
// set-valued contact and with the regularised Hunt-Crossley contact:
//   - a disk driven around the ring by a synchronous rotating load is synchronous full annular
//     rub, whirl ratio 1, contact fraction 1, normal force at the steady-state solution
//     (1 + mu^2) N^2 - 2 m Omega^2 c N + (m Omega^2 c)^2 - F^2 = 0 (tests/physics/test_ring.cpp);
//   - a fast-spinning disk on a soft shaft spring (Jeffcott: k, d, omega_n = sqrt(k / m)) thrown
//     against the ring with dry friction mu develops backward whirl: friction at the contact point
//     opposes the rim's slip R_d omega and drives the centre against the spin; the whirl speeds up
//     until the rim rolls on the ring, whirl omega_w = -omega R_d / c (ratio -R_d / c), held by
//     N = (m omega_w^2 - k) c > 0 (omega_w > omega_n) [dry-friction backward whirl, rolling].
#include <catch2/catch.hpp>
#include <cmath>

#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "elements/regularised.h"
#include "engine/data.h"
#include "engine/step.h"
#include "rotor/rub_state.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
using rotor::RubClassification;
using rotor::RubHistory;
using rotor::RubState;

namespace {

enum class Law { kSetValued, kHuntCrossley };

struct Disk {
  double m = 1.0, R_d = 0.05, c = 1e-3;  ///< [kg], disk radius, radial clearance [m]
  double omega = 50.0;                   ///< initial spin [rad/s], held by J = 1e6 kg m^2
  Eigen::Vector3d q0 = Eigen::Vector3d::Zero(), u0 = Eigen::Vector3d::Zero();
  double mu = 0.2, e = 0.0;                    ///< Coulomb; Newton (set-valued) or HC restitution
  double c_c = 1e9, v_in = 1.0, v_eps = 1e-3;  ///< Hunt-Crossley stiffness, alpha's v_in, sat
  double k = 0.0, d = 0.0;                     ///< shaft spring to the ring centre [N/m], [N s/m]
  double F = 0.0, Omega_F = 0.0;               ///< synchronous rotating load [N], its speed [rad/s]
};

Model disk_model(const Disk& s, Law law, double dt) {
  ModelBuilder b;
  b.options().dt = dt;
  if (law == Law::kHuntCrossley) b.options().integrator = IntegratorKind::kMoreauMidpoint;
  Eigen::Vector3d u0 = s.u0;
  u0(2) = s.omega;
  b.add_planar_body("disk", s.m, 1e6, s.q0, u0);
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  const int disk = b.find_frame("disk");
  if (law == Law::kSetValued) {
    add_ring_contact(b, "rub", disk, ring, s.R_d, s.R_d + s.c, FrictionKind::kPlanar, s.mu, s.e);
  } else {
    const double alpha = s.e > 0.0 ? hunt_crossley_alpha(s.e, s.v_in) : 10.0;
    add_hunt_crossley_contact(b, "rub", ContactKind::kCircleInCircle, disk, ring,
                              {s.R_d, s.R_d + s.c}, Eigen::Vector3d::UnitZ(), s.c_c, alpha, s.mu,
                              s.v_eps);
  }
  if (s.k > 0.0) add_spring_damper(b, "shaft", ring, disk, s.k, s.d, 0.0);
  if (s.F > 0.0) add_rotating_force(b, "load", disk, s.F, s.Omega_F, 0.3);
  return b.build();
}

// Runs for t_end, sampling every `every` steps: centre (x, y), spin angle, contact, normal force.
RubHistory run(const Model& model, double t_end, int every, double c) {
  Data data = make_data(model);
  const double dt = model.options.dt;
  const HuntCrossleyContact* hc = find_hunt_crossley_contact(model, "rub");
  RubHistory h;
  h.delta0 = c;
  const long steps = std::lround(t_end / dt);
  for (long k = 0; k <= steps; ++k) {
    if (k > 0) step(model, data);
    if (k % every != 0) continue;
    h.t.push_back(data.t);
    h.x.push_back(data.q(0));
    h.y.push_back(data.q(1));
    h.gamma.push_back(data.q(2));
    const double la_N = hc ? hc->state(model, data).F_N : data.La(0) / dt;
    h.la_N.push_back(la_N);
    h.contact.push_back(la_N > 0.0 ? 1 : 0);
  }
  return h;
}

}  // namespace

TEST_CASE("rub state of a simulation: rotating load gives synchronous full annular rub",
          "[rotor][rub_state][physics]") {
  Disk s;
  s.Omega_F = s.omega;  // the load turns with the spin (an unbalance)
  s.F = 10.0;
  s.q0 << s.c, 0.0, 0.0;
  s.u0 << 0.0, s.omega * s.c, 0.0;
  // Steady normal force at orbit radius e (c, plus the penetration for the regularised law).
  auto steady_N = [&](double e) {
    const double w2c = s.m * s.omega * s.omega * e, mu2 = 1.0 + s.mu * s.mu;
    return (w2c + std::sqrt(w2c * w2c - mu2 * (w2c * w2c - s.F * s.F))) / mu2;
  };
  const double T_rev = 2.0 * M_PI / s.omega;
  for (Law law : {Law::kSetValued, Law::kHuntCrossley}) {
    CAPTURE(law == Law::kSetValued ? "set-valued" : "Hunt-Crossley");
    const bool sv = law == Law::kSetValued;
    const Model model = disk_model(s, law, sv ? 1e-4 : 1e-5);
    const RubClassification c = rotor::classify_rub(run(model, 12.5 * T_rev, sv ? 1 : 10, s.c));
    REQUIRE(c.revolutions.size() == 12);
    for (const rotor::RevolutionStats& r : c.revolutions) {
      if (r.index < 2) continue;  // the start's transient
      const double N = steady_N(r.mean_radius);
      CAPTURE(r.index, r.whirl_ratio, r.mean_force, r.mean_radius, N);
      CHECK(r.state == RubState::kFullAnnularRub);
      CHECK(r.whirl_ratio == Approx(1.0).margin(tol::kRubStateSynchronous));
      CHECK(r.contact_fraction == 1.0);
      CHECK(r.impacts == 0);
      CHECK(r.mean_force == Approx(N).epsilon(tol::kRubStateFullRubForce));
    }
    CHECK(c.summary.dominant == RubState::kFullAnnularRub);
    CHECK(c.summary.final_state == RubState::kFullAnnularRub);
  }
}

TEST_CASE("rub state of a simulation: dry friction after an impact develops backward whirl",
          "[rotor][rub_state][physics]") {
  // omega_n = 100 rad/s; rolling whirl omega R_d / c = 1000 rad/s > omega_n: N ~ 990 N.
  Disk s;
  s.R_d = 0.01;
  s.omega = 100.0;
  s.mu = 0.3;
  s.k = 1e4;
  s.d = 2.0;              // zeta = 0.01
  s.u0 << 1.0, 0.0, 0.0;  // thrown from the centre against the ring at 1 m/s
  const double T_rev = 2.0 * M_PI / s.omega;
  for (Law law : {Law::kSetValued, Law::kHuntCrossley}) {
    const bool sv = law == Law::kSetValued;
    CAPTURE(sv ? "set-valued" : "Hunt-Crossley");
    Disk si = s;
    if (!sv) {
      si.c_c = 1e10;  // penetration ~2e-5 m at 1000 N, 2 % of c
      si.e = 0.3;
    }
    const Model model = disk_model(si, law, sv ? 1e-5 : 2e-6);
    const RubClassification c = rotor::classify_rub(run(model, 6 * T_rev, sv ? 1 : 5, s.c));
    REQUIRE(c.revolutions.size() >= 5);
    for (const rotor::RevolutionStats& r : c.revolutions) {
      if (r.index < 1) continue;  // the impact and the spin-up of the whirl
      // Rolling without slip: whirl ratio -R_d / e and N = (m omega_w^2 - k) e at the orbit
      // radius e (c, plus the penetration for the regularised law).
      const double e = r.mean_radius, omega_w = s.omega * s.R_d / e;
      CAPTURE(r.index, r.whirl_ratio, r.mean_force, r.mean_radius, r.contact_fraction);
      CHECK(r.state == RubState::kBackwardWhirl);
      CHECK(r.contact_fraction == 1.0);
      CHECK(r.whirl_ratio ==
            Approx(-s.R_d / e)
                .epsilon(sv ? tol::kRubStateRolling : tol::kRubStateRollingRegularised));
      CHECK(r.mean_force ==
            Approx((s.m * omega_w * omega_w - s.k) * e)
                .epsilon(sv ? tol::kRubStateRolling : tol::kRubStateRollingRegularised));
      if (sv) CHECK(std::abs(e - s.c) <= 1e-10);  // no drift of the set-valued orbit
    }
    CHECK(c.summary.dominant == RubState::kBackwardWhirl);
    CHECK(c.summary.final_state == RubState::kBackwardWhirl);
  }
}
