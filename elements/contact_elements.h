// Contact elements: named constructors pairing two contours (frames) with a set-valued law.
// Geometry kernels in contacts/geometry.h, laws in contacts/prox.h; the engine evaluates them.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/model_builder.h"

namespace rubsim {

/// Sphere of radius R (0: a point) at frame `sphere` against the plane through frame `plane` with
/// normal `normal` (in the plane frame). Friction: none, planar (tangent in the plane normal to
/// the plane frame's z axis) or spatial; mu [-], Newton restitution e in [0, 1].
int add_sphere_plane_contact(ModelBuilder& b, const std::string& name, int sphere, int plane,
                             double R, const Eigen::Vector3d& normal, FrictionKind friction,
                             double mu, double e);

/// Sphere of radius R1 at frame1 against sphere of radius R2 at frame2 (planar models: disks).
int add_sphere_sphere_contact(ModelBuilder& b, const std::string& name, int frame1, int frame2,
                              double R1, double R2, FrictionKind friction, double mu, double e);

/// Disk of radius R_disk at frame `disk` inside the ring of inner radius R_ring > R_disk at frame
/// `ring` (both in the plane normal to the ring frame's z axis): the rotor-ring rub contact.
/// The disk's and the ring's rotation enter the tangential velocity; planar friction acts along
/// the circumference, spatial friction adds the axial direction.
int add_ring_contact(ModelBuilder& b, const std::string& name, int disk, int ring, double R_disk,
                     double R_ring, FrictionKind friction, double mu, double e);

}  // namespace rubsim
