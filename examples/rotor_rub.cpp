// Rotor rub in the auxiliary bearing, the C++ way: the "12 mm shaft" rig of [T appendix C] at
// 500 rpm, the auxiliary bearing fixed ("without control", [T 4.2]), and at t_load the magnetic
// bearing switches on a synchronous rotating load that throws the auxiliary-bearing disk into
// the ring. The run is written to HDF5 (objects/rotor: the rotor DOFs q, u; links/rub: gap,
// impulses La [N s] and the forces la_N averaged over each output interval [N], decision 0006;
// solver statistics). The printed peak force is the largest la_N of the file's rows.
//
//   example_rotor_rub [output.h5] [t_load] [t_end]      defaults: rotor_rub.h5 1.0 1.5
//   example_rotor_rub ci.h5 0.2 0.4                    short run for CI
//
// The model is rotor/model/rig_models.h's rig scenario (parameters in rotor/README.md) plus one
// engine ExternalLoad on a node frame; everything else (unbalance, Craig-Bampton reduction,
// another rig) is an option of RigModelOptions.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "elements/elements.h"
#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/model/rig_models.h"
#include "rotor/rub_state.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "rotor_rub.h5";
  const double t_load = argc > 2 ? std::atof(argv[2]) : 1.0;  // [s], [T 4]: 1.0 s
  const double t_end = argc > 3 ? std::atof(argv[3]) : t_load + 0.5;
  try {
    // Scenario options: speed, ring, step and output. The fixed ring has 0.3 mm clearance and
    // Coulomb friction mu = 0.2 (RigModelOptions defaults).
    rr::RigModelOptions o;
    const double Omega = rr::rpm(500.0);
    o.Omega = rr::constant_speed(Omega);
    o.options.dt = 1e-4;  // chosen for the contact and control dynamics, not the FE
    o.options.t_end = t_end;
    o.options.output_interval = 1e-3;

    // The rig rotor, its node frames "rotor/node<i>", the ring and the rub contact.
    ModelBuilder b;
    const rr::RigModel rig = rr::add_rig(b, rr::rig_12mm_shaft(), o);

    // The magnetic-bearing exciter: 50 N (the 12 mm rig's bearing reaches 55 N [T 3.2.2])
    // rotating with the shaft, switched on at t_load. An ExternalLoad on the node frame of the
    // magnetic-bearing disk; at constant speed Omega_F = Omega is synchronous (for a speed
    // profile use RigModelOptions::load, which follows the spin angle).
    TimeFunction on;
    on.kind = TimeFunctionKind::kStep;
    on.t0 = t_load;
    add_rotating_force(b, "magnetic bearing",
                       rr::node_frame(rig.handle, rig.nodes.magnetic_bearing_disk), 50.0, Omega,
                       0.0, on);
    b.set_description("examples/rotor_rub.cpp: 12 mm rig, 500 rpm, 50 N synchronous load at " +
                      std::to_string(t_load) + " s, fixed ring");
    const Model model = b.build();

    // Run with HDF5 output; an observer records, once per output row, the rotor centre at the
    // auxiliary bearing (its node frame relative to the ring), the spin angle and the contact
    // force averaged over the row's interval (the la_N of links/rub) for the rub-state
    // classification, revolution by revolution.
    Data data = make_data(model);
    rr::RubHistory history;
    history.delta0 = rig.ring_radius - rig.disk_radius;
    const int disk_frame = rr::node_frame(rig.handle, rig.nodes.auxiliary_bearing_disk);
    const int row = model.contact_row[static_cast<size_t>(rig.contact)];
    RunOptions run;
    run.output_path = path;
    run.observer = [&](const Model& m, const Data& d) {
      const Eigen::Vector3d r = d.frames[static_cast<size_t>(disk_frame)].r -
                                d.frames[static_cast<size_t>(rig.ring_frame)].r;
      history.t.push_back(d.t);
      history.x.push_back(r.x());
      history.y.push_back(r.y());
      history.gamma.push_back(Omega * d.t);
      history.contact.push_back(d.active[static_cast<size_t>(rig.contact)]);
      history.la_N.push_back(average_force(m, d, row));
    };
    const RunSummary summary = simulate(model, data, run);
    std::printf("%s", format_summary(summary).c_str());
    std::printf("peak contact force (la_N, output rows): %.1f N\n",
                *std::max_element(history.la_N.begin(), history.la_N.end()));
    const rr::RubClassification rub = rr::classify_rub(history);
    std::printf("rub state:\n%s", rr::format_rub_summary(rub.summary).c_str());
    std::printf("output: %s\n", path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_rotor_rub: %s\n", e.what());
    return 1;
  }
}
