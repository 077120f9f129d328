# The "12 mm shaft" rotor of the test rig [T 3.1, 3.2, appendix C]: a uniform steel shaft of
# 12 mm diameter on two ball bearings (6000 N/mm mounting [T Table C.2]) carrying the
# magnetic-bearing disk, the big disk and the auxiliary-bearing (contact) disk.
#
# `rig: 12mm` is the preset rotor/rigs.h rig_12mm_shaft(): disk masses and shaft diameter from
# [T Table C.2]; positions, disk diameters and inertias, material and damping chosen; the
# bearing mounting, the big disk's position (18.5 mm beyond C) and diameter (130 mm) calibrated
# on the measured eigenfrequencies of both rigs, here 24, 97 and 231 Hz [T Table 3.2] (choices
# and reasons: docs/rig-parameters.md; the search: rotor/tools/rig_frequency_fit.cpp). The
# preset gives 24.0, 97.0 and 230.4 Hz (`rubsim modal` prints them), within 0.3 %.
#
#   rubsim modal examples/rig12.yaml -o rig12_modal.h5      # frequencies, Campbell, criticals
#   /usr/bin/python3 scripts/plot_campbell.py rig12_modal.h5  # Campbell diagram, mode shapes
#   rubsim run examples/rig12.yaml                           # 0.05 s of free spin (CI example)
#
# The time simulation is short on purpose (tests/app/CMakeLists.txt runs every example): the rotor
# spins at 1500 rpm from rest position with the disks' unbalance (none in the preset), no contact.
options:
  dt: 1.0e-4
  t_end: 0.05
  output_interval: 1.0e-3

rotor:
  name: rotor
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 1500}
