# [T 4.2.5, Figs. 4.15, 4.16]: the "12 mm shaft" rig at 600 rpm, auxiliary bearing without control
# (fixed mechanically), no lubrication. At t = 1.0 s a hammer hits the big disk. [T]: "Shortly after
# the impact ... the destructive backward whirling with a very high contact force occurs. The
# contact force is very high - up to 3200 N. The deflection of the rotor goes up to 0.5 mm."
#
# rubsim (docs/rig-parameters.md, "Uncontrolled rub scenarios"): the first revolution after the
# impact is a partial rub (8 impacts), backward whirl from the second on, -18.6 x the spin
# (187 Hz), last revolution 4.2 kN peak, 3.47 kN mean. The hammer is a 2 ms rectangular pulse of
# 135 N along x (0.27 N s, a light hand-hammer tap; [T] gives no figure), the blow of the
# controlled twin (its header says why). Other blows (rubsim run, this file; forces la_N, the
# average over each output row): 100 N no whirl (4 impacts, 186 N peak); 120, 150, 165 N and
# 500 N (the blow until session 5) backward whirl r_w -18.6, last revolution peak 3.8-4.4 kN,
# mean 3.43-3.50 kN: the whirl, not the blow, sets the force.
#
# The same model as the C++ preset rotor::rub_scenario_spec(kRig12HammerImpact600rpm).
options:
  dt: 1.25e-5              # converged: contact force within 1 % of dt / 4 (docs/benchmarks.md
                           # "Convergence of the rig scenarios"); at 1e-4 the whirl's mean is 7 % high
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 600}
  ring: {support: mounted, clearance: 0.3e-3, mass: 1.0, inertia: 2.3e-3, k: 1.6e7, d: 5600,
         arm: 0.04}
  contact: {law: set-valued, friction: planar, mu: 0.5, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: hammer, kind: pulse, at: big-disk, t0: 1.0, force: [135, 0], T: 2.0e-3}
