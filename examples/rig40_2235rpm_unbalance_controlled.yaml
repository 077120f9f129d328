# [T 4.1.2, Fig. 4.4]: the twin of rig40_2235rpm_unbalance_uncontrolled.yaml with the ring on the
# active auxiliary bearing (elements/active_bearing.h) and the cascade at 5 kHz
# (controller/cascade.h): the 40 mm rotor at 2235 rpm, a suddenly arising unbalance (the magnetic
# bearing's 500 N synchronous load) at 1.0 s. [T]: uncontrolled partial rub up to 700 N; the
# controller switches on a few milliseconds after the load and holds synchronous full annular rub,
# the contact force reduced by 87 %.
# rubsim: NOT reproduced (see rig40_2233rpm_controlled.yaml). With r_limit = 0.15 mm below the
# drive's 0.25-0.27 mm pre-load 3x orbit: 38 activations, peak 18.3 kN against 846 N. With
# r_limit = 0.29 mm (no activation before the load, [T 2.5]): 7 activations, partial rub with
# impacts, peak 8.69 kN, mean 95.3 N against 142 N uncontrolled (-33 %), deflection up to 0.32 mm.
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
    r_limit: 0.29e-3       # activation [T 2.5] [m]: above the 0.267 mm pre-load 3x orbit
    f_perm: 20             # target contact force [T 2.103] [N]
