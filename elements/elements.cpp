#include "elements/elements.h"

namespace rubsim {

Eigen::Matrix3d cylinder_inertia(double m, double R, double L) {
  const double Jd = m * (3.0 * R * R + L * L) / 12.0;
  return Eigen::Vector3d(Jd, Jd, 0.5 * m * R * R).asDiagonal();
}

Eigen::Matrix3d sphere_inertia(double m, double R) {
  return Eigen::Matrix3d::Identity() * (0.4 * m * R * R);
}

Eigen::Matrix3d box_inertia(double m, double a, double b, double c) {
  return Eigen::Vector3d(m * (b * b + c * c) / 12.0, m * (a * a + c * c) / 12.0,
                         m * (a * a + b * b) / 12.0)
      .asDiagonal();
}

namespace {

int add_joint(ModelBuilder& b, const std::string& name, JointKind kind, int frame1, int frame2,
              double d_viscous) {
  Joint j;
  j.name = name;
  j.kind = kind;
  j.frame1 = frame1;
  j.frame2 = frame2;
  j.d_viscous = d_viscous;
  return b.add_joint(j);
}

}  // namespace

int add_revolute_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2,
                       double d_viscous) {
  return add_joint(b, name, JointKind::kRevolutePlanar, frame1, frame2, d_viscous);
}

int add_prismatic_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2,
                        double d_viscous) {
  return add_joint(b, name, JointKind::kPrismaticPlanar, frame1, frame2, d_viscous);
}

int add_fixed_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2, bool planar) {
  return add_joint(b, name, planar ? JointKind::kFixedPlanar : JointKind::kFixedSpatial, frame1,
                   frame2, 0.0);
}

int add_spherical_joint(ModelBuilder& b, const std::string& name, int frame1, int frame2) {
  return add_joint(b, name, JointKind::kSpherical, frame1, frame2, 0.0);
}

int add_spring_damper(ModelBuilder& b, const std::string& name, int frame1, int frame2, double k,
                      double d, double l0) {
  SpringDamper s;
  s.name = name;
  s.frame1 = frame1;
  s.frame2 = frame2;
  s.k = k;
  s.d = d;
  s.l0 = l0;
  return b.add_spring(s);
}

int add_force(ModelBuilder& b, const std::string& name, int frame, const Eigen::Vector3d& F0,
              const Eigen::Vector3d& M0, const TimeFunction& shape) {
  ExternalLoad l;
  l.name = name;
  l.frame = frame;
  l.F0 = F0;
  l.M0 = M0;
  l.shape = shape;
  return b.add_load(l);
}

int add_rotating_force(ModelBuilder& b, const std::string& name, int frame, double F,
                       double Omega, double phase, const TimeFunction& shape) {
  ExternalLoad l;
  l.name = name;
  l.frame = frame;
  l.F0 = Eigen::Vector3d(F, 0.0, 0.0);
  l.shape = shape;
  l.rotating = true;
  l.Omega_F = Omega;
  l.phase_F = phase;
  return b.add_load(l);
}

}  // namespace rubsim
