// The actuated linkage of the active auxiliary bearing [T 2.2.2, Fig. 2.3, 2.4, Table A.1] as
// five planar rigid bodies with bilateral joints in the bearing plane (the engine's x-y plane;
// [T]'s y-z plane), two membranes and two electromagnetic actuators (elements/actuator.h).
// Equations as numbered in docs/active-bearing.md:
//
//   layout at the concentric position (x60 = x61 = 0), M0 the ring centre, psi the orientation:
//   (AB8)  A = M0 + R(psi) (-c/2, -h),  B = M0 + R(psi) (c/2, -h),  h = sqrt(b0^2 - c^2/4)
//          |AM0| = |BM0| = b0 [T: A0 = B0 ~ 283 mm],  |AB| = c [T: C = 406.5 mm],
//          alpha0 = angle A M0 B = 2 asin(c / (2 b0)) = 91.8 deg [T: ~90 deg];
//          C0 = A + a0 e60 on the line A M0, a0 = b0 - CM  ([T 2.2.2]: CM ~ b0 - a0)
//   bodies: stator 60 turning about A, armature 60 sliding along it (A to C: a0 + x60),
//           stator 61 turning about B, armature 61 sliding along it (B to M: b0 + x61),
//           the ring fixed to armature 61 and pinned at C to armature 60
//   (AB9)  forward kinematics (closed form): with p = (b0 + x61, 0) + c_M (C - M in the frame of
//          actuator 61), D = B - A, the loop |D + R(theta61) p| = a0 + x60 gives
//          cos(theta61 + arg p - arg D) = ((a0 + x60)^2 - c^2 - |p|^2) / (2 c |p|)   (law of
//          cosines, as [T 2.54, 2.56]); M = B + (b0 + x61) e(theta61), C = B + R(theta61) p,
//          e60 = (C - A) / (a0 + x60)
//   (AB10) inverse kinematics: x61 = |M - B| - b0, theta61 = arg(M - B),
//          C = M + R(theta61) c_M, x60 = |C - A| - a0
//   (AB11) linearisation at the concentric position [T 2.67]: u = N q' with N from
//          [W_B^T; E^T] N = [0; I] (W_B the engine's joint rows, E the actuator rates),
//          M_AB = N^T M N,  D_AB = -N^T dh/du N,  C_AB = -d(N^T h)/dq,  J = J_T,M N
//
// Everything the controller's model (controller/bearing_model.h) holds is computed by
// bearing_model() from a model built by add_active_bearing(): plant and controller model come
// from the same element definitions.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>

#include "controller/bearing_model.h"
#include "elements/actuator.h"
#include "engine/data.h"
#include "engine/model_builder.h"

