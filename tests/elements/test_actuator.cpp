// The electromagnetic actuator (elements/actuator.h): the force law (AB1)-(AB3) against the
// magnetic circuit it comes from, the numbers [T 3.3, 3.4] fix (190 N/A, 950 N at 5 A), the
// potential (AB7), the exact inverse, the fitted current map (AB5, AB6) [T 2.79], and the force
// element's current limit, output and parameter checks.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <random>

#include "elements/actuator.h"
#include "elements/elements.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/elements/active_bearing_tolerances.h"

using namespace rubsim;

namespace {

/// Force of the magnetic circuit solved independently (nodal analysis): the magnet (Theta_PM,
/// R_PM) feeds two parallel branches, air gap k2 (x0 - x) with coil +w i and air gap k2 (x0 + x)
/// with coil -w i; F = k1 (Phi_1^2 - Phi_2^2).
double circuit_force(const ActuatorParameters& p, double i, double x) {
  const double R1 = p.k2 * (p.x0 - x), R2 = p.k2 * (p.x0 + x);
  // node potential psi: (Theta - psi) / R_PM = (psi + w i) / R1 + (psi - w i) / R2
  const double psi =
      (p.Theta_PM / p.R_PM - p.w * i / R1 + p.w * i / R2) / (1.0 / p.R_PM + 1.0 / R1 + 1.0 / R2);
  const double Phi1 = (psi + p.w * i) / R1, Phi2 = (psi - p.w * i) / R2;
  return p.k1 * (Phi1 * Phi1 - Phi2 * Phi2);
}

/// An armature (planar body) on a prismatic guide along world x, its stator the ground, with the
/// actuator driven by a constant current command (no controller: the signal keeps its value).
struct Bench {
  Model model;
  int signal = -1;
};

Bench bench(double i_cmd, double x_start, const ActuatorParameters& p = {}) {
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.options().output_interval = 0.0;
  const double s0 = 0.1;
  b.add_planar_body("armature", 0.8, 0.004, Eigen::Vector3d(s0 + x_start, 0.0, 0.0));
  const int stator = b.add_frame("stator", -1, Eigen::Vector3d::Zero());
  add_prismatic_joint(b, "guide", stator, b.find_frame("armature"));
  Bench out;
  out.signal = b.add_signal("i_cmd [A]", i_cmd);
  b.add_force_element(
      std::make_shared<Actuator>("actuator", stator, b.find_frame("armature"), out.signal, s0, p));
  out.model = b.build();
  return out;
}

}  // namespace

TEST_CASE("actuator force law at the centre: k_i,lin = 190 N/A and 950 N at 5 A [T 3.3, 3.4]",
          "[elements][actuator]") {
  const ActuatorParameters p;
  const double h = 1e-3;
  const double k_i = (actuator_force(p, h, 0.0) - actuator_force(p, -h, 0.0)) / (2.0 * h);
  CAPTURE(k_i, actuator_force(p, p.i_max, 0.0));
  CHECK(k_i == Approx(190.0).epsilon(tol::kActuatorRoundOff));
  CHECK(actuator_k_i(p, 0.0, 0.0) == Approx(p.k_i_lin).epsilon(tol::kActuatorRoundOff));
  CHECK(actuator_force(p, p.i_max, 0.0) == Approx(950.0).epsilon(tol::kActuatorRoundOff));
  CHECK(actuator_force(p, -p.i_max, 0.0) == Approx(-950.0).epsilon(tol::kActuatorRoundOff));
  // negative stiffness: the force grows with x at zero current, and more with current (AB3)
  const double dx = 1e-7;
  const double k_x = (actuator_force(p, 0.0, dx) - actuator_force(p, 0.0, -dx)) / (2.0 * dx);
  CAPTURE(k_x, actuator_k_x(p, p.i_max, 0.0));
  CHECK(k_x > 0.0);
  CHECK(k_x == Approx(actuator_k_x(p, 0.0, 0.0)).epsilon(1e-6));
  CHECK(actuator_k_x(p, p.i_max, 0.0) > actuator_k_x(p, 0.0, 0.0));
  // odd symmetry of the differential actuator: F(-i, -x) = -F(i, x)
  for (double x : {-8e-4, -3e-4, 2e-4, 9e-4})
    for (double i : {-4.0, -1.0, 0.5, 5.0})
      CHECK(actuator_force(p, -i, -x) ==
            Approx(-actuator_force(p, i, x)).epsilon(tol::kActuatorRoundOff));
}

