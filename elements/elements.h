// Element builders: named constructors for the bodies, joints and force elements that the engine
// advances (engine/model.h holds the closed set of kinds). Each returns the element's index and
// leaves validation with units to ModelBuilder::build(). The electromagnetic actuator and the
// actuated linkage of the active auxiliary bearing (issue 5) will live here too.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/model_builder.h"

namespace rubsim {

// ---- inertia of homogeneous solids about their centre [kg m^2] ---------------------------------
/// Solid disk or cylinder of mass m, radius R, length L about its own axis z: J_p = m R^2 / 2,
/// diametral J_d = m (3 R^2 + L^2) / 12.
Eigen::Matrix3d cylinder_inertia(double m, double R, double L);
/// Solid sphere: 2/5 m R^2.
Eigen::Matrix3d sphere_inertia(double m, double R);
/// Box with edge lengths a, b, c along x, y, z: m (b^2 + c^2) / 12, ...
Eigen::Matrix3d box_inertia(double m, double a, double b, double c);

// ---- joints (bilateral constraints, design section 6) ------------------------------------------
/// Planar revolute joint: origins of frame1 and frame2 coincide in the x-y plane; optional viscous
/// friction d [N m s] on the relative rotation.
int add_revolute_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2,
                       double d_viscous = 0.0);
/// Planar prismatic joint: origin of frame2 on the x axis of frame1, no relative rotation;
/// optional viscous friction d [N s/m] on the sliding.
int add_prismatic_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2,
                        double d_viscous = 0.0);
/// Fixed joint, planar (3 rows) or spatial (6 rows).
int add_fixed_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2, bool planar);
/// Spherical joint (3 rows): origins coincide.
int add_spherical_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2);

// ---- force elements -----------------------------------------------------------------------------
/// Point-to-point spring-damper: f = k (l - l0) + d l' [N], k [N/m], d [N s/m], l0 [m].
int add_spring_damper(ModelBuilder& b, const std::string& name, int frame1, int frame2, double k,
                      double d, double l0);
/// Force F0 [N] and torque M0 [N m] (world components) on a frame, shaped by f(t).
int add_force(ModelBuilder& b, const std::string& name, int frame, const Eigen::Vector3d& F0,
              const Eigen::Vector3d& M0 = Eigen::Vector3d::Zero(), const TimeFunction& shape = {});
/// Rotating force of amplitude F [N] in the x-y plane, angle Omega t + phase, shaped by f(t)
/// (a synchronous load when Omega is the rotor speed).
int add_rotating_force(ModelBuilder& b, const std::string& name, int frame, double F,
                       double Omega, double phase, const TimeFunction& shape = {});

}  // namespace rubsim
