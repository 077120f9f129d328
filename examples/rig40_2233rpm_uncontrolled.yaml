# [T 4.1.1, Figs. 4.1, 4.2 (a)]: the "40 mm shaft" rig at 2233 rpm, auxiliary bearing without
# control (held concentric by the actuators in a stiff, well-damped mode). The magnetic bearing
# applies a radial force rotating synchronously with the shaft. [T]: "Without control the
# established rubbing state is partial rub with multiple impacts. The contact force is very high
# with magnitudes up to 600 N"; the deflection is limited to about the gap, 0.3 mm (Fig. 4.1 (b)).
# The speed is "within a critical range" [T 4.1.1]: the 3rd order of the drive's excitation meets
# the first bending mode [T 3.1.2], and the 500 N magnetic bearing alone cannot make the rotor rub
# [T 3.1.2]. Here: a 3rd-order spin-locked load lumped at the big disk, 90 N, ramped in from
# t = 0 over 0.5 s (free 3rd-order orbit 0.27 mm at the auxiliary bearing, no contact before the
# exciter), and the exciter at t = 1.0 s; docs/rig-parameters.md gives the reasons.
#
# rubsim: partial rub with multiple impacts every revolution (whirl at 3x), peak contact force
# about 840 N, deflection 0.36 mm.
#
# The same model as the C++ preset rotor::rub_scenario_spec(kRig40SynchronousLoad2233rpm).
options:
  dt: 1.0e-4
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: constant, a: 2233}
  ring: {support: mounted, clearance: 0.3e-3, mass: 1.0, inertia: 2.3e-3, k: 1.6e7, d: 5600,
         arm: 0.04}
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 90, order: 3,
       phase: 0, ramp: 0.5}
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 500,
       order: 1, phase: 0, ramp: 0}   # the 40 mm magnetic bearing's maximum [T 3.1.3]