TEST_CASE("actuator force law [T 3.1, 3.2] is the force of its magnetic circuit",
          "[elements][actuator]") {
  ActuatorParameters p;
  for (int variant = 0; variant < 2; ++variant) {
    if (variant == 1) {  // another circuit: thinner magnets, fewer turns, smaller gap
      p.R_PM = 0.4 * p.k2 * 2.5e-3;
      p.w = 250.0;
      p.x0 = 2.5e-3;
      p.Theta_PM = 3000.0;
    }
    for (double x : {-0.9e-3, -0.4e-3, 0.0, 0.3e-3, 1.0e-3})
      for (double i : {-5.0, -2.0, 0.0, 1.5, 5.0}) {
        CAPTURE(variant, x, i);
        CHECK(actuator_force(p, i, x) ==
              Approx(circuit_force(p, i, x)).epsilon(tol::kActuatorRoundOff).margin(1e-9));
      }
  }
}

TEST_CASE("actuator: (AB7) is the potential of the zero-current force", "[elements][actuator]") {
  const ActuatorParameters p;
  const double h = 1e-7;
  for (double x : {-9e-4, -4e-4, 1e-4, 6e-4, 1e-3}) {
    const double F = -(actuator_potential(p, x + h) - actuator_potential(p, x - h)) / (2.0 * h);
    CHECK(F == Approx(actuator_force(p, 0.0, x)).epsilon(1e-6));
  }
  CHECK(actuator_potential(p, 0.0) == 0.0);
  CHECK(actuator_potential(p, 5e-4) < 0.0);  // negative stiffness: a maximum at the centre
}

TEST_CASE("actuator: exact inverse of the force law", "[elements][actuator]") {
  const ActuatorParameters p;
  for (double x : {-1e-3, -5e-4, 0.0, 2e-4, 1e-3})
    for (double F : {-950.0, -300.0, 0.0, 100.0, 950.0}) {
      bool ok = false;
      const double i = actuator_current(p, F, x, &ok);
      CAPTURE(x, F, i);
      CHECK(ok);
      CHECK(actuator_force(p, i, x) == Approx(F).margin(1e-9));
    }
  // beyond the peak force at x = -1 mm no current produces 3000 N: the peak current is returned
  bool ok = true;
  const double i_peak = actuator_current(p, 3000.0, -1e-3, &ok);
  CHECK_FALSE(ok);
  const double F_peak = actuator_force(p, i_peak, -1e-3);
  CHECK(F_peak < 3000.0);
  CHECK(actuator_force(p, i_peak * 1.01, -1e-3) < F_peak);
  CHECK(actuator_force(p, i_peak * 0.99, -1e-3) < F_peak);
}

TEST_CASE("current map [T 3.3, 2.79] inverts the force law over the operating range",
          "[elements][actuator]") {
  const ActuatorParameters p;
  const CurrentMapFit fit = fit_current_map(p, 950.0, p.x_max, 41);
  CAPTURE(fit.rms_current_error, fit.max_current_error, fit.max_force_error);
  CHECK(fit.points == 41 * 41);
  CHECK(fit.unreachable == 0);
  CHECK(fit.map.k_i_lin == p.k_i_lin);
  // off the fitting grid: seeded random points over |F| <= 950 N, |x| <= 1 mm
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> uF(-950.0, 950.0), ux(-p.x_max, p.x_max);
  double worst = 0.0, worst_i = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double F = uF(rng), x = ux(rng);
    const double i = fit.map.current(F, x);
    worst = std::max(worst, std::abs(actuator_force(p, i, x) - F));
    worst_i = std::max(worst_i, std::abs(i - actuator_current(p, F, x)));
  }
  CAPTURE(worst, worst_i);
  CHECK(worst <= tol::kCurrentMapForce);
  CHECK(worst_i <= tol::kCurrentMapCurrent);
  // the compensation is what the linear part misses: without it the error is far larger
  double linear_worst = 0.0;
  for (double x : {-p.x_max, p.x_max})
    for (double F : {-950.0, 950.0})
      linear_worst = std::max(linear_worst, std::abs(actuator_force(p, F / p.k_i_lin, x) - F));
  CAPTURE(linear_worst);
  CHECK(linear_worst > 20.0 * tol::kCurrentMapForce);
  // at the centre the map is the linear gain: i = F / k_i,lin
  for (double F : {-950.0, -100.0, 400.0})
    CHECK(fit.map.current(F, 0.0) == Approx(F / p.k_i_lin).margin(tol::kCurrentMapCurrent));
  CHECK_THROWS_AS(fit_current_map(p, 950.0, 2.0 * p.x0), ModelError);
  CHECK_THROWS_AS(fit_current_map(p, -1.0), ModelError);
}

