# The catch of the 40 mm rig at its 3x-critical speed (rig40_resonance_controlled.yaml, docs/
# validation.md "Synchronous rotating load, 2233 rpm") against the approach speed v_pmax = A of
# [T 2.102]. The ring closes in on an orbit that still carries the drive's 3x resonance; a
# slower approach softens the first impacts, a faster one hardens them, and the steady rub does
# not change.
#
#   rubsim sweep examples/studies/rig40_resonance_catch.sweep.yaml -j 2     # 4 cases, ~5 s
#
# Measured (session 7): peak force 991 / 1140 / 1215 / 1621 N at A = 1 / 2 / 5 / 10 mm/s. In
# every case synchronous full annular rub at the end, with the last revolution at 38.1 N mean.
# The uncontrolled twin's first impact is 517 N.
base: rig40_resonance_controlled.yaml
parameters:
  - name: A
    unit: m/s
    values: [1.0e-3, 2.0e-3, 5.0e-3, 10.0e-3]
    path: rub_scenario.active_bearing.A
rub:
  disk_frame: rotor/node15
  ring_frame: active_bearing/ring/M
  contact: rub
  clearance: 0.3e-3
  from: 1.0
