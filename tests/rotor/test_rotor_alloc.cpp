// No heap allocation inside a step after the first for models with a rotor (full FE and
// Craig-Bampton): spinning linear body (UMFPACK LU of the unsymmetric Mhat), spin-locked
// unbalance and exciter force elements, the ring contact with friction, an ExternalLoad.
#include <catch2/catch.hpp>

#include "tests/support/malloc_counter.h"
#include <cstdlib>

#include "engine/data.h"
#include "engine/step.h"
#include "rotor/model/rig_models.h"


using namespace rubsim;
namespace rr = rubsim::rotor;

TEST_CASE("rotor element: no heap allocation inside a step after the first", "[rotor][alloc]") {
  for (int cb_bending : {0, 4}) {
    CAPTURE(cb_bending);
    rr::RigModelOptions ro;
    ro.options.dt = 1e-4;
    ro.options.output_interval = 0.0;
    ro.load = 50.0;  // exciter on from the start: the disk reaches the ring
    ro.load_on = 0.0;
    ro.unbalance = 2e-4;  // and a sudden unbalance at the big disk during the counted steps
    ro.unbalance_on = 0.05;
    ro.cb_bending = cb_bending;
    const rr::RigModel rig = rr::rig12_model(ro);
    Data data = make_data(rig.model);
    step(rig.model, data);
    long active = 0;
    test::count_mallocs(true);
    Eigen::internal::set_is_malloc_allowed(false);  // Eigen asserts on its own allocations
    for (int k = 0; k < 2000; ++k) {
      step(rig.model, data);
      active += data.step_stats.active_contacts;
    }
    Eigen::internal::set_is_malloc_allowed(true);
    test::count_mallocs(false);
    CHECK(test::malloc_count() == 0);
    CHECK(active > 0);  // the ring contact really closed during the counted steps
    CHECK(data.u.allFinite());
    CHECK(data.run_stats.factorisations == 1);
  }
}
