// Persistent contact on a curved contour: a disk driven around the inside of a ring by a rotating
// load (synchronous full annular rub, forward whirl at the load speed) for 200 revolutions.
// Steady state in the co-rotating frame: N = F cos(delta) + m Omega^2 c, mu N = F sin(delta), so
//   (1 + mu^2) N^2 - 2 m Omega^2 c N + (m Omega^2 c)^2 - F^2 = 0.
// The velocity-level law with the frozen normal would drift outward by (Omega dt)^2 / 2 of the
// radius per step; with the gap-stabilised law and (S9) the penetration stays at round-off, the
// contact stays closed at every step and friction acts throughout.
#include <catch2/catch.hpp>
#include <cmath>

#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/step.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

TEST_CASE("full annular rub: 200 revolutions without drift, friction throughout",
          "[physics][ring]") {
  const double m = 1.0, R_d = 0.05, c = 1e-3, Omega = 50.0, F = 10.0, mu = 0.2, dt = 1e-4;
  ModelBuilder b;
  b.options().dt = dt;
  // The disk's spin is held (huge polar inertia), as a rotor's spin is prescribed: the rim slides
  // on the ring throughout and friction sits at mu N.
  b.add_planar_body("disk", m, 1e6, {c, 0.0, 0.0}, {0.0, Omega * c, 0.0});
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  add_ring_contact(b, "rub", b.find_frame("disk"), ring, R_d, R_d + c, FrictionKind::kPlanar, mu, 0.0);
  add_rotating_force(b, "load", b.find_frame("disk"), F, Omega, 0.3);
  const Model model = b.build();
  Data data = make_data(model);
  const double w2c = m * Omega * Omega * c;
  const double N = (w2c + std::sqrt(w2c * w2c - (1 + mu * mu) * (w2c * w2c - F * F))) / (1 + mu * mu);
  const double revolutions = 200, T = revolutions * 2 * M_PI / Omega;
  const long steps = std::lround(T / dt);
  long open_steps = 0;
  double max_radial_error = 0.0, max_N_error = 0.0, max_friction_error = 0.0;
  for (long k = 0; k < steps; ++k) {
    step(model, data);
    if (!data.active[0]) ++open_steps;
    if (data.t > 0.2 * T) {  // after the transient
      max_radial_error = std::max(max_radial_error, std::abs(std::hypot(data.q(0), data.q(1)) - c));
      max_N_error = std::max(max_N_error, std::abs(data.La(0) / dt - N));
      max_friction_error = std::max(max_friction_error, std::abs(std::abs(data.La(1)) - mu * data.La(0)) / dt);
    }
  }
  CHECK(open_steps == 0);
  CHECK(max_radial_error <= tol::kRingRadialDrift);
  CHECK(data.run_stats.max_penetration <= tol::kRingRadialDrift);
  CHECK(max_N_error <= tol::kRingNormalForce * N);
  CHECK(max_friction_error <= 1e-6 * N);
}
