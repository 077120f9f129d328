// The controlled rub scenarios of [T 4] (target `rubsim_rotor_element`): each uncontrolled
// scenario of rub_scenarios.h with the auxiliary-bearing ring on the active auxiliary bearing
// instead of its mount — the five-body linkage with its electromagnetic actuators
// (elements/active_bearing.h), the eddy-current probes, load washers and encoder as sensors, and
// the cascade controller (elements/cascade.h) sampled at 5 kHz [T 3.4]:
//
//   rotor centre (y, z) at the bearing plane   disk node frame position, world x, y
//   ring centre (y, z)                         ring frame position (the ring's bore centre M)
//   actuator displacements x60, x61            actuator elements' output "displacement x"
//   actuator forces F60, F61 (load washers)    actuator elements' output "force F"
//   shaft speed Omega                          disk node frame angular velocity about z
//
// in the order of control::CascadeInput, each with the noise, latency and resolution of
// SensorOptions; the controller writes the current commands i60, i61 that the actuators read.
// The controller's plant model is bearing_model() of the same linkage parameters (optionally
// perturbed), so plant and controller cannot silently disagree.
//
// The rub contact (mid-plane) takes the scenario's law, set-valued or Hunt-Crossley
// (rig_models.h add_rub_contact); edge planes are refused (std::invalid_argument).
//
// `hold_concentric` replaces the cascade's activation and trajectory by a zero ring target: the
// ring "without control" of [T 4.1], held concentric by the actuators' stiff position loop.
#pragma once

#include <cstdint>
#include <string>

#include "controller/bearing_model.h"
#include "elements/active_bearing.h"
#include "elements/cascade.h"
#include "rotor/model/rub_scenarios.h"

namespace rubsim::rotor {

/// Noise (standard deviation), latency and resolution of the rig's sensors.
struct SensorOptions {
  double displacement_noise = 0.0;    ///< eddy-current probes [m]
  double displacement_quantum = 0.0;  ///< [m]
  double force_noise = 0.0;           ///< load washers [N]
  double latency = 0.0;               ///< all sensors [s], a multiple of dt
  std::uint64_t seed = 1;             ///< seed of the first sensor (the others: seed + index)
};

struct ControlledScenarioOptions {
  ActiveBearingParameters bearing;           ///< the linkage (its centre is put at the ring's place)
  control::CascadeOptions cascade;           ///< controller; `model` is filled from `bearing`
  control::BearingModelPerturbation model_error;  ///< detunes the controller's model (robustness)
  SensorOptions sensors;
  bool hold_concentric = false;              ///< ring held concentric ("without control" [T 4.1])
  /// The current-command map's compensation i_c(F, x) of [T 3.3, 2.79] (AB6), fitted to the
  /// linkage's actuators (elements/actuator.h fit_current_map), in the cascade's (C14); false:
  /// i = F / k_i,lin, the actuators' negative stiffness left to the feedback
  bool current_compensation = true;
};

/// What add_controlled_rub_scenario created, on top of the RubScenario.
struct ControlledRubScenario {
  RubScenario scenario;        ///< rig, recipe (rotor centre relative to the ring), t_load
  ActiveBearing bearing;       ///< linkage indices
  int controller = -1;         ///< index into Model::controllers
  int first_sensor = -1;       ///< the CascadeInput::kCount sensors start here
};

/// The scenario of `spec` (its ring options are replaced by the active bearing) with the linkage,
/// sensors and cascade. The engine step must divide T_c. Throws std::invalid_argument /
/// ModelError naming the quantity.
ControlledRubScenario add_controlled_rub_scenario(ModelBuilder& b, RubScenarioSpec spec,
                                                  const ControlledScenarioOptions& options);

/// add_controlled_rub_scenario and build(); the recipe is found in the built model.
ControlledRubScenario build_controlled_rub_scenario(const RubScenarioSpec& spec,
                                                    const ControlledScenarioOptions& options);

/// The controlled twin of a thesis case ("rig12_500rpm_controlled", ...), at the step and times
/// of `options` (RubScenarioOptions::dt must divide T_c = 2e-4 s).
ControlledRubScenario make_controlled_rub_scenario(RubScenarioKind kind,
                                                   const RubScenarioOptions& options,
                                                   const ControlledScenarioOptions& control);
/// The same with the default ControlledScenarioOptions.
ControlledRubScenario make_controlled_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& options);

/// "rig12_500rpm_controlled", ... (the uncontrolled name with "controlled").
std::string controlled_name(RubScenarioKind kind);

}  // namespace rubsim::rotor
