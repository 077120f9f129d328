// Peer cross-check with Siconos (issue 6) and the speed comparison against it (issue 7 target 2):
// the same models, with the same parameters, built once with rubsim's ModelBuilder API
// (rubsim_side.cpp) and once with Siconos' C++ API (siconos_side.cpp), both advanced by
// Moreau-Jean theta = 0.5 at the same step with a Gauss-Seidel friction solver at the same
// tolerance, and recorded step by step in the same Trajectory.
//
// Models (planar; SI units; gravity g = 9.81 m/s^2 along -y where it acts):
//   (C1) bouncing ball: disk of mass m, radius R, J = 2/5 m R^2, dropped from height h0 (centre
//        at h0 + R) on the ground y = 0, Newton restitution e, frictionless.
//   (C2) block on a plane inclined by alpha (alpha = 0: the sliding block), mass m, half-width a,
//        half-height c, J = m (4 a^2 + 4 c^2) / 12, two corner point contacts with Coulomb mu,
//        initial speed v0 down the slope. Slides to a stop at t = v0 / (g (mu cos a - sin a)) for
//        tan(alpha) < mu, accelerates at g (sin a - mu cos a) for tan(alpha) > mu.
//   (C3) Jeffcott rotor in a rigid circular clearance: disk centre (x, y), mass m, isotropic
//        spring k and damping c to the ring centre, rim radius R, radial clearance delta,
//        prescribed constant spin Omega (the rim moves at R Omega: it enters the tangential
//        contact velocity, not a DOF), Coulomb mu, e = 0, optional load F rotating at Omega
//        (an unbalance m_u e Omega^2). Contact: g_N = delta - |(x, y)|, n = -(x, y)/|(x, y)|,
//        t = e_z x n, gd_T = t . (x', y') - R Omega.
//          m (x'', y'') = -k (x, y) - c (x', y') + F (cos(Omega t + phase), sin(Omega t + phase))
//                         + La_N n + La_T t          (impulses over the step)
//        Steady synchronous full annular rub (whirl at +Omega, radius delta, load angle beta to
//        the orbit radius):  (N + k delta - m Omega^2 delta)^2 + (c Omega delta + mu N)^2 = F^2.
//        Rolling backward whirl (rim at rest on the ring, whirl -Omega R / delta):
//          N = (m (Omega R / delta)^2 - k) delta.
//   (C4) finite-element shaft (rubsim's rotor/ assembly: 5 DOF per node, M, D + Omega G,
//        K + Omega K_c of the spinning shaft) with one rubbing disk at node `disk_node` in a fixed
//        ring; a radial push at the disk, ramped up to a constant, presses it into the ring.
//        Siconos gets rubsim's matrices as a LagrangianLinearTIDS; the contact acts on the node's
//        u_x, u_y and phi (tangential velocity t . (u_x', u_y') - R (Omega + phi')).
//
// Impulses La [N s] over a step; forces la = La / dt [N].
#pragma once

#include <string>
#include <vector>

