// examples/README.md's "what to look for", asserted: each example scenario is read by the scenario
// reader and run as `rubsim run` runs it, and its promise is checked against the closed form
// (apex heights, slide distance, pendulum period, loop closure, 5/7 v0 and -3/14 m/s, the
// precession rate, Newton's cradle, the braked spin in the ring).
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "app/scenario.h"
#include "engine/data.h"
#include "engine/simulate.h"
#include "tests/support/tolerances.h"

using namespace rubsim;

namespace {

const std::string kExamples = std::string(RUBSIM_SOURCE_DIR) + "/examples/";
constexpr double kG = 9.81;  // the examples' gravity [m/s^2]

/// State (t, q, u) at every output row of an example run.
struct Row {
  double t;
  Eigen::VectorXd q, u;
};

std::vector<Row> run_example(const std::string& file, Model& model) {
  model = read_scenario(kExamples + file);
  Data data = make_data(model);
  std::vector<Row> rows;
  RunOptions run;
  run.observer = [&](const Model&, const Data& d) { rows.push_back({d.t, d.q, d.u}); };
  simulate(model, data, run);
  return rows;
}

const Body& body(const Model& model, const std::string& name) {
  const int b = model.find_body(name);
  REQUIRE(b >= 0);
  return model.bodies[static_cast<size_t>(b)];
}

}  // namespace

TEST_CASE("examples: bouncing_ball.yaml's apexes are e^(2k) h0 = 0.64, 0.41, 0.26 m",
          "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("bouncing_ball.yaml", model);
  const double R = model.contacts[0].radius1, e = model.contacts[0].e;
  const double h0 = model.bodies[0].q0(1) - R;
  std::vector<double> apex;
  for (size_t i = 1; i + 1 < rows.size(); ++i)
    if (rows[i - 1].u(1) > 0.0 && rows[i].u(1) <= 0.0) apex.push_back(rows[i].q(1) - R);
  REQUIRE(apex.size() >= 3);
  for (int k = 1; k <= 3; ++k) {
    INFO("apex " << k);
    CHECK(apex[static_cast<size_t>(k - 1)] == Approx(std::pow(e, 2 * k) * h0).margin(tol::kBallApex));
  }
}

TEST_CASE("examples: incline.yaml: mu = 0.7 > tan 30 deg sticks, mu = 0.4 slides "
          "g (sin a - mu cos a) t^2 / 2 = 0.753 m in 1 s", "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("incline.yaml", model);
  const Row& end = rows.back();
  REQUIRE(end.t == Approx(1.0));
  const double alpha = M_PI / 6.0, mu = 0.4;
  const Eigen::Vector2d down(std::cos(alpha), -std::sin(alpha));
  const Body& sticky = body(model, "sticky");
  const Body& slippery = body(model, "slippery");
  const Eigen::Vector2d sticky_move =
      end.q.segment<2>(sticky.q_offset) - sticky.q0.head<2>();
  CHECK(sticky_move.norm() <= tol::kStickDrift);
  CHECK(end.u.segment<3>(sticky.u_offset).norm() <= tol::kStickSpeed);
  const double expected = 0.5 * kG * (std::sin(alpha) - mu * std::cos(alpha)) * end.t * end.t;
  const Eigen::Vector2d slide = end.q.segment<2>(slippery.q_offset) - slippery.q0.head<2>();
  CHECK(expected == Approx(0.753).margin(5e-4));  // the README's figure
  CHECK(slide.dot(down) == Approx(expected).epsilon(tol::kSlideDistance));
  CHECK(std::abs(slide.dot(Eigen::Vector2d(-down.y(), down.x()))) <= tol::kStickDrift);  // on the plane
}

