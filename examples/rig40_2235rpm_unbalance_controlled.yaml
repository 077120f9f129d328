# [T 4.1.2, Fig. 4.4]: the twin of rig40_2235rpm_unbalance_uncontrolled.yaml with the ring on the
# active auxiliary bearing (elements/active_bearing.h) and the cascade at 5 kHz
# (elements/cascade.h): the 40 mm rotor at 2235 rpm, a suddenly arising unbalance (the magnetic
# bearing's 500 N synchronous load) at 1.0 s. [T]: uncontrolled partial rub up to 700 N; the
# controller switches on a few milliseconds after the load and holds synchronous full annular rub,
# the contact force reduced by 87 %.
# rubsim: on the raw rotor centre not reproduced: with r_limit = 0.15 mm below the drive's
# 0.20-0.26 mm pre-load 3x orbit 38 activations; with r_limit = 0.29 mm (no activation before
# the load, [T 2.5]) 7 activations, partial rub with impacts, mean 95.3 N against 142 N
# uncontrolled (-33 %), deflection up to 0.32 mm (session 5). Here, as in
# rig40_2233rpm_controlled.yaml (see there, also for how narrow the tuning is), the cascade
# follows the synchronous component of the orbit (C26) (orbit_filter, two sections of 5.5 ms,
# r_limit 0.06 mm on |r_1x|, r_release 0.01 mm) with the compliant contact loop (C9a), real
# poles -10 and -1000 1/s (session 7; -10 / -600 before, partial rub at half the exciter phases,
# see rig40_2233rpm_controlled.yaml). Measured (dt 2e-5, --twin of the uncontrolled file; the
# current map with the [T 2.79] compensation): 1 activation at 1.014 s, synchronous full annular
# rub in 19 of 21 revolutions, permanent contact over the last 0.3 s at 44-292 N (mean 152 N), a
# 978 N catch (la_N the average over each 2e-4 s output row, docs/theory.md (S11a); the
# step-sampled force of session 5 showed 8.6 kN), the mean force after the activation 140 N
# against the twin's 131 N (+7 %; [T] -87 %),
# deflection 0.141 mm mean over the last 0.3 s, 0.198 mm at most after 1.1 s. The regime is [T]'s,
# the force is not: the ring follows the rotor's 3x ripple (docs/validation.md, 2233 rpm).
options:
  dt: 2.0e-5               # the linkage; T_c = 2e-4 s is 10 steps
  t_end: 1.6               # 0.6 s (22 revolutions) after the unbalance
  output_interval: 2.0e-4  # the rig's 5 kHz

rub_scenario:
  case: rig40_2233rpm_uncontrolled          # the preset [T 4.1.1], then:
  speed: {unit: rpm, kind: constant, a: 2235}   # [T 4.1.2]
  active_bearing:
    control: cascade
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    orbit_filter: synchronous   # (C26): activation and target on the 1x component of the orbit
    orbit_filter_tau: 0.0055    # [s] per section (5-6 ms work, see rig40_2233rpm_controlled.yaml)
    orbit_filter_sections: 2
    contact_poles: {a: -505, b: 495, real: true}  # (C9a) in contact: real poles -10, -1000 1/s (a soft, damped ring)
    r_limit: 0.06e-3       # activation [T 2.5] [m]: on |r_1x| (the 3x leaves 0.035 mm of it)
    r_release: 0.01e-3     # [m]: the ring wall may push the 1x down to here (C21)
    f_perm: 20             # target contact force [T 2.103] [N]
