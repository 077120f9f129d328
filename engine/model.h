// Model: everything fixed during a run (design section 2). Built by ModelBuilder, validated once,
// immutable afterwards; several Data may share one Model.
//
// Degrees of freedom, per body kind (u is what the laws and the mass matrix act on, q' = T(q) u):
//   planar  rigid body  q = (x, y, phi) [m, m, rad]          u = (vx, vy, omega_z) world    nq = nu = 3
//   spatial rigid body  q = (r, quaternion w x y z) [m, -]   u = (v world, omega body)     nq = 7, nu = 6
//                       r' = v,  p' = 1/2 p (x) (0, omega)  (T(q) of the quaternion)
//   linear  body        q, u of size n: M u' = f - D u - K q (shaft FE, modal models)     nq = nu = n
// The mass matrix of every kind is constant in these coordinates (body-frame angular velocity
// for spatial bodies; the gyroscopic term -omega x I omega is part of h).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "contacts/prox_solver.h"
#include "engine/control.h"
#include "engine/observer.h"
#include "engine/time_function.h"

namespace rubsim {

struct Data;
class Model;

enum class BodyKind { kPlanar, kSpatial, kLinear };

/// A rigid body (planar or spatial) or a linear flexible body.
struct Body {
  std::string name;
  BodyKind kind = BodyKind::kPlanar;
  double m = 0.0;                                     ///< mass [kg] (rigid)
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();        ///< inertia about the COM, body frame [kg m^2];
                                                      ///< planar bodies use I(2,2)
  Eigen::VectorXd q0, u0;                             ///< initial state, sizes nq, nu
  bool gravity = true;                                ///< subject to Options::gravity
  // Linear bodies: M u' = f - (D + Omega G) u - (K + Omega K_c + Omega' N_B) q, constant sparse
  // n x n matrices; the speed terms only when the body spins (a rotor, [T 2.35, 2.39]).
  Eigen::SparseMatrix<double> M_lin, D_lin, K_lin;    ///< [kg], [N s/m], [N/m] (generalised)
  Eigen::VectorXd f_lin;                              ///< constant generalised force [N]
  bool spins = false;                                 ///< prescribed spin Omega(t) below
  TimeFunction spin;                                  ///< Omega(t) [rad/s]
  Eigen::SparseMatrix<double> gyro_lin, Kc_lin, NB_lin;  ///< per unit Omega, Omega, Omega' (may be empty)
  /// Gravity on a linear body: generalised force per unit of Options::gravity, nu x 3 [kg]
  /// (f = gravity_lin g; a shaft's M R with R its rigid translations, a reduced one's T^T M R);
  /// empty: no gravity (ModelBuilder::set_linear_gravity sets it and `gravity`).
  Eigen::MatrixXd gravity_lin;
  /// Linear bodies: the output column label of each q and u entry, "<quantity> [<unit>]"
  /// (a rotor: "node6 u_x [m]", "node6 beta_y [rad]", ...); empty: "q[i] [-]", "u[i] [-]".
  std::vector<std::string> q_labels, u_labels;
  // Layout, set by ModelBuilder::build.
  int q_offset = 0, u_offset = 0, nq = 0, nu = 0;
};

/// A frame attached to a body (or to ground, body = -1): the contours, joints and force elements
/// refer to frames. On a linear body the frame follows the listed DOFs of one node.
struct Frame {
  std::string name;
  int body = -1;                                          ///< -1: ground (inertial)
  Eigen::Vector3d r = Eigen::Vector3d::Zero();            ///< position in the body frame [m]
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();        ///< orientation in the body frame
  std::array<int, 3> translation_dof{{-1, -1, -1}};       ///< linear body: local DOF of x, y, z
  std::array<int, 3> rotation_dof{{-1, -1, -1}};          ///< linear body: small rotations about x, y, z
  bool spinning = false;  ///< adds the body's prescribed spin Omega(t) about this frame's z axis
                          ///< to its angular velocity (explicit time dependence j_R)
};

/// Point-to-point linear spring-damper between two frames: f = k (l - l0) + d l'.
struct SpringDamper {
  std::string name;
  int frame1 = -1, frame2 = -1;
  double k = 0.0;   ///< stiffness [N/m]
  double d = 0.0;   ///< damping [N s/m]
  double l0 = 0.0;  ///< unstretched length [m]
};

/// External force and torque on a frame (world components), shaped by a time function:
///   F(t) = f(t) F0 (fixed direction)   or, when rotating,
///   F(t) = f(t) |F0| (cos(Omega_F t + phase_F), sin(Omega_F t + phase_F), 0)  (rotating load).
struct ExternalLoad {
  std::string name;
  int frame = -1;
  Eigen::Vector3d F0 = Eigen::Vector3d::Zero();   ///< force [N]
  Eigen::Vector3d M0 = Eigen::Vector3d::Zero();   ///< torque [N m]
  TimeFunction shape;
  bool rotating = false;
  double Omega_F = 0.0;   ///< rotation speed of a rotating load [rad/s]
  double phase_F = 0.0;   ///< phase of a rotating load [rad]
};

/// Bilateral constraint kinds between frame 1 and frame 2 (rows in parentheses):
///   kRevolutePlanar  (2) origins coincide in the x-y plane
///   kPrismaticPlanar (2) origin 2 on the x axis of frame 1, no relative rotation about z
///   kFixedPlanar     (3) origins coincide in x-y, no relative rotation about z
///   kSpherical       (3) origins coincide
///   kFixedSpatial    (6) origins coincide, no relative rotation
enum class JointKind { kRevolutePlanar, kPrismaticPlanar, kFixedPlanar, kSpherical, kFixedSpatial };

struct Joint {
  std::string name;
  JointKind kind = JointKind::kRevolutePlanar;
  int frame1 = -1, frame2 = -1;
  double d_viscous = 0.0;   ///< viscous joint friction on the free relative motion [N m s or N s/m]
};

/// Unilateral contact kinds (contour 1 on frame1, contour 2 on frame2), geometry in contacts/geometry.h:
///   kSpherePlane     sphere (radius1 >= 0, 0: point) at frame1 vs plane through frame2 with normal
///                    frame2.R * normal (body frame of frame2)
///   kCircleInCircle  disk (radius1) at frame1 inside ring (radius2 > radius1) at frame2; both in the
///                    plane normal to frame2's z axis
///   kSphereSphere    sphere (radius1) at frame1 against sphere (radius2) at frame2
enum class ContactKind { kSpherePlane, kCircleInCircle, kSphereSphere };
/// Friction directions of a contact: none, planar (one tangent in the plane normal to frame2's
/// z axis), spatial (two tangents; circle-in-circle: circumferential and axial).
enum class FrictionKind { kNone, kPlanar, kSpatial };

struct Contact {
  std::string name;
  ContactKind kind = ContactKind::kSpherePlane;
  int frame1 = -1, frame2 = -1;
  double radius1 = 0.0, radius2 = 0.0;              ///< [m]
  Eigen::Vector3d normal = Eigen::Vector3d::UnitY();  ///< plane normal in frame2 (sphere-plane)
  FrictionKind friction = FrictionKind::kNone;
  double mu = 0.0;   ///< Coulomb coefficient [-]
  double e = 0.0;    ///< Newton restitution [-], 0 <= e <= 1
};

enum class IntegratorKind {
  kMoreauJeanTheta,   ///< default: theta scheme, linear-implicit in the linear bodies
  kMoreauMidpoint,    ///< Moreau's midpoint scheme, explicit h
  kHalfExplicit,      ///< MBSim's half-explicit time stepping: positions first, first order
};
/// Where the Moreau-Jean theta scheme evaluates the explicit smooth forces acting on rigid bodies
/// (springs, loads, joint friction, user force elements): theory (S1a), docs/decisions/0004.
/// Linear bodies, the constraint rows and the laws stay at q_k; the other integrators have their
/// own evaluation point (S1).
enum class ExplicitForcesAt {
  kPredicted,    ///< default: rigid bodies at q_h = q_k + theta dt T(q_k) u_k (theta = 1/2: the
                 ///< Stoermer-Verlet point); a spring's step has det 1 + (1 - 2 theta) (omega dt)^2
  kBeginOfStep,  ///< at q_k, as before decision 0004: det 1 + (1 - theta) (omega dt)^2, a gain
                 ///< of (omega dt)^2 / 2 of the energy per step at theta = 1/2
};
enum class DelassusMethod {
  kSparse,  ///< G from the compliance of each body at its constraint DOFs (default)
  kDense,   ///< G = W^T (Mhat^-1 W) with dense W, one factor solve per column (reference)
};
enum class NonConvergencePolicy {
  kWarn,    ///< keep the last iterate, count the step in the statistics (a diverged solve,
            ///< non-finite La, throws SolverError under every policy)
  kRetry,   ///< retry with the semi-smooth Newton solver (contacts/newton_solver.h, from the
            ///< prox iterate), then warn; the retry allocates (sparse LU)
  kStop,    ///< throw rubsim::SolverError with the statistics
};

/// Integrator, solver and output options (typed, with units).
struct Options {
  double dt = 1e-4;           ///< step [s]
  double t_end = 1.0;         ///< end time [s]
  double t0 = 0.0;            ///< start time [s]
  IntegratorKind integrator = IntegratorKind::kMoreauJeanTheta;
  double theta = 0.5;         ///< theta in [0.5, 1] (Moreau-Jean)
  ExplicitForcesAt explicit_forces_at = ExplicitForcesAt::kPredicted;  ///< Moreau-Jean (S1a)
  double gamma = 1.0;         ///< activation: contact active when g + gamma dt gd_free <= g_tol,
                              ///< gamma in [0, 1]
  double g_tol = 1e-8;        ///< activation tolerance g_tol >= 0 [m]: contacts this close count as
                              ///< closed, so impulses through touching chains (stacks) propagate
  DelassusMethod delassus = DelassusMethod::kSparse;
  ProxOptions prox;
  NonConvergencePolicy policy = NonConvergencePolicy::kWarn;
  /// Path prefix for dumping the contact problems of steps that stay unconverged (after the
  /// policy), in the fclib local layout (contacts/fclib_io.h), e.g. "out/hard-" gives
  /// out/hard-step000123.hdf5; empty: off. At most `max_dumps` files per run.
  std::string dump_unconverged;
  int max_dumps = 10;
  bool position_correction = true;    ///< (S9) project closed contacts and joints onto g >= 0, g_B = 0
  double gap_stabilisation = 1.0;     ///< factor on min(g_N, 0)/dt in the normal law [-], in [0, 1]
  Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< [m/s^2]
  double output_interval = 1e-3;      ///< [s], an integer multiple of dt; 0: no output
  double flush_interval = 0.1;        ///< [s] of simulated time between file flushes
  double refactor_tolerance = 0.05;   ///< refactorise a spinning body's Mhat when Omega changed by
                                      ///< more than this fraction of max(|Omega|, 1 rad/s) [-];
                                      ///< h always uses the exact Omega, the factor only sets how
                                      ///< implicit the speed terms are (docs/decisions/0003)
};

/// User-extensible force element (one level of virtual interface, design: users extend here).
class ForceElement {
 public:
  virtual ~ForceElement() = default;
  virtual std::string name() const = 0;
  /// Adds the element's generalised forces to h (size nu) at the state of `data`.
  /// Must not allocate (it is called inside the step).
  virtual void add_h(const Model& model, const Data& data, Eigen::VectorXd& h) const = 0;
  /// Called once by ModelBuilder::build() with the laid-out model; throws ModelError naming the
  /// element and the quantity (frame indices, parameters).
  virtual void validate(const Model& model) const { (void)model; }
  /// Appends the frames (indices into Model::frames) whose kinematics in Data::frames add_h and
  /// output read, and returns true; the step then evaluates only the frames that something reads
  /// (Model::step_frames). The default returns false: the element may read any frame, so every
  /// frame is evaluated in every step. Called once by ModelBuilder::build().
  virtual bool frames_read(std::vector<int>& frames) const {
    (void)frames;
    return false;
  }
  /// Column labels (after "time") of the element's output series links/<name>; empty: none.
  virtual std::vector<std::string> output_labels() const { return {}; }
  /// Writes output_labels().size() values for the current state (no allocation).
  virtual void output(const Model& model, const Data& data, double* values) const {
    (void)model;
    (void)data;
    (void)values;
  }
};

/// The immutable model. Fields are public for reading; only ModelBuilder writes them.
class Model {
 public:
  std::vector<Body> bodies;
  std::vector<Frame> frames;
  std::vector<SpringDamper> springs;
  std::vector<ExternalLoad> loads;
  std::vector<Joint> joints;
  std::vector<Contact> contacts;
  std::vector<std::shared_ptr<const ForceElement>> force_elements;
  std::vector<Signal> signals;             ///< engine/control.h
  std::vector<Sensor> sensors;
  std::vector<ControllerSlot> controllers;
  std::vector<std::shared_ptr<const Observer>> observers;  ///< engine/observer.h, written by Output
  Options options;
  std::string description;   ///< free text, e.g. the scenario file, stored in the output

