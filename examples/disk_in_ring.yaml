# Disk in a ring: circle-in-circle contact with friction, the precursor of the rotor rub
# (design sections 4 and 6).
#
# A disk (radius 40 mm, 0.3 kg) spins at 100 rad/s inside a ring (inner radius 50 mm: 10 mm
# clearance). The ring is a free planar body (2 kg) held by three spring-dampers, a soft mount
# like the auxiliary bearing's linkage; gravity acts on the disk only. A rotating force of 2 N at
# the spin speed, an unbalance, drives the disk around. The disk falls onto the ring, bounces
# (e = 0.3), and rubs: Coulomb friction (mu = 0.2) brakes its spin, pushes it around the ring and
# turns and moves the ring on its springs.
# Shows: the circle-in-circle contact between two moving bodies, planar friction on both bodies'
# translation and rotation, springs between ground frames and body frames, a rotating load,
# a body without gravity.
#
# Mount: springs from ground anchors to the points (-0.1, 0) and (0.1, 0) of the ring, two along
# y (they also hold the ring's rotation, 2 k (0.1 m)^2 = 200 N m/rad) and one along x; each
# unstretched at 0.2 m.
options:
  dt: 1.0e-4
  t_end: 1.0
  gravity: [0, -9.81, 0]
  output_interval: 1.0e-3

bodies:
  - name: ring
    type: planar
    mass: 2.0
    inertia: 0.02
    gravity: false         # the mount carries the ring's weight: leave it out
  - name: disk
    type: planar
    mass: 0.3
    inertia: 2.4e-4        # m r^2 / 2 [kg m^2]
    position: [0.0, -0.009]
    velocity: [0.2, 0.0, 100.0]

frames:
  - {name: ring-left,    body: ring,   position: [-0.1, 0.0]}
  - {name: ring-right,   body: ring,   position: [0.1, 0.0]}
  - {name: anchor-left,  body: ground, position: [-0.1, -0.2]}
  - {name: anchor-right, body: ground, position: [0.1, -0.2]}
  - {name: anchor-side,  body: ground, position: [-0.3, 0.0]}

springs:
  - {name: mount-left,  frame1: anchor-left,  frame2: ring-left,  k: 1.0e4, d: 10.0, l0: 0.2}
  - {name: mount-right, frame1: anchor-right, frame2: ring-right, k: 1.0e4, d: 10.0, l0: 0.2}
  - {name: mount-side,  frame1: anchor-side,  frame2: ring-left,  k: 1.0e4, d: 10.0, l0: 0.2}

loads:
  - name: unbalance
    frame: disk
    force: [2.0, 0.0, 0.0]   # |F0| = 2 N, turned by the rotation below [N]
    rotating:
      speed: 100.0           # [rad/s], the spin speed
      phase: 0.0             # [rad]

contacts:
  - name: rub
    type: circle-in-circle
    frame1: disk             # the disk, radius1, inside ...
    frame2: ring             # ... the ring, radius2, in the plane normal to the ring frame's z axis
    radius1: 0.04
    radius2: 0.05
    friction: planar
    mu: 0.2
    e: 0.3
