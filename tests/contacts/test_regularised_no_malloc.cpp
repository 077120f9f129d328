// The regularised contact runs inside the step (compute_h, (S2)): no heap allocation after the
// first step, with Hunt-Crossley contacts closed and sliding.
#include <catch2/catch.hpp>

#include "tests/support/malloc_counter.h"
#include <cstdlib>

#include "elements/regularised.h"
#include "engine/data.h"
#include "engine/step.h"
#include "tests/support/models.h"


using namespace rubsim;

TEST_CASE("no heap allocation inside a step with Hunt-Crossley contacts",
          "[contacts][regularised][alloc]") {
  for (IntegratorKind integrator :
       {IntegratorKind::kMoreauJeanTheta, IntegratorKind::kMoreauMidpoint,
        IntegratorKind::kHalfExplicit}) {
    CAPTURE(to_string(integrator));
    // A spinning disk sliding in a ring under a load, and a ball resting on a plane; a set-valued
    // sphere-plane contact beside them so that the engine's own contact path runs as well.
    ModelBuilder b;
    b.options().dt = 1e-5;
    b.options().integrator = integrator;
    b.set_gravity({0.0, -test::kG, 0.0});
    const double R_d = 0.05, c = 1e-3, delta = 2e-6;
    b.add_planar_body("disk", 1.0, 1e3, {0.0, -(c + delta), 0.0}, {0.0, 0.0, 80.0});
    const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
    add_hunt_crossley_contact(b, "rub", ContactKind::kCircleInCircle, b.find_frame("disk"), ring,
                              {R_d, R_d + c}, Eigen::Vector3d::UnitZ(), 1e9, 5.0, 0.3, 1e-3);
    b.add_planar_body("ball", 1.0, 4e-3, {1.0, 0.1, 0.0}, {0.5, 0.0, 0.0});
    const int plane = b.add_frame("plane", -1, Eigen::Vector3d::Zero());
    add_hunt_crossley_contact(b, "ball-plane", ContactKind::kSpherePlane, b.find_frame("ball"),
                              plane, {0.1, 0.0}, Eigen::Vector3d::UnitY(), 1e8, 20.0, 0.2, 1e-3);
    b.add_planar_body("puck", 1.0, 4e-3, {3.0, 0.1, 0.0});
    Contact set_valued;
    set_valued.name = "puck-plane";
    set_valued.kind = ContactKind::kSpherePlane;
    set_valued.frame1 = b.find_frame("puck");
    set_valued.frame2 = plane;
    set_valued.radius1 = 0.1;
    set_valued.friction = FrictionKind::kPlanar;
    set_valued.mu = 0.3;
    b.add_contact(set_valued);
    const Model model = b.build();
    Data data = make_data(model);
    const HuntCrossleyContact* rub = find_hunt_crossley_contact(model, "rub");
    const HuntCrossleyContact* ball = find_hunt_crossley_contact(model, "ball-plane");
    REQUIRE(rub != nullptr);
    REQUIRE(ball != nullptr);
    step(model, data);
    int closed_rub = 0, closed_ball = 0;
    test::count_mallocs(true);
    Eigen::internal::set_is_malloc_allowed(false);  // Eigen asserts on its own allocations
    for (int k = 0; k < 3000; ++k) {
      step(model, data);
      closed_rub += rub->state(model, data).closed ? 1 : 0;
      closed_ball += ball->state(model, data).closed ? 1 : 0;
    }
    Eigen::internal::set_is_malloc_allowed(true);
    test::count_mallocs(false);
    CHECK(test::malloc_count() == 0);
    CHECK(closed_rub > 2000);  // the contacts really carried load during the checked steps
    CHECK(closed_ball > 2000);
    CHECK(data.u.allFinite());
  }
}
