// Sampled control (design section 7, step stage S10): signals, sensors and controllers.
//
//   signal      a named scalar channel in Data::signals (an actuator current command, a magnetic
//               exciter force, ...). Controllers write them, force elements read them in add_h
//               (data.signals[index]); they keep their value between samples (zero-order hold).
//   sensor      a measured scalar of the state: frame position, velocity, angle or angular
//               velocity (world components, optionally relative to a second frame), a contact
//               force la = La/dt of the last step, a column of a force element's output (a load
//               washer on an actuator), a signal, or a user function. Its true value is recorded
//               every step (so a latency of whole steps can be applied), and the value a
//               controller reads at a sample is
//                   (C5) y = Q( s(t - L) + n ),   n ~ N(0, sigma^2) seeded per sensor,
//                        Q(v) = quantum * round(v / quantum)   (no rounding when quantum = 0)
//   controller  a user element with its own fixed period T_c = `every` dt (checked when the model
//               is built): at t0 and at every t0 + k T_c it reads its sensors (in the order given
//               when it was added), updates its own state and writes its outputs, which are held
//               until the next sample; with a computation delay of one period the outputs of
//               sample k reach the signals at sample k + 1.
//
// The controller's mutable state lives in Data (Model/Data split): Controller::make_state creates
// it when a Data is made; Controller::sample must not allocate (it runs inside the step).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace rubsim {

class Model;
struct Data;

enum class SensorKind {
  kPosition,         ///< component `axis` of the frame's position [m], minus that of `relative_to`
  kVelocity,         ///< component `axis` of the frame's velocity [m/s], minus that of `relative_to`
  kAngle,            ///< rotation of the frame about the world z axis [rad] (planar bodies; node
                     ///< frames: torsion DOF plus the prescribed spin angle of a spinning frame)
  kAngularVelocity,  ///< component `axis` of the frame's angular velocity [rad/s] (spin included)
  kContactForce,     ///< la = La/dt of contact `contact` over the last step [N]: component 0
                     ///< normal, 1 and 2 the tangents
  kElementOutput,    ///< column `column` of force element `element`'s output (output_labels order)
  kSignal,           ///< the value of signal `signal`
  kCustom,           ///< custom(model, data), which must not allocate
};

struct Sensor {
  std::string name;
  SensorKind kind = SensorKind::kPosition;
  int frame = -1;        ///< kPosition, kVelocity, kAngle, kAngularVelocity
  int relative_to = -1;  ///< kPosition, kVelocity: frame subtracted (-1: none, world origin)
  int axis = 0;          ///< world component 0, 1, 2 (x, y, z)
  int contact = -1;      ///< kContactForce
  int component = 0;     ///< kContactForce: 0 normal, 1 first tangent, 2 second tangent
  int element = -1;      ///< kElementOutput: index into Model::force_elements
  int column = 0;        ///< kElementOutput
  int signal = -1;       ///< kSignal
  std::function<double(const Model&, const Data&)> custom;  ///< kCustom
  double noise_std = 0.0;  ///< standard deviation of the white measurement noise [unit]
  std::uint64_t seed = 1;  ///< seed of the sensor's noise generator
  double latency = 0.0;    ///< measurement latency L >= 0 [s], an integer multiple of dt
  double quantum = 0.0;    ///< resolution [unit] (>= 0; 0: none)
  /// Unit of the measured value (its output column label); empty: from the kind (m, m/s, rad,
  /// rad/s, N; a signal's unit; kElementOutput: the unit of the element's column; kCustom: "-").
  std::string unit;
  int latency_steps = 0;   ///< L / dt, set by ModelBuilder::build
};

/// A controller's mutable state (derive from it; created per Data by Controller::make_state).
class ControllerState {
 public:
  virtual ~ControllerState() = default;
};

