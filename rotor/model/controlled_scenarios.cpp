#include "rotor/model/controlled_scenarios.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "elements/contact_elements.h"
#include "engine/control.h"

namespace rubsim::rotor {

ControlledRubScenario add_controlled_rub_scenario(ModelBuilder& b, RubScenarioSpec spec,
                                                  const ControlledScenarioOptions& o) {
  const RigModelOptions rig_options = spec.options;
  spec.options.ring = false;  // the ring is the linkage's
  ControlledRubScenario c;
  c.scenario = add_rub_scenario(b, spec);
  RigModel& rig = c.scenario.rig;

  // The linkage, concentric with the undeformed rotor at the auxiliary bearing.
  ActiveBearingParameters bp = o.bearing;
  bp.centre = Eigen::Vector2d::Zero();
  c.bearing = add_active_bearing(b, bp);
  rig.ring_body = c.bearing.ring;
  rig.ring_frame = c.bearing.ring_frame;
  rig.ring_radius = rig.disk_radius + rig_options.clearance;
  const int disk = node_frame(rig.handle, rig.nodes.auxiliary_bearing_disk);
  if (rig_options.edge_planes)
    throw std::invalid_argument("controlled rub scenario '" + spec.name +
                                "': edge_planes is not available on the active bearing's ring "
                                "(the mid-plane contact only)");
  add_rub_contact(b, rig_options, "rub", disk, rig.ring_frame, rig);  // the rig's law, either kind
  rig.contact = rig.contacts.empty() ? -1 : rig.contacts.front();

  // Sensors in the order of control::CascadeInput.
  const SensorOptions& so = o.sensors;
  auto sensor = [&](const std::string& name, SensorKind kind, double noise, double quantum) {
    Sensor s;
    s.name = "sensors/" + name;
    s.kind = kind;
    s.noise_std = noise;
    s.quantum = quantum;
    s.latency = so.latency;
    return s;
  };
  std::vector<Sensor> sensors;
  for (int axis = 0; axis < 2; ++axis) {
    Sensor s = sensor(axis == 0 ? "rotor y" : "rotor z", SensorKind::kPosition,
                      so.displacement_noise, so.displacement_quantum);
    s.frame = disk;
    s.axis = axis;
    sensors.push_back(s);
  }
  for (int axis = 0; axis < 2; ++axis) {
    Sensor s = sensor(axis == 0 ? "ring y" : "ring z", SensorKind::kPosition, so.displacement_noise,
                      so.displacement_quantum);
    s.frame = c.bearing.ring_frame;
    s.axis = axis;
    sensors.push_back(s);
  }
  const char* ids[2] = {"60", "61"};
  for (int k = 0; k < 2; ++k) {
    Sensor s = sensor(std::string("x") + ids[k], SensorKind::kElementOutput, so.displacement_noise,
                      so.displacement_quantum);
    s.element = c.bearing.actuator[static_cast<size_t>(k)];
    s.column = 2;  // Actuator output: displacement x [m]
    sensors.push_back(s);
  }
  for (int k = 0; k < 2; ++k) {
    Sensor s = sensor(std::string("F") + ids[k], SensorKind::kElementOutput, so.force_noise, 0.0);
    s.element = c.bearing.actuator[static_cast<size_t>(k)];
    s.column = 3;  // Actuator output: force F [N]
    sensors.push_back(s);
  }
  {
    Sensor s = sensor("shaft speed", SensorKind::kAngularVelocity, 0.0, 0.0);
    s.frame = disk;
    s.axis = 2;
    sensors.push_back(s);
  }
  if (c.bearing.actuator[0] < 0 || c.bearing.actuator[1] < 0)
    throw std::invalid_argument("controlled rub scenario: the active bearing needs its actuators");
  std::vector<int> inputs;
  for (size_t i = 0; i < sensors.size(); ++i) {
    sensors[i].seed = so.seed + i;
    inputs.push_back(b.add_sensor(sensors[i]));
  }
  c.first_sensor = inputs.front();

  // The cascade on the controller's model of the same linkage.
  control::CascadeOptions co = o.cascade;
  co.model = control::perturb_bearing_model(bearing_model(bp, rig_options.options.gravity), o.model_error);
  co.trajectory.delta0 = rig_options.clearance;
  if (o.current_compensation) {  // (C14) with (AB6) fitted over the actuators' range
    const CurrentMap map = fit_current_map(bp.actuator).map;
    co.current_compensation = [map](double F, double x) { return map.compensation(F, x); };
  }
  if (o.hold_concentric)
    co.prescribed_target = [](double) { return control::RingTarget{}; };
  c.controller = b.add_controller(std::make_shared<control::CascadeController>(co), co.T_c, inputs,
                                  {c.bearing.current[0], c.bearing.current[1]});
  b.set_description("rotor/model/controlled_scenarios.h: " + spec.name + " on the active auxiliary bearing");
  return c;
}

ControlledRubScenario build_controlled_rub_scenario(const RubScenarioSpec& spec,
                                                    const ControlledScenarioOptions& options) {
  ModelBuilder b;
  ControlledRubScenario c = add_controlled_rub_scenario(b, spec, options);
  c.scenario.rig.model = b.build();
  if (!find_rub_recipe(c.scenario.rig.model, c.scenario.recipe))
    throw std::logic_error("controlled rub scenario: no rub contact found");
  return c;
}

std::string controlled_name(RubScenarioKind kind) {
  std::string name = to_string(kind);
  const std::string suffix = "uncontrolled";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.replace(name.size() - suffix.size(), suffix.size(), "controlled");
  return name;
}

ControlledRubScenario make_controlled_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& options,
                                                   const ControlledScenarioOptions& control) {
  RubScenarioSpec spec = rub_scenario_spec(kind, options);
  spec.name = controlled_name(kind);
  ControlledRubScenario c = build_controlled_rub_scenario(spec, control);
  c.scenario.name = spec.name;
  return c;
}

ControlledRubScenario make_controlled_rub_scenario(RubScenarioKind kind, const RubScenarioOptions& options) {
  const ControlledScenarioOptions control;
  return make_controlled_rub_scenario(kind, options, control);
}

}  // namespace rubsim::rotor
