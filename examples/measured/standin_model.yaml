# STAND-IN for a rig: the model that make_standin.py turns into the stand-in "measured" record
# of this example (no rig records ship with rubsim). It is examples/rig12_500rpm_uncontrolled.yaml
# with other parameters, so that the record differs from the simulation it is compared with as a
# rig would: friction mu 0.48 instead of 0.5, a ring mount 6 % softer (k 1.5e7 N/m), the sudden
# unbalance 6 % larger (53 N) and 10 ms later (1.01 s), output at 4 kHz instead of 5 kHz, 1.45 s.
# Its rub state: no contact, partial rub from 0.96 s, backward whirl from 1.20 s (one revolution
# later than the simulation's 1.08 s).
options:
  dt: 1.25e-5
  t_end: 1.45
  output_interval: 2.5e-4
rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 500}
  ring: {support: mounted, clearance: 0.3e-3, mass: 1.0, inertia: 2.3e-3, k: 1.5e7, d: 5600,
         arm: 0.04}
  contact: {law: set-valued, friction: planar, mu: 0.48, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  reduction: {method: craig-bampton, bending_modes: 12, torsion_modes: 2}
  excitations:
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.01, force: 53,
       order: 1, phase: 0, ramp: 0}
