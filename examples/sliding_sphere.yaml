# Sliding sphere: a spatial rigid body with spatial (disk) Coulomb friction ([T 5.13]).
#
# A solid sphere (radius 50 mm, 0.2 kg, I = 2/5 m r^2 = 2e-4 kg m^2) is launched along the floor
# with v0 = (1, 0, 0.5) m/s and no spin. Friction (mu = 0.3) acts against the slip velocity, a
# direction in the floor plane, until the sphere rolls: then v = 5/7 v0 (|v| = 0.80 m/s), reached
# after t = 2 |v0| / (7 mu g) = 0.109 s. A second sphere, at 0.5 m/s along x, starts with backspin
# (omega = +40 rad/s about z): friction reverses it, and it rolls back at -3/14 m/s.
# Shows: spatial bodies (q: position and quaternion), orientation as axis-angle and quaternion,
# the body-frame angular velocity, spatial friction with two tangents, e = 0.
options:
  dt: 1.0e-4
  t_end: 1.0
  gravity: [0, -9.81, 0]
  output_interval: 1.0e-3

bodies:
  - name: sphere
    type: spatial
    mass: 0.2
    inertia: [2.0e-4, 2.0e-4, 2.0e-4]   # principal moments [kg m^2]
    position: [0.0, 0.05, 0.0]
    orientation: {axis: [0, 1, 0], angle: 0.0}
    velocity: [1.0, 0.0, 0.5]           # world [m/s]
  - name: backspin
    type: spatial
    mass: 0.2
    inertia: [[2.0e-4, 0, 0], [0, 2.0e-4, 0], [0, 0, 2.0e-4]]   # the full matrix, body frame
    position: [0.0, 0.05, 1.0]
    orientation: [1, 0, 0, 0]           # quaternion [w, x, y, z]
    velocity: [0.5, 0.0, 0.0]
    angular_velocity: [0.0, 0.0, 40.0]  # body frame [rad/s]: backspin (rolling +x would be -z)

contacts:
  - {name: sphere-floor,   type: sphere-plane, frame1: sphere,   frame2: ground, radius1: 0.05,
     normal: [0, 1, 0], friction: spatial, mu: 0.3}
  - {name: backspin-floor, type: sphere-plane, frame1: backspin, frame2: ground, radius1: 0.05,
     normal: [0, 1, 0], friction: spatial, mu: 0.3}
