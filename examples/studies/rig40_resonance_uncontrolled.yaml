# The 40 mm rig [T 4.1.1] at the model's own 3x-critical speed instead of [T]'s 2233 rpm: a study
# of why rig40_2233rpm_controlled.yaml holds the rotor at 43-295 N where [T] has 20-120 N.
# [T 3.1.2]: at 2230-2240 rpm "the third order of the excitation caused by the speed droop of the
# motor hits the first eigenfrequency". The calibrated model (docs/rig-parameters.md) has its
# first forward mode 1.7 % below [T]'s, so its 3rd-order drive load meets the mode at 2176 rpm
# (free 3x orbit over the speed with a 5 N load: 0.148 mm at 2176, 0.143 at 2174, 0.098 at
# 2182 rpm, 0.026 mm per 10 N at 2233 rpm). Here the rotor runs at 2174 rpm, 2233 rpm scaled by
# 2176 / 2235 (the model's critical over the middle of [T]'s range), with a drive load of 12 N
# (not ramped: at the resonance there is no start-up beat) whose 3x orbit has grown to 0.284 mm
# by the exciter's 1.0 s, without contact before it, as [T 4.1.2] says of the rig.
# Measured (`rubsim run`): partial rub every revolution (2 impacts, whirl at 3x), 517 N at the
# load's first impact ([T]: "up to 600 N"), but the impacts detune the sharp resonance (zeta
# 0.3 %): the per-revolution peak falls to 30-45 N within 0.12 s and rebuilds slowly (113 N in
# the last revolution), the mean 7.4 N. The controlled twin: rig40_resonance_controlled.yaml.
options:
  dt: 1.0e-4
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: constant, a: 2174}
  ring: {support: mounted, clearance: 0.3e-3, mass: 1.0, inertia: 2.3e-3, k: 1.6e7, d: 5600,
         arm: 0.04}
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 12, order: 3,
       phase: 0, ramp: 0}
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 500,
       order: 1, phase: 0, ramp: 0}   # the 40 mm magnetic bearing's maximum [T 3.1.3]
