// Tiny real models with the regularised (Hunt-Crossley) contact for tests/contacts (no mocks of
// physics). Planar bodies on ground frames; each factory returns a ready Model.
#pragma once

#include <cmath>

#include "elements/regularised.h"
#include "engine/model_builder.h"

namespace rubsim::test {

/// Ball (planar body, mass m, radius R, J = 2/5 m R^2) with its lowest point at height y0 above
/// the ground plane y = 0 (negative: penetration), velocity (vx, vy); Hunt-Crossley sphere-plane
/// contact "ball-plane". Gravity g along -y (0: none). Friction mu, v_eps.
inline Model hc_ball(double m, double R, double y0, double vx, double vy, double g, double c_c,
                     double alpha, double mu, double v_eps, const Options& options) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -g, 0.0});
  b.add_planar_body("ball", m, 0.4 * m * R * R, {0.0, R + y0, 0.0}, {vx, vy, 0.0});
  const int plane = b.add_frame("plane", -1, Eigen::Vector3d::Zero());
  add_hunt_crossley_contact(b, "ball-plane", ContactKind::kSpherePlane, b.find_frame("ball"), plane,
                            {R, 0.0}, Eigen::Vector3d::UnitY(), c_c, alpha, mu, v_eps);
  return b.build();
}

/// Block (planar body, mass m, J = m (0.1 m)^2 / 6) resting on the ground plane y = 0 through a
/// point contact (radius 0) at its centre, at height y0 (negative: penetration), velocity
/// (vx, vy); Hunt-Crossley contact "block-plane", gravity g along -y. The contact force passes
/// through the centre, so the block never turns.
inline Model hc_point_block(double m, double y0, double vx, double vy, double g, double c_c,
                            double alpha, double mu, double v_eps, const Options& options) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -g, 0.0});
  b.add_planar_body("block", m, m * 0.01 / 6.0, {0.0, y0, 0.0}, {vx, vy, 0.0});
  const int plane = b.add_frame("plane", -1, Eigen::Vector3d::Zero());
  add_hunt_crossley_contact(b, "block-plane", ContactKind::kSpherePlane, b.find_frame("block"),
                            plane, {0.0, 0.0}, Eigen::Vector3d::UnitY(), c_c, alpha, mu, v_eps);
  return b.build();
}

}  // namespace rubsim::test
