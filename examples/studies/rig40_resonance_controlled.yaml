# The controlled twin of rig40_resonance_uncontrolled.yaml (see there): the 40 mm rig at the
# model's 3x-critical speed, the ring on the active auxiliary bearing under the cascade at 5 kHz
# with [T Table 2.4]'s poles -270 +- 50j in every phase (no compliant contact loop) and the
# synchronous orbit filter (C26) as in rig40_2233rpm_controlled.yaml.
# Measured (`rubsim run ... --twin` the uncontrolled study's result): 1 activation at 1.011 s,
# synchronous full annular rub in the last 16 of 21 revolutions; over the last 0.3 s permanent
# contact at 23-56 N (mean 38 N) and the deflection 0.075 mm mean, 0.099 mm at most: [T 4.1.1]'s
# "between 20 N and 120 N", "below 0.16 mm". The permanent contact adds the linkage's mass to the
# rotor at the contact disk and detunes the resonance ([T 1]: "a shift of the resonant
# frequencies of a rubbing rotor running at a critical speed"), so the 3x ripple that costs
# rig40_2233rpm_controlled.yaml its +-79-98 N is gone. Not reproduced here: the catch (impacts
# to 1.2 kN in the first 0.1 s, while the ring closes in on the still-large 3x orbit; the ring
# yields under them and the deflection reaches 0.37 mm once, at 1.01 s), and the
# twin's steady level (its impacts detune the resonance too); docs/validation.md.
options:
  dt: 2.0e-5               # the linkage; T_c = 2e-4 s is 10 steps
  t_end: 1.6
  output_interval: 2.0e-4

rub_scenario:
  rig: 40mm                # [T appendix B]
  speed: {unit: rpm, kind: constant, a: 2174}
  ring: {clearance: 0.3e-3}   # [T 3]; the ring is the active bearing's (below)
  contact: {law: set-valued, friction: planar, mu: 0.2, e: 0.0, edge_planes: false}
  drive: {k: 5000, d: 2}
  excitations:
    - {name: drive 3rd order, kind: synchronous-load, at: big-disk, t0: 0.0, force: 12, order: 3,
       phase: 0, ramp: 0}
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 500,
       order: 1, phase: 0, ramp: 0}   # the 40 mm magnetic bearing's maximum [T 3.1.3]
  active_bearing:
    control: cascade       # or hold-concentric: the ring held at the centre by the actuators
    law: feedback-linearisation   # poles -270 +- 50j [T Table 2.4]; or pid [T Table 2.3]
    T_c: 2.0e-4            # 5 kHz [T 3.4]
    orbit_filter: synchronous   # (C26): activation and target on the 1x component of the orbit
    orbit_filter_tau: 0.0055    # [s] per section (5-6 ms work, see the header)
    orbit_filter_sections: 2
    r_limit: 0.06e-3       # activation [T 2.5] [m]: on |r_1x| (the 3x leaves 0.035 mm of it)
    r_release: 0.01e-3     # [m]: the ring wall may push the 1x down to here (C21)
    A: 5.0e-3              # approach speed v_pmax [T 2.102] [m/s] (the default; rig40_resonance_catch.sweep.yaml varies it)
    f_perm: 20             # target contact force [T 2.103] [N]
    displacement_noise: 0  # eddy-current probes [m] (0: ideal sensors)
    force_noise: 0         # load washers [N]
    latency: 0             # [s]
