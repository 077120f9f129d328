# [T 2.6.2, Figs. 2.21, 2.22]: the thesis' SIMULINK simulation of the "12 mm shaft" rig, rubbing
# without control: "The rotor runs at a constant rotational frequency of about 11 Hz without
# contact. At a time of 1.0 s there is a short-time excitation in form of a radial force, which
# leads to contact ... The rubbing turns into backward whirling ... After the first multiple
# impacts with up to 500 N, there is rubbing with forces up to 200 N." Fig. 2.22 (b): the phase
# angle of the rotor centre (here observers/rotor_phase).
#
# rubsim with the rig parameters calibrated on the experiments [T 4.2.2, 4.2.5]: backward whirl
# from the first revolution, -16.9 x the spin (187 Hz), about 3.6 kN: the regime of [T], forces of
# the experiments rather than of [T]'s basic simulation (which [T 6] says "is not able to
# represent the dynamics of a real rotor system"); docs/rig-parameters.md. The pulse, 300 N for
# 5 ms along x at the magnetic-bearing disk, is chosen ([T] gives neither amplitude nor duration).
#
# The same model as the C++ preset rotor::rub_scenario_spec(kRig12RadialPulse11Hz).
options:
  dt: 1.25e-5              # converged: contact force within 1 % of dt / 4 (docs/benchmarks.md
                           # "Convergence of the rig scenarios"); at 1e-4 the whirl's mean is 7 % high
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 660}   # 11 Hz
  ring: {support: mounted, clearance: 0.3e-3, mass: 1.0, inertia: 2.3e-3, k: 1.6e7, d: 5600,
         arm: 0.04}
  contact: {law: set-valued, friction: planar, mu: 0.5, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  reduction: {method: craig-bampton, bending_modes: 12, torsion_modes: 2}  # docs/scenario-format.md
  excitations:
    - {name: pulse, kind: pulse, at: magnetic-bearing-disk, t0: 1.0, force: [300, 0], T: 5.0e-3}
