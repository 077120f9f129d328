# Slider-crank: a closed kinematic loop of revolute and prismatic joints.
#
# Crank (r = 0.1 m, 1 kg) on a ground pivot, connecting rod (l = 0.3 m, 1.5 kg) pinned to the crank
# and to a slider (2 kg) that moves along the x axis on a prismatic guide. No gravity; the crank is
# started at 20 rad/s and the mechanism runs free. Three joints and a guide give 8 joint rows for
# 9 coordinates (one degree of freedom), solved together in one Delassus system with
# the bilateral law [T 5.10]; the position correction (S9) closes the loop each step.
# Shows: a closed loop, the prismatic joint, initial velocities consistent with the joints.
#
# Initial state at crank angle 0 (all bodies on the x axis):
#   crank pin velocity r omega = 2 m/s along y; rod angular velocity -2/0.3 rad/s so that the
#   slider end stands still; body centres at their mid-points.
options:
  dt: 1.0e-4
  t_end: 1.0
  output_interval: 1.0e-3

bodies:
  - name: crank
    type: planar
    mass: 1.0
    inertia: 8.33333333333e-4      # m r^2 / 12
    position: [0.05, 0.0]
    velocity: [0.0, 1.0, 20.0]     # [vx, vy, omega]: centre at r/2 moves with r omega / 2
  - name: rod
    type: planar
    mass: 1.5
    inertia: 0.01125               # m l^2 / 12
    position: [0.25, 0.0]
    velocity: [0.0, 1.0, -6.66666666666667]
  - name: slider
    type: planar
    mass: 2.0
    inertia: 0.01
    position: [0.4, 0.0]

frames:
  - {name: crank-root, body: crank, position: [-0.05, 0.0]}
  - {name: crank-pin,  body: crank, position: [0.05, 0.0]}
  - {name: rod-a,      body: rod,   position: [-0.15, 0.0]}
  - {name: rod-b,      body: rod,   position: [0.15, 0.0]}

joints:
  - {name: crank-ground, type: revolute,  frame1: crank-root, frame2: ground}
  - {name: crank-rod,    type: revolute,  frame1: crank-pin,  frame2: rod-a}
  - {name: rod-slider,   type: revolute,  frame1: rod-b,      frame2: slider}
  # The slider's centre stays on the x axis of frame1 (the ground) and does not turn.
  - {name: slider-guide, type: prismatic, frame1: ground,     frame2: slider}
