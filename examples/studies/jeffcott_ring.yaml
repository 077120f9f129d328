# Jeffcott rotor in a rigid clearance: the base scenario of the regime-map sweeps
# (jeffcott_forward.sweep.yaml, jeffcott_backward.sweep.yaml; docs/sweeps.md).
#
# A planar disk (m = 1 kg, radius R = 10 mm) on an isotropic spring-damper (k = 1e4 N/m,
# d = 10 N s/m: omega_n = sqrt(k / m) = 100 rad/s, zeta = d / (2 sqrt(k m)) = 0.05) inside a
# fixed ring of inner radius R + delta, radial clearance delta = 1 mm, Newton e = 0, Coulomb mu.
# The spin Omega is the disk's angular velocity u0[2], held by a huge polar inertia (1e6 kg m^2)
# as a rotor's spin is prescribed; it enters the contact's tangential velocity as R Omega.
# The unbalance is a force m e Omega^2 rotating with the spin (e = 0.5 mm: eps = e / delta = 0.5).
#
# The spring is four spring-dampers of k/2, d/2, each 1 m long and unstretched, from ground
# anchors at (+-1, 0) and (0, +-1) m: isotropic stiffness k and viscous damping d in x and y
# (the geometric nonlinearity is of order (r / 1 m)^2 = 1e-6).
#
# As it stands: Omega = 120 rad/s (eta = 1.2), mu = 0.2, started in contact at (delta, 0) whirling
# forward at Omega: synchronous full annular rub on the stable root of
# (1 + mu^2) n^2 + 2 [(1 - eta^2) + 2 mu zeta eta] n + (1 - eta^2)^2 + (2 zeta eta)^2 - eps^2 eta^4 = 0,
# n = N / (k delta) (here n = 1.077, N = 10.8 N). The sweeps vary Omega, mu and the start.
options:
  dt: 5.0e-5
  t_end: 1.5
  output_interval: 5.0e-4

bodies:
  - name: disk
    type: planar
    mass: 1.0
    inertia: 1.0e6            # holds the spin [kg m^2]
    position: [1.0e-3, 0.0]   # in contact: delta from the ring centre [m]
    velocity: [0.0, 0.12, 120.0]   # forward whirl delta Omega [m/s], spin Omega [rad/s]

frames:
  - {name: ring, body: ground}
  - {name: anchor-x+, body: ground, position: [1.0, 0.0]}
  - {name: anchor-x-, body: ground, position: [-1.0, 0.0]}
  - {name: anchor-y+, body: ground, position: [0.0, 1.0]}
  - {name: anchor-y-, body: ground, position: [0.0, -1.0]}

springs:
  - {name: shaft-x+, frame1: anchor-x+, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}
  - {name: shaft-x-, frame1: anchor-x-, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}
  - {name: shaft-y+, frame1: anchor-y+, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}
  - {name: shaft-y-, frame1: anchor-y-, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}

loads:
  - name: unbalance
    frame: disk
    force: [7.2, 0.0, 0.0]    # m e Omega^2 = 1 kg 0.5e-3 m (120 rad/s)^2 [N]
    rotating: {speed: 120.0, phase: 0.0}

contacts:
  - name: rub
    type: circle-in-circle
    frame1: disk
    frame2: ring
    radius1: 0.010
    radius2: 0.011
    friction: planar
    mu: 0.2
    e: 0.0
