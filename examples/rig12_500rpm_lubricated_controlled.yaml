# [T 4.2.3, Figs. 4.9 (a), 4.10 (a), 4.11 (a)]: the procedure of [T 4.2.2] with a lubricated
# auxiliary bearing ("low friction"; the dry case, "high friction", is
# rig12_500rpm_controlled.yaml). [T]: both controlled; with low friction the contact force is a
# little lower, the orbit larger and smoother, the deflection fluctuates less. mu = 0.1 is chosen
# for a greased steel bushing ([T] gives no value; docs/rig-parameters.md). The ring is on the
# active auxiliary bearing (the five-body linkage with its two actuators, elements/active_bearing.h)
# under the cascade at 5 kHz (elements/cascade.h, docs/controller.md); measured results:
# rotor/README.md "Controlled rub scenarios" and docs/validation.md. rubsim (rotor/README.md
# "Controlled rub scenarios"): synchronous full annular rub from the second revolution in contact,
# 20.7 N mean, 21.9 N peak in the last revolution (26.2 N after the first; 153 N at the catch, la_N
# of the output row). Against [T]: the force is a little higher than dry (18.6 N), and the orbit
# smaller (0.285 mm mean deflection against 0.298 mm; probably the dry friction's moment on the
# ring, which the controller's force-only model (BM1) does not see and the yield compensation (C21a)
# therefore leaves uncompensated).
options:
  dt: 2.0e-5               # the linkage's joints and stops; T_c = 2e-4 s is 10 steps
  t_end: 1.6               # 0.6 s (5 revolutions) after the load
  output_interval: 2.0e-4  # the rig's 5 kHz

rub_scenario:
  rig: 12mm                # [T appendix C]
  speed: {unit: rpm, kind: constant, a: 500}
  ring:
    clearance: 0.3e-3      # [T 3]; the ring is the active bearing's (active_bearing below)
  contact:
    law: set-valued
    friction: planar
    mu: 0.1                # lubricated (chosen; [T] gives no value)
    e: 0.0
  drive: {k: 5000, d: 2}   # coupling c_K [N m/rad], d_K [N m s/rad] [T 2.68, 2.69]
  excitations:
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 50,
       order: 1, phase: 0, ramp: 0}   # 12 mm magnetic bearing: up to 55 N [T 3.2.2]
  active_bearing:
    control: cascade       # or hold-concentric: the ring held at the centre by the actuators
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]; or pid [T Table 2.3]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.15e-3       # activation [T 2.5] [m]
    f_perm: 20             # target contact force [T 2.103] [N]
    displacement_noise: 0  # eddy-current probes [m] (0: ideal sensors)
    force_noise: 0         # load washers [N]
    latency: 0             # [s]
