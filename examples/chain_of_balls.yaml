# Chain of balls: impacts between moving bodies, a Newton's cradle on a line.
#
# Five equal balls (radius 20 mm, 0.1 kg) lie on the x axis, 1 mm apart; the first comes in at
# 1 m/s. Each pair touches through a contact with e = 1, so the impacts are elastic and, with the
# gaps, happen one after the other: the momentum runs down the chain and the last ball leaves at
# 1 m/s while the others come to rest (exactly so for equal masses).
# (Without gaps, Moreau's scheme would treat the impacts as simultaneous and share the momentum:
# the known limit of a simultaneous Newton law.)
# Shows: contacts between two moving bodies, a plane carried by a body frame, e = 1, no gravity.
#
# Contact i: the centre of ball i+1 as a sphere of radius 2R = 0.04 m against the plane through
# the centre of ball i with normal +x, so the gap is x_{i+1} - x_i - 2R.
options:
  dt: 1.0e-5
  t_end: 0.2
  output_interval: 1.0e-4

bodies:
  - {name: ball1, type: planar, mass: 0.1, inertia: 1.6e-5, position: [0.0, 0.0], velocity: [1.0, 0.0, 0.0]}
  - {name: ball2, type: planar, mass: 0.1, inertia: 1.6e-5, position: [0.041, 0.0]}
  - {name: ball3, type: planar, mass: 0.1, inertia: 1.6e-5, position: [0.082, 0.0]}
  - {name: ball4, type: planar, mass: 0.1, inertia: 1.6e-5, position: [0.123, 0.0]}
  - {name: ball5, type: planar, mass: 0.1, inertia: 1.6e-5, position: [0.164, 0.0]}

contacts:
  - {name: ball1-ball2, type: sphere-plane, frame1: ball2, frame2: ball1, radius1: 0.04, normal: [1, 0, 0], e: 1.0}
  - {name: ball2-ball3, type: sphere-plane, frame1: ball3, frame2: ball2, radius1: 0.04, normal: [1, 0, 0], e: 1.0}
  - {name: ball3-ball4, type: sphere-plane, frame1: ball4, frame2: ball3, radius1: 0.04, normal: [1, 0, 0], e: 1.0}
  - {name: ball4-ball5, type: sphere-plane, frame1: ball5, frame2: ball4, radius1: 0.04, normal: [1, 0, 0], e: 1.0}
