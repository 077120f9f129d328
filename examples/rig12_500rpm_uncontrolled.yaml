# [T 4.2.2, Figs. 4.7 (a), 4.8 (a); 4.2.1, Fig. 4.6 (a); 5.8, Fig. 5.4 (a)]: the "12 mm shaft" rig
# at 500 rpm, auxiliary bearing without control (fixed mechanically, concentric), no lubrication. At
# t = 1.0 s the magnetic bearing switches on a radial force rotating synchronously with the shaft (a
# suddenly arising unbalance). [T]: "rubbing in the very destructive state of backward whirling. The
# contact force is very high, up to 5000 N" (5500 N in [T 5.8]), the rotor deflection "extraordinary
# high" because the auxiliary bearing yields.
#
# rubsim (docs/rig-parameters.md, "Uncontrolled rub scenarios"; rubsim run prints the rub state
# and writes it to observers/rub_state): partial rub in the first revolution, backward whirl from
# the second at about -22.4 x the spin (187 Hz) with peak contact force about 4.0 kN (mean 3.5 kN in
# the last revolution), deflection 0.52 mm.
#
# The same model as the C++ preset rotor::rub_scenario_spec(kRig12SynchronousLoad500rpm)
# (rotor/model/rub_scenarios.h; every key is written out here so that it can be edited and swept).
options:
  dt: 1.25e-5              # converged: mean and peak contact force within 2 % of dt / 4
                           # (docs/benchmarks.md "Convergence of the rig scenarios"); at 1e-4 the
                           # whirl's mean force is 8.5 % high
  t_end: 1.6               # 0.6 s (5 revolutions) after the load
  output_interval: 2.0e-4  # the rig's 5 kHz: resolves the backward whirl for the rub state

rub_scenario:
  rig: 12mm                # [T appendix C] rotor, calibrated mounting (docs/rig-parameters.md)
  speed: {unit: rpm, kind: constant, a: 500}
  ring:
    support: mounted       # ring on a stiff, damped mount: a 3-DOF linear body
    clearance: 0.3e-3      # [T 3]
    mass: 1.0              # ring 0.69 kg + housing share [kg]
    inertia: 2.3e-3        # [kg m^2]
    k: 1.6e7               # [T 4.2.5]: 0.5 mm deflection at 3200 N with a 0.3 mm gap [N/m]
    d: 5600                # zeta 0.7, calibrated on [T 4.2.5] [N s/m]
    arm: 0.04              # rotational mount stiffness 2 k arm^2 [m]
  contact:
    law: set-valued        # Signorini + Newton + Coulomb
    friction: planar
    mu: 0.5                # dry steel on steel, "no lubrication at all" [T 4.2.1]
    e: 0.0
    edge_planes: false     # true: the disk's edge planes too [T 5.4]
  drive: {k: 5000, d: 2}   # coupling c_K [N m/rad], d_K [N m s/rad] [T 2.68, 2.69]
  reduction:               # Craig-Bampton (rotor/linear_rotor.h (L2)): 5 times cheaper steps, the
    method: craig-bampton  # contact force within 0.05 % of the full FE model (docs/benchmarks.md)
    bending_modes: 12      # fixed-interface modes per plane (12: the rig's frequencies, rotor/README.md)
    torsion_modes: 2
  excitations:
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 50,
       order: 1, phase: 0, ramp: 0}   # 12 mm magnetic bearing: up to 55 N [T 3.2.2]
