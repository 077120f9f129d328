# Bouncing ball: Newton's impact law with restitution e (design section 4, [T 5.11]).
#
# A ball (planar rigid body, radius R = 0.1 m) is dropped from a height h0 = 1 m (its lowest point
# above the floor) onto the floor y = 0. Each impact reverses the normal velocity times e, so the
# k-th apex is e^(2k) h0: 0.64 m, 0.41 m, 0.26 m, ... (tests/physics/test_bouncing_ball.cpp,
# tests/app/test_scenario.cpp check the first one against this file).
# Shows: a sphere-plane contact against `ground`, restitution e, gravity, the event-free
# Moreau-Jean scheme resolving each impact within one step.
#
#   rubsim run examples/bouncing_ball.yaml
#   -> bouncing_ball.h5: objects/ball (x, y, phi, vx, vy, omega), links/ball-floor (g_N, La_N, ...)
options:
  dt: 1.0e-4              # step [s]: the impact is resolved within one step
  t_end: 3.0              # [s]: five bounces
  gravity: [0, -9.81, 0]  # [m/s^2]
  output_interval: 1.0e-3 # one row per 10 steps [s]

bodies:
  - name: ball
    type: planar
    mass: 1.0             # [kg]
    inertia: 0.004        # 2/5 m R^2 [kg m^2]
    position: [0.0, 1.1]  # centre at h0 + R [m]

contacts:
  - name: ball-floor
    type: sphere-plane
    frame1: ball          # the ball's own frame, at its centre
    frame2: ground        # the world frame: the floor is the plane through the origin ...
    normal: [0, 1, 0]     # ... with normal +y (in frame2)
    radius1: 0.1          # ball radius R [m]
    e: 0.8                # restitution [-]
