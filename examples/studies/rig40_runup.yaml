# The speeding-up experiment of [T 4.1.3, Fig. 4.5 (a)] on the "40 mm shaft" rig, uncontrolled,
# with a run-down after it: 2080 -> 2350 rpm in 3 s, then back to 2080 rpm in 3 s. The third
# order of the drive's excitation (speed droop of the motor [T 3.1.2]) meets the first bending
# mode in this range; [T]: "the rotor deflection becomes larger than the nominal air gap, and
# rubbing occurs". The magnetic-bearing exciter is off. Model as rig40_2233rpm_uncontrolled.yaml
# (docs/rig-parameters.md): the 3rd-order drive load of 90 N lumped at the big disk.
#
#   rubsim run examples/studies/rig40_runup.yaml -o rig40_runup.h5
#   rubsim runup rig40_runup.h5 --rub '{disk_frame: rotor/node15, ring_frame: ring/plane,
#                                      contact: rub, clearance: 0.3e-3}'
# (node 15: the auxiliary-bearing disk of the 40 mm rig; docs/sweeps.md, "Run-up and run-down").
#
# rubsim (2.3 s wall): no contact up to 2130 rpm (223.3 rad/s), then permanent contact with the
# whirl at 3x the spin (forward, non-synchronous: "unclassified" (RS9)) up to 2350 rpm and back
# down to 2122 rpm, mean force up to 150 N, peak 320 N; no hysteresis band wider than one
# revolution's speed step. [T] reports rubbing in this range (contact-force peaks in Fig. 4.5 (a)).
options:
  dt: 1.0e-4
  t_end: 6.0
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: table, t: [0.0, 3.0, 6.0], f: [2080, 2350, 2080]}
  ring: {support: mounted, clearance: 0.3e-3, mass: 1.0, inertia: 2.3e-3, k: 1.6e7, d: 5600,
         arm: 0.04}
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 90, order: 3,
       phase: 0, ramp: 0.5}
