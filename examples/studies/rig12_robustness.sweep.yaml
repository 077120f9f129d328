# Robustness of the cascade to errors in its plant model [issue 5: "an option to perturb the
# controller's model for robustness studies"]: the 12 mm rig at 500 rpm with the load arising at
# 1.0 s (../rig12_500rpm_controlled.yaml, [T 4.2.2]), the controller's linkage model (BM1) detuned
# by relative errors of its masses M and of the actuators' gain k_i,lin (`active_bearing.
# model_error`, docs/scenario-format.md); the plant stays the same. The feedback linearisation
# then cancels a wrong M v + D q' + C q and commands forces with a wrong gain; the yield
# compensation (C21a) computes the loop's compliance from the wrong M.
#
#   rubsim sweep examples/studies/rig12_robustness.sweep.yaml -j 2
#
# Measured (each case to 1.6 s): synchronous full annular rub in the last revolution in every
# case (docs/controller.md "Robustness to model errors").
base: ../rig12_500rpm_controlled.yaml
combine: grid
parameters:
  - name: mass_error
    values: [-0.3, 0, 0.3]
    path: rub_scenario.active_bearing.model_error.mass
  - name: gain_error
    values: [-0.2, 0, 0.2]
    path: rub_scenario.active_bearing.model_error.gain
rub:
  disk_frame: rotor/node15
  ring_frame: active_bearing/ring/M
  contact: rub
  clearance: 0.3e-3
  from: 1.0
  spin: 52.35987755982988   # 500 rpm [rad/s]
