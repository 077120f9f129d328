# [T 4.1.1, Figs. 4.1-4.3]: the twin of rig40_2233rpm_uncontrolled.yaml with the ring on the
# active auxiliary bearing and the cascade at 5 kHz: the 40 mm rotor at 2233 rpm, its first
# eigenfrequency met by the drive's 3rd speed harmonic, a synchronous load of 500 N arising at
# 1.0 s. [T]: uncontrolled partial rub up to 600 N, deflection about 0.3 mm; controlled,
# synchronous full annular rub with 20-120 N and the deflection below 0.16 mm.
# Measured results: rotor/README.md "Controlled rub scenarios" and docs/validation.md.
# rubsim: on the raw rotor centre NOT reproduced. The drive's 3rd-order load drives a free 3x
# orbit before the exciter (0.5-1.0 s) whose largest radius per revolution is 0.21-0.27 mm; the
# exciter's 1x response under the load is only about 0.1 mm. On the raw rotor centre the cascade (a
# synchronous tracker behind a ~43 Hz actuator loop) chases the 3x (peaks of session 5, before
# (S11a): one step's La / dt): with r_limit = 0.15 mm 53 activations, 14.7 kN peak; with r_limit =
# 0.29 mm (above the 3x orbit) 8 activations, partial rub with impacts, peak 7.96 kN, mean 87.9 N
# against 122 N (-28 %), deflection up to 0.32 mm, no contact at the end. Here the cascade follows
# the synchronous (1x) component of the orbit, (C26) of docs/controller.md (orbit_filter, two
# sections of 5.5 ms): the 3x leaves |r_1x| at 0.035 mm at most before the load, so r_limit is set
# to 0.06 mm, below the 1x response (0.15 mm is never reached: no activation; 0.1 mm switches on at
# 1.032 s, 17 ms later, with the same steady rub and a 1216 N catch), and the ring wall may push the
# 1x down to r_release = 0.01 mm. Measured (dt 2e-5, --twin of the uncontrolled file; the current
# map with the [T 2.79] compensation, (C14)); in contact the actuator loop is the compliant one of
# (C9a) (contact_poles: real poles -10 and -1000 1/s, a soft, damped ring): 1 activation at 1.015 s,
# synchronous full annular rub in 18 of 21 revolutions, permanent contact over the last 0.3 s at
# 43-295 N (mean 152 N; the last revolution 295 N peak against the twin's 464 N), the catch 1562 N
# (la_N averaged over each 2e-4 s output row, (S11a); 0.95-2.0 kN over 2225-2241 rpm), the mean
# after 1 s 136 N against the twin's 121 N (+13 %: the ring has to follow the rotor's 3x ripple of
# +-0.064 mm, +-79-98 N of its inertia, docs/validation.md; [T] 20-120 N, -80 %), the deflection
# 0.143 mm mean over the last 0.3 s, 0.201 mm at most after 1.1 s ([T]: below 0.16 mm). The same at
# dt 1e-5 (the last revolution 294.5 against 294.8 N). Robust in the exciter's phase and the speed:
# synchronous full annular rub at the end, 18-20 of 21 revolutions, at every phase 0, 0.5, ..., 5.5
# rad and at every speed 2225, 2227, ..., 2241 rpm. Until session 7 the fast pole was -600 1/s:
# 25-305 N, and partial rub at 1.0, 1.5, 3.0, 3.5, 5.0 and 5.5 rad (docs/validation.md). With the
# stiff loop of [T Table 2.4] in contact as well the rub stays partial (contact 50 % of the last
# revolution, -40 % mean); docs/controller.md (C9a), (C26) has the scans (filter tau, poles).
options:
  dt: 2.0e-5               # the linkage; T_c = 2e-4 s is 10 steps
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: constant, a: 2233}
  ring: {clearance: 0.3e-3}   # [T 3]; the ring is the active bearing's (below)
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 90, order: 3,
       phase: 0, ramp: 0.5}
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 500,
       order: 1, phase: 0, ramp: 0}   # the 40 mm magnetic bearing's maximum [T 3.1.3]
  active_bearing:
    control: cascade       # or hold-concentric: the ring held at the centre by the actuators
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]; or pid [T Table 2.3]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    orbit_filter: synchronous   # (C26): activation and target on the 1x component of the orbit
    orbit_filter_tau: 0.0055    # [s] per section (5-6 ms work, see the header)
    orbit_filter_sections: 2
    contact_poles: {a: -505, b: 495, real: true}  # (C9a) in contact: real poles -10, -1000 1/s (a soft, damped ring)
    r_limit: 0.06e-3       # activation [T 2.5] [m]: on |r_1x| (the 3x leaves 0.035 mm of it)
    r_release: 0.01e-3     # [m]: the ring wall may push the 1x down to here (C21)
    f_perm: 20             # target contact force [T 2.103] [N]
    displacement_noise: 0  # eddy-current probes [m] (0: ideal sensors)
    force_noise: 0         # load washers [N]
    latency: 0             # [s]
