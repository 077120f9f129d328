#include "tests/support/models.h"

#include <memory>
#include <string>

#include "engine/data.h"
#include "engine/stages.h"

#include <cmath>

namespace rubsim::test {

Model bouncing_ball(double h0, double e, const Options& options, double R) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -kG, 0.0});
  const double m = 1.0;
  const int ball = b.add_planar_body("ball", m, 0.4 * m * R * R, {0.0, h0 + R, 0.0});
  (void)ball;
  const int ground = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
  Contact c;
  c.name = "ball-ground";
  c.kind = ContactKind::kSpherePlane;
  c.frame1 = b.find_frame("ball");
  c.frame2 = ground;
  c.radius1 = R;
  c.normal = Eigen::Vector3d::UnitY();
  c.e = e;
  b.add_contact(c);
  return b.build();
}

Model block_on_incline(double alpha, double mu, double v0, const Options& options) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -kG, 0.0});
  const double a = 0.1, c = 0.05, m = 2.0;
  // Slope direction s (down the slope) and normal n of the plane through the origin.
  const Eigen::Vector3d s(std::cos(alpha), -std::sin(alpha), 0.0);
  const Eigen::Vector3d n(std::sin(alpha), std::cos(alpha), 0.0);
  const Eigen::Vector3d centre = c * n;
  const int block = b.add_planar_body("block", m, m * (4 * a * a + 4 * c * c) / 12.0,
                                      {centre.x(), centre.y(), -alpha}, {v0 * s.x(), v0 * s.y(), 0.0});
  const int plane = b.add_frame("plane", -1, Eigen::Vector3d::Zero(),
                                Eigen::AngleAxisd(-alpha, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  for (int side = 0; side < 2; ++side) {
    const std::string name = side == 0 ? "corner-left" : "corner-right";
    const int corner = b.add_frame(name, block, {side == 0 ? -a : a, -c, 0.0});
    Contact k;
    k.name = name;
    k.kind = ContactKind::kSpherePlane;
    k.frame1 = corner;
    k.frame2 = plane;
    k.normal = Eigen::Vector3d::UnitY();
    k.friction = FrictionKind::kPlanar;
    k.mu = mu;
    b.add_contact(k);
  }
  (void)block;
  return b.build();
}

Model pendulum(double phi0, const Options& options, double L) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -kG, 0.0});
  const double m = 1.0, J = 0.01;
  const Eigen::Vector3d tip(L * std::sin(phi0), -L * std::cos(phi0), 0.0);
  const int bob = b.add_planar_body("bob", m, J, {tip.x(), tip.y(), phi0});
  const int pivot_on_bob = b.add_frame("bob-pivot", bob, {0.0, L, 0.0});
  const int ground = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
  Joint j;
  j.name = "pivot";
  j.kind = JointKind::kRevolutePlanar;
  j.frame1 = pivot_on_bob;
  j.frame2 = ground;
  b.add_joint(j);
  return b.build();
}

Model slider_crank(double omega0, const Options& options) {
  ModelBuilder b;
  b.options() = options;
  const double r = 0.1, l = 0.3;
  const double mc = 1.0, mr = 1.5, ms = 2.0;
  // Crank at angle 0: pin at (r, 0); rod from (r, 0) to slider at (r + l, 0).
  const int crank = b.add_planar_body("crank", mc, mc * r * r / 12.0, {0.5 * r, 0.0, 0.0},
                                      {0.0, 0.5 * r * omega0, omega0});
  // Rod: angular velocity and COM velocity from the loop closure at phi = 0.
  const double vy_pin = r * omega0;
  const double omega_rod = -vy_pin / l;
  const int rod = b.add_planar_body("rod", mr, mr * l * l / 12.0, {r + 0.5 * l, 0.0, 0.0},
                                    {0.0, 0.5 * vy_pin, omega_rod});
  b.add_planar_body("slider", ms, 0.01, {r + l, 0.0, 0.0});
  const int ground = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
  auto joint = [&](const std::string& name, JointKind kind, int f1, int f2) {
    Joint j;
    j.name = name;
    j.kind = kind;
    j.frame1 = f1;
    j.frame2 = f2;
    b.add_joint(j);
  };
  joint("crank-ground", JointKind::kRevolutePlanar, b.add_frame("crank-root", crank, {-0.5 * r, 0, 0}), ground);
  joint("crank-rod", JointKind::kRevolutePlanar, b.add_frame("crank-pin", crank, {0.5 * r, 0, 0}),
        b.add_frame("rod-a", rod, {-0.5 * l, 0, 0}));
  joint("rod-slider", JointKind::kRevolutePlanar, b.add_frame("rod-b", rod, {0.5 * l, 0, 0}),
        b.find_frame("slider"));
  joint("slider-guide", JointKind::kPrismaticPlanar, b.add_frame("guide", -1, Eigen::Vector3d::Zero()),
        b.find_frame("slider"));
  return b.build();
}

