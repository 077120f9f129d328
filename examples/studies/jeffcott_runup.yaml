# Run-up and run-down of a Jeffcott rotor through its critical speed inside a rigid clearance
# (the thesis' speeding-up experiment [T 4.1.3] in its simplest form; docs/sweeps.md,
# "Run-up and run-down").
#
# Shaft: steel, 12 mm, 0.5 m between two stiff bearings (pinned: no tilt stiffness), a 2 kg disk
# (radius R = 40 mm) in the middle with an unbalance e = 0.25 mm. Midspan stiffness
# 48 E I / L^3 = 8.2e4 N/m; with the shaft's mass omega_n = 192 rad/s (1837 rpm, `rubsim modal`). Four dampers of 5 N s/m each on
# long arms from ground act on the disk: isotropic external damping d = 10 N s/m, zeta = 0.012,
# and the shaft's torsion is held by a torsion spring at the drive end.
# Ring: fixed, concentric, radial clearance delta = 0.5 mm (eps = e / delta = 0.5), Coulomb
# mu = 0.8, e = 0.
# Speed: 100 -> 500 rad/s in 4 s, then back to 100 rad/s in 4 s.
#
# On the way up the orbit reaches the ring before the critical speed and the rotor runs around
# it in synchronous full annular rub; beyond the fold of the forward full-annular-rub root (at
# eta = Omega / omega_n between 1.5 and 2 for mu = 0.8, eps = 0.5) it jumps off the ring onto the
# free orbit. On the way down the free orbit (amplitude eps eta^2 / |1 - eta^2| delta) touches
# the ring only near eta = 1.4: between the two speeds the rotor is off the ring going down but
# on it going up, the hysteresis `rubsim runup` reports.
#
#   rubsim run examples/studies/jeffcott_runup.yaml -o runup.h5
#   rubsim runup runup.h5 --rub '{disk_frame: jeffcott/node1, ring_frame: ring, contact: rub,
#                                 clearance: 0.5e-3}'
options:
  dt: 5.0e-5
  t_end: 8.0
  output_interval: 2.5e-4
  theta: 0.7   # damps the bearing and higher shaft modes (omega dt > 1) that contact impulses
               # ring at theta = 0.5 (they make the contact chatter); numerical damping of the
               # first mode (theta - 1/2) omega_n dt / 2 = 1e-3, a tenth of zeta

rotor:
  name: jeffcott
  sections:
    - {length: 0.25, outer_diameter: 0.012, n_elements: 1}
    - {length: 0.25, outer_diameter: 0.012, n_elements: 1}
  disks:
    - {z: 0.25, mass: 2.0, J_p: 1.6e-3, J_d: 8.0e-4, eccentricity: 2.5e-4}
  bearings:
    - {node: 0, k: 1.0e8, d: 100, k_phi: 1.0e4, d_phi: 10}
    - {z: 0.5, k: 1.0e8, d: 100}
  speed: {kind: table, t: [0.0, 4.0, 8.0], f: [100.0, 500.0, 100.0]}

frames:
  - {name: ring, body: ground, position: [0.0, 0.0, 0.25]}
  - {name: anchor-x+, body: ground, position: [1.0, 0.0, 0.25]}
  - {name: anchor-x-, body: ground, position: [-1.0, 0.0, 0.25]}
  - {name: anchor-y+, body: ground, position: [0.0, 1.0, 0.25]}
  - {name: anchor-y-, body: ground, position: [0.0, -1.0, 0.25]}

springs:
  - {name: damper-x+, frame1: anchor-x+, frame2: jeffcott/node1, k: 0.0, d: 5.0, l0: 1.0}
  - {name: damper-x-, frame1: anchor-x-, frame2: jeffcott/node1, k: 0.0, d: 5.0, l0: 1.0}
  - {name: damper-y+, frame1: anchor-y+, frame2: jeffcott/node1, k: 0.0, d: 5.0, l0: 1.0}
  - {name: damper-y-, frame1: anchor-y-, frame2: jeffcott/node1, k: 0.0, d: 5.0, l0: 1.0}

contacts:
  - name: rub
    type: circle-in-circle
    frame1: jeffcott/node1
    frame2: ring
    radius1: 0.040
    radius2: 0.0405
    friction: planar
    mu: 0.8
    e: 0.0
