// Shaft builder: sections of Rayleigh, Euler-Bernoulli or Timoshenko elements (beam_element.h),
// rigid disks and spring-damper bearings on nodes, assembled into global sparse matrices of the
// linear rotor
//
//   (R1) M q'' + (D + Omega G) q' + (K + Omega K_c + Omega_dot N_B) q
//          = f_u(gamma, Omega, Omega_dot) + f_ext                               [T 2.35, 2.39]
//
// with q = (q_node_0, ..., q_node_{n-1}), q_node = (u_x, u_y, beta_x, beta_y, phi) (sign
// convention in beam_element.h: beta_x = -du_y/dz, beta_y = +du_x/dz, spin positive about +z).
//
//   M   = sum_e M_e + sum_disks diag(m, m, J_d, J_d, J_p)                           [T 2.24]
//   K   = sum_e K_e + sum_bearings K_L                                              [T 2.27, 2.32]
//   D   = sum_e eta K_e + sum_bearings D_L                                          [T 2.28, 2.32]
//   G   = sum_e G_e + sum_disks J_p (e_bx e_by^T - e_by e_bx^T)   (per unit Omega) [T 2.42]
//   K_c = sum_e eta [0 K_b; -K_b 0]                             (per unit Omega)   [T 2.48]
//   N_B = G                                                     (per unit Omega_dot) [T 2.47]
//
// Bearing i at node n acts on the translations [T 2.31, 2.32]:
//   (B1) f = -[k_xx k_xy; k_yx k_yy] (u_x, u_y) - [d_xx d_xy; d_yx d_yy] (u_x', u_y'),
// and optionally on the tilts (k_tilt, d_tilt, isotropic) and the torsion (k_phi, d_phi).
//
// Unbalance of a disk with mass m, eccentricity e of its centre of mass and phase phi_0, at spin
// angle gamma: Phi = gamma + phi_0 [T 2.51]
//   (U1) f_x = m e (Omega^2 cos Phi + Omega_dot sin Phi)
//   (U2) f_y = m e (Omega^2 sin Phi - Omega_dot cos Phi)
// At constant speed (gamma = Omega t) f = Re(F e^{i Omega t}), F_x = m e Omega^2 e^{i phi_0},
// F_y = -i m e Omega^2 e^{i phi_0}.
//
// Indices in error messages (sections, disks, bearings, nodes) count from 0, as in the vectors.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "rotor/beam_element.h"

