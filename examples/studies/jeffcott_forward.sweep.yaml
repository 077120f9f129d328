# Regime map of the Jeffcott rotor in a rigid clearance, started in forward contact whirl:
# speed Omega x friction mu (docs/sweeps.md). Base: jeffcott_ring.yaml (omega_n = 100 rad/s,
# zeta = 0.05, delta = 1 mm, eps = e / delta = 0.5, R = 10 mm).
#
# Every case starts at (delta, 0) whirling forward at Omega (velocity delta Omega) with the
# unbalance force m e Omega^2 turning with the spin. Where the forward full-annular-rub equation
# (1 + mu^2) n^2 + 2 [(1 - eta^2) + 2 mu zeta eta] n + (1 - eta^2)^2 + (2 zeta eta)^2
#   - eps^2 eta^4 = 0,  n = N / (k delta), eta = Omega / omega_n
# has a root n > 0 with cos(theta) + mu sin(theta) > 0 (stable), the rotor settles into
# synchronous full annular rub at that N; with no root (eta = 0.8: the free orbit lies inside
# the clearance; eta = 2, mu = 0.8) it cannot stay in forward contact.
#
#   rubsim sweep examples/studies/jeffcott_forward.sweep.yaml -j 2
#   /usr/bin/python3 scripts/plot_regime_map.py jeffcott_forward_sweep/summary.h5 -o map.png
base: jeffcott_ring.yaml
combine: grid
parameters:
  - name: Omega
    unit: rad/s
    values: [80, 120, 200]
    set:
      - bodies[disk].velocity[2]                                # spin [rad/s]
      - {path: "bodies[disk].velocity[1]", scale: 1.0e-3}         # whirl velocity delta Omega [m/s]
      - loads[unbalance].rotating.speed                         # the unbalance turns with the spin
      - {path: "loads[unbalance].force[0]", scale: 5.0e-4, power: 2}   # m e Omega^2 [N]
  - name: mu
    values: [0.1, 0.4, 0.8]
    path: contacts[rub].mu
rub:
  disk_frame: disk
  ring_frame: ring
  contact: rub
  clearance: 1.0e-3
  from: 0.5          # classify after the start's transient [s]