  int nq = 0, nu = 0;        ///< total sizes
  // Constraint row layout: joints first, then contacts (normal row, then tangent rows).
  std::vector<int> joint_row, joint_rows;       ///< first row and row count of each joint
  std::vector<int> contact_row, contact_rows;   ///< first row and row count of each contact
  int n_rows = 0;                               ///< total constraint rows (m in docs/theory.md)
  int output_every = 0;                         ///< steps between output rows (0: none)
  /// Some smooth force on a rigid body depends on positions (a spring or a viscous prismatic
  /// joint on it, a load off its COM or a torque on a spatial body, any user force element), so
  /// the theta scheme's predicted evaluation (S1a) changes h; false: gravity and gyroscopic terms
  /// only, (S1a) is skipped. Set by build.
  bool rigid_position_forces = false;
  /// Frames on rigid bodies that joints and contacts use (sorted): after (S1a) only these are
  /// evaluated again at q_k for the rows. Set by build.
  std::vector<int> rigid_row_frames;
  /// Frames the step evaluates (sorted): those on bodies that joints, contacts, springs, loads,
  /// sensors or force elements read (all frames on bodies when a force element does not say
  /// which it reads, ForceElement::frames_read, or a custom sensor exists). Ground frames are
  /// constant and evaluated once by make_data. Set by build (decision 0005).
  std::vector<int> step_frames;

  int find_body(const std::string& name) const;   ///< -1 if absent
  int find_frame(const std::string& name) const;  ///< -1 if absent
  int find_signal(const std::string& name) const; ///< -1 if absent
  int find_sensor(const std::string& name) const; ///< -1 if absent
};

/// Number of constraint rows of a joint kind / a contact's friction kind.
int joint_row_count(JointKind kind);
int friction_row_count(FrictionKind kind);

const char* to_string(BodyKind kind);
const char* to_string(JointKind kind);
const char* to_string(ContactKind kind);
const char* to_string(IntegratorKind kind);
const char* to_string(ExplicitForcesAt at);  ///< "predicted", "begin-of-step"

}  // namespace rubsim
