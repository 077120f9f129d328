# Spinning top: a spatial body on a spherical joint; gyroscopic precession.
#
# A symmetric top (0.5 kg, centre L = 50 mm from its tip, inertia about the centre diag(5e-4,
# 5e-4, 8e-4) kg m^2) spins at 150 rad/s about its axis, tilted by 0.3 rad from the vertical z,
# with its tip held in a spherical joint at the origin. Gravity (-z) does not topple it: the axis
# precesses about z at about m g L / (I_z omega) = 2.0 rad/s (slow-precession estimate), with a
# small nutation. The gyroscopic term -omega x I omega is in h.
# Shows: a spherical joint, a spatial body tilted by an axis-angle orientation, a body-frame
# angular velocity, gravity along z.
#
# Initial state: axis R_x(0.3) e_z, centre at L (0, -sin 0.3, cos 0.3) = (0, -0.0147760, 0.0477668);
# the spin is along the tip-centre line, so the centre starts at rest.
options:
  dt: 1.0e-4
  t_end: 1.5
  gravity: [0, 0, -9.81]
  output_interval: 1.0e-3

bodies:
  - name: top
    type: spatial
    mass: 0.5
    inertia: [5.0e-4, 5.0e-4, 8.0e-4]
    position: [0.0, -0.0147760133, 0.0477667913]
    orientation: {axis: [1, 0, 0], angle: 0.3}
    angular_velocity: [0.0, 0.0, 150.0]   # body frame: spin about the top's axis [rad/s]

frames:
  - name: tip
    body: top
    position: [0.0, 0.0, -0.05]           # body frame [m]

joints:
  - {name: pivot, type: spherical, frame1: tip, frame2: ground}
