# [T 2.6.2, Figs. 2.21-2.24]: the twin of rig12_11Hz_pulse_uncontrolled.yaml with the ring on the
# active auxiliary bearing and the cascade at 5 kHz: the rotor at 11 Hz (660 rpm), a short radial
# force pulse (300 N for 5 ms) at the magnetic-bearing disk at 1.0 s. [T] (its SIMULINK model):
# uncontrolled, impacts to 500 N and then backward whirl with forces to 200 N; controlled, the
# contact force stays below 40 N after the first impact.
# Measured results: rotor/README.md "Controlled rub scenarios" and docs/validation.md.
# rubsim (rotor/README.md "Controlled rub scenarios"): NOT reproduced: rolling backward whirl
# (r_w -133) as in the hammer case.
options:
  dt: 2.0e-5               # the linkage; T_c = 2e-4 s is 10 steps
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 660}   # 11 Hz
  ring: {clearance: 0.3e-3}   # [T 3]; the ring is the active bearing's (below)
  contact: {law: set-valued, friction: planar, mu: 0.5, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  reduction: {method: craig-bampton, bending_modes: 12, torsion_modes: 2}  # as the twin
  excitations:
    - {name: pulse, kind: pulse, at: magnetic-bearing-disk, t0: 1.0, force: [300, 0], T: 5.0e-3}
  active_bearing:
    control: cascade       # or hold-concentric: the ring held at the centre by the actuators
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]; or pid [T Table 2.3]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.15e-3       # activation [T 2.5] [m]
    f_perm: 20             # target contact force [T 2.103] [N]
    displacement_noise: 0  # eddy-current probes [m] (0: ideal sensors)
    force_noise: 0         # load washers [N]
    latency: 0             # [s]
