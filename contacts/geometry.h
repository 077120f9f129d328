// Contact geometry kernels: gap, normal, tangents and contact points of two contours from their
// world positions and orientations. Plain inputs, no Model or Data (design section 1).
//
//   (K1) point/sphere - plane:   g_N = n . (p - r_P) - R_s,          n = R_P n_P
//        contact points          p1 = p - R_s n (on the sphere),  p2 = p1 - g_N n projected on plane
//   (K2) circle in circle (disk of radius R_d inside a ring of radius R_r, both in the ring's plane):
//        d = P(c_d - c_r),  g_N = R_r - R_d - |d|,  n = -d/|d|  (from the ring wall towards its centre)
//        contact points      p1 = c_d - R_d n (on the disk rim),  p2 = c_r - R_r n (on the ring)
//   (K4) sphere - sphere:        g_N = |c1 - c2| - R1 - R2,  n = (c1 - c2)/|c1 - c2|
//        contact points          p1 = c1 - R1 n,  p2 = c2 + R2 n
//   (K3) tangents: planar friction t1 = a x n (a: normal of the plane of motion);
//        spatial friction t1, t2 orthonormal, completing n to a right-handed frame.
//
// Sign convention: n points from contour 2 into contour 1, so the relative normal velocity of
// contour 1 w.r.t. contour 2 along n is gd_N = n . (v1(p1) - v2(p2)); the reaction La_N >= 0 acts
// with +n on contour 1 and -n on contour 2.
#pragma once

#include <Eigen/Core>

namespace rubsim {

/// Result of a geometry kernel: all vectors in world coordinates.
struct ContactGeometry {
  double g_N = 0.0;           ///< normal gap [m], negative when penetrating
  Eigen::Vector3d n;          ///< unit normal, from contour 2 into contour 1
  Eigen::Vector3d t1, t2;     ///< unit tangents (t2 unused for planar friction)
  Eigen::Vector3d p1, p2;     ///< contact points on contour 1 and 2 [m]
};

/// (K1) sphere of radius R_s (>= 0; 0 is a point) centred at p, against the plane through r_P with
/// unit normal n_P (world). The normal points from the plane into the sphere's half-space.
ContactGeometry sphere_plane(const Eigen::Vector3d& p, double R_s, const Eigen::Vector3d& r_P,
                             const Eigen::Vector3d& n_P);

/// (K2) disk (contour 1) centred at c_d with radius R_d inside the ring (contour 2) centred at c_r
/// with inner radius R_r > R_d; `a` is the unit axis of the ring (normal of its plane). When the
/// centres coincide the normal is taken along `n_default` (projected to the plane).
ContactGeometry circle_in_circle(const Eigen::Vector3d& c_d, double R_d, const Eigen::Vector3d& c_r,
                                 double R_r, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& n_default);

/// (K4) sphere (contour 1) of radius R1 at c1 against sphere (contour 2) of radius R2 at c2.
/// Coincident centres take the normal `n_default`.
ContactGeometry sphere_sphere(const Eigen::Vector3d& c1, double R1, const Eigen::Vector3d& c2,
                              double R2, const Eigen::Vector3d& n_default);

/// (K1), (K2), (K4): the gap g_N alone, by the same operations as the kernels above (the same
/// number), for callers that need no normal, points or tangents (the position correction (S9)).
double sphere_plane_gap(const Eigen::Vector3d& p, double R_s, const Eigen::Vector3d& r_P,
                        const Eigen::Vector3d& n_P);
double circle_in_circle_gap(const Eigen::Vector3d& c_d, double R_d, const Eigen::Vector3d& c_r,
                            double R_r, const Eigen::Vector3d& a);
double sphere_sphere_gap(const Eigen::Vector3d& c1, double R1, const Eigen::Vector3d& c2,
                         double R2);

/// (K3) tangents for planar friction: t1 = a x n, t2 = a.
void planar_tangents(const Eigen::Vector3d& a, ContactGeometry& geometry);

/// (K3) tangents for spatial friction: t1 orthogonal to n (chosen from the world axis least aligned
/// with n), t2 = n x t1.
void spatial_tangents(ContactGeometry& geometry);

}  // namespace rubsim