TEST_CASE("examples: pendulum.yaml keeps the joint closed and swings with the period of a "
          "physical pendulum at 0.5 rad", "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("pendulum.yaml", model);
  const Body& bob = model.bodies[0];
  const double L = 1.0, phi0 = 0.5;
  double drift = 0.0;
  std::vector<double> crossings;  // upward zero crossings of phi, interpolated
  for (size_t i = 0; i < rows.size(); ++i) {
    const Eigen::VectorXd& q = rows[i].q;
    // the pivot point (0, L) of the bob's frame at the origin
    const Eigen::Vector2d pivot = q.head<2>() + Eigen::Rotation2Dd(q(2)) * Eigen::Vector2d(0.0, L);
    drift = std::max(drift, pivot.norm());
    if (i > 0 && rows[i - 1].q(2) < 0.0 && q(2) >= 0.0) {
      const double a = rows[i - 1].q(2), b = q(2);
      crossings.push_back(rows[i - 1].t + (rows[i].t - rows[i - 1].t) * (-a) / (b - a));
    }
  }
  CHECK(drift <= tol::kJointDrift);
  REQUIRE(crossings.size() >= 2);
  const double period = (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
  // T = 2 pi sqrt((m L^2 + J) / (m g L)) (1 + phi0^2 / 16 + 11 phi0^4 / 3072 + ...)
  const double T0 = 2.0 * M_PI * std::sqrt((bob.m * L * L + bob.I(2, 2)) / (bob.m * kG * L));
  const double T = T0 * (1.0 + phi0 * phi0 / 16.0 + 11.0 * std::pow(phi0, 4) / 3072.0);
  CHECK(period == Approx(T).epsilon(tol::kExamplePendulumPeriod));
}

TEST_CASE("examples: slider_crank.yaml's loop stays closed", "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("slider_crank.yaml", model);
  const Body& crank = body(model, "crank");
  const Body& rod = body(model, "rod");
  const Body& slider = body(model, "slider");
  double gap = 0.0;
  for (const Row& row : rows) {
    auto point = [&](const Body& b, double s) {  // body point (s, 0)
      const Eigen::Vector3d q = row.q.segment<3>(b.q_offset);
      return Eigen::Vector2d(q.head<2>() + Eigen::Rotation2Dd(q(2)) * Eigen::Vector2d(s, 0.0));
    };
    gap = std::max({gap, point(crank, -0.05).norm(), (point(crank, 0.05) - point(rod, -0.15)).norm(),
                    (point(rod, 0.15) - point(slider, 0.0)).norm(),
                    std::abs(row.q(slider.q_offset + 1)), std::abs(row.q(slider.q_offset + 2))});
  }
  CHECK(gap <= tol::kJointDrift);
  CHECK(std::abs(rows.back().q(crank.q_offset + 2)) > 10.0);  // the crank turned round
}

TEST_CASE("examples: sliding_sphere.yaml rolls at 5/7 v0 from t = 2 |v0| / (7 mu g), the backspin "
          "ball rolls back at -3/14 m/s", "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("sliding_sphere.yaml", model);
  const Body& sphere = body(model, "sphere");
  const Body& back = body(model, "backspin");
  const double R = 0.05, mu = 0.3;
  const Eigen::Vector3d v0 = sphere.u0.head<3>();
  // slip velocity of the contact point: v + omega x (-R e_y), omega = R_body omega_B
  auto slip = [&](const Row& row, const Body& b) {
    const Eigen::VectorXd q = row.q.segment(b.q_offset, 7);
    const Eigen::Quaterniond p(q(3), q(4), q(5), q(6));
    const Eigen::Vector3d omega = p * Eigen::Vector3d(row.u.segment<3>(b.u_offset + 3));
    return Eigen::Vector3d(row.u.segment<3>(b.u_offset) + omega.cross(Eigen::Vector3d(0, -R, 0)));
  };
  double t_roll = -1.0;
  for (const Row& row : rows)
    if (t_roll < 0.0 && slip(row, sphere).norm() <= tol::kRollingSlip) t_roll = row.t;
  const double t_expected = 2.0 * v0.norm() / (7.0 * mu * kG);
  CHECK(t_expected == Approx(0.109).margin(5e-4));
  // rolling from the output row after the last sliding step: within one row (1 ms) and a step
  CHECK(t_roll == Approx(t_expected).margin(model.options.output_interval + model.options.dt));
  const Row& end = rows.back();
  CHECK(slip(end, sphere).norm() <= tol::kRollingSlip);
  const Eigen::Vector3d v = end.u.segment<3>(sphere.u_offset);
  CHECK((v - 5.0 / 7.0 * v0).norm() <= tol::kRollingSpeed * v0.norm());
  // Backspin: the angular momentum about the contact point is kept, rolling back at
  // (I omega0 - m R v0) / (-(I / R + m R)) = -3/14 m/s for I = 2/5 m R^2, omega0 R = 4 v0.
  CHECK(slip(end, back).norm() <= tol::kRollingSlip);
  CHECK(end.u(back.u_offset) == Approx(-3.0 / 14.0).epsilon(tol::kRollingSpeed));
  CHECK(std::abs(end.u(back.u_offset + 2)) <= tol::kRollingSlip);
}

TEST_CASE("examples: spinning_top.yaml precesses at about m g L / (I_z omega) = 2 rad/s",
          "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("spinning_top.yaml", model);
  const Body& top = model.bodies[0];
  const double L = 0.05, omega = 150.0, I_z = top.I(2, 2);
  // Azimuth of the centre about the tip (origin), unwrapped
  double azimuth = 0.0, previous = std::atan2(rows[0].q(1), rows[0].q(0));
  for (const Row& row : rows) {
    const double a = std::atan2(row.q(top.q_offset + 1), row.q(top.q_offset));
    azimuth += std::remainder(a - previous, 2.0 * M_PI);
    previous = a;
  }
  const double rate = azimuth / (rows.back().t - rows.front().t);
  const double slow = top.m * kG * L / (I_z * omega);
  CHECK(slow == Approx(2.0).margin(0.05));
  CHECK(rate == Approx(slow).epsilon(tol::kExamplePrecession));
}

TEST_CASE("examples: chain_of_balls.yaml is Newton's cradle: the last ball leaves at 1 m/s, the "
          "others stop", "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("chain_of_balls.yaml", model);
  const Row& end = rows.back();
  for (int i = 1; i <= 5; ++i) {
    const Body& ball = body(model, "ball" + std::to_string(i));
    INFO(ball.name);
    CHECK(end.u(ball.u_offset) == Approx(i == 5 ? 1.0 : 0.0).margin(tol::kExampleCradle));
    CHECK(std::abs(end.u(ball.u_offset + 1)) <= tol::kExampleCradle);
  }
}

TEST_CASE("examples: disk_in_ring.yaml: the rub brakes the disk's spin and turns the ring the "
          "same way", "[app][examples][physics]") {
  Model model;
  const std::vector<Row> rows = run_example("disk_in_ring.yaml", model);
  const Body& disk = body(model, "disk");
  const Body& ring = body(model, "ring");
  const double omega0 = disk.u0(2);
  double ring_move = 0.0, ring_turn_sum = 0.0;
  for (const Row& row : rows) {
    ring_move = std::max(ring_move, row.q.segment<2>(ring.q_offset).norm());
    ring_turn_sum += row.q(ring.q_offset + 2);
  }
  const double omega_end = rows.back().u(disk.u_offset + 2);
  CAPTURE(omega0, omega_end, ring_move, ring_turn_sum / static_cast<double>(rows.size()));
  // Friction mu N R_d against the slip: the spin falls, and the ring, dragged along the disk's
  // surface, turns with the spin's sign on average (its mount holds it at 200 N m/rad).
  CHECK(omega_end < 0.5 * omega0);
  CHECK(ring_turn_sum > 0.0);
  CHECK(ring_move > 1e-5);  // pushed on its 1e4 N/m springs by forces of a few N
}
