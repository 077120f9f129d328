// Rotor disk in a ring: the auxiliary-bearing disk of the 12 mm rig, pushed by a radial load,
// rubs on a fixed ring (circle-in-circle, clearance 0.3 mm, Coulomb mu = 0.2). Contact forces
// appear, the penetration stays bounded, the friction is at the slip limit, and the friction
// torque twists the torsion DOF against the spin: phi = -sign(Omega) mu N R C_phi quasi-statically.
#include <catch2/catch.hpp>
#include <cmath>

#include "tests/rotor/rotor_element_models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

TEST_CASE("rotor element: auxiliary-bearing disk rubs on a fixed ring, friction twists phi",
          "[rotor][element][rub]") {
  const rr::Rotor rotor = test::rig12_rotor();
  const rr::RigNodes nodes = rr::rig_nodes(rr::rig_12mm_shaft(), rotor);
  const int aux = nodes.auxiliary_bearing_disk;
  const double R = 0.04, clearance = 0.3e-3, mu = 0.2;
  const int ux = rr::dof_index(aux, rr::NodeDof::kUx), phi = rr::dof_index(aux, rr::NodeDof::kPhi);
  // Radial push at the disk: three clearances of free static deflection.
  Eigen::VectorXd unit = Eigen::VectorXd::Zero(rotor.n_dofs);
  unit(ux) = 1.0;
  const double c_x = test::static_displacement(rotor, unit)(ux);
  const double F = 3.0 * clearance / c_x;
  unit.setZero();
  unit(phi) = 1.0;
  const double C_phi =
      test::static_displacement(rotor, unit)(phi);  // torsional compliance [rad/(N m)]

  Options o;
  o.dt = 1e-4;
  o.output_interval = 0.0;
  for (double sign : {1.0, -1.0}) {
    const double Omega = sign * rr::rpm(500.0);
    const test::RubModel m =
        test::rub_model(rotor, rr::constrained_rotor(rotor), aux, R, clearance, Omega, mu, 0.0,
                        Eigen::Vector3d(F, 0.0, 0.0), test::step_function(0.01), o);
    Data data = make_data(m.model);
    const int row = m.model.contact_row[static_cast<size_t>(m.contact)];
    long active = 0;
    double la_max = 0.0, slip_err = 0.0, N_sum = 0.0, phi_sum = 0.0;
    int n_avg = 0;
    const double t_end = 1.0;
    while (data.t < t_end - 0.5 * o.dt) {
      step(m.model, data);
      if (!data.active[static_cast<size_t>(m.contact)]) continue;
      ++active;
      const double La_N = data.La(row), La_T = data.La(row + 1);
      la_max = std::max(la_max, La_N / o.dt);
      if (La_N > 1e-9) slip_err = std::max(slip_err, std::abs(std::abs(La_T) - mu * La_N) / La_N);
      if (data.t > t_end - 0.8) {
        N_sum += La_N / o.dt;
        phi_sum += rr::rotor_dof(m.model, data, m.rotor, phi);
        ++n_avg;
      }
    }
    const double N = n_avg ? N_sum / n_avg : 0.0, phi_mean = n_avg ? phi_sum / n_avg : 0.0;
    const double phi_expected = -sign * mu * N * R * C_phi;
    CAPTURE(sign, F, active, la_max, N, phi_mean, phi_expected);
    CHECK(data.q.allFinite());
    CHECK(data.u.allFinite());
    CHECK(active > 1000);
    CHECK(la_max > 0.0);
    CHECK(data.run_stats.max_penetration < 1e-6);
    CHECK(slip_err <= tol::kRotorRubSlip);
    CHECK(phi_mean * sign < 0.0);  // twisted against the spin
    CHECK(std::abs(phi_mean / phi_expected - 1.0) <= tol::kRotorRubTorsion);
  }
}