Model disk_in_ring(double mu, double omega0, double v0, const Options& options) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({kG, 0.0, 0.0});
  const double R_d = 0.05, R_r = 0.06, m = 1.0;
  b.add_planar_body("disk", m, 0.5 * m * R_d * R_d, {R_r - R_d, 0.0, 0.0}, {0.0, v0, omega0});
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  Contact c;
  c.name = "disk-ring";
  c.kind = ContactKind::kCircleInCircle;
  c.frame1 = b.find_frame("disk");
  c.frame2 = ring;
  c.radius1 = R_d;
  c.radius2 = R_r;
  c.friction = FrictionKind::kPlanar;
  c.mu = mu;
  b.add_contact(c);
  return b.build();
}

}  // namespace rubsim::test

namespace rubsim::test {

namespace {

void chain_matrices(int n, double m, double k, Eigen::SparseMatrix<double>& M,
                    Eigen::SparseMatrix<double>& K) {
  std::vector<Eigen::Triplet<double>> tm, tk;
  for (int i = 0; i < n; ++i) {
    tm.emplace_back(i, i, m);
    tk.emplace_back(i, i, i + 1 < n ? 2 * k : k);
    if (i + 1 < n) {
      tk.emplace_back(i, i + 1, -k);
      tk.emplace_back(i + 1, i, -k);
    }
  }
  M.resize(n, n);
  K.resize(n, n);
  M.setFromTriplets(tm.begin(), tm.end());
  K.setFromTriplets(tk.begin(), tk.end());
}

}  // namespace

Model spring_chain(int n, double m, double k, const Options& options) {
  ModelBuilder b;
  b.options() = options;
  Eigen::SparseMatrix<double> M, K, D(n, n);
  chain_matrices(n, m, k, M, K);
  b.add_linear_body("chain", M, D, K, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                    Eigen::VectorXd::Zero(n));
  return b.build();
}

Model kitchen_sink(const Options& options) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -kG, 0.0});
  // Linear body: 4-mass chain along y, hanging, with a node that hits a plane below.
  const int n = 4;
  Eigen::SparseMatrix<double> M, K, D;
  chain_matrices(n, 0.5, 2e4, M, K);
  D = 0.001 * K;
  Eigen::VectorXd f = Eigen::VectorXd::Constant(n, -0.5 * kG);
  const int chain = b.add_linear_body("chain", M, D, K, f, Eigen::VectorXd::Zero(n),
                                      Eigen::VectorXd::Constant(n, -0.2));
  // Spinning at a constant speed with a small skew (gyroscopic-like) coupling of DOFs 0 and 1.
  Eigen::SparseMatrix<double> Gyro(n, n);
  Gyro.insert(0, 1) = 1e-3;
  Gyro.insert(1, 0) = -1e-3;
  TimeFunction Omega;
  Omega.a = 100.0;
  b.set_spin(chain, Omega, Gyro, Eigen::SparseMatrix<double>(), Eigen::SparseMatrix<double>());
  const int tip = b.add_node_frame("chain-tip", chain, {2.0, 0.0, 0.0}, {{-1, n - 1, -1}},
                                   {{-1, -1, -1}}, true);
  Contact stop;
  stop.name = "chain-stop";
  stop.kind = ContactKind::kSpherePlane;
  stop.frame1 = tip;
  stop.frame2 = b.add_frame("stop-plane", -1, {2.0, -0.001, 0.0});
  stop.normal = Eigen::Vector3d::UnitY();
  b.add_contact(stop);
  // Pendulum with a ball at the tip that bounces on the floor.
  const int bob = b.add_planar_body("bob", 1.0, 0.01, {0.5, -0.5, 0.0}, {0.0, 0.0, 0.0});
  Joint pivot;
  pivot.name = "pivot";
  pivot.kind = JointKind::kRevolutePlanar;
  pivot.frame1 = b.add_frame("bob-pivot", bob, {-0.5, 0.5, 0.0});
  pivot.frame2 = b.add_frame("pivot-ground", -1, Eigen::Vector3d::Zero());
  pivot.d_viscous = 0.01;
  b.add_joint(pivot);
  Contact floor;
  floor.name = "bob-floor";
  floor.kind = ContactKind::kSpherePlane;
  floor.frame1 = b.find_frame("bob");
  floor.frame2 = b.add_frame("floor", -1, {0.0, -0.62, 0.0});
  floor.radius1 = 0.05;
  floor.normal = Eigen::Vector3d::UnitY();
  floor.friction = FrictionKind::kPlanar;
  floor.mu = 0.3;
  floor.e = 0.5;
  b.add_contact(floor);
  // Slider on a prismatic guide, pushed by a spring and a pulse load.
  b.add_planar_body("slider", 0.5, 0.01, {-1.0, 0.0, 0.0});
  Joint guide;
  guide.name = "guide";
  guide.kind = JointKind::kPrismaticPlanar;
  guide.frame1 = b.add_frame("guide-ground", -1, {-1.0, 0.0, 0.0});
  guide.frame2 = b.find_frame("slider");
  guide.d_viscous = 0.1;
  b.add_joint(guide);
  SpringDamper s;
  s.name = "slider-spring";
  s.frame1 = b.add_frame("spring-anchor", -1, {-1.5, 0.0, 0.0});
  s.frame2 = b.find_frame("slider");
  s.k = 100.0;
  s.d = 0.5;
  s.l0 = 0.4;
  b.add_spring(s);
  ExternalLoad push;
  push.name = "push";
  push.frame = b.find_frame("slider");
  push.F0 = {5.0, 0.0, 0.0};
  push.shape.kind = TimeFunctionKind::kPulse;
  push.shape.t0 = 0.01;
  push.shape.T = 0.02;
  b.add_load(push);
  // Disk rolling inside a ring that is itself a free planar body on a spring mount.
  const int ring = b.add_planar_body("ring", 2.0, 0.02, {1.0, 1.0, 0.0});
  b.set_body_gravity(ring, false);
  SpringDamper mount;
  mount.name = "ring-mount";
  mount.frame1 = b.add_frame("mount", -1, {1.0, 1.2, 0.0});
  mount.frame2 = b.find_frame("ring");
  mount.k = 1e4;
  mount.d = 10.0;
  mount.l0 = 0.2;
  b.add_spring(mount);
  b.add_planar_body("disk", 0.3, 0.3 * 0.04 * 0.04 / 2, {1.0, 0.99, 0.0}, {0.2, 0.0, 30.0});
  Contact rub;
  rub.name = "disk-ring";
  rub.kind = ContactKind::kCircleInCircle;
  rub.frame1 = b.find_frame("disk");
  rub.frame2 = b.find_frame("ring");
  rub.radius1 = 0.04;
  rub.radius2 = 0.05;
  rub.friction = FrictionKind::kPlanar;
  rub.mu = 0.2;
  b.add_contact(rub);
  // Spatial sphere bouncing and sliding on an inclined plane under a rotating load.
  b.add_spatial_body("sphere", 0.2, Eigen::Matrix3d::Identity() * 2e-4, {3.0, 0.06, 0.0},
                     Eigen::Quaterniond::Identity(), {0.5, 0.0, 0.2}, {1.0, 2.0, 3.0});
  Contact ground;
  ground.name = "sphere-ground";
  ground.kind = ContactKind::kSpherePlane;
  ground.frame1 = b.find_frame("sphere");
  ground.frame2 = b.add_frame("ground", -1, {3.0, 0.0, 0.0});
  ground.radius1 = 0.05;
  ground.normal = Eigen::Vector3d(0.05, 1.0, 0.0);
  ground.friction = FrictionKind::kSpatial;
  ground.mu = 0.4;
  ground.e = 0.3;
  b.add_contact(ground);
  // Second sphere resting on the first one's neighbour: sphere-sphere contact with spatial friction,
  // tied to ground by a spherical joint through a stick; a user force element (air drag).
  b.add_spatial_body("sphere2", 0.1, Eigen::Matrix3d::Identity() * 1e-4, {3.0, 0.2, 0.0});
  Contact stack;
  stack.name = "sphere-sphere";
  stack.kind = ContactKind::kSphereSphere;
  stack.frame1 = b.find_frame("sphere2");
  stack.frame2 = b.find_frame("sphere");
  stack.radius1 = 0.05;
  stack.radius2 = 0.05;
  stack.friction = FrictionKind::kSpatial;
  stack.mu = 0.2;
  b.add_contact(stack);
  Joint tether;
  tether.name = "tether";
  tether.kind = JointKind::kSpherical;
  tether.frame1 = b.add_frame("sphere2-top", b.find_body("sphere2"), {0.0, 0.3, 0.0});
  tether.frame2 = b.add_frame("tether-anchor", -1, {3.0, 0.5, 0.0});
  b.add_joint(tether);
  struct Drag : ForceElement {
    int frame;
    explicit Drag(int f) : frame(f) {}
    std::string name() const override { return "drag"; }
    void add_h(const Model&, const Data& data, Eigen::VectorXd& h) const override {
      const FrameState& F = data.frames[static_cast<size_t>(frame)];
      add_frame_wrench(F, -0.01 * F.v, Eigen::Vector3d::Zero(), h);
    }
  };
  b.add_force_element(std::make_shared<Drag>(b.find_frame("sphere2")));
  ExternalLoad spin;
  spin.name = "rotating";
  spin.frame = b.find_frame("sphere");
  spin.F0 = {0.5, 0.0, 0.0};
  spin.rotating = true;
  spin.Omega_F = 50.0;
  b.add_load(spin);
  return b.build();
}

}  // namespace rubsim::test

