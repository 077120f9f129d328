# A 16-case sweep (4 speeds x 4 friction coefficients) of the Jeffcott rotor from forward contact
# whirl, 5 s each (100000 steps of 5e-5 s): the benchmark of `rubsim sweep -j 2` against `-j 1`
# (docs/benchmarks.md, "Parameter sweeps").
base: jeffcott_ring.yaml
parameters:
  - name: Omega
    unit: rad/s
    values: [80, 120, 160, 200]
    set:
      - bodies[disk].velocity[2]
      - {path: "bodies[disk].velocity[1]", scale: 1.0e-3}
      - loads[unbalance].rotating.speed
      - {path: "loads[unbalance].force[0]", scale: 5.0e-4, power: 2}
  - name: mu
    values: [0.1, 0.3, 0.5, 0.8]
    path: contacts[rub].mu
  - name: t_end
    unit: s
    values: [5.0]
    path: options.t_end
rub: {disk_frame: disk, ring_frame: ring, contact: rub, clearance: 1.0e-3, from: 0.5}
