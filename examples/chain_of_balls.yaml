# Chain of balls: impacts between moving bodies, a Newton's cradle on a line.
#
# Five equal balls (radius 20 mm, 0.1 kg) lie on the x axis, 1 mm apart; the first comes in at
# 1 m/s. Neighbours touch through sphere-sphere contacts with e = 1, so the impacts are elastic
# and, with the gaps, happen one after the other: the momentum runs down the chain and the last
# ball leaves at 1 m/s while the others come to rest (exactly so for equal masses).
# (Without gaps, Moreau's scheme would treat the impacts as simultaneous and share the momentum
# out: the known limit of a simultaneous Newton law.)
# Shows: sphere-sphere contacts between two moving bodies, e = 1, no gravity, a small step for
# fast impacts.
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
  # Gap |c2 - c1| - radius1 - radius2 between the balls' centres (their own frames).
  - {name: ball1-ball2, type: sphere-sphere, frame1: ball2, frame2: ball1, radius1: 0.02, radius2: 0.02, e: 1.0}
  - {name: ball2-ball3, type: sphere-sphere, frame1: ball3, frame2: ball2, radius1: 0.02, radius2: 0.02, e: 1.0}
  - {name: ball3-ball4, type: sphere-sphere, frame1: ball4, frame2: ball3, radius1: 0.02, radius2: 0.02, e: 1.0}
  - {name: ball4-ball5, type: sphere-sphere, frame1: ball5, frame2: ball4, radius1: 0.02, radius2: 0.02, e: 1.0}
