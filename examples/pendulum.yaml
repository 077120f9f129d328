# Pendulum: a revolute joint, a bilateral constraint in the Delassus system ([T 5.10]).
#
# A bob (1 kg, J = 0.01 kg m^2 about its centre) hangs at L = 1 m below a pivot at the origin and is
# released from phi0 = 0.5 rad. Small-angle period 2 pi sqrt(L/g) ~ 2.0 s (a bit longer at 0.5 rad).
# A little viscous joint friction (0.01 N m s) damps the swing slowly.
# Shows: a revolute joint between a body frame and `ground`, a frame placed on a body, joint
# viscous friction, the position correction (S9) keeping the joint drift at round-off
# (links/pivot: g_B; the run summary: largest joint drift).
#
# Geometry: bob centre at (L sin phi0, -L cos phi0) = (0.4794255386, -0.8775825619), turned by
# phi0, so the body point (0, L) lies on the pivot.
options:
  dt: 1.0e-3
  t_end: 5.0
  gravity: [0, -9.81, 0]
  output_interval: 1.0e-2

bodies:
  - name: bob
    type: planar
    mass: 1.0
    inertia: 0.01
    position: [0.4794255386, -0.8775825619]
    angle: 0.5

frames:
  - name: bob-pivot          # the pivot point on the bob, L above its centre (bob frame)
    body: bob
    position: [0.0, 1.0, 0.0]

joints:
  - name: pivot
    type: revolute
    frame1: bob-pivot
    frame2: ground
    viscous: 0.01            # [N m s]