namespace rubsim::test {

Model ball_column(int n, double mu, const Options& options, double R, double m) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -kG, 0.0});
  const int ground = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
  int below = -1;
  for (int i = 0; i < n; ++i) {
    const std::string name = "ball" + std::to_string(i);
    b.add_planar_body(name, m, 0.5 * m * R * R, {0.0, R + 2.0 * R * i, 0.0});
    const int frame = b.find_frame(name);
    Contact c;
    c.name = name + "-below";
    c.frame1 = frame;
    c.friction = FrictionKind::kPlanar;
    c.mu = mu;
    c.radius1 = R;
    if (below < 0) {
      c.kind = ContactKind::kSpherePlane;
      c.frame2 = ground;
      c.normal = Eigen::Vector3d::UnitY();
    } else {
      c.kind = ContactKind::kSphereSphere;
      c.frame2 = below;
      c.radius2 = R;
    }
    b.add_contact(c);
    below = frame;
  }
  return b.build();
}

Model link_chain(int n, double floor, const Options& options, double L) {
  ModelBuilder b;
  b.options() = options;
  b.set_gravity({0.0, -kG, 0.0});
  const int plane = b.add_frame("floor", -1, {0.0, -floor, 0.0});
  int previous_tip = b.add_frame("pivot", -1, Eigen::Vector3d::Zero());
  const double m = 0.05;
  for (int i = 0; i < n; ++i) {
    const std::string name = "link" + std::to_string(i);
    b.add_planar_body(name, m, m * L * L / 12.0, {L * (i + 0.5), 0.0, 0.0});
    const int body = b.find_body(name);
    const int root = b.add_frame(name + "-root", body, {-0.5 * L, 0.0, 0.0});
    const int tip = b.add_frame(name + "-tip", body, {0.5 * L, 0.0, 0.0});
    Joint j;
    j.name = name + "-joint";
    j.kind = JointKind::kRevolutePlanar;
    j.frame1 = root;
    j.frame2 = previous_tip;
    b.add_joint(j);
    Contact c;
    c.name = name + "-floor";
    c.kind = ContactKind::kSpherePlane;
    c.frame1 = tip;
    c.frame2 = plane;
    c.normal = Eigen::Vector3d::UnitY();
    c.friction = FrictionKind::kPlanar;
    c.mu = 0.3;
    b.add_contact(c);
    previous_tip = tip;
  }
  return b.build();
}