/// User-extensible sampled controller: measurements in, held outputs out, own state.
class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  /// Fresh state for a run (allocates; called by make_data).
  virtual std::unique_ptr<ControllerState> make_state() const = 0;
  /// One sample at time t [s]: y the measurements (ny values, the controller's sensors in order),
  /// u the outputs (nu values; on entry the values held since the last sample). Must not allocate.
  virtual void sample(double t, const double* y, int ny, double* u, int nu,
                      ControllerState& state) const = 0;
  /// Called once by ModelBuilder::build() with the numbers of inputs and outputs and the period;
  /// throws ModelError naming the controller and the quantity.
  virtual void validate(const Model& model, int ny, int nu, double period) const {
    (void)model;
    (void)ny;
    (void)nu;
    (void)period;
  }
  /// Column labels (after "time") of the series controllers/<name>; empty: none.
  virtual std::vector<std::string> output_labels() const { return {}; }
  /// Writes output_labels().size() values of the state (no allocation).
  virtual void output(const ControllerState& state, double* values) const {
    (void)state;
    (void)values;
  }
  /// Lines for the run summary after a run (e.g. when it switched on and off, limits reached);
  /// empty: none.
  virtual std::string summary(const ControllerState& state) const {
    (void)state;
    return {};
  }
};

/// A Controller whose state is a plain struct of the author's: derive from
/// TypedController<State> and write update() on Eigen views of the measurements and outputs;
/// make_state, the state casts and the raw pointers are done here. State must be
/// default-constructible (or override initial_state()).
///
///   struct PdState { double last = 0.0; };
///   class Pd : public TypedController<PdState> {
///     std::string name() const override { return "pd"; }
///     void update(double t, const Input& y, Output& u, PdState& s) const override { ... }
///   };
template <class State>
class TypedController : public Controller {
 public:
  using Input = Eigen::Map<const Eigen::VectorXd>;  ///< the measurements y (ny values)
  using Output = Eigen::Map<Eigen::VectorXd>;       ///< the outputs u (nu values; on entry the
                                                    ///< values held since the last sample)
  /// One sample at time t [s]. Must not allocate.
  virtual void update(double t, const Input& y, Output& u, State& state) const = 0;
  /// A fresh state for a run.
  virtual State initial_state() const { return State{}; }
  /// Writes output_labels().size() values of the state (no allocation).
  virtual void output_values(const State& state, double* values) const {
    (void)state;
    (void)values;
  }
  /// Lines for the run summary; empty: none.
  virtual std::string summary_of(const State& state) const {
    (void)state;
    return {};
  }
  /// The run's state of this controller in a Data (ControllerRun::state).
  static const State& state_of(const ControllerState& state) {
    return static_cast<const Holder&>(state).value;
  }

  std::unique_ptr<ControllerState> make_state() const final {
    auto holder = std::make_unique<Holder>();
    holder->value = initial_state();
    return holder;
  }
  void sample(double t, const double* y, int ny, double* u, int nu,
              ControllerState& state) const final {
    const Input y_in(y, ny);
    Output u_out(u, nu);
    update(t, y_in, u_out, static_cast<Holder&>(state).value);
  }
  void output(const ControllerState& state, double* values) const final {
    output_values(state_of(state), values);
  }
  std::string summary(const ControllerState& state) const final {
    return summary_of(state_of(state));
  }

 private:
  struct Holder : ControllerState {
    State value;
  };
};

/// A controller in the model with its period, sensors and output signals.
struct ControllerSlot {
  std::shared_ptr<const Controller> controller;
  double period = 0.0;          ///< T_c [s], an integer multiple of dt
  std::vector<int> sensors;     ///< measurement y_i is sensor sensors[i]
  std::vector<int> outputs;     ///< output u_j goes to signal outputs[j]
  bool delay = false;           ///< computation delay of one period
  int every = 0;                ///< T_c / dt, set by ModelBuilder::build
};

/// A named signal and its value before the first sample.
struct Signal {
  std::string name;
  double initial = 0.0;
  std::string unit = "-";  ///< of its value, e.g. "A", "N" (its output column label)
};

/// Per-sensor run state in Data: the history of true values (a ring of latency_steps + 1), the
/// noise generator and the value read at the current step.
struct SensorState {
  std::vector<double> history;
  int head = 0;          ///< index of the newest true value
  long recorded = 0;     ///< true values recorded so far
  std::mt19937_64 rng;
  std::normal_distribution<double> noise{0.0, 1.0};
  long measured_step = -1;  ///< step of `measured` (one measurement per step, shared by readers)
  double measured = 0.0;    ///< the last value read by a controller (C5)
};

/// Per-controller run state in Data.
struct ControllerRun {
  std::unique_ptr<ControllerState> state;
  Eigen::VectorXd y;        ///< measurements of the last sample
  Eigen::VectorXd u;        ///< outputs of the last sample (before the delay)
  long samples = 0;
};

}  // namespace rubsim
