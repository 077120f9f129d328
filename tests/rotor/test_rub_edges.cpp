// Edge-plane contacts of the rotor-ring rub [T 5.4] ("the two unilateral contacts to the top and
// bottom circles of auxiliary bearing"): RigModelOptions::edge_planes adds FE nodes in the disk's
// two edge planes z_d -+ w/2, joined to the disk node by the rigid hub, each with its own
// circle-in-circle contact. A disk pushed slowly towards the ring while tilted (a force F_x and
// moment M_y at its node, ramped in over 0.5 s, chosen from the rotor's static compliance so that
// the centre would end at 2/3 of the gap and the leading edge at 1.5 gaps) touches first with the
// edge that leans out, when the centre is at 4/9 of the gap,
// the mid-plane and the other edge still open; the rigid hub moves that edge by (w/2) beta_y
// ahead of the centre. Without edge planes the same push lets that edge run through the ring.
#include <Eigen/SparseLU>
#include <catch2/catch.hpp>
#include <cmath>

#include "elements/elements.h"
#include "engine/data.h"
#include "engine/step.h"
#include "rotor/model/rig_models.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

struct Push {
  double F = 0.0, M = 0.0;  ///< force along x [N], moment about y [N m] at the disk node
};

RigModelOptions edge_options(bool edge_planes) {
  RigModelOptions o;
  o.Omega = constant_speed(0.0);  // standing rotor: the geometry alone decides
  o.edge_planes = edge_planes;
  o.mu = 0.3;
  o.options.dt = 1e-4;
  o.options.t_end = 1.0;
  o.options.output_interval = 0.0;
  return o;
}

RigModel pushed_rig(bool edge_planes, const Push& p) {
  ModelBuilder b;
  RigModel r = add_rig(b, rig_12mm_shaft(), edge_options(edge_planes));
  TimeFunction on;
  on.kind = TimeFunctionKind::kRamp;  // quasi-static: 0.5 s >> the first period 42 ms
  on.a = 1.0;
  on.t0 = 0.0;
  on.T = 0.5;
  add_force(b, "push", node_frame(r.handle, r.nodes.auxiliary_bearing_disk),
            Eigen::Vector3d(p.F, 0.0, 0.0), Eigen::Vector3d(0.0, p.M, 0.0), on);
  r.model = b.build();
  return r;
}

double x_of(const Data& d, int frame) { return d.frames[static_cast<size_t>(frame)].r.x(); }

}  // namespace

TEST_CASE("rub edges: a tilted disk touches the ring first with the edge that leans out [T 5.4]",
          "[rotor][rub][edges]") {
  // The push from the static compliance of the edge-plane rotor: K u = F e_ux + M e_betay.
  ModelBuilder probe;
  const RigModel r0 = add_rig(probe, rig_12mm_shaft(), edge_options(true));
  const int c = r0.nodes.auxiliary_bearing_disk;
  const double delta = r0.ring_radius - r0.disk_radius, half = 0.5 * r0.disk_width;
  Eigen::SparseLU<Eigen::SparseMatrix<double>> K(r0.rotor.matrices.K);
  REQUIRE(K.info() == Eigen::Success);
  auto unit = [&](int dof) {
    Eigen::VectorXd f = Eigen::VectorXd::Zero(r0.rotor.n_dofs);
    f(dof) = 1.0;
    return Eigen::VectorXd(K.solve(f));
  };
  const int ux = dof_index(c, NodeDof::kUx), by = dof_index(c, NodeDof::kBetaY);
  const Eigen::VectorXd uF = unit(ux), uM = unit(by);
  Eigen::Matrix2d C;  // (x_c, beta_y) per (F, M)
  C << uF(ux), uM(ux), uF(by), uM(by);
  const Eigen::Vector2d target(2.0 / 3.0 * delta, (1.5 - 2.0 / 3.0) * delta / half);
  const Eigen::Vector2d FM = C.lu().solve(target);
  const Push push{FM(0), FM(1)};
  INFO("push F = " << push.F << " N, M = " << push.M << " N m");

  const RigModel r = pushed_rig(true, push);
  REQUIRE(r.contacts.size() == 3);
  const int mid = r.contacts[0], lower = r.contacts[1], upper = r.contacts[2];
  const int f_mid = node_frame(r.handle, c), f_lower = node_frame(r.handle, r.edge_nodes[0]),
            f_upper = node_frame(r.handle, r.edge_nodes[1]);
  CHECK(r.rotor.z[static_cast<size_t>(r.edge_nodes[1])] -
            r.rotor.z[static_cast<size_t>(r.edge_nodes[0])] ==
        Approx(r.disk_width));
  Data d = make_data(r.model);
  double t_touch = -1.0;
  for (int k = 0; k < 6000 && t_touch < 0.0; ++k) {
    step(r.model, d);
    const bool any = d.active[static_cast<size_t>(mid)] || d.active[static_cast<size_t>(lower)] ||
                     d.active[static_cast<size_t>(upper)];
    if (!any) {
      // Free flight: the rigid hub carries the edges at -+ (w/2) beta_y from the centre.
      const double beta = rotor_dof(r.model, d, r.handle, by);
      CHECK(x_of(d, f_upper) - x_of(d, f_mid) ==
            Approx(half * beta).epsilon(2e-3).margin(1e-4 * delta));
      continue;
    }
    t_touch = d.t;
    CHECK(d.active[static_cast<size_t>(upper)]);
    CHECK_FALSE(d.active[static_cast<size_t>(mid)]);
    CHECK_FALSE(d.active[static_cast<size_t>(lower)]);
    CHECK(x_of(d, f_mid) == Approx(4.0 / 9.0 * delta).epsilon(0.05));  // well inside the ring
    CHECK(x_of(d, f_lower) < x_of(d, f_mid));  // the trailing edge even more so
    CHECK(x_of(d, f_upper) == Approx(delta).margin(2e-6));  // the leading edge on the ring
  }
  REQUIRE(t_touch > 0.0);

  // The mid-plane contact alone: at the same instant no contact, yet the disk's leading edge
  // (centre + (w/2) beta_y) already lies beyond the ring.
  const RigModel m = pushed_rig(false, push);
  Data e = make_data(m.model);
  while (e.t < t_touch - 1e-12) step(m.model, e);
  CHECK_FALSE(e.active[static_cast<size_t>(m.contact)]);
  const int cm = m.nodes.auxiliary_bearing_disk;  // no edge nodes: other numbering
  const double beta = rotor_dof(m.model, e, m.handle, dof_index(cm, NodeDof::kBetaY));
  const double edge = x_of(e, node_frame(m.handle, cm)) + half * beta;
  CHECK(edge > delta);
}
