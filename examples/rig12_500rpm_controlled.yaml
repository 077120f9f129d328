# [T 4.2.2, Figs. 4.7 (b), 4.8 (b)]: the twin of rig12_500rpm_uncontrolled.yaml with the ring on
# the active auxiliary bearing: the five-body linkage with its two electromagnetic actuators
# (elements/active_bearing.h, docs/active-bearing.md) and the cascade controller at 5 kHz
# (elements/cascade.h, docs/controller.md): activation when the rotor deflection exceeds
# r_limit, synchronisation with the orbit and a soft approach, permanent contact at f_perm.
# [T]: "synchronous full annular rub", the contact force reduced by 96 %, the deflection below
# the gap.
#
# rubsim (rotor/README.md "Controlled rub scenarios", docs/validation.md): synchronous full
# annular rub from the second revolution in contact, 18.5 N mean, 19.4 N peak in the last
# revolution against 2.5 kN mean uncontrolled (-99.2 %; 27.6 N peak after the first revolution;
# 248 N at the catch, its impulse over one 2e-4 s output interval); the rotor deflection 0.298 mm mean, 0.307 mm at most
# over the last 0.1 s (yield compensation (C21a), docs/controller.md; the actuators' current map
# with the [T 2.79] compensation, (C14)).
# `rubsim run` this file with `--twin` naming the uncontrolled twin's result for the reductions.
options:
  dt: 1.0e-4               # converged: mean and peak contact force within 2 % of dt / 4
                           # (docs/benchmarks.md "Convergence of the rig scenarios"); T_c = 2 steps
  t_end: 1.6               # 0.6 s (5 revolutions) after the load
  output_interval: 2.0e-4  # the rig's 5 kHz

rub_scenario:
  rig: 12mm                # [T appendix C]
  speed: {unit: rpm, kind: constant, a: 500}
  ring:
    clearance: 0.3e-3      # [T 3]; the ring is the active bearing's (active_bearing below)
  contact:
    law: set-valued
    friction: planar
    mu: 0.5                # dry, as the uncontrolled twin
    e: 0.0
  drive: {k: 5000, d: 2}   # coupling c_K [N m/rad], d_K [N m s/rad] [T 2.68, 2.69]
  reduction: {method: craig-bampton, bending_modes: 12, torsion_modes: 2}  # as the twin
  excitations:
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 50,
       order: 1, phase: 0, ramp: 0}   # 12 mm magnetic bearing: up to 55 N [T 3.2.2]
  active_bearing:
    control: cascade       # or hold-concentric: the ring held at the centre by the actuators
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]; or pid [T Table 2.3]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    r_limit: 0.15e-3       # activation [T 2.5] [m]
    f_perm: 20             # target contact force [T 2.103] [N]
    model_error: {mass: 0, damping: 0, stiffness: 0, gain: 0}   # the controller's model detuned:
                           # relative errors of M, D, C, k_i,lin (studies/rig12_robustness.sweep.yaml)
    displacement_noise: 0  # eddy-current probes [m] (0: ideal sensors)
    force_noise: 0         # load washers [N]
    latency: 0             # [s]
