#include "contacts/geometry.h"

#include <Eigen/Geometry>
#include <cmath>

namespace rubsim {

ContactGeometry sphere_plane(const Eigen::Vector3d& p, double R_s, const Eigen::Vector3d& r_P,
                             const Eigen::Vector3d& n_P) {
  ContactGeometry geo;
  geo.n = n_P;
  geo.g_N = n_P.dot(p - r_P) - R_s;     // (K1)
  geo.p1 = p - R_s * n_P;
  geo.p2 = geo.p1 - geo.g_N * n_P;
  geo.t1.setZero();
  geo.t2.setZero();
  return geo;
}

ContactGeometry circle_in_circle(const Eigen::Vector3d& c_d, double R_d, const Eigen::Vector3d& c_r,
                                 double R_r, const Eigen::Vector3d& a,
                                 const Eigen::Vector3d& n_default) {
  ContactGeometry geo;
  Eigen::Vector3d d = c_d - c_r;
  d -= a.dot(d) * a;                    // (K2) offset in the ring's plane
  const double e = d.norm();
  Eigen::Vector3d outward;
  if (e > 1e-14 * (1.0 + R_r)) {
    outward = d / e;
  } else {
    outward = n_default - a.dot(n_default) * a;
    outward.normalize();
  }
  geo.g_N = R_r - R_d - e;              // (K2)
  geo.n = -outward;
  geo.p1 = c_d + R_d * outward;
  geo.p2 = c_r + R_r * outward + (a.dot(c_d - c_r)) * a;
  geo.t1.setZero();
  geo.t2.setZero();
  return geo;
}

ContactGeometry sphere_sphere(const Eigen::Vector3d& c1, double R1, const Eigen::Vector3d& c2,
                              double R2, const Eigen::Vector3d& n_default) {
  ContactGeometry geo;
  const Eigen::Vector3d d = c1 - c2;
  const double l = d.norm();
  geo.n = l > 1e-14 * (1.0 + R1 + R2) ? Eigen::Vector3d(d / l) : n_default.normalized();
  geo.g_N = l - R1 - R2;  // (K4)
  geo.p1 = c1 - R1 * geo.n;
  geo.p2 = c2 + R2 * geo.n;
  geo.t1.setZero();
  geo.t2.setZero();
  return geo;
}

double sphere_plane_gap(const Eigen::Vector3d& p, double R_s, const Eigen::Vector3d& r_P,
                        const Eigen::Vector3d& n_P) {
  return n_P.dot(p - r_P) - R_s;  // (K1)
}

double circle_in_circle_gap(const Eigen::Vector3d& c_d, double R_d, const Eigen::Vector3d& c_r,
                            double R_r, const Eigen::Vector3d& a) {
  Eigen::Vector3d d = c_d - c_r;
  d -= a.dot(d) * a;
  return R_r - R_d - d.norm();  // (K2)
}

double sphere_sphere_gap(const Eigen::Vector3d& c1, double R1, const Eigen::Vector3d& c2,
                         double R2) {
  return (c1 - c2).norm() - R1 - R2;  // (K4)
}

void planar_tangents(const Eigen::Vector3d& a, ContactGeometry& geometry) {
  geometry.t1 = a.cross(geometry.n).normalized();  // (K3)
  geometry.t2 = a;
}

void spatial_tangents(ContactGeometry& geometry) {
  const Eigen::Vector3d& n = geometry.n;
  Eigen::Index axis = 0;
  n.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d e = Eigen::Vector3d::Unit(axis);
  geometry.t1 = (e - e.dot(n) * n).normalized();  // (K3)
  geometry.t2 = n.cross(geometry.t1);
}

}  // namespace rubsim
