# [T 4.1.2, Fig. 4.4 (a)]: the "40 mm shaft" rig at a constant 2235 rpm, auxiliary bearing without
# control (held concentric by the actuators in a stiff, well-damped mode [T 4.1]). At t = 1.0 s
# the magnetic bearing applies a suddenly arising radial force rotating synchronously with the
# shaft: "a suddenly arising unbalance is simulated". [T]: "a state of partial rub with a high
# contact force up to 700 N"; with control "reduced by 87 percent" [T 4.1.2, Fig. 4.4 (b)].
#
# The model is the preset of rig40_2233rpm_uncontrolled.yaml [T 4.1.1] at 2235 rpm: 2235 rpm is
# in the same critical range, where the 3rd order of the drive's excitation meets the first
# bending mode [T 3.1.2] and the 500 N magnetic bearing alone cannot make the rotor rub
# [T 3.1.2]. The preset holds the ring on its mount, the 3rd-order drive load at the big disk
# from t = 0 and the magnetic bearing's 500 N synchronous load from t_load = 1.0 s, which is
# [T 4.1.2]'s sudden unbalance (an `unbalance` excitation of m e = 500 N / Omega^2 = 9.13e-3 kg m
# at the magnetic-bearing disk would give the same force at this constant speed); taking the
# preset keeps this case on the 2233 rpm case's calibration (docs/rig-parameters.md). So in
# rubsim the two cases differ only by the 2 rpm; docs/validation.md, row "sudden unbalance,
# 2235 rpm", gives the numbers.
options:
  dt: 1.0e-4               # half the rig's 5 kHz sample period [T 3.4]
  t_end: 1.6               # 0.6 s (22 revolutions) after the unbalance
  output_interval: 2.0e-4  # the rig's 5 kHz: resolves the whirl for the rub state

rub_scenario:
  case: rig40_2233rpm_uncontrolled          # the preset [T 4.1.1], then:
  speed: {unit: rpm, kind: constant, a: 2235}   # [T 4.1.2]
