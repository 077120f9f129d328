# [T 4.1.2, Fig. 4.4]: the twin of rig40_2235rpm_unbalance_uncontrolled.yaml with the ring on the
# active auxiliary bearing (elements/active_bearing.h) and the cascade at 5 kHz
# (controller/cascade.h): the 40 mm rotor at 2235 rpm, a suddenly arising unbalance (the magnetic
# bearing's 500 N synchronous load) at 1.0 s. [T]: uncontrolled partial rub up to 700 N; the
# controller switches on a few milliseconds after the load and holds synchronous full annular rub,
# the contact force reduced by 87 %.
# rubsim: see docs/validation.md and rotor/README.md "Controlled rub scenarios" (the 40 mm rig's
# control is not reproduced: the drive's 3rd harmonic keeps the rotor near r_limit before the load;
# measured: 38 activations, partial rub with impacts, peak 18 kN against 846 N uncontrolled).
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
    r_limit: 0.15e-3       # activation [T 2.5] [m]
    f_perm: 20             # target contact force [T 2.103] [N]
