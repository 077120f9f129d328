#include "elements/signal_force.h"

#include "engine/data.h"
#include "engine/element.h"
#include "engine/model_builder.h"

namespace rubsim {

SignalForce::SignalForce(std::string name, int frame, std::array<int, 3> force_signals,
                         int torque_signal)
    : name_(std::move(name)), frame_(frame), force_signals_(force_signals),
      torque_signal_(torque_signal) {}

Eigen::Vector3d SignalForce::force(const Data& data) const {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a)
    if (force_signals_[static_cast<size_t>(a)] >= 0) F(a) = data.signals(force_signals_[static_cast<size_t>(a)]);
  return F;
}

void SignalForce::add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const {
  (void)model;
  const Eigen::Vector3d M(0.0, 0.0, torque_signal_ >= 0 ? data.signals(torque_signal_) : 0.0);
  add_frame_wrench(data.frames[static_cast<size_t>(frame_)], force(data), M, h);
}

void SignalForce::validate(const Model& model) const {
  const std::string who = "signal force '" + name_ + "'";
  if (frame_ < 0 || frame_ >= static_cast<int>(model.frames.size()))
    throw ModelError(who + ": frame index " + std::to_string(frame_) + " does not name a frame");
  const int n = static_cast<int>(model.signals.size());
  for (int s : force_signals_)
    if (s < -1 || s >= n) throw ModelError(who + ": force signal index " + std::to_string(s) + " does not name a signal");
  if (torque_signal_ < -1 || torque_signal_ >= n)
    throw ModelError(who + ": torque signal index " + std::to_string(torque_signal_) + " does not name a signal");
}

std::vector<std::string> SignalForce::output_labels() const {
  return {"F_x [N]", "F_y [N]", "F_z [N]", "M_z [N m]"};
}

void SignalForce::output(const Model& model, const Data& data, double* values) const {
  (void)model;
  const Eigen::Vector3d F = force(data);
  values[0] = F(0);
  values[1] = F(1);
  values[2] = F(2);
  values[3] = torque_signal_ >= 0 ? data.signals(torque_signal_) : 0.0;
}

}  // namespace rubsim
