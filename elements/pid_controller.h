// A sampled PID controller element: one discrete PID law (controller/pid.h (C1)-(C4)) per
// measurement, reference 0, output j from measurement j:
//
//   (PC1) u_j,k = pid_update(gains, 0, y_j,k)   (e = -y: a regulator driving y_j to zero)
//
// The engine samples it every T_c = gains.T_c and holds u between samples (engine/control.h).
// It is the C++ twin of a PD or PID written in Python (docs/python.md): the same law in the
// same floating-point order.
#pragma once

#include <string>
#include <vector>

#include "controller/pid.h"
#include "engine/control.h"

namespace rubsim {

/// Run state: one PidState per channel (sized on the first sample, at most kMaxChannels).
struct PidControllerState {
  static constexpr int kMaxChannels = 8;
  PidState channel[kMaxChannels];
};

class PidController : public TypedController<PidControllerState> {
 public:
  /// `name`: the controller's name in the Model and the output; gains.T_c must be the period it
  /// is added with (checked by build()).
  PidController(std::string name, const PidGains& gains);
  std::string name() const override { return name_; }
  const PidGains& gains() const { return gains_; }
  void update(double t, const Input& y, Output& u, PidControllerState& s) const override;
  /// Throws ModelError naming the controller: ny != nu, more than kMaxChannels channels, a
  /// period other than gains.T_c, or bad gains.
  void validate(const Model& model, int ny, int nu, double period) const override;

 private:
  std::string name_;
  PidGains gains_;
};

}  // namespace rubsim
