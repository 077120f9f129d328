# Test input of scripts_animate (tests/scripts/CMakeLists.txt): the 12 mm rig at 600 rpm with the
# Hunt-Crossley rub contact (elements/regularised.h, a force element: links/rub holds g_N, delta',
# F_N, |F_T|, closed) and a hammer blow at once, so that a short run (--t-end) has the rotor in
# the ring: rubsim animate draws the contact point and force of a regularised contact.
options:
  dt: 1.0e-5               # the contact oscillation resolved (examples/rub_scenarios.cpp "hc")
  t_end: 0.03
  output_interval: 2.0e-4

rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 600}
  ring: {support: mounted, clearance: 0.3e-3}
  contact: {law: hunt-crossley, friction: planar, mu: 0.3, c_c: 1.0e9, alpha: 0.5, v_eps: 2.0e-3}
  excitations:
    - {name: hammer, kind: pulse, at: big-disk, t0: 0.0, force: [400, 0], T: 4.0e-3}
