// A rotor built from scratch through the public C++ API (rotor/model/rotor_model.h): a 0.8 m
// steel shaft with three disks on two bearings (one anisotropic), an unbalance at the middle disk
// and a sudden unbalance at 0.2 s (a blade loss) that throws the rotor into a ring with 0.2 mm
// clearance and Coulomb friction, and a sampled controller of the user's own (a magnetic-bearing
// damper at 5 kHz). The run is written to HDF5 and the rub state is printed per revolution.
//
//   example_custom_rotor [output.h5] [t_end]      defaults: custom_rotor.h5 0.6
//
// The code between the [doc:...] markers is the step-by-step text of docs/user-guide.md, "Your
// first rotor model in C++" (scripts/doc_code.py, the CTest scripts_user_guide_code, keeps the
// two equal).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <string>

// [doc:headers]
#include "elements/signal_force.h"
#include "engine/control.h"
#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/model/rotor_model.h"
#include "rotor/rub_state.h"
// [/doc]

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

// [doc:controller]
/// A sampled magnetic-bearing damper: F = -d v with v the backward difference of the measured
/// position (y = (x, y) [m]), saturated at F_max [N] per axis; outputs (F_x, F_y) [N].
struct DamperState {
  double x = 0.0, y = 0.0;  // the previous sample's position [m]
  bool started = false;
};

class Damper : public TypedController<DamperState> {
 public:
  Damper(double d, double F_max, double T_c) : d_(d), F_max_(F_max), T_c_(T_c) {}
  std::string name() const override { return "damper"; }
  void update(double, const Input& y, Output& u, DamperState& s) const override {
    const double vx = s.started ? (y(0) - s.x) / T_c_ : 0.0;
    const double vy = s.started ? (y(1) - s.y) / T_c_ : 0.0;
    u(0) = std::clamp(-d_ * vx, -F_max_, F_max_);
    u(1) = std::clamp(-d_ * vy, -F_max_, F_max_);
    s.x = y(0);
    s.y = y(1);
    s.started = true;
  }

 private:
  double d_, F_max_, T_c_;
};
// [/doc]

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "custom_rotor.h5";
  const double t_end = argc > 2 ? std::atof(argv[2]) : 0.6;
  try {
    // [doc:definition]
    // The rotor: 8 elements of a 20 mm steel shaft, 0.8 m long (nodes 0..8, 0.1 m apart).
    rr::RotorModelDefinition def;
    def.name = "rotor";
    rr::ShaftSection shaft;
    shaft.length = 0.8;
    shaft.outer_diameter = 0.02;
    shaft.n_elements = 8;
    def.rotor.sections = {shaft};
    // Three steel disks (outer diameter, bore, thickness [m], density [kg/m^3]); the middle one
    // carries an unbalance of 50 um eccentricity.
    rr::Disk middle = rr::disk_from_geometry(4, 0.15, 0.02, 0.025, 7850.0);
    middle.eccentricity = 50e-6;
    def.rotor.disks = {rr::disk_from_geometry(2, 0.10, 0.02, 0.02, 7850.0), middle,
                       rr::disk_from_geometry(6, 0.10, 0.02, 0.02, 7850.0)};
    // Two bearings: isotropic at node 0, anisotropic at node 8 (k_xx != k_yy), both damped; the
    // drive-end one holds the torsion (k_phi), so the spin does not drift under rub friction.
    rr::Bearing drive_end = rr::isotropic_bearing(0, 2e7, 200.0);
    drive_end.k_phi = 5000.0;
    drive_end.d_phi = 2.0;
    rr::Bearing free_end = rr::isotropic_bearing(8, 2e7, 200.0);
    free_end.k_yy = 1e7;
    def.rotor.bearings = {drive_end, free_end};
    // 1400 rpm, and a sudden unbalance of 1e-3 kg m at the middle disk at 0.2 s.
    def.speed = rr::constant_speed(rr::rpm(1400.0));
    TimeFunction at_02;
    at_02.kind = TimeFunctionKind::kStep;
    at_02.t0 = 0.2;
    def.unbalances.push_back({"blade loss", 4, 1e-3, 0.0, at_02});
    // A fixed ring around the disk at node 6: 0.2 mm radial clearance, Coulomb mu = 0.1.
    rr::RubRing ring;
    ring.node = 6;
    ring.disk_radius = 0.05;
    ring.clearance = 0.2e-3;
    ring.law.mu = 0.1;
    def.rings = {ring};
    // Position sensors (x and y) at the disk of node 2, for the controller.
    for (int axis = 0; axis < 2; ++axis) {
      rr::RotorSensor s;
      s.node = 2;
      s.sensor.name = axis == 0 ? "node2 x" : "node2 y";
      s.sensor.kind = SensorKind::kPosition;
      s.sensor.axis = axis;
      def.sensors.push_back(s);
    }
    // [/doc]

    // [doc:build]
    ModelBuilder b;
    b.options().dt = 1e-4;
    b.options().t_end = t_end;
    b.options().output_interval = 5e-4;
    const rr::RotorModel rotor = rr::add_rotor_model(b, def);
    // The damper: two signals, a force element on the node frame that applies them, and the
    // controller at 5 kHz reading the two sensors.
    const int Fx = b.add_signal("damper F_x [N]"), Fy = b.add_signal("damper F_y [N]");
    const int node2 = rr::node_frame(rotor.handle, 2);
    b.add_force_element(std::make_shared<SignalForce>("damper", node2,
                                                      std::array<int, 3>{{Fx, Fy, -1}}));
    const double T_c = 2e-4;
    b.add_controller(std::make_shared<Damper>(500.0, 200.0, T_c), T_c, rotor.sensors, {Fx, Fy});
    b.set_description("examples/custom_rotor.cpp: three disks, two bearings, ring at node 6");
    const Model model = b.build();
    // [/doc]

    // [doc:run]
    // Run with HDF5 output; the observer feeds the rub-state classifier once per output row with
    // the disk centre relative to the ring, the spin angle and the interval-average contact
    // force la_N (the value written to links/rub, docs/decisions/0006).
    Data data = make_data(model);
    const rr::RingHandle& r = rotor.rings.front();
    const int disk = rr::node_frame(rotor.handle, 6);
    const int row = model.contact_row[static_cast<std::size_t>(r.contacts.front())];
    rr::RubClassifier rub(r.ring_radius - r.disk_radius);
    double peak = 0.0;
    RunOptions run;
    run.output_path = path;
    run.observer = [&](const Model& m, const Data& d) {
      const Eigen::Vector3d c = d.frames[static_cast<std::size_t>(disk)].r -
                                d.frames[static_cast<std::size_t>(r.frame)].r;
      const double la_N = average_force(m, d, row);
      peak = std::max(peak, la_N);
      rub.push(d.t, c.x(), c.y(), rr::rpm(1400.0) * d.t,
               d.active[static_cast<std::size_t>(r.contacts.front())] != 0, std::max(la_N, 0.0));
    };
    const RunSummary summary = simulate(model, data, run);
    std::printf("%s", format_summary(summary).c_str());
    std::printf("peak contact force (la_N, output rows): %.1f N\n", peak);
    std::printf("rub state:\n%s", rr::format_rub_summary(rub.summary()).c_str());
    std::printf("output: %s\n", path.c_str());
    // [/doc]
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_custom_rotor: %s\n", e.what());
    return 1;
  }
}
