# Blocks on an incline: Coulomb friction, stick and slip (design section 4, [T 5.12]).
#
# Two equal blocks (2a x 2c = 0.2 m x 0.1 m, 2 kg) rest on a plane inclined by alpha = 30 deg,
# each touching it with two corner points. A block sticks while mu >= tan(alpha) = 0.577 and
# slides otherwise, with acceleration g (sin(alpha) - mu cos(alpha)):
#   block `sticky`   mu = 0.7: stays at rest (La_T inside the friction interval)
#   block `slippery` mu = 0.4: slides, a = 1.506 m/s^2, 0.75 m after 1 s
# Shows: planar friction (one tangent per contact), two point contacts per body, frames rotated
# about z by an angle, contact frames placed on a body.
#
# Geometry (YAML has no arithmetic, so the numbers are written out):
#   down-slope s = (cos 30, -sin 30) = (0.8660254, -0.5), normal n = (0.5, 0.8660254)
#   block centre = c n + d s, c = 0.05 m; `sticky` at d = 0, `slippery` at d = 0.5 m.
options:
  dt: 1.0e-3
  t_end: 1.0
  gravity: [0, -9.81, 0]
  output_interval: 1.0e-2

bodies:
  - name: sticky
    type: planar
    mass: 2.0
    inertia: 0.00833333333     # m (4a^2 + 4c^2) / 12 [kg m^2]
    position: [0.025, 0.0433012702]
    angle: -0.523598775598     # -30 deg [rad]
  - name: slippery
    type: planar
    mass: 2.0
    inertia: 0.00833333333
    position: [0.4580127019, -0.2066987298]
    angle: -0.523598775598

frames:
  - name: slope                # the inclined plane: the world frame turned by -30 deg about z
    body: ground
    orientation: -0.523598775598
  - {name: sticky-left,    body: sticky,   position: [-0.1, -0.05]}
  - {name: sticky-right,   body: sticky,   position: [0.1, -0.05]}
  - {name: slippery-left,  body: slippery, position: [-0.1, -0.05]}
  - {name: slippery-right, body: slippery, position: [0.1, -0.05]}

contacts:
  # Point contacts (radius1 0) of the corners with the plane y' = 0 of `slope`.
  - {name: sticky-left,    type: sphere-plane, frame1: sticky-left,    frame2: slope, friction: planar, mu: 0.7}
  - {name: sticky-right,   type: sphere-plane, frame1: sticky-right,   frame2: slope, friction: planar, mu: 0.7}
  - {name: slippery-left,  type: sphere-plane, frame1: slippery-left,  frame2: slope, friction: planar, mu: 0.4}
  - {name: slippery-right, type: sphere-plane, frame1: slippery-right, frame2: slope, friction: planar, mu: 0.4}
