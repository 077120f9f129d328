// Two-node shaft element: bending in two planes (cubic Hermite; Euler-Bernoulli, Rayleigh or
// Timoshenko), torsion (linear), 5 DOF per node. The element matrices of the thesis's Ritz
// formulation [T 2.24-2.28, 2.42-2.48], with the B-spline ansatz functions u(z), w(z) of
// [T 2.8-2.10] replaced by finite-element shape functions, in the inertial frame (Omega_B = 0, so W
// = 0 in [T 2.16, 2.40]).
//
// Coordinates. The shaft axis is the global z axis, the spin Omega is positive about +z (from x
// towards y). Node DOFs, in this order:
//
//   q_node = (u_x, u_y, beta_x, beta_y, phi)      [m, m, rad, rad, rad]
//
//   u_x, u_y   translation of the neutral line in x and y,
//   beta_x     rotation of the cross-section about +x:  beta_x = -du_y/dz    ([T 2.11] alpha)
//   beta_y     rotation of the cross-section about +y:  beta_y = +du_x/dz    ([T 2.11] beta)
//   phi        torsion angle about +z                                       ([T 2.10] theta)
//
// beta_x, beta_y are true right-handed rotations, so a moment M_x does work on beta_x and M_y on
// beta_y. Element DOF order: node a (0..4) then node b (5..9). The x-z plane uses (u_x, beta_y)
// with the usual Hermite slope; the y-z plane uses (u_y, beta_x), i.e. the Hermite slope with
// the sign S = diag(1, -1, 1, -1) on (u_y_a, beta_x_a, u_y_b, beta_x_b).
//
// Equation of motion of a shaft (element or assembled), spin speed Omega, spin acceleration
// Omega_dot [T 2.35, 2.39]:
//
//   (R1) M q'' + (D + Omega G) q' + (K + Omega K_c + Omega_dot N_B) q = f
//
// Element matrices, with the Hermite functions N_w(z) (1x4, DOFs (w_a, w'_a, w_b, w'_b)) and the
// linear torsion functions N_t(z) (1x2); A area, I = I_x = I_y diametral area moment, I_p = 2 I
// polar area moment, all per section:
//
//   (E1) M_t   = rho A   int N_w^T  N_w  dz   translational mass                      [T 2.24]
//   (E2) M_r   = rho I   int N_w'^T N_w' dz   rotary inertia of the cross-sections    [T 2.24]
//   (E3) K_b   = E I     int N_w''^T N_w'' dz bending stiffness                       [T 2.27]
//   (E4) M_tor = rho I_p int N_t^T  N_t  dz   torsion mass                            [T 2.24]
//   (E5) K_tor = G I_p   int N_t'^T N_t' dz   torsion stiffness                       [T 2.27]
//   (E6) G_b   = rho I_p int N_w'^T N_w' dz   gyroscopic block; G = [0 G_b; -G_b 0]
//        in the thesis's plane coordinates (q_x, q_y)                                 [T 2.42]
//   (E7) D_R   = eta K_V, K_V = K_b (both planes) + K_tor: Kelvin-Voigt internal
//        damping, eta the material damping (retardation) time [s]        [T 2.28, 2.43]
//   (E8) K_c   = eta [0 K_b; -K_b 0] (per unit Omega): the circulatory part of the
//        rotating internal damping, skew, N_D = Omega K_c                             [T 2.48]
//   (E9) N_B   = [0 G_b; -G_b 0] (per unit Omega_dot): angular-acceleration term,
//        the same matrix as G                                            [T 2.34, 2.47]
//
// Beam theory per element (BeamTheory), all with the gyroscopic matrix (E6):
//   kRayleigh (default): Euler-Bernoulli bending with the rotary inertia (E2), as above;
//   kEulerBernoulli: the same without (E2) (M_r = 0);
//   kTimoshenko: shear deformation and rotary inertia, the element of Nelson [J. Mech. Des. 102
//   (1980) 793] in the form of Friswell et al., Dynamics of Rotating Machines (2010) sec. 5.4.3,
//   with the shear parameter
//     (E10) Phi = 12 E I / (kappa G A L^2)
//   and the per-plane blocks (DOFs (w_a, w'_a, w_b, w'_b), w' the section rotation):
//     (E11) K_b = E I / ((1 + Phi) L^3) [12, 6L, -12, 6L; 6L, (4 + Phi) L^2, -6L, (2 - Phi) L^2;
//                 -12, -6L, 12, -6L; 6L, (2 - Phi) L^2, -6L, (4 + Phi) L^2]
//     (E12) M_t = rho A L / (840 (1 + Phi)^2) [m1, m2 L, m3, -m4 L; m2 L, m5 L^2, m4 L, -m6 L^2;
//                 m3, m4 L, m1, -m2 L; -m4 L, -m6 L^2, -m2 L, m5 L^2],
//           m1 = 312 + 588 Phi + 280 Phi^2, m2 = 44 + 77 Phi + 35 Phi^2,
//           m3 = 108 + 252 Phi + 140 Phi^2, m4 = 26 + 63 Phi + 35 Phi^2,
//           m5 = 8 + 14 Phi + 7 Phi^2,      m6 = 6 + 14 Phi + 7 Phi^2
//     (E13) M_r = rho I / (30 L (1 + Phi)^2) [36, r2 L, -36, r2 L; r2 L, r3 L^2, -r2 L, r4 L^2;
//                 -36, -r2 L, 36, -r2 L; r2 L, r4 L^2, -r2 L, r3 L^2],
//           r2 = 3 - 15 Phi, r3 = 4 + 5 Phi + 10 Phi^2, r4 = -1 - 5 Phi + 5 Phi^2
//     (E14) G_b = (E13) with rho I_p in place of rho I; K_c = eta [0 K_b; -K_b 0] with (E11)
//   Phi = 0 gives the Rayleigh element. The shear coefficient kappa is given, or by Cowper's
//   formula for a hollow circular section [J. Appl. Mech. 33 (1966) 335, Table 1], m = d_i / d_o,
//   Poisson's ratio nu = E / (2 G) - 1:
//     (E15) kappa = 6 (1 + nu) (1 + m^2)^2 / ((7 + 6 nu) (1 + m^2)^2 + (20 + 12 nu) m^2)
//   (solid: 6 (1 + nu) / (7 + 6 nu) = 0.886 for nu = 0.3).
//
// Mapped to the node DOF order above, the skew plane coupling [0 X; -X 0] of (E6, E8, E9) becomes
// rows of the x plane times columns of the y plane: +X S, and rows y times columns x: -S X. For a
// rigid disk this gives J_d beta_x'' + Omega J_p beta_y' = M_x, J_d beta_y'' - Omega J_p beta_x' =
// M_y; for a Jeffcott rotor the internal damping force x-row is +Omega c_i u_y (destabilising the
// forward whirl above the critical speed).
#pragma once

