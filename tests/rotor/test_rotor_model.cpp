// The public rotor-model builder (rotor/model/rotor_model.h): the 12 mm rig written out by hand
// through it equals the preset (rotor/model/rig_models.h) in sizes, matrices and 1000 steps of
// trajectory to the bit; its checks name the item and the quantity.
#include <catch2/catch.hpp>
#include <string>

#include "engine/step.h"
#include "rotor/model/rig_models.h"
#include "rotor/model/rotor_model.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

/// The 12 mm rig at 500 rpm with a 50 N exciter at 0.01 s, written as a user would: the rig's
/// shaft, disks and bearings (rig_definition), the drive coupling as a torsion bearing at the
/// drive-end node, the fixed ring with 0.3 mm clearance around the auxiliary-bearing disk.
rr::RotorModelDefinition rig12_by_hand(bool craig_bampton) {
  const rr::RigData rig = rr::rig_12mm_shaft();
  rr::RotorModelDefinition d;
  d.rotor = rr::rig_definition(rig);
  const std::vector<double> z = rr::node_positions(d.rotor.sections);
  const int drive = rr::node_at(z, rig.z_bearing_drive, 1e-6);
  for (rr::Bearing& b : d.rotor.bearings)
    if (b.node == drive) {
      b.k_phi = 5000.0;
      b.d_phi = 2.0;
    }
  const int mb = rr::node_at(z, rig.magnetic_bearing_disk.z, 1e-6);
  const int aux = rr::node_at(z, rig.auxiliary_bearing_disk.z, 1e-6);
  d.speed = rr::constant_speed(rr::rpm(500.0));
  if (craig_bampton) {
    d.reduction.craig_bampton = true;
    d.reduction.n_bending = 8;
    d.reduction.boundary_nodes = {mb, aux};
  }
  rr::RubRing ring;
  ring.node = aux;
  ring.z = rig.auxiliary_bearing_disk.z;
  ring.disk_radius = 0.5 * rig.auxiliary_bearing_disk.outer_diameter;
  ring.clearance = 0.3e-3;
  d.rings = {ring};
  TimeFunction on;
  on.kind = TimeFunctionKind::kStep;
  on.t0 = 0.01;
  d.loads.push_back({"exciter", mb, 50.0, 0.0, 1.0, on});
  return d;
}

bool sparse_equal(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         Eigen::MatrixXd(a) == Eigen::MatrixXd(b);
}

}  // namespace

TEST_CASE("rotor model: the 12 mm rig by hand equals the preset, 1000 steps to the bit",
          "[rotor][rotor_model]") {
  for (bool cb : {false, true}) {
    CAPTURE(cb);
    rr::RigModelOptions o;
    o.options.dt = 1e-4;
    o.load = 50.0;
    o.load_on = 0.01;
    o.cb_bending = cb ? 8 : 0;
    const rr::RigModel preset = rr::rig12_model(o);

    ModelBuilder b;
    b.options() = o.options;
    const rr::RotorModel api = rr::add_rotor_model(b, rig12_by_hand(cb));
    b.set_description(preset.model.description);
    const Model model = b.build();

    REQUIRE(model.nq == preset.model.nq);
    REQUIRE(model.nu == preset.model.nu);
    REQUIRE(model.frames.size() == preset.model.frames.size());
    REQUIRE(model.contacts.size() == preset.model.contacts.size());
    REQUIRE(model.force_elements.size() == preset.model.force_elements.size());
    for (std::size_t i = 0; i < model.frames.size(); ++i)
      CHECK(model.frames[i].name == preset.model.frames[i].name);
    const rr::RotorMatrices& m1 = api.handle.linear.matrices;
    const rr::RotorMatrices& m2 = preset.handle.linear.matrices;
    CHECK(sparse_equal(m1.M, m2.M));
    CHECK(sparse_equal(m1.K, m2.K));
    CHECK(sparse_equal(m1.D, m2.D));
    CHECK(sparse_equal(m1.G, m2.G));
    CHECK(sparse_equal(api.handle.linear.T, preset.handle.linear.T));

    Data d1 = make_data(model), d2 = make_data(preset.model);
    long first_contact = -1;
    bool identical = true;
    for (long k = 0; k < 1000 && identical; ++k) {
      step(model, d1);
      step(preset.model, d2);
      identical = d1.q == d2.q && d1.u == d2.u && d1.La == d2.La;
      if (first_contact < 0 && d2.active[0]) first_contact = k;
    }
    CHECK(identical);
    // The comparison covers contact: the exciter throws the disk into the ring within the steps.
    CHECK(first_contact >= 0);
  }
}

TEST_CASE("rotor model: bad input names the rotor model, the item and the quantity",
          "[rotor][rotor_model]") {
  auto expect = [](rr::RotorModelDefinition d, const std::string& message) {
    ModelBuilder b;
    CHECK_THROWS_WITH(rr::add_rotor_model(b, d), Catch::Contains(message));
  };
  const rr::RotorModelDefinition good = rig12_by_hand(false);
  {
    rr::RotorModelDefinition d = good;
    d.rings[0].clearance = -1e-3;
    expect(d, "rotor model 'rotor': ring 0 ('ring'): clearance must be > 0 m, got -0.001 m");
  }
  {
    rr::RotorModelDefinition d = good;
    d.rings[0].node = 99;
    expect(d, "ring 0 ('ring'): node 99 is not a node of the rotor");
  }
  {
    rr::RotorModelDefinition d = good;
    d.rings[0].law.law = rr::RubContactLaw::kHuntCrossley;
    d.rings[0].law.c_c = 0.0;
    expect(d, "c_c must be > 0 N/m^(3/2)");
  }
  {
    rr::RotorModelDefinition d = good;
    d.rings[0].mount.support = rr::RingSupport::kMounted;
    d.rings[0].mount.k = -1.0;
    expect(d, "mount stiffness k must be > 0 N/m");
  }
  {
    rr::RotorModelDefinition d = good;
    d.loads[0].F = -5.0;
    expect(d, "load 0 ('exciter'): amplitude F must be >= 0 N, got -5 N");
  }
  {
    rr::RotorModelDefinition d = good;
    d.rotor.sections[0].outer_diameter = -0.01;
    expect(d, "rotor model 'rotor': rotor: shaft section 0");
  }
}

TEST_CASE("rotor model: Craig-Bampton keeps the nodes of rings, loads and sensors physical",
          "[rotor][rotor_model]") {
  rr::RotorModelDefinition d = rig12_by_hand(true);
  d.reduction.boundary_nodes.clear();
  rr::RotorSensor s;
  s.node = 3;
  s.sensor.name = "probe";
  d.sensors = {s};
  ModelBuilder b;
  const rr::RotorModel r = rr::add_rotor_model(b, d);
  for (int node : {d.rings[0].node, d.loads[0].node, 3}) {
    CAPTURE(node);
    CHECK(r.handle.linear.node_is_physical(node));
    CHECK(r.handle.node_frame[static_cast<std::size_t>(node)] >= 0);
  }
  const Model model = b.build();
  REQUIRE(r.sensors.size() == 1);
  CHECK(model.sensors[static_cast<std::size_t>(r.sensors[0])].frame ==
        model.find_frame("rotor/node3"));
}