Model jeffcott_ring(const Options& options, int unread, std::shared_ptr<const ForceElement> element) {
  ModelBuilder b;
  b.options() = options;
  const double m = 1.0, k = 1e4, c = 2.0, delta = 1e-3, R = 0.05, Omega = 50.0;
  Eigen::SparseMatrix<double> M(2, 2), D(2, 2), K(2, 2);
  for (int i = 0; i < 2; ++i) {
    M.insert(i, i) = m;
    D.insert(i, i) = c;
    K.insert(i, i) = k;
  }
  const int body =
      b.add_linear_body("disk", M, D, K, Eigen::Vector2d::Zero(), Eigen::Vector2d(delta, 0.0),
                        Eigen::Vector2d(0.0, Omega * delta));
  TimeFunction spin;
  spin.a = Omega;
  b.set_spin(body, spin, {}, {}, {});
  for (int i = 0; i < unread; ++i)
    b.add_node_frame("unread" + std::to_string(i), body, {0.1 * (i + 1), 0.0, 0.0}, {{0, 1, -1}},
                     {{-1, -1, -1}}, i % 2 == 0);
  const int disk = b.add_node_frame("disk-centre", body, Eigen::Vector3d::Zero(), {{0, 1, -1}},
                                    {{-1, -1, -1}}, true);
  Contact rub;
  rub.name = "rub";
  rub.kind = ContactKind::kCircleInCircle;
  rub.frame1 = disk;
  rub.frame2 = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  rub.radius1 = R;
  rub.radius2 = R + delta;
  rub.friction = FrictionKind::kPlanar;
  rub.mu = 0.2;
  b.add_contact(rub);
  ExternalLoad load;
  load.name = "load";
  load.frame = disk;
  load.F0 = {30.0, 0.0, 0.0};
  load.rotating = true;
  load.Omega_F = Omega;
  load.phase_F = 0.3;
  b.add_load(load);
  if (element) b.add_force_element(std::move(element));
  return b.build();
}

}  // namespace rubsim::test
