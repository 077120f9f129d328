# [T 4.2.5, Figs. 4.17, 4.18]: the twin of rig12_600rpm_hammer_uncontrolled.yaml with the ring on
# the active auxiliary bearing (elements/active_bearing.h, docs/active-bearing.md) and the cascade
# at 5 kHz (elements/cascade.h, docs/controller.md). The rotor runs at 600 rpm without contact;
# at 1.0 s a hammer blow on the big disk drives it into the auxiliary bearing. [T]: the
# controller switches on just before the first contact, "backward whirling" is avoided, the
# contact force is reduced by 95 % (3200 N uncontrolled), the deflection by 40 % (0.5 mm
# uncontrolled: 0.3 mm, the clearance), and the ring separates from the rotor after the impact.
#
# The blow: 135 N for 2 ms (0.27 N s; [T] gives no figure). Free (no ring) the rotor answers
# 3.8 um/N (135 N: 0.51 mm, decaying by 11 % in 0.5 s). The friction impulse of the first impact
# at the gap (mu times the normal impulse m v) leaves the rotor a backward tangential speed
# mu v; it stays inside the gap only if mu sqrt(A^2 - delta0^2) < delta0 (circular speed at the
# wall), i.e. a free amplitude A < delta0 sqrt(1 + 1/mu^2) = 0.67 mm, F < ~176 N. Uncontrolled
# (the ring mounted, the twin at its 1.25e-5 s) the blow gives backward whirl from 120 N (r_w
# -18.6, peak 4.07-4.4 kN, mean 3.43-3.48 kN in the last revolution at 120, 135, 165 N; 100 N:
# no whirl): 135 N is inside the window 120-165 N in which [T]'s result — a catch at the gap
# (deflection 0.3 mm) and no whirl — is possible at all. The uncontrolled twin has the same
# 135 N (r_w -18.6, last revolution peak 4.2 kN, mean 3.47 kN).
#
# Trajectory options (docs/controller.md): target_rate_min 0 (C20a): the ring target never
# turns backward with the orbit; t_free, r_free (C17a): the contact phase ends once the orbit
# has stayed clear of the ring and inside 0.28 mm for 50 ms, the ring returns to the centre and
# the controller to stand-by (latched: switch-on again only at the concentric ring's wall);
# t_release 0.1 s (C17): one revolution, longer than the free orbit's period (~30 ms), so a free
# orbit through the centre does not count as "load gone" (with the default 2 ms, 80 and 100 N
# blows are released and switched on again 96 and 72 times, though without whirl).
# v_target_max 0.02 m/s (C21b): the ring target slews instead of jumping across the bearing when
# the free orbit passes near the centre (phi flips by pi); without it the ring's own swings cause
# most impacts after the first (19 impacts instead of 6; the same 284 N first impact).
# Measured (rubsim run this file --twin the uncontrolled twin's result; dt 2e-5 s; la_N the
# average force over each 5 kHz output row, docs/theory.md (S11a)): rub state "no contact" (16 of
# 20 revolutions, 4 partial rub; compare.py after its 1.004 s split: 16 of 19), 1 activation (1.0042
# s), 6 impacts, peak 284 N at the first impact (28 N after the first revolution), mean 0.11 N to
# 3.0 s (uncontrolled: 4.2 kN peak, 2.7 kN mean: -93 % and -100 %), largest deflection 0.358 mm
# (1.19 delta0, at the first impact; uncontrolled 0.54 mm: -34 %, [T] -40 %), controller off and the
# ring concentric from 2.51 s. Blows of 80, 100 and 150 N (dt 2e-5; 100 and 150 N also 1e-5 before
# (S11a)): no whirl, 1 activation, off by 1.97-2.73 s, peaks 116-309 N; from 165 N (the window's
# edge) rolling backward whirl (r_w -133); the 500 N blow of earlier sessions locks into it within
# 0.1 s. At 50 N (which alone never touches the ring) the cascade switches on at 1.007 s and, the
# ring held at the centre by (C21), waits in the approach phase to the end (the free orbit stays
# above r_release): no contact in 30 revolutions. v_target_max is not used in the synchronous-load
# examples: there it costs the full annular rub (500 rpm: partial rub, 72 N peak in the last
# revolution).
options:
  dt: 2.0e-5               # the linkage's joints and stops; T_c = 2e-4 s is 10 steps
  t_end: 3.0               # 2 s after the blow: release and stand-by (the orbit rings down slowly)
  output_interval: 2.0e-4  # the rig's 5 kHz

rub_scenario:
  rig: 12mm                # [T appendix C]
  speed: {unit: rpm, kind: constant, a: 600}
  ring:
    clearance: 0.3e-3      # [T 3]
  contact: {law: set-valued, friction: planar, mu: 0.5, e: 0.0, edge_planes: false}  # dry [T 4.2.5]
  drive: {k: 5000, d: 2}   # coupling c_K [N m/rad], d_K [N m s/rad] [T 2.68, 2.69]
  excitations:
    - {name: hammer, kind: pulse, at: big-disk, t0: 1.0, force: [135, 0], T: 2.0e-3}
  active_bearing:
    control: cascade
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.15e-3       # activation [T 2.5] [m]
    f_perm: 20             # target contact force [T 2.103] [N]
    target_rate_min: 0     # (C20a) [rad/s]: the target direction never turns backward
    t_free: 0.05           # (C17a) free-orbit release [s]: longer than the free orbit's period
    r_free: 0.28e-3        # (C17a) [m]: the orbit clears the concentric ring by 20 um
    t_release: 0.1         # (C17) [s]: one revolution (see the header)
    v_target_max: 0.02     # (C21b) [m/s]: the ring target slews, it does not jump across the bearing
