// (S10) sampled controllers: zero-order hold against the exact discretisation, independence of the
// engine step, computation delay, sensor latency, noise and quantisation, build-time checks, no
// allocation in the step (engine/control.h).
#include <Eigen/Core>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "elements/elements.h"
#include "elements/signal_force.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/step.h"
#include "tests/support/malloc_counter.h"

using namespace rubsim;

namespace {

struct PdState : ControllerState {
  double last_force = 0.0;
};

/// u = -K_P y0 - K_D y1 (a PD law on a position and a velocity sensor).
class Pd : public Controller {
 public:
  Pd(double kp, double kd) : kp_(kp), kd_(kd) {}
  std::string name() const override { return "pd"; }
  std::unique_ptr<ControllerState> make_state() const override { return std::make_unique<PdState>(); }
  void sample(double, const double* y, int, double* u, int, ControllerState& s) const override {
    u[0] = -kp_ * y[0] - kd_ * y[1];
    static_cast<PdState&>(s).last_force = u[0];
  }
  void validate(const Model&, int ny, int nu, double) const override {
    if (ny != 2 || nu != 1) throw ModelError("controller 'pd': needs 2 sensors and 1 output");
  }
  std::vector<std::string> output_labels() const override { return {"F [N]"}; }
  void output(const ControllerState& s, double* v) const override {
    v[0] = static_cast<const PdState&>(s).last_force;
  }

 private:
  double kp_, kd_;
};

/// Records every measurement it gets (a probe for the sensor pipeline; allocates only in make_state).
struct ProbeState : ControllerState {
  std::vector<double> t, y;
};
class Probe : public Controller {
 public:
  explicit Probe(std::string name = "probe") : name_(std::move(name)) {}
  std::string name() const override { return name_; }
  std::unique_ptr<ControllerState> make_state() const override {
    auto s = std::make_unique<ProbeState>();
    s->t.reserve(100000);
    s->y.reserve(100000);
    return s;
  }
  void sample(double t, const double* y, int, double*, int, ControllerState& s) const override {
    auto& p = static_cast<ProbeState&>(s);
    p.t.push_back(t);
    p.y.push_back(y[0]);
  }

 private:
  std::string name_;
};

struct Plant {
  Model model;
  int signal = -1;
};

/// A planar body of mass m on a spring k to ground along x (k = 0: a free mass), started at
/// x0, v0, with a PD controller at period Tc acting through a SignalForce.
Plant make_plant(double m, double k, double dt, double Tc, bool delay, double x0 = 1e-3,
                 double v0 = 0.0) {
  ModelBuilder b;
  b.options().dt = dt;
  b.options().t_end = 0.2;
  b.options().output_interval = 0.0;
  int f = -1;
  if (k > 0.0) {
    // A one-DOF linear body (implicit in the theta scheme: the trapezoidal rule, second order).
    Eigen::SparseMatrix<double> M(1, 1), D(1, 1), K(1, 1);
    M.insert(0, 0) = m;
    K.insert(0, 0) = k;
    const int body = b.add_linear_body("mass", M, D, K, Eigen::VectorXd::Zero(1),
                                       Eigen::VectorXd::Constant(1, x0), Eigen::VectorXd::Constant(1, v0));
    f = b.add_node_frame("node", body, Eigen::Vector3d::Zero(), {{0, -1, -1}}, {{-1, -1, -1}});
  } else {
    b.add_planar_body("mass", m, 1e-3, Eigen::Vector3d(x0, 0, 0), Eigen::Vector3d(v0, 0, 0));
    f = b.find_frame("mass");
  }
  Plant p;
  p.signal = b.add_signal("force", 0.0);
  b.add_force_element(std::make_shared<SignalForce>("actuator", f, std::array<int, 3>{{p.signal, -1, -1}}));
  Sensor x;
  x.name = "x";
  x.kind = SensorKind::kPosition;
  x.frame = f;
  Sensor v = x;
  v.name = "v";
  v.kind = SensorKind::kVelocity;
  const int sx = b.add_sensor(x), sv = b.add_sensor(v);
  b.add_controller(std::make_shared<Pd>(40.0, 0.5), Tc, {sx, sv}, {p.signal}, delay);
  p.model = b.build();
  return p;
}

/// Runs to n_samples sample instants, returning (x, v) at each sample instant.
std::vector<Eigen::Vector2d> run_samples(const Plant& p, int n_samples, double Tc) {
  Data data = make_data(p.model);
  const int every = static_cast<int>(std::lround(Tc / p.model.options.dt));
  std::vector<Eigen::Vector2d> out{Eigen::Vector2d(data.q(0), data.u(0))};
  for (int s = 0; s < n_samples; ++s) {
    for (int i = 0; i < every; ++i) step(p.model, data);
    out.emplace_back(data.q(0), data.u(0));
  }
  return out;
}

/// Exact zero-order-hold discretisation of m x'' + k x = F, F_k = -K_P x_k - K_D v_k (held), with an
/// optional one-sample delay (F_{k-1} applied over [t_k, t_k+1), F_{-1} = 0).
std::vector<Eigen::Vector2d> exact_zoh(double m, double k, double Tc, bool delay, int n, Eigen::Vector2d z) {
  Eigen::Matrix2d Ad;
  Eigen::Vector2d Bd;
  if (k > 0.0) {
    const double w = std::sqrt(k / m), c = std::cos(w * Tc), s = std::sin(w * Tc);
    Ad << c, s / w, -w * s, c;
    Bd << (1.0 - c) / k, s / (m * w);
  } else {
    Ad << 1.0, Tc, 0.0, 1.0;
    Bd << Tc * Tc / (2.0 * m), Tc / m;
  }
  std::vector<Eigen::Vector2d> out{z};
  double F_prev = 0.0;
  for (int i = 0; i < n; ++i) {
    const double F = -40.0 * z(0) - 0.5 * z(1);
    z = Ad * z + Bd * (delay ? F_prev : F);
    F_prev = F;
    out.push_back(z);
  }
  return out;
}

double max_error(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double e = 0.0;
  for (size_t i = 0; i < a.size(); ++i) e = std::max(e, (a[i] - b[i]).cwiseAbs().maxCoeff());
  return e;
}

}  // namespace