namespace rubsim {

/// Geometry, inertia, stiffness and friction of the linkage. [T] gives b0 (A0 = B0), c and alpha0
/// (Table A.1); everything else is chosen (docs/active-bearing.md, "Chosen parameters").
struct ActiveBearingParameters {
  std::string name = "active_bearing";  ///< prefix of every element name ("<name>/ring", ...)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< ring centre M0 at x = 0 (world x, y) [m]
  /// psi: rotation of the layout about z [rad]; 0: A and B below M0 (-y), A at -x.
  double orientation = 0.0;
  double b0 = 0.283;          ///< |AM0| = |BM0| [m] [T Table A.1]
  double c = 0.4065;          ///< |AB| [m] [T Table A.1]
  double CM = 0.07;           ///< |C M0| = b0 - a0 [m] (chosen: outside the ring's bore)
  double s_B0 = 0.06;         ///< joint A (B) to the stator's centre of gravity [m] [T s_B0]
  double s_T0 = 0.15;         ///< joint A (B) to the armature's centre of gravity at x = 0 [m]
  double m_ActB = 3.0;        ///< stator mass [kg] [T m_ActB]
  double I_ActB = 0.012;      ///< stator inertia about its centre of gravity [kg m^2]
  double m_ActT = 0.8;        ///< armature mass [kg] [T m_ActT]
  double I_ActT = 0.004;      ///< armature inertia about its centre of gravity [kg m^2]
  double m_AuxB = 1.2;        ///< ring (auxiliary bearing) mass [kg] [T m_AuxB]
  double I_AuxB = 0.003;      ///< ring inertia about its centre of gravity [kg m^2]
  /// Ring centre of gravity relative to M in the ring's frame (x along actuator 61 towards M,
  /// y = e_z x x) [m] [T s_x*, s_y*]: 10 mm towards C (the arm carrying the pin).
  Eigen::Vector2d s_AuxB = Eigen::Vector2d(0.0, 0.01);
  double c60 = 3.0e5;         ///< membrane stiffness of actuator 60 along its axis [N/m]
  double c61 = 3.0e5;         ///< membrane stiffness of actuator 61 [N/m]
  double d_membrane = 0.0;    ///< membrane damping along each axis [N s/m]
  double d_A = 2.0;           ///< viscous friction of the ground joints A and B (d_A = d_B) [N m s]
  double d_C = 1.0;           ///< viscous friction of the pin C [N m s]
  ActuatorParameters actuator;  ///< both actuators (same type)
  bool actuators = true;      ///< add the two Actuator force elements (false: membranes only)
  bool stroke_stops = true;   ///< unilateral stops (frictionless contacts) at x = +-x_max
  double e_stop = 0.0;        ///< Newton restitution of the stops [-]
  Eigen::Vector2d x_initial = Eigen::Vector2d::Zero();  ///< initial (x60, x61) [m]
  Eigen::Vector2d v_initial = Eigen::Vector2d::Zero();  ///< initial (x60', x61') [m/s]
  /// Current commands (the signals' values before the first controller sample) [A].
  Eigen::Vector2d i_initial = Eigen::Vector2d::Zero();
};

/// Indices of what add_active_bearing created (bodies, frames, joints, springs, contacts into the
/// Model's arrays; signals into Model::signals; actuators into Model::force_elements).
struct ActiveBearing {
  int stator60 = -1, armature60 = -1, stator61 = -1, armature61 = -1, ring = -1;  ///< bodies
  /// On the ring at its centre M, z normal to the bearing plane (for the rotor-ring contact).
  int ring_frame = -1;
  std::array<int, 2> stator_frame{{-1, -1}};    ///< on the stators at A, B; x along the actuator
  std::array<int, 2> armature_frame{{-1, -1}};  ///< the armatures' centres of gravity (on the axes)
  int joint_A = -1, joint_B = -1, joint_C = -1, joint_ring = -1;  ///< revolute A, B, C; fixed ring
  std::array<int, 2> guide{{-1, -1}};           ///< prismatic joints of actuators 60, 61
  std::array<int, 2> membrane{{-1, -1}};        ///< spring-dampers along the axes
  std::array<int, 2> current{{-1, -1}};         ///< current-command signals of 60, 61 [A]
  std::array<int, 2> actuator{{-1, -1}};        ///< force elements (-1: actuators off)
  std::array<int, 4> stop{{-1, -1, -1, -1}};    ///< contacts 60+, 60-, 61+, 61- (-1: stops off)
  double s0 = 0.0;                              ///< stator frame to armature frame at x = 0 [m]
};

/// The layout (AB8) at the concentric position, world coordinates.
struct LinkageGeometry {
  Eigen::Vector2d A, B, M0, C0;   ///< [m]
  double a0 = 0.0, b0 = 0.0, c = 0.0;
  double theta60 = 0.0, theta61 = 0.0;   ///< angles of the actuator axes (towards the ring) [rad]
  double alpha0 = 0.0;                   ///< angle A M0 B [rad]
  Eigen::Vector2d c_M;                   ///< C - M in the frame of actuator 61 [m]
};

/// Poses (x, y, phi) of the five bodies [m, m, rad] and the points M, C for given (x60, x61);
/// phi is the angle of the actuator axis (the ring turns with armature 61).
struct LinkagePose {
  Eigen::Vector3d stator60, armature60, stator61, armature61, ring;
  Eigen::Vector2d M, C;
};

/// Throws ModelError "active bearing '<name>': <quantity> ..." for inadmissible parameters.
void validate(const ActiveBearingParameters& p);
/// (AB8). Throws ModelError for inadmissible parameters.
LinkageGeometry linkage_geometry(const ActiveBearingParameters& p);
/// (AB9) body poses for actuator coordinates x = (x60, x61) [m]; throws ModelError when the loop
/// cannot be closed at x.
LinkagePose linkage_pose(const ActiveBearingParameters& p, const Eigen::Vector2d& x);
/// (AB9) ring centre relative to M0 (world x, y) [m] for x = (x60, x61) [m].
Eigen::Vector2d forward_kinematics(const ActiveBearingParameters& p, const Eigen::Vector2d& x);
/// (AB10) actuator coordinates (x60, x61) [m] for the ring centre r relative to M0 [m].
Eigen::Vector2d inverse_kinematics(const ActiveBearingParameters& p, const Eigen::Vector2d& r);

/// Adds the linkage to the builder: 5 planar bodies (initial state from x_initial, v_initial by
/// (AB9)), 6 joints (13 bilateral rows), 2 membranes, 2 current-command signals, 2 actuators and
/// 4 stroke stops when enabled. The rotor-ring contact, sensors and controllers are the caller's.
/// Throws ModelError naming the bearing and the quantity.
ActiveBearing add_active_bearing(ModelBuilder& b, const ActiveBearingParameters& p);

/// Actuator coordinates (x60, x61) [m] at data.q (computed from q, not from data.frames).
Eigen::Vector2d actuator_coordinates(const Model& model, const Data& data, const ActiveBearing& ab);
/// Ring centre M (world x, y) [m] at data.q.
Eigen::Vector2d ring_centre(const Model& model, const Data& data, const ActiveBearing& ab);

/// (AB11) The controller's model of the linkage [T 2.67]: M_AB, D_AB, C_AB (membranes and joint
/// friction; the actuators' negative stiffness k_x is not in C, it is part of the actuator force
/// that the current map (AB5) delivers), J = dr_M/dq, forward and inverse kinematics (AB9, AB10),
/// k_i,lin, i_max and the stroke, all computed from a model built by add_active_bearing with these
/// parameters (with `gravity` [m/s^2] acting on the linkage, which adds its geometric stiffness).
control::BearingModel bearing_model(const ActiveBearingParameters& p,
                                    const Eigen::Vector3d& gravity = Eigen::Vector3d::Zero());

}  // namespace rubsim
