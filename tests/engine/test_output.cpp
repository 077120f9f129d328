// Oracle of the HDF5 output (engine/output.cpp, docs/hdf5-layout.md): a link on a ground pivot
// falls onto a floor (impact, then sliding and sticking contact with friction, a revolute joint);
// every column of objects/<body>, links/<contact>, links/<joint>, observers/energy and solver is
// recomputed in the test, from Data after each step and the link's closed-form kinematics, and
// compared with the file: positions and gaps from (x, y, phi), the relative velocities gd+ from
// (vx, vy, omega) at the step's start angle (the law's gd+, (P1)), the impulses of the row's last step, the interval averages la = sum La / sum dt and
// the interval maxima summed here step by step, the energies 1/2 m v^2 + 1/2 J omega^2 and m g y.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/output.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

TEST_CASE("output: the columns of links/<contact>, links/<joint>, objects, observers/energy and "
          "solver are the values recomputed from Data", "[engine][output]") {
  Options o;
  o.dt = 1e-3;
  o.output_interval = 5e-3;
  o.t_end = 0.6;
  const double floor = 0.05, L = 0.1;
  const Model model = test::link_chain(1, floor, o, L);
  REQUIRE(model.output_every == 5);
  const Body& link = model.bodies[0];
  const double m = link.m, J = link.I(2, 2), dt = model.options.dt;
  const std::string path = std::string(RUBSIM_BINARY_DIR) + "/test_output_columns.h5";
  Data data = make_data(model);
  reset_interval(data.interval_stats);
  Output output(model, path);

  const int contact_row = model.contact_row[0], joint_row = model.joint_row[0];
  REQUIRE(model.contact_rows[0] == 2);  // normal and one planar tangent
  std::vector<std::vector<double>> contact_rows, joint_rows, body_rows, energy_rows, solver_rows;
  // Sums and maxima over the steps of the current output interval (S11a).
  Eigen::VectorXd La_sum = Eigen::VectorXd::Zero(model.n_rows);
  double time_sum = 0.0, max_residual = 0.0, max_penetration = 0.0;
  int steps = 0, max_iterations = 0, nonconverged = 0;
  bool active_any = false;
  int impacts = 0, sticking_rows = 0;
  const long n_steps = std::lround(o.t_end / dt);
  for (long k = 1; k <= n_steps; ++k) {
    const bool was_active = data.active.empty() ? false : data.active[0] != 0;
    const double phi_k = data.q(2);  // the rows of the step are taken at q_k
    step(model, data);
    const double x = data.q(0), y = data.q(1), phi = data.q(2);
    const double vx = data.u(0), vy = data.u(1), omega = data.u(2);
    // Tip (contact point, radius 0) and root (joint point) of the link, centre +- L/2 along it.
    const double c = std::cos(phi), s = std::sin(phi);
    const double g_N = y + 0.5 * L * s + floor;  // tip above the floor y = -floor
    // gd is the velocity-level law's gd+ = W(q_k)^T u_{k+1} (docs/theory.md (P1)): the tip's
    // velocity with u after the step at the link's angle before it; t1 = e_z x n = -e_x.
    const double gd_N = vy + 0.5 * L * omega * std::cos(phi_k);
    const double gd_T = -(vx - 0.5 * L * omega * std::sin(phi_k));
    const double g_B0 = x - 0.5 * L * c, g_B1 = y - 0.5 * L * s;  // root - pivot (origin)
    La_sum += data.La;
    time_sum += dt;
    ++steps;
    const StepStats& st = data.step_stats;
    max_iterations = std::max(max_iterations, st.solve.iterations);
    max_residual = std::max(max_residual, st.solve.residual);
    nonconverged += st.solve.status == SolveStatus::kConverged ? 0 : 1;
    const bool active = data.active[0] != 0;
    active_any = active_any || active;
    if (active && !was_active) ++impacts;
    const double penetration = active ? std::max(-g_N, 0.0) : 0.0;
    max_penetration = std::max(max_penetration, penetration);
    if (k % model.output_every != 0) continue;
    output.write(model, data);
    const double t = data.t;
    contact_rows.push_back({t, g_N, gd_N, gd_T, data.La(contact_row), data.La(contact_row + 1),
                            La_sum(contact_row) / time_sum, La_sum(contact_row + 1) / time_sum,
                            active_any ? 1.0 : 0.0});
    joint_rows.push_back({t, g_B0, g_B1, data.La(joint_row), data.La(joint_row + 1),
                          La_sum(joint_row) / time_sum, La_sum(joint_row + 1) / time_sum});
    body_rows.push_back({t, x, y, phi, vx, vy, omega});
    const double T = 0.5 * m * (vx * vx + vy * vy) + 0.5 * J * omega * omega, V = m * test::kG * y;
    energy_rows.push_back({t, T, V, T + V});
    solver_rows.push_back({t, static_cast<double>(st.solve.iterations), st.solve.residual,
                           st.solve.change, static_cast<double>(st.solve.status),
                           active ? 1.0 : 0.0, penetration,
                           std::max(std::abs(g_B0), std::abs(g_B1)),
                           static_cast<double>(st.correction.iterations), st.retried ? 1.0 : 0.0,
                           static_cast<double>(steps), static_cast<double>(max_iterations),
                           max_residual, static_cast<double>(nonconverged), max_penetration});
    if (active && std::abs(gd_T) < 1e-9 && data.La(contact_row) > 0.0) ++sticking_rows;
    reset_interval(data.interval_stats);
    La_sum.setZero();
    time_sum = max_residual = max_penetration = 0.0;
    steps = max_iterations = nonconverged = 0;
    active_any = false;
  }
  output.close();
  // The run shows what the columns are for: the tip hits the floor and stays on it, sticking.
  CHECK(impacts >= 1);
  CHECK(sticking_rows > 10);

  auto compare = [&](const std::string& series, const std::vector<std::vector<double>>& expected) {
    INFO(series);
    const Eigen::MatrixXd file = read_series(path, series);
    REQUIRE(file.rows() == static_cast<Eigen::Index>(expected.size()));
    REQUIRE(file.cols() == static_cast<Eigen::Index>(expected[0].size()));
    double worst = 0.0;
    for (Eigen::Index r = 0; r < file.rows(); ++r)
      for (Eigen::Index col = 0; col < file.cols(); ++col) {
        const double e = expected[static_cast<size_t>(r)][static_cast<size_t>(col)];
        worst = std::max(worst, std::abs(file(r, col) - e) / (1.0 + std::abs(e)));
      }
    CHECK(worst <= tol::kOutputRecomputed);
  };
  compare("links/link0-floor", contact_rows);
  compare("links/link0-joint", joint_rows);
  compare("objects/link0", body_rows);
  compare("observers/energy", energy_rows);
  compare("solver", solver_rows);
}
