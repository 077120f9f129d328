// Writing your own sampled controller (engine/control.h): a mass on a spring, pushed by a 10 N
// step load at 0.05 s, held at its set point by a user-written PID at 1 kHz that reads a noisy,
// delayed position sensor and commands a force through a signal. The controller's own columns
// go to controllers/hold in the HDF5 file.
//
//   example_custom_controller [output.h5]      default: custom_controller.h5
//
// A controller derives from rubsim::TypedController<State> (engine/control.h): name, update
// (measurements in, held outputs out, on its own State, which lives in Data; must not allocate),
// and optionally validate, output_labels and output_values. The engine samples it every T_c (an
// integer multiple of dt) and holds its outputs in between (zero-order hold).
#include <cmath>
#include <cstdio>
#include <memory>

#include "controller/pid.h"
#include "elements/elements.h"
#include "elements/signal_force.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"

using namespace rubsim;

namespace {

/// The controller's state: the PID kernel's memory and the last command.
struct HoldState {
  PidState pid;
  double F = 0.0;
};

/// Holds the measured position y[0] at x_set with the PID kernel of controller/pid.h. A
/// TypedController (engine/control.h) gets its own state type and Eigen views of the inputs and
/// outputs: no casts, no raw pointers.
class HoldPosition : public TypedController<HoldState> {
 public:
  HoldPosition(double x_set, PidGains gains) : x_set_(x_set), gains_(gains) {}
  std::string name() const override { return "hold"; }
  void update(double, const Input& y, Output& u, HoldState& s) const override {
    s.F = pid_update(gains_, x_set_, y(0), s.pid);
    u(0) = s.F;  // held until the next sample
  }
  void validate(const Model&, int ny, int nu, double period) const override {
    if (ny != 1 || nu != 1)
      throw ModelError("controller 'hold': needs 1 sensor and 1 output signal");
    if (std::abs(period - gains_.T_c) > 1e-12)
      throw ModelError("controller 'hold': period must equal the PID's T_c");
  }
  std::vector<std::string> output_labels() const override { return {"F [N]", "integral [m s]"}; }
  void output_values(const HoldState& s, double* values) const override {
    values[0] = s.F;
    values[1] = s.pid.integral;
  }

 private:
  double x_set_;
  PidGains gains_;
};

}  // namespace

int main(int argc, char** argv) {
  const char* path = argc > 1 ? argv[1] : "custom_controller.h5";
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.options().t_end = 0.3;
  // The plant: 1 kg on a 10 kN/m spring (16 Hz), at rest at x = 0.1 m, and a 10 N step load.
  b.add_planar_body("mass", 1.0, 1e-3, Eigen::Vector3d(0.1, 0.0, 0.0));
  const int mass = b.find_frame("mass");
  const int anchor = b.add_frame("anchor", -1, Eigen::Vector3d::Zero());
  add_spring_damper(b, "spring", anchor, mass, 1e4, 2.0, 0.1);
  TimeFunction step_load;
  step_load.kind = TimeFunctionKind::kStep;
  step_load.t0 = 0.05;
  add_force(b, "load", mass, Eigen::Vector3d(10.0, 0.0, 0.0), Eigen::Vector3d::Zero(), step_load);
  // The actuator: a force along x commanded by the signal "F".
  const int F = b.add_signal("F");
  b.add_force_element(
      std::make_shared<SignalForce>("actuator", mass, std::array<int, 3>{{F, -1, -1}}));
  // The sensor: x with 1 um noise (seeded) and 0.2 ms latency.
  Sensor x;
  x.name = "x";
  x.kind = SensorKind::kPosition;
  x.frame = mass;
  x.noise_std = 1e-6;
  x.seed = 3;
  x.latency = 2e-4;
  const int sx = b.add_sensor(x);
  // The controller at 1 kHz: sensors in, signals out.
  PidGains g;
  g.K_P = 1e5;
  g.K_I = 2e6;
  g.K_D = 300.0;
  g.T_c = 1e-3;
  b.add_controller(std::make_shared<HoldPosition>(0.1, g), g.T_c, {sx}, {F});
  const Model model = b.build();

  Data data = make_data(model);
  RunOptions run;
  run.output_path = path;
  const RunSummary summary = simulate(model, data, run);
  const double error = data.q(0) - 0.1;
  std::printf(
      "%s\nposition error at t = %.2f s: %.2e m (uncontrolled: 1e-3 m), actuator force %.2f N\n",
      format_summary(summary).c_str(), data.t, error, data.signals(F));
  // The check CI runs: held within 10 um, the actuator carrying the load.
  return std::abs(error) < 1e-5 && std::abs(data.signals(F) + 10.0) < 1.0 ? 0 : 1;
}