TEST_CASE("actuator element: the current limit is respected and reported", "[elements][actuator]") {
  const ActuatorParameters p;
  for (double i_cmd : {-8.0, -5.0, 3.0, 5.0, 12.0}) {
    const Bench b = bench(i_cmd, 2e-4, p);
    Data data = make_data(b.model);
    evaluate_frames(b.model, data);
    const auto& element = *b.model.force_elements[0];
    std::vector<double> out(element.output_labels().size());
    element.output(b.model, data, out.data());
    const double i = std::clamp(i_cmd, -p.i_max, p.i_max);
    CAPTURE(i_cmd);
    CHECK(out[Actuator::kCurrentCommand] == i_cmd);
    CHECK(out[Actuator::kCurrent] == i);
    CHECK(out[Actuator::kDisplacement] == Approx(2e-4).margin(1e-15));
    CHECK(out[Actuator::kForce] == Approx(actuator_force(p, i, 2e-4)));
    CHECK(out[Actuator::kSaturated] == (std::abs(i_cmd) > p.i_max ? 1.0 : 0.0));
    CHECK(out[Actuator::kStrokeLimit] == 0.0);
    // the force applied in h is the limited one: one step accelerates the armature by F / m
    step(b.model, data);
    CHECK(data.u(0) == Approx(actuator_force(p, i, 2e-4) / 0.8 * b.model.options.dt).epsilon(1e-3));
  }
}

TEST_CASE("actuator element: stroke flag and the force law beyond the gap",
          "[elements][actuator]") {
  const ActuatorParameters p;
  const Bench b = bench(0.0, p.x_max, p);
  Data data = make_data(b.model);
  evaluate_frames(b.model, data);
  std::vector<double> out(6);
  b.model.force_elements[0]->output(b.model, data, out.data());
  CHECK(out[Actuator::kStrokeLimit] == 1.0);
  CHECK(out[Actuator::kForce] == Approx(actuator_force(p, 0.0, p.x_max)));
}

TEST_CASE("actuator: bad parameters give a ModelError naming the element and the quantity",
          "[elements][actuator]") {
  auto message = [](const ActuatorParameters& p) {
    try {
      bench(0.0, 0.0, p);
    } catch (const ModelError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ActuatorParameters p;
  p.x0 = -1e-3;
  CHECK_THAT(message(p), Catch::Contains("actuator 'actuator'") && Catch::Contains("air gap x0"));
  p = ActuatorParameters();
  p.x_max = 5e-3;
  CHECK_THAT(message(p),
             Catch::Contains("actuator 'actuator'") && Catch::Contains("stroke limit x_max"));
  p = ActuatorParameters();
  p.i_max = 0.0;
  CHECK_THAT(message(p), Catch::Contains("current limit i_max"));
  p = ActuatorParameters();
  p.Theta_PM = std::nan("");
  CHECK_THAT(message(p), Catch::Contains("Theta_PM"));
  // a signal index that names no signal
  ModelBuilder b;
  b.add_planar_body("armature", 1.0, 0.01, Eigen::Vector3d::Zero());
  const int stator = b.add_frame("stator", -1, Eigen::Vector3d::Zero());
  b.add_force_element(std::make_shared<Actuator>("a60", stator, b.find_frame("armature"), 3, 0.1,
                                                 ActuatorParameters()));
  try {
    b.build();
    FAIL("no ModelError");
  } catch (const ModelError& e) {
    CHECK_THAT(std::string(e.what()),
               Catch::Contains("actuator 'a60'") && Catch::Contains("current signal"));
  }
}
