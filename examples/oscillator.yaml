# Oscillator: a spring-damper and loads of every time-function kind (engine/time_function.h).
#
# A 1 kg slider moves along the x axis on a prismatic guide, held by a spring-damper to the ground
# (k = 400 N/m, d = 2 N s/m: f_0 = sqrt(k/m)/(2 pi) = 3.18 Hz, damping ratio 0.05), unstretched at
# x = 0.5 m. Five loads push it along x:
#   step   10 N from t = 0.1 s                    (F2)   static offset 10/400 = 25 mm
#   ramp   -5 N reached over 0.5 s from t = 1 s   (F3)
#   sine   1 N at 3.18 Hz (resonance) from 0      (F4)
#   pulse  50 N for 10 ms at t = 0.5 s            (F5)   an impulse of 0.5 N s
#   table  a measured force, piecewise linear     (F6)
# Shows: springs, loads with shapes, a prismatic joint that also takes the torque, and options
# beyond the defaults: the Moreau midpoint integrator, the dense Delassus path, solver settings.
options:
  dt: 1.0e-4
  t_end: 2.0
  integrator: moreau-midpoint
  delassus: dense
  solver: {method: gauss-seidel, alpha: 1.0, tol_La: 1.0e-12, tol_residual: 1.0e-12, max_iterations: 200}
  policy: stop                # a solver failure ends the run with exit code 2
  output_interval: 1.0e-3
  flush_interval: 0.5

bodies:
  - name: slider
    type: planar
    mass: 1.0
    inertia: 0.01
    position: [0.5, 0.0]

springs:
  - {name: spring, frame1: ground, frame2: slider, k: 400.0, d: 2.0, l0: 0.5}

joints:
  - {name: guide, type: prismatic, frame1: ground, frame2: slider}

loads:
  - {name: step,  frame: slider, force: [10, 0, 0], shape: {kind: step, t0: 0.1}}
  - {name: ramp,  frame: slider, force: [1, 0, 0], shape: {kind: ramp, a: -5.0, t0: 1.0, T: 0.5}}
  - {name: sine,  frame: slider, force: [1, 0, 0], shape: {kind: sine, frequency: 3.183, phase: 0.0}}
  - {name: pulse, frame: slider, force: [50, 0, 0], shape: {kind: pulse, t0: 0.5, T: 0.01}}
  - name: measured
    frame: slider
    force: [1, 0, 0]          # times the table value [N]
    torque: 0.1               # a torque about z [N m], taken by the guide
    shape:
      kind: table
      t: [0.0, 0.5, 1.0, 1.5, 2.0]   # [s]
      f: [0.0, 2.0, -1.0, 0.5, 0.0]  # [-]