TEST_CASE("a free mass under a sampled PD law equals its exact zero-order-hold discretisation", "[control]") {
  // For a constant force the Moreau-Jean theta = 1/2 step is exact on a free mass, so the sampled
  // loop must reproduce the exact ZOH recursion to rounding, for every dt dividing T_c.
  const double m = 0.5, Tc = 2e-3;
  for (bool delay : {false, true}) {
    const auto exact = exact_zoh(m, 0.0, Tc, delay, 100, Eigen::Vector2d(1e-3, 0.0));
    for (double dt : {2e-3, 5e-4, 1e-4}) {
      const auto sim = run_samples(make_plant(m, 0.0, dt, Tc, delay), 100, Tc);
      INFO("dt = " << dt << ", delay = " << delay);
      CHECK(max_error(sim, exact) < 1e-13);
    }
  }
  // The delay changes the response (the check above could not pass for both otherwise).
  CHECK(max_error(exact_zoh(m, 0.0, Tc, true, 100, Eigen::Vector2d(1e-3, 0.0)),
                  exact_zoh(m, 0.0, Tc, false, 100, Eigen::Vector2d(1e-3, 0.0))) > 1e-5);
}

TEST_CASE("a spring-mass plant converges to its exact ZOH discretisation at second order in dt", "[control]") {
  const double m = 0.5, k = 2000.0, Tc = 2e-3;  // f_n = 10 Hz, 50 samples per period
  const auto exact = exact_zoh(m, k, Tc, false, 200, Eigen::Vector2d(1e-3, 0.0));
  std::vector<double> err;
  std::vector<std::vector<Eigen::Vector2d>> runs;
  for (double dt : {4e-4, 2e-4, 1e-4}) {
    runs.push_back(run_samples(make_plant(m, k, dt, Tc, false), 200, Tc));
    err.push_back(max_error(runs.back(), exact));
  }
  INFO("errors " << err[0] << " " << err[1] << " " << err[2]);
  CHECK(err[2] < 1e-3 * 0.063);  // against amplitudes of 1e-3 m and 0.063 m/s
  CHECK(err[0] / err[1] > 3.5);
  CHECK(err[1] / err[2] > 3.5);
  // So for fixed T_c the controller's outputs do not depend on the engine step (to tolerance):
  // the sampled force F_k = -K_P x_k - K_D v_k at dt = T_c/5 and T_c/20 over 200 samples.
  double dF = 0.0, F_peak = 0.0;
  for (size_t i = 0; i < runs[0].size(); ++i) {
    const double Fa = -40.0 * runs[0][i](0) - 0.5 * runs[0][i](1);
    const double Fb = -40.0 * runs[2][i](0) - 0.5 * runs[2][i](1);
    dF = std::max(dF, std::abs(Fa - Fb));
    F_peak = std::max(F_peak, std::abs(Fb));
  }
  INFO("max output difference " << dF << " N of " << F_peak << " N");
  CHECK(dF < 0.01 * F_peak);
}

TEST_CASE("controller outputs are held between samples and written to the output", "[control]") {
  const Plant p = make_plant(0.5, 0.0, 1e-4, 1e-3, false);
  Data data = make_data(p.model);
  double held = 0.0;
  for (int i = 0; i < 30; ++i) {
    step(p.model, data);
    if ((i + 1) % 10 == 0) held = data.signals(p.signal);
    else if (i >= 10) CHECK(data.signals(p.signal) == held);
  }
  CHECK(data.controllers[0].samples == 4);  // t0, 1, 2, 3 ms
}

TEST_CASE("a sample period that is not a multiple of dt is refused when the model is built", "[control]") {
  CHECK_THROWS_WITH(make_plant(0.5, 0.0, 3e-4, 1e-3, false),
                    Catch::Contains("controller 'pd'") && Catch::Contains("T_c = 0.001 s") &&
                        Catch::Contains("integer multiple"));
  CHECK_THROWS_WITH(make_plant(0.5, 0.0, 1e-4, -1e-3, false), Catch::Contains("controller 'pd'"));
  CHECK_NOTHROW(make_plant(0.5, 0.0, 1e-4, 1e-3, false));
}

