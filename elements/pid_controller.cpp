#include "elements/pid_controller.h"

#include <cmath>
#include <stdexcept>

#include "base/format.h"
#include "engine/model.h"
#include "engine/model_builder.h"

namespace rubsim {

PidController::PidController(std::string name, const PidGains& gains)
    : name_(std::move(name)), gains_(gains) {}

void PidController::update(double, const Input& y, Output& u, PidControllerState& s) const {
  for (Eigen::Index j = 0; j < y.size(); ++j) u(j) = pid_update(gains_, 0.0, y(j), s.channel[j]);  // (PC1)
}

void PidController::validate(const Model&, int ny, int nu, double period) const {
  const std::string who = "PID controller '" + name_ + "'";
  if (ny != nu)
    throw ModelError(who + ": needs one output per measurement, got " + std::to_string(ny) +
                     " sensors and " + std::to_string(nu) + " outputs");
  if (ny > PidControllerState::kMaxChannels)
    throw ModelError(who + ": at most " + std::to_string(PidControllerState::kMaxChannels) +
                     " channels, got " + std::to_string(ny));
  if (std::abs(period - gains_.T_c) > 1e-12 * gains_.T_c)
    throw ModelError(who + ": gains T_c " + num(gains_.T_c) + " s differs from its period " +
                     num(period) + " s");
  try {
    rubsim::validate(gains_, who.c_str());
  } catch (const std::invalid_argument& e) {
    throw ModelError(e.what());
  }
}

}  // namespace rubsim
