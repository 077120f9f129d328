# The controlled 40 mm run-up (rig40_runup_controlled.yaml, [T 4.1.3]; docs/validation.md
# "Speeding-up 2080-2350 rpm") against the release (C17) on the raw orbit: the deflection below
# r_release for t_release. The cases are zipped: the base, two longer holds, and a higher release
# radius.
#
#   rubsim sweep examples/studies/rig40_runup_release.sweep.yaml -j 2     # 4 cases of 6 s, ~20 s
#
# Measured (session 7; the summary from 0.5 s on; the uncontrolled run-up, rig40_runup.yaml,
# peaks at 321 N): the base gives 33 activations, 2683 N peak, 45 N mean; t_release 0.05 s and
# 0.3 s give one activation and are never released, ending in partial rub at 4303 N peak and
# 203 N mean; r_release 0.2 mm gives 39 activations, 889 N peak, 34 N mean.
base: rig40_runup_controlled.yaml
combine: zip
parameters:
  - name: t_release
    unit: s
    values: [2.0e-3, 0.05, 0.3, 2.0e-3]
    path: rub_scenario.active_bearing.t_release
  - name: r_release
    unit: m
    values: [0.1e-3, 0.1e-3, 0.1e-3, 0.2e-3]
    path: rub_scenario.active_bearing.r_release
rub:
  disk_frame: rotor/node15
  ring_frame: active_bearing/ring/M
  contact: rub
  clearance: 0.3e-3
  from: 0.5
