#include "elements/contact_elements.h"

namespace rubsim {

int add_sphere_plane_contact(ModelBuilder& b, const std::string& name, int sphere, int plane,
                             double R, const Eigen::Vector3d& normal, FrictionKind friction,
                             double mu, double e) {
  Contact c;
  c.name = name;
  c.kind = ContactKind::kSpherePlane;
  c.frame1 = sphere;
  c.frame2 = plane;
  c.radius1 = R;
  c.normal = normal;
  c.friction = friction;
  c.mu = mu;
  c.e = e;
  return b.add_contact(c);
}

int add_sphere_sphere_contact(ModelBuilder& b, const std::string& name, int frame1, int frame2,
                              double R1, double R2, FrictionKind friction, double mu, double e) {
  Contact c;
  c.name = name;
  c.kind = ContactKind::kSphereSphere;
  c.frame1 = frame1;
  c.frame2 = frame2;
  c.radius1 = R1;
  c.radius2 = R2;
  c.friction = friction;
  c.mu = mu;
  c.e = e;
  return b.add_contact(c);
}

int add_ring_contact(ModelBuilder& b, const std::string& name, int disk, int ring, double R_disk,
                     double R_ring, FrictionKind friction, double mu, double e) {
  Contact c;
  c.name = name;
  c.kind = ContactKind::kCircleInCircle;
  c.frame1 = disk;
  c.frame2 = ring;
  c.radius1 = R_disk;
  c.radius2 = R_ring;
  c.friction = friction;
  c.mu = mu;
  c.e = e;
  return b.add_contact(c);
}

}  // namespace rubsim