#include <Eigen/Core>

namespace rubsim::rotor {

/// DOFs per node and per element.
constexpr int kNodeDofs = 5;
constexpr int kElementDofs = 2 * kNodeDofs;

/// Position of a DOF inside a node's block of kNodeDofs.
enum class NodeDof : int { kUx = 0, kUy = 1, kBetaX = 2, kBetaY = 3, kPhi = 4 };

/// Global DOF index of `d` at node `node` (nodes numbered from 0 along +z).
constexpr int dof_index(int node, NodeDof d) { return kNodeDofs * node + static_cast<int>(d); }

using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

/// Bending theory of an element (header comment).
enum class BeamTheory {
  kRayleigh,        ///< Euler-Bernoulli with rotary inertia (E1-E3)
  kEulerBernoulli,  ///< without rotary inertia (E2 = 0)
  kTimoshenko,      ///< shear deformation and rotary inertia (E10-E14)
};

/// Geometry and material of one shaft element (a hollow or solid circular tube).
struct BeamElementProperties {
  double L = 0.0;               ///< element length [m], > 0
  double outer_diameter = 0.0;  ///< [m], > 0
  double inner_diameter = 0.0;  ///< bore [m], 0 <= inner < outer
  double E = 0.0;               ///< Young's modulus [Pa]
  double G = 0.0;               ///< shear modulus [Pa]
  double rho = 0.0;             ///< density [kg/m^3]
  double eta = 0.0;  ///< Kelvin-Voigt material damping time d_i [s], stress E (eps + eta eps')
  BeamTheory theory = BeamTheory::kRayleigh;  ///< bending theory
  double kappa = 0.0;  ///< Timoshenko shear coefficient [-], in (0, 1]; 0: Cowper's (E15)
};

/// Area and area moments of a circular tube.
struct CrossSection {
  double A = 0.0;    ///< area [m^2]
  double I = 0.0;    ///< diametral area moment I_x = I_y [m^4]
  double I_p = 0.0;  ///< polar area moment, 2 I [m^4]
};
CrossSection cross_section(double outer_diameter, double inner_diameter);

/// (E15) Cowper's shear coefficient of a circular tube for Poisson's ratio nu [-].
double cowper_shear_coefficient(double nu, double outer_diameter, double inner_diameter);

/// The shear coefficient kappa [-] used by a Timoshenko element: p.kappa if > 0, else (E15) with
/// nu = E / (2 G) - 1.
double shear_coefficient(const BeamElementProperties& p);

/// (E10) the shear parameter Phi [-]: 12 E I / (kappa G A L^2) for kTimoshenko, 0 otherwise.
double shear_parameter(const BeamElementProperties& p);

/// (E1) consistent translational mass [kg, kg m, kg m^2 entries] ((E12) for kTimoshenko).
ElementMatrix translational_mass_e(const BeamElementProperties& p);
/// (E2) rotary inertia of the cross-sections (zero for kEulerBernoulli; (E13) for kTimoshenko).
ElementMatrix rotary_mass_e(const BeamElementProperties& p);
/// (E4) torsion mass (only the two phi DOFs).
ElementMatrix torsion_mass_e(const BeamElementProperties& p);
/// (E1) + (E2) + (E4): the element mass matrix M_e, symmetric positive definite.
ElementMatrix mass_e(const BeamElementProperties& p);

/// (E3) bending stiffness in both planes [N/m, N, N m entries] ((E11) for kTimoshenko).
ElementMatrix bending_stiffness_e(const BeamElementProperties& p);
/// (E5) torsion stiffness (only the two phi DOFs) [N m/rad].
ElementMatrix torsion_stiffness_e(const BeamElementProperties& p);
/// (E3) + (E5): the element stiffness matrix K_e (K_V of [T 2.27]), symmetric, 5 rigid modes.
ElementMatrix stiffness_e(const BeamElementProperties& p);

/// (E6) gyroscopic matrix per unit spin speed [kg m^2]; skew ((E14) for kTimoshenko). Multiply
/// by Omega [rad/s].
ElementMatrix gyroscopic_e(const BeamElementProperties& p);
/// (E7) internal (Kelvin-Voigt) damping D_R = eta K_e [N s/m ...]; symmetric.
ElementMatrix internal_damping_e(const BeamElementProperties& p);
/// (E8) circulatory matrix of the internal damping per unit spin speed, eta [0 K_b; -K_b 0]; skew.
/// Multiply by Omega [rad/s].
ElementMatrix circulatory_e(const BeamElementProperties& p);
/// (E9) angular-acceleration stiffness per unit Omega_dot [kg m^2]; equals gyroscopic_e.
ElementMatrix angular_acceleration_e(const BeamElementProperties& p);

}  // namespace rubsim::rotor
