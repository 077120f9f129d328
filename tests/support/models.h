// Tiny real models for the tests (no mocks of physics). Each factory returns a ready Model.
#pragma once

#include <memory>

#include "engine/model.h"
#include "engine/model_builder.h"

namespace rubsim::test {

constexpr double kG = 9.81;  ///< gravity used by every factory [m/s^2]

/// Ball (planar body, radius R) dropped from height h0 (centre at h0 + R) onto the ground plane
/// y = 0, restitution e, frictionless.
Model bouncing_ball(double h0, double e, const Options& options, double R = 0.1);

/// Block (planar body, 2 corner contacts, half-width a, half-height c) on a plane inclined by
/// alpha, Coulomb mu, initial speed v0 down the slope. Gravity along -y; the plane is the frame
/// rotated by -alpha.
Model block_on_incline(double alpha, double mu, double v0, const Options& options);

/// Pendulum: planar body of mass m and length L (COM at the tip), revolute joint to ground at
/// the origin, released from angle phi0 (from the downward vertical).
Model pendulum(double phi0, const Options& options, double L = 1.0);

/// Slider-crank (closed loop): crank (r) on a ground revolute, rod (l) pinned to the crank and to a
/// slider on a ground prismatic joint along x; initial crank speed omega0. No gravity.
Model slider_crank(double omega0, const Options& options);

/// Disk (radius R_d, mass m, spin omega0, centre velocity v0 along +y) inside a fixed ring of
/// radius R_r, in contact at the +x wall with pressing gravity g along +x. Coulomb mu.
Model disk_in_ring(double mu, double omega0, double v0, const Options& options);

/// Jeffcott rotor in a ring (the Siconos peer case (C3), forward synchronous full annular rub): a
/// spinning 2-DOF linear body (m 1 kg, k 1e4 N/m, c 2 N s/m, Omega 50 rad/s) pressed into a fixed
/// ring (clearance 1 mm, disk radius 50 mm) by a 30 N load rotating with the spin, Coulomb
/// friction mu 0.2; `unread` extra node frames on the rotor that nothing reads and an optional
/// force element (decision 0005's frame selection).
Model jeffcott_ring(const Options& options, int unread = 0,
                    std::shared_ptr<const ForceElement> element = nullptr);

}  // namespace rubsim::test

namespace rubsim::test {

/// A model with every element kind the engine advances: planar and spatial rigid bodies, a linear
/// body (a chain of n masses with springs, fixed at one end), springs, a time-dependent load,
/// revolute and prismatic joints, point-plane, sphere-plane and circle-in-circle contacts with
/// friction. Used by the allocation and equivalence tests.
Model kitchen_sink(const Options& options);

/// Linear body: n equal masses m in a chain of springs k along x, first spring to ground;
/// q are the displacements [m].
Model spring_chain(int n, double m, double k, const Options& options);

}  // namespace rubsim::test

namespace rubsim::test {

/// Column of n disks (planar bodies, radius R, mass m) stacked on the ground plane y = 0, each
/// touching the next (sphere-sphere contacts) with planar friction mu; at rest initially.
Model ball_column(int n, double mu, const Options& options, double R = 0.05, double m = 0.1);

/// Chain of n links (planar bodies of length L) hanging from a ground revolute joint, released
/// horizontally; each link's far end carries a point contact with the floor at y = -floor.
Model link_chain(int n, double floor, const Options& options, double L = 0.1);

}  // namespace rubsim::test
