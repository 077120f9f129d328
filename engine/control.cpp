// (S10) sampled controllers: sensors, zero-order hold, computation delay (engine/control.h).
#include <cmath>

#include "engine/data.h"
#include "engine/stages.h"

namespace rubsim {

namespace {

/// Rotation angle of a frame about the world z axis [rad] (engine/control.h, kAngle).
double frame_angle(const Model& model, const Data& data, int f) {
  const Frame& frame = model.frames[static_cast<size_t>(f)];
  const Eigen::Matrix3d& R = data.frames[static_cast<size_t>(f)].R;
  if (frame.body < 0) return std::atan2(R(1, 0), R(0, 0));
  const Body& b = model.bodies[static_cast<size_t>(frame.body)];
  if (b.kind == BodyKind::kPlanar)
    return data.q(b.q_offset + 2) + std::atan2(frame.R(1, 0), frame.R(0, 0));
  // Node frame of a linear body: torsion DOF plus the prescribed spin angle.
  double angle = frame.rotation_dof[2] >= 0 ? data.q(b.q_offset + frame.rotation_dof[2]) : 0.0;
  if (frame.spinning) angle += b.spin.integral(data.t);
  return angle;
}

/// The true value of a sensor at the current state.
double sensor_value(const Model& model, Data& data, const Sensor& s) {
  auto frame = [&](int f) -> const FrameState& { return data.frames[static_cast<size_t>(f)]; };
  switch (s.kind) {
    case SensorKind::kPosition:
      return frame(s.frame).r(s.axis) - (s.relative_to >= 0 ? frame(s.relative_to).r(s.axis) : 0.0);
    case SensorKind::kVelocity:
      return frame(s.frame).v(s.axis) - (s.relative_to >= 0 ? frame(s.relative_to).v(s.axis) : 0.0);
    case SensorKind::kAngle: return frame_angle(model, data, s.frame);
    case SensorKind::kAngularVelocity: return frame(s.frame).omega(s.axis);
    case SensorKind::kContactForce:
      return data.La(model.contact_row[static_cast<size_t>(s.contact)] + s.component) / model.options.dt;
    case SensorKind::kElementOutput:
      model.force_elements[static_cast<size_t>(s.element)]->output(model, data,
                                                                    data.element_scratch.data());
      return data.element_scratch[static_cast<size_t>(s.column)];
    case SensorKind::kSignal: return data.signals(s.signal);
    case SensorKind::kCustom: return s.custom(model, data);
  }
  return 0.0;
}

/// Records the true value of every sensor at the current state.
void record_sensors(const Model& model, Data& data) {
  for (size_t i = 0; i < model.sensors.size(); ++i) {
    SensorState& st = data.sensors[i];
    st.head = (st.head + 1) % static_cast<int>(st.history.size());
    st.history[static_cast<size_t>(st.head)] = sensor_value(model, data, model.sensors[i]);
    ++st.recorded;
  }
}

/// (C5): the delayed true value, noise, quantisation; one measurement per sensor and step.
double measure(const Model& model, Data& data, int i) {
  const Sensor& s = model.sensors[static_cast<size_t>(i)];
  SensorState& st = data.sensors[static_cast<size_t>(i)];
  const long step = data.run_stats.steps;
  if (st.measured_step == step) return st.measured;
  const int size = static_cast<int>(st.history.size());
  const int back = static_cast<int>(std::min<long>(s.latency_steps, st.recorded - 1));
  double y = st.history[static_cast<size_t>((st.head - back + size) % size)];
  if (s.noise_std > 0.0) y += s.noise_std * st.noise(st.rng);
  if (s.quantum > 0.0) y = s.quantum * std::round(y / s.quantum);
  st.measured = y;
  st.measured_step = step;
  return y;
}

void sample(const Model& model, Data& data, size_t c) {
  const ControllerSlot& slot = model.controllers[c];
  ControllerRun& run = data.controllers[c];
  for (size_t i = 0; i < slot.sensors.size(); ++i)
    run.y(static_cast<Eigen::Index>(i)) = measure(model, data, slot.sensors[i]);
  // With the computation delay the outputs of the previous sample reach the signals now.
  if (slot.delay)
    for (size_t j = 0; j < slot.outputs.size(); ++j) data.signals(slot.outputs[j]) = run.u(static_cast<Eigen::Index>(j));
  slot.controller->sample(data.t, run.y.data(), static_cast<int>(run.y.size()), run.u.data(),
                          static_cast<int>(run.u.size()), *run.state);
  if (!slot.delay)
    for (size_t j = 0; j < slot.outputs.size(); ++j) data.signals(slot.outputs[j]) = run.u(static_cast<Eigen::Index>(j));
  ++run.samples;
}

}  // namespace

void start_control(const Model& model, Data& data) {
  data.control_started = true;
  if (model.sensors.empty() && model.controllers.empty()) return;
  evaluate_frames(model, data);
  record_sensors(model, data);
  for (size_t c = 0; c < model.controllers.size(); ++c) sample(model, data, c);
}

void sample_controllers(const Model& model, Data& data) {
  if (model.sensors.empty() && model.controllers.empty()) return;
  record_sensors(model, data);
  const long steps = data.run_stats.steps;
  for (size_t c = 0; c < model.controllers.size(); ++c)
    if (steps % model.controllers[c].every == 0) sample(model, data, c);
}

}  // namespace rubsim