namespace rubsim::peer {

/// Integrator and solver settings shared by both engines.
struct Settings {
  double dt = 1e-3;            ///< step [s]
  double t_end = 1.0;          ///< simulated time [s]; round(t_end / dt) steps
  double theta = 0.5;          ///< Moreau-Jean theta [-]
  double tolerance = 1e-8;     ///< friction solver tolerance on the fclib / Siconos error [-]
  int max_iterations = 10000;  ///< Gauss-Seidel sweeps at most
  /// Activation predictor gamma [-]: a contact enters the step's problem when its gap predicted
  /// gamma dt ahead is closed (rubsim Options::gamma, default 1; Siconos MoreauJeanOSI's gamma,
  /// default 1/2). Both engines get this value.
  double gamma = 1.0;
  /// Siconos' 2-D friction solver: NSGS (SICONOS_FRICTION_2D_NSGS) or Lemke's pivoting method on
  /// the LCP form (SICONOS_FRICTION_2D_LEMKE, exact, no tolerance). rubsim always uses prox
  /// Gauss-Seidel.
  enum class SiconosSolver { kNsgs, kLemke } siconos_solver = SiconosSolver::kNsgs;
};

/// (C1)
struct BallCase {
  double m = 1.0, R = 0.1;  ///< [kg], [m]
  double h0 = 1.0;          ///< drop height of the lowest point [m]
  double e = 0.8;           ///< restitution [-]
  Settings settings{1e-3, 3.0};
};

/// (C2)
struct BlockCase {
  double m = 2.0, a = 0.1, c = 0.05;  ///< [kg], half-width, half-height [m]
  double alpha = 0.0;                 ///< incline [rad]
  double mu = 0.25;                   ///< Coulomb [-]
  double v0 = 2.0;                    ///< initial speed down the slope [m/s]
  Settings settings{1e-3, 1.0};
};

/// (C3)
struct JeffcottCase {
  double m = 1.0, k = 1e4, c = 2.0;  ///< [kg], [N/m], [N s/m]
  double R = 0.05, delta = 1e-3;     ///< rim radius, radial clearance [m]
  double Omega = 50.0;               ///< spin [rad/s]
  double mu = 0.2;                   ///< Coulomb [-]
  double F = 0.0, phase = 0.0;       ///< load rotating at Omega [N], its phase at t = 0 [rad]
  double x0 = 1e-3, y0 = 0.0;        ///< initial centre [m]
  double vx0 = 0.0, vy0 = 0.0;       ///< initial centre velocity [m/s]
  Settings settings{1e-4, 1.0};
};

/// Forward synchronous full annular rub driven by a load rotating with the spin, started on the
/// synchronous orbit in contact.
JeffcottCase forward_rub_case();
/// Rolling (dry-friction) backward whirl, started rolling on the ring.
JeffcottCase backward_whirl_case();
/// (C3) steady normal force of synchronous full annular rub [N] (the formula above).
double synchronous_rub_force(const JeffcottCase& s);
/// (C3) normal force of rolling backward whirl [N].
double rolling_whirl_force(const JeffcottCase& s);

/// (C4)
struct ShaftCase {
  int n_elements = 40;               ///< uniform steel shaft 1 m x 20 mm, bearings at both ends
  double Omega = 52.35987755982988;  ///< spin [rad/s] (500 rpm)
  double R = 0.04;                   ///< disk rim radius [m]
  double delta = 0.3e-3;             ///< radial clearance [m]
  double mu = 0.2;                   ///< Coulomb [-]
  double push_clearances = 3.0;      ///< push = this many clearances of static deflection [-]
  double push_ramp = 0.1;            ///< the push rises linearly from 0 over this time [s]
  Settings settings{1e-4, 0.3};
};

/// One run, recorded after every step k = 1..n (sample 0 is the initial state).
struct Trajectory {
  std::string engine;              ///< "rubsim" or "Siconos"
  double dt = 0.0;                 ///< [s]
  std::vector<double> t;           ///< [s]
  std::vector<double> x, y;        ///< body / disk centre (block, ball: COM) [m]
  std::vector<double> vx, vy;      ///< [m/s]
  std::vector<double> La_N, La_T;  ///< summed over the model's contacts [N s]
  double seconds = 0.0;            ///< wall time of the stepping loop [s]
  double cpu_seconds = 0.0;        ///< process CPU time of the stepping loop [s]
  long solver_iterations = 0;      ///< Gauss-Seidel sweeps (NSGS iterations) over all steps
  long unconverged_steps = 0;      ///< steps whose friction solve missed the tolerance
  double max_penetration = 0.0;    ///< max(-g_N) after the steps [m]
  double force_mean = 0.0;         ///< mean la_N over the steps with t > t_force [N]
};

/// What to record: `every` = 0 records no samples (timing runs); t_force sets the window of
/// Trajectory::force_mean.
struct Record {
  int every = 1;
  double t_force = 0.0;
};

Trajectory rubsim_ball(const BallCase& s, const Record& r = {});
Trajectory rubsim_block(const BlockCase& s, const Record& r = {});
Trajectory rubsim_jeffcott(const JeffcottCase& s, const Record& r = {});
Trajectory rubsim_shaft(const ShaftCase& s, const Record& r = {});

Trajectory siconos_ball(const BallCase& s, const Record& r = {});
Trajectory siconos_block(const BlockCase& s, const Record& r = {});
Trajectory siconos_jeffcott(const JeffcottCase& s, const Record& r = {});
Trajectory siconos_shaft(const ShaftCase& s, const Record& r = {});

/// The Siconos package version the programs were built against (e.g. "4.4.0+dfsg-2").
std::string siconos_version();

/// CPU time of the process so far (CLOCK_PROCESS_CPUTIME_ID) [s].
double process_cpu_seconds();

}  // namespace rubsim::peer
