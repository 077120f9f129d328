// The rig scenarios in C++ (rotor/model/rig_models.h): the 12 mm and 40 mm rigs build with the ring
// around the auxiliary-bearing disk, and the 12 mm rig at 500 rpm rubs after the exciter is
// switched on, with bounded penetration.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/step.h"
#include "rotor/model/rig_models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

TEST_CASE("rig models: both rigs build with the ring at the auxiliary-bearing disk",
          "[rotor][rigs][element]") {
  for (int which : {12, 40}) {
    CAPTURE(which);
    rr::RigModelOptions o;
    o.load = which == 12 ? 50.0 : 500.0;
    o.unbalance = 1e-4;
    const rr::RigModel r = which == 12 ? rr::rig12_model(o) : rr::rig40_model(o);
    const rr::RigData rig = which == 12 ? rr::rig_12mm_shaft() : rr::rig_40mm_shaft();
    REQUIRE(r.contact >= 0);
    const Contact& c = r.model.contacts[static_cast<size_t>(r.contact)];
    CHECK(c.name == "rub");
    CHECK(c.frame1 ==
          r.model.find_frame("rotor/node" + std::to_string(r.nodes.auxiliary_bearing_disk)));
    CHECK(c.frame2 == r.model.find_frame("ring"));
    CHECK(c.radius2 - c.radius1 == Approx(0.3e-3));
    CHECK(r.model.frames[static_cast<size_t>(c.frame2)].r.z() ==
          Approx(rig.auxiliary_bearing_disk.z));
    CHECK(r.model.force_elements.size() == 2);  // exciter and sudden unbalance
    CHECK(r.model.bodies[static_cast<size_t>(r.handle.body)].spins);
    // The drive coupling holds the torsion: no rigid-body mode left.
    const Eigen::VectorXd f = rr::standing_frequencies(rr::constrained_rotor(r.rotor).matrices);
    CHECK(f.minCoeff() > 10.0);
  }
  rr::RigModelOptions bad;
  bad.clearance = -1.0;
  CHECK_THROWS_WITH(rr::rig12_model(bad), Catch::Contains("clearance"));
}

TEST_CASE("rig models: the 12 mm rig at 500 rpm rubs after the exciter switches on",
          "[rotor][rigs][element]") {
  for (int cb : {0, 8}) {
    CAPTURE(cb);
    rr::RigModelOptions o;
    o.options.output_interval = 0.0;
    o.load = 50.0;  // [T 3.2.2]: the 12 mm rig's magnetic bearing reaches 55 N
    o.load_on = 0.05;
    o.cb_bending = cb;
    const rr::RigModel r = rr::rig12_model(o);
    Data data = make_data(r.model);
    double t_contact = -1.0, la_max = 0.0;
    const int row = r.model.contact_row[static_cast<size_t>(r.contact)];
    while (data.t < 0.3) {
      step(r.model, data);
      if (data.active[static_cast<size_t>(r.contact)] && data.La(row) > 0.0) {
        if (t_contact < 0.0) t_contact = data.t;
        la_max = std::max(la_max, data.La(row) / r.model.options.dt);
      }
    }
    CAPTURE(t_contact, la_max, data.run_stats.max_penetration);
    CHECK(t_contact > o.load_on);
    CHECK(la_max > 0.0);
    CHECK(data.run_stats.max_penetration < 1e-6);
    CHECK(data.q.allFinite());
  }
}
