// A force on a frame commanded by signals (engine/control.h): the plant side of a sampled
// controller, e.g. a magnetic-bearing exciter or an ideal force actuator.
//
//   (E1) F = sum_a s_a e_a  (world axes e_x, e_y, e_z),  M = s_M e_z
// where s_a is the value of the signal assigned to axis a (-1: none). Held constant between
// controller samples (zero-order hold), it enters h like any external load.
#pragma once

#include <array>
#include <string>

#include "engine/model.h"

namespace rubsim {

class SignalForce : public ForceElement {
 public:
  /// `force_signals[a]`: signal of the force along world axis a [N] (-1: none); `torque_signal`:
  /// signal of the torque about world z [N m] (-1: none).
  SignalForce(std::string name, int frame, std::array<int, 3> force_signals, int torque_signal = -1);
  std::string name() const override { return name_; }
  void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const override;
  void validate(const Model& model) const override;
  /// Its one frame (ForceElement::frames_read, decision 0005).
  bool frames_read(std::vector<int>& frames) const override {
    frames.push_back(frame_);
    return true;
  }
  std::vector<std::string> output_labels() const override;
  void output(const Model& model, const Data& data, double* values) const override;

 private:
  Eigen::Vector3d force(const Data& data) const;
  std::string name_;
  int frame_;
  std::array<int, 3> force_signals_;
  int torque_signal_;
};

}  // namespace rubsim
