// Element builders: a rotating load on a free mass against the closed-form response; joints and
// springs built through the named constructors behave like the engine's own kinds.
#include <catch2/catch.hpp>
#include <cmath>

#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/step.h"

using namespace rubsim;

TEST_CASE("rotating force on a free mass: closed-form velocity", "[elements][load]") {
  // m v' = F (cos W t, sin W t)  =>  v = F/(m W) (sin W t, 1 - cos W t).
  ModelBuilder b;
  b.options().dt = 1e-4;
  const double m = 2.0, F = 3.0, W = 40.0;
  b.add_planar_body("mass", m, 0.1, Eigen::Vector3d::Zero());
  add_rotating_force(b, "unbalance", b.find_frame("mass"), F, W, 0.0);
  const Model model = b.build();
  Data data = make_data(model);
  for (int k = 0; k < 5000; ++k) step(model, data);
  const double t = data.t;
  CHECK(data.u(0) == Approx(F / (m * W) * std::sin(W * t)).margin(1e-6));
  CHECK(data.u(1) == Approx(F / (m * W) * (1.0 - std::cos(W * t))).margin(1e-6));
}

TEST_CASE("solid inertias", "[elements]") {
  const Eigen::Matrix3d J = cylinder_inertia(2.0, 0.1, 0.0);
  CHECK(J(2, 2) == Approx(0.01));
  CHECK(J(0, 0) == Approx(0.005));
  CHECK(sphere_inertia(1.0, 0.5)(1, 1) == Approx(0.1));
  CHECK(box_inertia(12.0, 1.0, 2.0, 3.0)(0, 0) == Approx(13.0));
}

TEST_CASE("mass on a spring-damper along a prismatic guide: damped oscillation", "[elements]") {
  // m x'' + d x' + k x = 0 with x(0) = x0: amplitude decays as exp(-d t / (2 m)).
  ModelBuilder b;
  b.options().dt = 1e-4;
  const double m = 1.0, k = 400.0, d = 2.0, x0 = 0.01;
  b.add_planar_body("slider", m, 0.01, {x0, 0.0, 0.0});
  const int anchor = b.add_frame("anchor", -1, {-0.5, 0.0, 0.0});
  const int guide = b.add_frame("guide", -1, Eigen::Vector3d::Zero());
  add_spring_damper(b, "spring", anchor, b.find_frame("slider"), k, d, 0.5);
  add_prismatic_joint(b, "guide", guide, b.find_frame("slider"));
  const Model model = b.build();
  Data data = make_data(model);
  const double wd = std::sqrt(k / m - d * d / (4 * m * m));
  for (int s = 0; s < 10000; ++s) step(model, data);
  const double t = data.t;
  const double x = x0 * std::exp(-d * t / (2 * m)) *
                   (std::cos(wd * t) + d / (2 * m * wd) * std::sin(wd * t));
  CHECK(data.q(0) == Approx(x).margin(2e-5));
  CHECK(std::abs(data.q(1)) < 1e-12);
  CHECK(std::abs(data.q(2)) < 1e-12);
}

TEST_CASE("ring contact builder: disk held by a ring against gravity", "[elements][contacts]") {
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.set_gravity({0.0, -9.81, 0.0});
  b.add_planar_body("disk", 1.0, 0.5 * 0.04 * 0.04, {0.0, 0.0, 0.0});
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  add_ring_contact(b, "rub", b.find_frame("disk"), ring, 0.04, 0.0403, FrictionKind::kPlanar, 0.3,
                   0.0);
  const Model model = b.build();
  Data data = make_data(model);
  for (int s = 0; s < 5000; ++s) step(model, data);
  // Resting at the bottom of the ring: centre at -clearance, normal force m g.
  CHECK(data.q(1) == Approx(-3e-4).margin(1e-7));
  CHECK(data.La(0) / 1e-4 == Approx(9.81).epsilon(1e-6));
}
