# A short sweep over an existing scenario: the disk in a ring on its soft mount
# (examples/disk_in_ring.yaml) at two friction coefficients and two restitution coefficients,
# the first 0.4 s of each run. CI runs it (examples/CMakeLists.txt); docs/sweeps.md explains the
# keys.
#
#   rubsim sweep examples/studies/disk_in_ring.sweep.yaml -j 2
#   /usr/bin/python3 scripts/plot_regime_map.py disk_in_ring_sweep/summary.h5 -o map.png
base: ../disk_in_ring.yaml     # relative to this file
combine: grid                  # every combination: 2 x 2 = 4 cases, the last parameter fastest
parameters:
  - name: mu
    values: [0.1, 0.3]
    path: contacts[rub].mu
  - name: e
    range: {start: 0.0, stop: 0.6, count: 2}
    path: contacts[rub].e
  - name: t_end                # one value: shortens every case
    unit: s
    values: [0.4]
    path: options.t_end
rub:
  disk_frame: disk             # rotor centre: the disk body's frame
  ring_frame: ring             # ring centre: the ring body's frame (it moves on its mount)
  contact: rub                 # force la_N and contact flag
  clearance: 0.01              # radius2 - radius1 [m]
  spin: {body: disk}           # the spin angle: the disk's angle phi (the default here)
summary: [final_state, dominant_state, peak_force, mean_force, peak_deflection, whirl_ratio,
          contact_fraction, impacts]