namespace rubsim::rotor {

/// A run of uniform shaft, split into equal elements. Sections follow each other along +z from
/// z = 0; each section boundary is a node.
struct ShaftSection {
  double length = 0.0;              ///< [m], > 0
  double outer_diameter = 0.0;      ///< [m], > 0
  double inner_diameter = 0.0;      ///< bore [m], 0 <= inner < outer
  double E = 2.1e11;                ///< Young's modulus [Pa] (steel)
  double G = 8.08e10;               ///< shear modulus [Pa] (steel, E / (2 (1 + 0.3)))
  double rho = 7850.0;              ///< density [kg/m^3] (steel), > 0
  double eta = 0.0;                 ///< Kelvin-Voigt material damping time [s], >= 0
  BeamTheory beam = BeamTheory::kRayleigh;  ///< bending theory of the elements (beam_element.h)
  double shear_coefficient = 0.0;           ///< Timoshenko kappa [-] in (0, 1]; 0: Cowper's (E15)
  int n_elements = 0;               ///< element count; 0: use max_element_length
  double max_element_length = 0.0;  ///< [m]; used when n_elements == 0; both 0: one element
};

/// Rigid disk on a node. Unbalance: centre of mass at distance `eccentricity` from the shaft
/// axis, at angle `phase` from the rotor's reference mark (measured in the spin direction).
struct Disk {
  int node = -1;              ///< node index, 0 <= node < n_nodes
  double m = 0.0;             ///< mass [kg], >= 0
  double J_p = 0.0;           ///< polar moment of inertia about the spin axis [kg m^2], >= 0
  double J_d = 0.0;           ///< diametral moment of inertia through the centre [kg m^2], >= 0
  double eccentricity = 0.0;  ///< [m], >= 0
  double phase = 0.0;         ///< [rad]
};

/// Solid or bored cylinder of density rho: m = rho pi (D^2 - d^2) t / 4, J_p = m (D^2 + d^2) / 8,
/// J_d = J_p / 2 + m t^2 / 12. Throws std::invalid_argument for non-positive sizes.
Disk disk_from_geometry(int node, double outer_diameter, double bore, double thickness, double rho);

/// Linear spring-damper between a node and the ground, (B1).
struct Bearing {
  int node = -1;                                          ///< node index
  double k_xx = 0.0, k_xy = 0.0, k_yx = 0.0, k_yy = 0.0;  ///< translational stiffness [N/m]
  double d_xx = 0.0, d_xy = 0.0, d_yx = 0.0, d_yy = 0.0;  ///< translational damping [N s/m]
  double k_tilt = 0.0;  ///< rotational stiffness on beta_x and beta_y [N m/rad], >= 0
  double d_tilt = 0.0;  ///< rotational damping on beta_x and beta_y [N m s/rad], >= 0
  double k_phi = 0.0;   ///< torsional stiffness to ground [N m/rad], >= 0
  double d_phi = 0.0;   ///< torsional damping to ground [N m s/rad], >= 0
};

/// Isotropic bearing: k_xx = k_yy = k, d_xx = d_yy = d, no cross-coupling.
Bearing isotropic_bearing(int node, double k, double d);

/// Everything needed to build a rotor. Plain data; validated by build_rotor.
struct RotorDefinition {
  std::vector<ShaftSection> sections;  ///< at least one
  std::vector<Disk> disks;
  std::vector<Bearing> bearings;
};

/// The global matrices of (R1), n_dofs x n_dofs, column-major sparse.
struct RotorMatrices {
  Eigen::SparseMatrix<double> M;    ///< mass [kg, kg m^2], symmetric positive definite
  Eigen::SparseMatrix<double> K;    ///< shaft + bearing stiffness [N/m, N m/rad]; symmetric
                                    ///< unless bearings are cross-coupled (k_xy != k_yx)
  Eigen::SparseMatrix<double> D;    ///< bearing damping + internal damping eta K_V [N s/m]
  Eigen::SparseMatrix<double> G;    ///< gyroscopic, per unit Omega [kg m^2]; skew
  Eigen::SparseMatrix<double> K_c;  ///< circulatory (internal damping), per unit Omega; skew
  Eigen::SparseMatrix<double> N_B;  ///< angular acceleration, per unit Omega_dot; equals G
};

/// The assembled rotor. Immutable after build_rotor.
struct Rotor {
  RotorDefinition definition;  ///< validated copy of the input
  int n_nodes = 0;
  int n_dofs = 0;                               ///< kNodeDofs * n_nodes
  std::vector<double> z;                        ///< node positions [m], size n_nodes, increasing
  std::vector<BeamElementProperties> elements;  ///< element e joins nodes e and e + 1
  std::vector<int> element_section;             ///< section index of each element
  std::vector<int> section_first_node;          ///< first node of each section
  RotorMatrices matrices;
};

/// Node positions [m] of a list of sections (validates the sections; throws as build_rotor).
/// Use it to find node indices for disks and bearings before building.
std::vector<double> node_positions(const std::vector<ShaftSection>& sections);

/// Index of the node at z [m] within tol [m]; throws std::invalid_argument if there is none.
int node_at(const std::vector<double>& z_nodes, double z, double tol = 1e-9);

/// Validates the definition and assembles the matrices. Throws std::invalid_argument with a
/// message naming the section, disk or bearing and the quantity.
Rotor build_rotor(const RotorDefinition& definition);

/// (U1, U2): unbalance forces of all disks at spin angle gamma [rad], speed Omega [rad/s] and
/// acceleration Omega_dot [rad/s^2]; size n_dofs [N].
Eigen::VectorXd unbalance_force(const Rotor& rotor, double gamma, double Omega, double Omega_dot);

/// Complex amplitude F of the unbalance force at constant speed, f(t) = Re(F e^{i Omega t}) with
/// gamma = Omega t; size n_dofs [N].
Eigen::VectorXcd unbalance_phasor(const Rotor& rotor, double Omega);

/// DOF lists for boundary conditions of the analysis functions (modal.h): translations of a node
/// (pinned support), translations and tilts (clamp), the torsion angle.
std::vector<int> pinned_dofs(int node);
std::vector<int> clamped_dofs(int node);

}  // namespace rubsim::rotor
