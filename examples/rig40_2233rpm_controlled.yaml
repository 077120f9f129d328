# [T 4.1.1, Figs. 4.1-4.3]: the twin of rig40_2233rpm_uncontrolled.yaml with the ring on the
# active auxiliary bearing and the cascade at 5 kHz: the 40 mm rotor at 2233 rpm, its first
# eigenfrequency met by the drive's 3rd speed harmonic, a synchronous load of 500 N arising at
# 1.0 s. [T]: uncontrolled partial rub up to 600 N, deflection about 0.3 mm; controlled,
# synchronous full annular rub with 20-120 N and the deflection below 0.16 mm.
# Measured results: rotor/README.md "Controlled rub scenarios" and docs/validation.md.
# rubsim: NOT reproduced. The drive's 3rd-order load drives a free 3x orbit of 0.245-0.267 mm
# before the exciter (0.5-1.0 s); with r_limit = 0.15 mm the cascade switched on and off on it
# (53 activations, 14.7 kN peak). r_limit is therefore set above that orbit ([T 2.5]: the
# controller is not activated during normal operation): no activation before the load, the
# first 2 ms after it ([T 4.1.2]: "a few milliseconds after the arising of the unbalance").
# Measured (dt 2e-5, --twin of the uncontrolled file): 8 activations, partial rub with impacts,
# peak 7.96 kN, mean 87.9 N against 122 N from the first contact (-28 %), deflection up to
# 0.32 mm. What is left: the rotor's orbit under the load is the 3x (112 Hz) circle plus the 1x
# exciter response, which passes within 0.01 mm of the centre; the cascade (a synchronous
# tracker behind a ~43 Hz actuator loop) cannot follow it. With the exciter's 1x orbit alone the
# same cascade reaches synchronous full annular rub at 81-91 N.
options:
  dt: 2.0e-5               # the linkage; T_c = 2e-4 s is 10 steps
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: constant, a: 2233}
  ring: {clearance: 0.3e-3}   # [T 3]; the ring is the active bearing's (below)
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 90, order: 3,
       phase: 0, ramp: 0.5}
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 500,
       order: 1, phase: 0, ramp: 0}   # the 40 mm magnetic bearing's maximum [T 3.1.3]
  active_bearing:
    control: cascade       # or hold-concentric: the ring held at the centre by the actuators
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]; or pid [T Table 2.3]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.29e-3       # activation [T 2.5] [m]: above the 0.267 mm pre-load 3x orbit
    f_perm: 20             # target contact force [T 2.103] [N]
    displacement_noise: 0  # eddy-current probes [m] (0: ideal sensors)
    force_noise: 0         # load washers [N]
    latency: 0             # [s]
