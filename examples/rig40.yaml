# The "40 mm shaft" rotor of the test rig [T 3.1, 3.2, appendix B]: a uniform steel shaft of
# 40 mm diameter on two ball bearings (6000 N/mm mounting [T Table B.2]) carrying the
# magnetic-bearing disk, the big disk and the auxiliary-bearing (contact) disk.
#
# `rig: 40mm` is the preset rotor/rigs.h rig_40mm_shaft(): disk masses and shaft diameter from
# [T Table B.2]; positions, disk diameters and inertias, material and damping chosen, and the
# bearing mounting calibrated on the measured eigenfrequencies of both rigs (choices and reasons:
# docs/rig-parameters.md): the standing rotor gives 108.1 and 369.7 Hz against the measured 110
# and 367 Hz [T Table 3.1], within 1.7 % (`rubsim modal` prints them).
#
#   rubsim modal examples/rig40.yaml -o rig40_modal.h5 --speeds 0:30000:61
#   /usr/bin/python3 scripts/plot_campbell.py rig40_modal.h5
#   rubsim run examples/rig40.yaml                           # 0.05 s run-up (CI example)
#
# The speed is a run-up ramp to 3000 rpm in 0.05 s (the time-function keys of `loads: shape`,
# values in rpm); the time simulation is short on purpose (tests/app/CMakeLists.txt runs every
# example).
options:
  dt: 1.0e-4
  t_end: 0.05
  output_interval: 1.0e-3

rotor:
  name: rotor
  rig: 40mm
  speed: {unit: rpm, kind: ramp, a: 3000, t0: 0.0, T: 0.05}
