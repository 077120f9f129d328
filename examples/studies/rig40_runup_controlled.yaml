# [T 4.1.3, Fig. 4.5]: the controlled twin of rig40_runup.yaml: the 40 mm rig sped up from 2080
# to 2350 rpm and back in 6 s with the drive's 3rd speed harmonic on the big disk, the ring on the
# active auxiliary bearing (elements/active_bearing.h) under the cascade at 5 kHz
# (elements/cascade.h). [T]: the controller holds synchronous full annular rub through the
# critical range, the contact force -65 %, and switches off when the range is crossed.
# rubsim: docs/validation.md (the 40 mm rig's control is not reproduced, see there). r_limit is
# 0.29 mm on the raw orbit, as rig40_2233rpm_controlled.yaml had before its 1x filter (session 5;
# the drive's 3x orbit alone is 0.27 mm at 2233 rpm),
# so the cascade switches on only where the orbit is about to touch the ring. Measured against
# rig40_runup.yaml: r_limit 0.15 mm 80 activations, peak 18.5 kN, mean 96 N (-35 %); r_limit
# 0.29 mm 35 activations, peak 10.9 kN, mean 53 N against 152 N (-65 %), partial rub with
# impacts in 80 of 202 revolutions.
# The synchronous orbit filter of rig40_2233rpm_controlled.yaml (orbit_filter: synchronous, two
# sections of 5.5 ms, r_limit 0.06 mm, r_release 0.01 mm) is not used here: without the exciter
# the orbit is the 3x alone, its 1x component (the filter's 13 % leak of the 3x) stays below
# 0.044 mm, and the cascade never switches on (0 activations; partial rub in 88 of 202
# revolutions, peak 1.60 kN, mean 31.8 N against 152 N (-79 %), the ring held concentric by the
# actuator loop throughout; likewise with tau 10 ms and r_limit 0.08 mm, also at dt 1e-5: 83
# revolutions of partial rub, 1.77 kN, 31.5 N). With r_limit 0.03 mm, on that leak: 3 activations,
# mean 187 N (+23 %).
options:
  dt: 2.0e-5               # the linkage; T_c = 2e-4 s is 10 steps
  t_end: 6.0
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: table, t: [0.0, 3.0, 6.0], f: [2080, 2350, 2080]}
  ring: {clearance: 0.3e-3}   # the ring is the active bearing's (below)
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 90, order: 3,
       phase: 0, ramp: 0.5}
  active_bearing:
    control: cascade
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.29e-3       # activation [T 2.5] [m]: above the pre-load 3x orbit
    r_release: 0.1e-3      # release below this [m] (the default; rig40_runup_release.sweep.yaml varies it)
    t_release: 2.0e-3      # ... for this long [s] (the default)
    f_perm: 20             # target contact force [T 2.103] [N]
