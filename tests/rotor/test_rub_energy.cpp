// Energy bookkeeping of a rubbing rotor (issue 4): a Jeffcott rotor as a linear body (k, c,
// trapezoidal in the theta = 1/2 scheme) spinning at a prescribed speed inside a fixed ring with
// Coulomb friction, driven by a synchronous rotating load. Dotting the discrete equation of motion
//   M (u+ - u) = dt (f - D u_m - K q_m) + W La,   u_m = (u + u+)/2,  q_m = (q + q+)/2
// with u_m gives, step by step and exactly,
//   (E1) dE = dt u_m.f  -  dt u_m.D u_m  +  (W^T u_m).La,     E = u.M u / 2 + q.K q / 2
// and (W^T u_m).La = gd_m.La - w.La splits the contact term into the work of the contact
// reactions on the relative motion, gd_m.La (<= 0: e = 0 impacts and Coulomb friction only
// dissipate), and the power the prescribed spin delivers through friction, -w.La (w: the rim
// speed R Omega in the tangent row). The test checks that (E1) closes over the run (input from the
// drive and the load = dissipation + change of energy), that the contact never does positive
// work, and that Signorini and Coulomb hold at every step (solver residual below its tolerance).
#include <catch2/catch.hpp>
#include <cmath>

#include "elements/contact_elements.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/step.h"

using namespace rubsim;

TEST_CASE("rubbing Jeffcott rotor: drive and load input = dissipation + change of energy, step by step",
          "[rotor][rub][energy]") {
  const double m = 1.0, k = 4e4, c = 8.0, R = 0.04, delta = 0.3e-3, mu = 0.3;
  const double Omega = 150.0, F = 40.0;  // below omega_n = 200 rad/s; free orbit 0.57 mm > delta
  ModelBuilder b;
  b.options().dt = 1e-5;
  b.options().output_interval = 0.0;
  b.options().position_correction = false;  // (S9) moves q without forces: outside (E1)
  Eigen::SparseMatrix<double> M(2, 2), D(2, 2), K(2, 2);
  for (int i = 0; i < 2; ++i) {
    M.insert(i, i) = m;
    D.insert(i, i) = c;
    K.insert(i, i) = k;
  }
  const int body = b.add_linear_body("jeffcott", M, D, K, Eigen::VectorXd::Zero(2),
                                     Eigen::VectorXd::Zero(2), Eigen::VectorXd::Zero(2));
  TimeFunction spin;
  spin.a = Omega;
  b.set_spin(body, spin, {}, {}, {});
  const int disk = b.add_node_frame("disk", body, Eigen::Vector3d::Zero(), {{0, 1, -1}}, {{-1, -1, -1}}, true);
  const int ring = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
  const int contact = add_ring_contact(b, "rub", disk, ring, R, R + delta, FrictionKind::kPlanar, mu, 0.0);
  add_rotating_force(b, "load", disk, F, Omega, 0.0);
  const Model model = b.build();
  Data data = make_data(model);
  const int r0 = model.contact_row[static_cast<size_t>(contact)];
  const int nrows = model.contact_rows[static_cast<size_t>(contact)];
  const double dt = model.options.dt, tol = 1e-8;  // [m/s] on the law residual

  auto energy = [&](const Data& d) { return 0.5 * m * d.u.squaredNorm() + 0.5 * k * d.q.squaredNorm(); };
  const double E0 = energy(data);
  double load = 0.0, damping = 0.0, contact_work = 0.0, drive = 0.0, worst_step_work = 0.0, E_max = 0.0;
  double worst_residual = 0.0;
  int contact_steps = 0, nonconverged = 0;
  for (int n = 0; n < 60000; ++n) {  // 0.6 s, 14 revolutions
    const Eigen::Vector2d u0 = data.u;
    step(model, data);
    const Eigen::Vector2d um = 0.5 * (u0 + data.u);
    const double te = data.t_eval;  // the load is evaluated at t_k + theta dt
    const Eigen::Vector2d f(F * std::cos(Omega * te), F * std::sin(Omega * te));
    load += dt * um.dot(f);
    damping += dt * c * um.squaredNorm();
    double gdLa = 0.0, wLa = 0.0;
    for (int i = 0; i < nrows; ++i) {
      const ConstraintRow& row = data.rows[static_cast<size_t>(r0 + i)];
      double Wu = 0.0;
      for (int j = 0; j < row.ndof; ++j) Wu += row.W[static_cast<size_t>(j)] * um(row.dof[static_cast<size_t>(j)]);
      gdLa += (Wu + row.w) * data.La(r0 + i);
      wLa += row.w * data.La(r0 + i);
    }
    contact_work += gdLa;
    drive -= wLa;
    worst_step_work = std::max(worst_step_work, gdLa);
    if (data.active[static_cast<size_t>(contact)]) {
      ++contact_steps;
      worst_residual = std::max(worst_residual, data.step_stats.solve.residual);
      nonconverged += data.step_stats.solve.status == SolveStatus::kConverged ? 0 : 1;
    }
    E_max = std::max(E_max, energy(data));
  }
  const double dE = energy(data) - E0;
  const double balance = load + drive - damping + contact_work;
  INFO("dE " << dE << " J, load " << load << " J, drive " << drive << " J, damping " << damping
             << " J, contact " << contact_work << " J, contact steps " << contact_steps);
  REQUIRE(contact_steps > 10000);                   // it rubs
  CHECK(std::abs(dE - balance) < 1e-8 * (load + std::abs(drive) + damping));  // (E1) closes
  CHECK(contact_work < 0.0);                        // the contact dissipates
  CHECK(worst_step_work < 1e-9 * E_max);            // and never does positive work
  CHECK(drive > 0.0);                               // forward rub: the spin drags the rotor along
  CHECK(nonconverged == 0);                         // Signorini and Coulomb at every contact step
  CHECK(worst_residual <= tol);
}
