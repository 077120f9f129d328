// Craig-Bampton rotor in time simulation with a contact at a physical (boundary) node: an
// impact of the auxiliary-bearing disk on the ring after a short radial pulse, reduced against
// the full FE model (orbit of the disk, first impact).
#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "tests/rotor/rotor_element_models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

struct History {
  std::vector<double> x, y;   // disk translation [m]
  double t_first = -1.0;      // first contact step [s]
  double P_first = 0.0;       // normal impulse of the first impact (until the contact opens) [N s]
  double wall = 0.0;          // [s]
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
      if (active) hist.P_first += data.La(row);
      else first_open = true;
    }
  }
  hist.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return hist;
}

}  // namespace

TEST_CASE("rotor element: Craig-Bampton and full model agree on an impact in the ring",
          "[rotor][element][cb]") {
  const rr::Rotor rotor = test::rig12_rotor();
  const rr::RigNodes nodes = rr::rig_nodes(rr::rig_12mm_shaft(), rotor);
  const int aux = nodes.auxiliary_bearing_disk;
  rr::CraigBamptonOptions cbo;
  cbo.boundary_nodes = {nodes.magnetic_bearing_disk, aux};
  cbo.n_bending = 6;
  cbo.n_torsion = 2;
  const rr::LinearRotor cb = rr::craig_bampton(rotor, cbo);
  Options o;
  o.dt = 1e-4;
  o.output_interval = 0.0;
  const double R = 0.04, clearance = 0.3e-3, mu = 0.2, F = 300.0;
  const TimeFunction pulse = test::pulse_function(0.002, 0.004);
  const test::RubModel full_m = test::rub_model(rotor, rr::constrained_rotor(rotor), aux, R, clearance,
                                                rr::rpm(500.0), mu, 0.0, Eigen::Vector3d(F, 0, 0), pulse, o);
  const test::RubModel cb_m = test::rub_model(rotor, cb, aux, R, clearance, rr::rpm(500.0), mu, 0.0,
                                              Eigen::Vector3d(F, 0, 0), pulse, o);
  const double t_end = 0.05;
  const History a = run(full_m, aux, t_end), b = run(cb_m, aux, t_end);
  REQUIRE(a.t_first > 0.0);
  REQUIRE(b.t_first > 0.0);
  double d_max = 0.0, r_max = 0.0;
  for (size_t k = 0; k < a.x.size(); ++k) {
    d_max = std::max(d_max, std::hypot(a.x[k] - b.x[k], a.y[k] - b.y[k]));
    r_max = std::max(r_max, std::hypot(a.x[k], a.y[k]));
  }
  std::printf("CB impact: n_x %d vs %d, first contact %.5g / %.5g s, impulse %.6g / %.6g N s "
              "(rel %.3g), orbit diff %.3g of %.3g m (rel %.3g), wall %.3g / %.3g s\n",
              cb.n_x(), rotor.n_dofs, a.t_first, b.t_first, a.P_first, b.P_first,
              b.P_first / a.P_first - 1.0, d_max, r_max, d_max / r_max, a.wall, b.wall);
  CHECK(std::abs(a.t_first - b.t_first) <= 1.5 * o.dt);
  CHECK(std::abs(b.P_first / a.P_first - 1.0) <= tol::kRotorCraigBamptonImpact);
  CHECK(d_max <= tol::kRotorCraigBamptonImpact * r_max);
}
