// Craig-Bampton rotor in time simulation with a contact at a physical (boundary) node: an
// impact of the auxiliary-bearing disk on the ring after a short radial pulse, reduced against
// the full FE model (orbit of the disk, first impact).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>

#include "tests/rotor/rotor_element_models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

struct History {
  std::vector<double> x, y;  // disk translation [m]
  double t_first = -1.0;     // first contact step [s]
  double P_first = 0.0;      // normal impulse of the first impact (until the contact opens) [N s]
  double wall = 0.0;         // [s]
  long steps = 0;
};

History run(const test::RubModel& m, int aux, double t_end) {
  History hist;
  Data data = make_data(m.model);
  const int row = m.model.contact_row[static_cast<size_t>(m.contact)];
  const int ux = rr::dof_index(aux, rr::NodeDof::kUx), uy = rr::dof_index(aux, rr::NodeDof::kUy);
  bool first_open = false;
  const auto t0 = std::chrono::steady_clock::now();
  while (data.t < t_end - 1e-9) {
    step(m.model, data);
    ++hist.steps;
    hist.x.push_back(rr::rotor_dof(m.model, data, m.rotor, ux));
    hist.y.push_back(rr::rotor_dof(m.model, data, m.rotor, uy));
    const bool active = data.active[static_cast<size_t>(m.contact)] && data.La(row) > 0.0;
    if (active && hist.t_first < 0.0) hist.t_first = data.t;
    if (hist.t_first >= 0.0 && !first_open) {
      if (active)
        hist.P_first += data.La(row);
      else
        first_open = true;
    }
  }
  hist.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return hist;
}

}  // namespace

TEST_CASE("rotor element: Craig-Bampton and full model agree on an impact in the ring",
          "[rotor][element][cb]") {
  // 12 mm rig at 500 rpm; a 300 N radial pulse of 4 ms throws the auxiliary-bearing disk into
  // the ring (clearance 0.3 mm, mu = 0.2, e = 0); it impacts and whirls around the ring.
  const rr::Rotor rotor = test::rig12_rotor();
  const rr::RigNodes nodes = rr::rig_nodes(rr::rig_12mm_shaft(), rotor);
  const int aux = nodes.auxiliary_bearing_disk;
  Options o;
  o.dt = 1e-4;
  o.output_interval = 0.0;
  const double R = 0.04, clearance = 0.3e-3, mu = 0.2, F = 300.0, t_end = 0.05;
  const TimeFunction pulse = test::pulse_function(0.002, 0.004);
  const test::RubModel full_m =
      test::rub_model(rotor, rr::constrained_rotor(rotor), aux, R, clearance, rr::rpm(500.0), mu,
                      0.0, Eigen::Vector3d(F, 0, 0), pulse, o);
  const History a = run(full_m, aux, t_end);
  REQUIRE(a.t_first > 0.0);
  std::vector<double> orbit_err;
  for (int n_bending : {6, 12}) {
    rr::CraigBamptonOptions cbo;
    cbo.boundary_nodes = {nodes.magnetic_bearing_disk, aux};
    cbo.n_bending = n_bending;
    cbo.n_torsion = 2;
    const rr::LinearRotor cb = rr::craig_bampton(rotor, cbo);
    const test::RubModel cb_m = test::rub_model(rotor, cb, aux, R, clearance, rr::rpm(500.0), mu,
                                                0.0, Eigen::Vector3d(F, 0, 0), pulse, o);
    const History b = run(cb_m, aux, t_end);
    REQUIRE(b.t_first > 0.0);
    double d_max = 0.0, r_max = 0.0;
    for (size_t k = 0; k < a.x.size(); ++k) {
      d_max = std::max(d_max, std::hypot(a.x[k] - b.x[k], a.y[k] - b.y[k]));
      r_max = std::max(r_max, std::hypot(a.x[k], a.y[k]));
    }
    orbit_err.push_back(d_max / r_max);
    CAPTURE(n_bending, a.P_first, b.P_first, d_max, r_max);
    CHECK(std::abs(a.t_first - b.t_first) <= 1.5 * o.dt);
    if (n_bending == 12) {
      CHECK(std::abs(b.P_first / a.P_first - 1.0) <= tol::kRotorCraigBamptonImpulse);
      CHECK(d_max <= tol::kRotorCraigBamptonOrbit * r_max);
    }
  }
  CHECK(orbit_err[1] < orbit_err[0]);  // converges with the number of retained modes
}
