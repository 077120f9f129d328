# Regime map of the Jeffcott rotor in a rigid clearance, started in backward contact whirl:
# spin Omega x friction mu, no unbalance (docs/sweeps.md). Base: jeffcott_ring.yaml
# (omega_n = 100 rad/s, zeta = 0.05, delta = 1 mm, R = 10 mm).
#
# Every case starts at (delta, 0) whirling backward at the rolling speed omega_w = Omega R / delta
# (velocity -R Omega). Dry-friction backward whirl holds when friction can carry the damping,
# mu N >= d omega_w delta with N = (m omega_w^2 - k) delta, i.e. above
#   omega* = omega_n [zeta / mu + sqrt(1 + (zeta / mu)^2)]
# (omega* = 161.8, 128.1, 113.3 rad/s for mu = 0.1, 0.2, 0.4: spin 16.2, 12.8, 11.3 rad/s): there
# the rotor rolls on the ring, whirl ratio -R / delta = -10, N = (m omega_w^2 - k) delta; below it
# slips, the whirl decays and the rotor leaves the ring.
#
#   rubsim sweep examples/studies/jeffcott_backward.sweep.yaml -j 2
base: jeffcott_ring.yaml
combine: grid
parameters:
  - name: Omega
    unit: rad/s
    values: [8, 14, 20]
    set:
      - bodies[disk].velocity[2]                                # spin [rad/s]
      - {path: "bodies[disk].velocity[1]", scale: -1.0e-2}        # whirl velocity -R Omega [m/s]
  - name: mu
    values: [0.1, 0.2, 0.4]
    path: contacts[rub].mu
  - name: unbalance
    unit: N
    values: [0]
    path: loads[unbalance].force[0]
  - name: t_end
    unit: s
    values: [3.0]
    path: options.t_end
rub:
  disk_frame: disk
  ring_frame: ring
  contact: rub
  clearance: 1.0e-3
  from: 0.5