namespace {

/// A body moving at constant speed v along x (no forces) with one probe sensor on x.
Model probe_model(Sensor s, double dt = 1e-4) {
  ModelBuilder b;
  b.options().dt = dt;
  b.options().output_interval = 0.0;
  b.add_planar_body("mover", 1.0, 1.0, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.5, 0, 0));
  s.frame = b.find_frame("mover");
  s.kind = SensorKind::kPosition;
  const int id = b.add_sensor(s);
  b.add_controller(std::make_shared<Probe>(), 5e-4, {id}, {});
  return b.build();
}

const ProbeState& probe(const Data& d) { return static_cast<const ProbeState&>(*d.controllers[0].state); }

}  // namespace

TEST_CASE("sensor latency, noise and quantisation", "[control]") {
  Sensor s;
  s.name = "x";
  SECTION("latency of whole steps: y(t) = x(t - L)") {
    s.latency = 3e-4;
    const Model model = probe_model(s);
    Data data = make_data(model);
    for (int i = 0; i < 100; ++i) step(model, data);
    const ProbeState& p = probe(data);
    REQUIRE(p.t.size() == 21);
    for (size_t i = 1; i < p.t.size(); ++i) CHECK(p.y[i] == Approx(0.5 * (p.t[i] - 3e-4)).margin(1e-12));
    CHECK(p.y[0] == 0.0);  // before the history fills: the value at t0
  }
  SECTION("latency not a multiple of dt is refused") {
    s.latency = 2.5e-4;
    CHECK_THROWS_WITH(probe_model(s), Catch::Contains("sensor 'x'") && Catch::Contains("latency"));
  }
  SECTION("quantisation rounds to the resolution") {
    s.quantum = 1e-4;
    const Model model = probe_model(s);
    Data data = make_data(model);
    for (int i = 0; i < 100; ++i) step(model, data);
    const ProbeState& p = probe(data);
    for (size_t i = 0; i < p.t.size(); ++i) {
      CHECK(std::abs(p.y[i] - 0.5 * p.t[i]) <= 0.5e-4 + 1e-15);
      CHECK(std::abs(p.y[i] / 1e-4 - std::round(p.y[i] / 1e-4)) < 1e-9);
    }
  }
  SECTION("seeded white noise: reproducible, with the given standard deviation") {
    s.noise_std = 2e-5;
    s.seed = 7;
    auto run = [](const Model& model) {
      Data data = make_data(model);
      for (int i = 0; i < 20000; ++i) step(model, data);
      const ProbeState& p = probe(data);
      std::vector<double> n(p.t.size());
      for (size_t i = 0; i < p.t.size(); ++i) n[i] = p.y[i] - 0.5 * p.t[i];
      return n;
    };
    const Model m1 = probe_model(s);
    const auto n1 = run(m1), n1b = run(m1);
    s.seed = 8;
    const auto n2 = run(probe_model(s));
    CHECK(n1 == n1b);
    CHECK(n1 != n2);
    const double mean = std::accumulate(n1.begin(), n1.end(), 0.0) / n1.size();
    double var = 0.0;
    for (double x : n1) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / (n1.size() - 1));
    INFO("samples " << n1.size() << ", mean " << mean << ", sd " << sd);
    CHECK(std::abs(mean) < 4.0 * 2e-5 / std::sqrt(n1.size()));
    CHECK(sd == Approx(2e-5).epsilon(0.06));
  }
}

TEST_CASE("bad sensors and signals are refused with the element named", "[control]") {
  Sensor s;
  s.name = "gap probe";
  s.axis = 3;
  CHECK_THROWS_WITH(probe_model(s), Catch::Contains("sensor 'gap probe'") && Catch::Contains("axis"));
  s.axis = 0;
  s.noise_std = -1.0;
  CHECK_THROWS_WITH(probe_model(s), Catch::Contains("sensor 'gap probe'") && Catch::Contains("noise"));
  ModelBuilder b;
  b.add_planar_body("m", 1.0, 1.0, Eigen::Vector3d::Zero());
  const int sig = b.add_signal("F");
  b.add_controller(std::make_shared<Probe>("first"), 1e-3, {}, {sig});
  b.add_controller(std::make_shared<Probe>(), 1e-3, {}, {sig});
  CHECK_THROWS_WITH(b.build(), Catch::Contains("controller 'probe'") && Catch::Contains("signal 'F'") &&
                                   Catch::Contains("already written"));
}

TEST_CASE("the step with a sampled controller allocates nothing", "[control][alloc]") {
  const Plant p = make_plant(0.5, 2000.0, 1e-4, 2e-4, true);
  Data data = make_data(p.model);
  for (int i = 0; i < 10; ++i) step(p.model, data);
  test::count_mallocs(true);
  for (int i = 0; i < 1000; ++i) step(p.model, data);
  test::count_mallocs(false);
  CHECK(test::malloc_count() == 0);
}
