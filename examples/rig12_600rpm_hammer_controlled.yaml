# [T 4.2.5, Figs. 4.17, 4.18]: the twin of rig12_600rpm_hammer_uncontrolled.yaml with the ring on
# the active auxiliary bearing (elements/active_bearing.h, docs/active-bearing.md) and the cascade
# at 5 kHz (controller/cascade.h, docs/controller.md). The rotor runs at 600 rpm without contact;
# at 1.0 s a hammer blow on the big disk (500 N for 2 ms, as in the uncontrolled twin) drives it
# into the auxiliary bearing. [T]: the controller switches on just before the first contact,
# "backward whirling" is avoided, the contact force is reduced by 95 % (3200 N uncontrolled), the
# deflection by 40 %, and the ring separates from the rotor after the impact.
# rubsim (rotor/README.md "Controlled rub scenarios"): NOT reproduced. With dry friction the
# rotor locks into rolling backward whirl (r_w -133 = -R/delta0) on the light linkage ring within
# 30 ms of the first impact; at mu = 0.2 control avoids the whirl (partial rub, -95 % mean).
options:
  dt: 2.0e-5               # the linkage's joints and stops; T_c = 2e-4 s is 10 steps
  t_end: 1.6               # 0.6 s (6 revolutions) after the blow
  output_interval: 2.0e-4  # the rig's 5 kHz

rub_scenario:
  rig: 12mm                # [T appendix C]
  speed: {unit: rpm, kind: constant, a: 600}
  ring:
    clearance: 0.3e-3      # [T 3]
  contact: {law: set-valued, friction: planar, mu: 0.5, e: 0.0, edge_planes: false}  # dry [T 4.2.5]
  drive: {k: 5000, d: 2}   # coupling c_K [N m/rad], d_K [N m s/rad] [T 2.68, 2.69]
  excitations:
    - {name: hammer, kind: pulse, at: big-disk, t0: 1.0, force: [500, 0], T: 2.0e-3}
  active_bearing:
    control: cascade
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.15e-3       # activation [T 2.5] [m]
    f_perm: 20             # target contact force [T 2.103] [N]
