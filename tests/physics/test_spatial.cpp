// Spatial rigid bodies: torque-free motion conserves angular momentum and energy; a sliding
// sphere ends rolling at 5/7 of its initial speed (spatial Coulomb friction with the disk law).
#include <catch2/catch.hpp>
#include <Eigen/Geometry>
#include <cmath>

#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

TEST_CASE("free spatial body: angular momentum and energy conserved", "[physics][spatial]") {
  ModelBuilder b;
  b.options().dt = 1e-4;
  Eigen::Matrix3d I = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  // Spin near the intermediate axis: the hard case (Dzhanibekov tumbling).
  b.add_spatial_body("body", 1.0, I, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity(),
                     Eigen::Vector3d::Zero(), Eigen::Vector3d(0.01, 5.0, 0.01));
  const Model model = b.build();
  Data data = make_data(model);
  auto momentum = [&]() {
    const Eigen::Quaterniond p(data.q(3), data.q(4), data.q(5), data.q(6));
    return Eigen::Vector3d(p.toRotationMatrix() * (I * data.u.tail<3>()));
  };
  const Eigen::Vector3d L0 = momentum();
  const double E0 = kinetic_energy(model, data);
  double max_dL = 0.0, max_dE = 0.0;
  for (int k = 0; k < 20000; ++k) {
    step(model, data);
    max_dL = std::max(max_dL, (momentum() - L0).norm());
    max_dE = std::max(max_dE, std::abs(kinetic_energy(model, data) - E0));
  }
  CHECK(max_dL <= tol::kFreeBodyMomentum * L0.norm());
  CHECK(max_dE <= tol::kFreeBodyEnergy * E0);
  CHECK(std::abs(data.q.segment<4>(3).norm() - 1.0) <= 1e-12);
}

TEST_CASE("sliding sphere ends rolling at 5/7 of its speed", "[physics][spatial][friction]") {
  const double R = 0.05, m = 0.2, v0 = 1.0, mu = 0.3, dt = 1e-4;
  ModelBuilder b;
  b.options().dt = dt;
  b.set_gravity({0.0, 0.0, -test::kG});
  const double J = 0.4 * m * R * R;
  b.add_spatial_body("ball", m, Eigen::Matrix3d::Identity() * J, Eigen::Vector3d(0, 0, R),
                     Eigen::Quaterniond::Identity(), Eigen::Vector3d(v0, 0.3 * v0, 0),
                     Eigen::Vector3d::Zero());
  Contact c;
  c.name = "ball-floor";
  c.kind = ContactKind::kSpherePlane;
  c.frame1 = b.find_frame("ball");
  c.frame2 = b.add_frame("floor", -1, Eigen::Vector3d::Zero());
  c.radius1 = R;
  c.normal = Eigen::Vector3d::UnitZ();
  c.friction = FrictionKind::kSpatial;
  c.mu = mu;
  b.add_contact(c);
  const Model model = b.build();
  Data data = make_data(model);
  // Sliding phase lasts 2 v0' / (7 mu g) with v0' = |v0|.
  const double speed0 = std::hypot(v0, 0.3 * v0);
  const double t_roll = 2.0 * speed0 / (7.0 * mu * test::kG);
  while (data.t < 2.0 * t_roll) step(model, data);
  const Eigen::Vector3d v = data.u.head<3>();
  CHECK(v.head<2>().norm() == Approx(5.0 / 7.0 * speed0).epsilon(tol::kRollingSpeed));
  // Direction kept (friction opposes the slip, which stays parallel to v0).
  CHECK(std::abs(v.y() / v.x() - 0.3) <= 1e-6);
  // Rolling: contact point at rest.
  const Eigen::Quaterniond p(data.q(3), data.q(4), data.q(5), data.q(6));
  const Eigen::Vector3d omega_world = p.toRotationMatrix() * data.u.tail<3>();
  const Eigen::Vector3d v_contact = v + omega_world.cross(Eigen::Vector3d(0, 0, -R));
  CHECK(v_contact.norm() <= tol::kRollingSlip);
}
