# [T 4.2.4, Figs. 4.12-4.14]: the procedure of [T 4.2.2] (rig12_500rpm_controlled.yaml) at
# 600 rpm: the rotor runs without contact, at 1.0 s a synchronous rotating load of 50 N arises
# at the magnetic-bearing disk and drives it into the auxiliary bearing. [T]: "with an increasing
# speed it takes longer to stabilize the rotor in the controlled rubbing state", "in all cases
# the control system stabilizes the rotor after a few revolutions". Dry (mu 0.5). [T] shows no
# uncontrolled run at this speed (every 12 mm run without control whirled backward [T 4.2]).
# The ring is on the active auxiliary bearing (the five-body linkage with its two actuators,
# elements/active_bearing.h) under the cascade at 5 kHz (elements/cascade.h, docs/controller.md);
# measured results: rotor/README.md "Controlled rub scenarios" and docs/validation.md.
# rubsim (rotor/README.md "Controlled rub scenarios"): synchronous full annular rub from the
# second revolution in contact, 19.4 N mean, 20.2 N peak in the last revolution (31.5 N peak after
# the first; 252 N at the catch, la_N of the output row). 400 rpm: 18.0 N, 200 rpm: 17.9 N.
options:
  dt: 2.0e-5               # the linkage's joints and stops; T_c = 2e-4 s is 10 steps
  t_end: 1.6               # 0.6 s (6 revolutions) after the load
  output_interval: 2.0e-4  # the rig's 5 kHz

rub_scenario:
  rig: 12mm                # [T appendix C]
  speed: {unit: rpm, kind: constant, a: 600}
  ring:
    clearance: 0.3e-3      # [T 3]; the ring is the active bearing's (active_bearing below)
  contact:
    law: set-valued
    friction: planar
    mu: 0.5                # dry, as the uncontrolled twin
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
