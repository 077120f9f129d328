// The rotor in the coordinates x of an engine linear body: physical node DOFs q = T x, and the
// matrices of (R1) in x. Three ways to choose x (all plain matrices, no engine types):
//
//   (L1) full FE model with boundary conditions: x = the free DOFs (fixed DOFs eliminated, not
//        penalised), T = selection; every free DOF is physical.
//   (L2) Craig-Bampton reduction [Craig, Bampton, AIAA J. 6 (1968) 1313]: the free DOFs split into
//        boundary B (every free DOF of the chosen nodes: contact, load and sensor nodes) and
//        interior I;
//          q_I = Psi q_B + Phi eta,   Psi = -K_II^-1 K_IB          (static constraint modes)
//          K_II,g phi = w^2 M_II,g phi,  phi^T M_II,g phi = 1      (fixed-interface modes, per
//          group
//                                                                   g: x-plane, y-plane, torsion)
//          x = (q_B, eta),  T = [E 0; Psi Phi],  X_r = T^T X T  for X in {M, K, D, G, K_c, N_B}
//        so that K_r = blockdiag(K_BB + K_BI Psi, diag(w^2)) (symmetric K), M_r(eta, eta) = E.
//        The boundary DOFs stay physical: contacts, bearings and loads act on them directly, the
//        retained modes carry the dynamics of the interior up to the cut-off w_max of Phi.
//   (L3) free-interface modal reduction (reduce_modal, (A2) [T 2.38-2.52]) as a linear body:
//        x = q_r, T = [X_Bx X_By X_T]; no physical DOFs (no contacts at nodes), for unbalance and
//        load studies; the analysis tool remains reduce_modal.
//
// Forces at physical DOFs enter as T^T f, displacements leave as T x [T 2.51, 2.52].
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <vector>

#include "rotor/modal.h"
#include "rotor/shaft.h"

namespace rubsim::rotor {

/// What a coordinate of x is.
enum class CoordinateKind { kPhysical, kBendingX, kBendingY, kTorsion };

/// A rotor in linear-body coordinates x (size n_x): q = T x.
struct LinearRotor {
  RotorMatrices matrices;            ///< n_x x n_x, the matrices of (R1) in x
  Eigen::SparseMatrix<double> T;     ///< n_dofs x n_x, q = T x (rows of fixed DOFs empty)
  std::vector<int> coordinate_of;    ///< size n_dofs: index of x equal to physical DOF i, or -1
  std::vector<bool> fixed;           ///< size n_dofs: DOF held at zero (eliminated)
  std::vector<CoordinateKind> kind;  ///< size n_x
  Eigen::VectorXd omega;             ///< size n_x: fixed- or free-interface frequency of a
                                     ///< modal coordinate [rad/s], 0 for physical ones
  int n_nodes = 0, n_dofs = 0;

  int n_x() const { return static_cast<int>(T.cols()); }
  /// True if every DOF of the node is physical in x or fixed (a frame can follow the node).
  bool node_is_physical(int node) const;
};

/// (L1) the full model with fixed_dofs eliminated. Throws std::invalid_argument for a DOF out of
/// range.
LinearRotor constrained_rotor(const Rotor& rotor, const std::vector<int>& fixed_dofs = {});

/// Options of the Craig-Bampton reduction (L2).
struct CraigBamptonOptions {
  std::vector<int> boundary_nodes;  ///< nodes kept physical (all their free DOFs); may be empty
  int n_bending = 4;                ///< fixed-interface bending modes per plane, >= 0
  int n_torsion = 2;                ///< fixed-interface torsion modes, >= 0
  std::vector<int> fixed_dofs;      ///< DOFs held at zero (eliminated first)
};

/// (L2) Craig-Bampton reduction. Throws std::invalid_argument for a node or DOF out of range, a
/// node listed twice, a negative mode count or more modes than the interior has, and
/// std::runtime_error if K_II is singular (an interior part not held by a boundary node, a fixed
/// DOF or a bearing) or M_II not positive definite.
LinearRotor craig_bampton(const Rotor& rotor, const CraigBamptonOptions& options);

/// (L3) a free-interface modal reduction (reduce_modal) as linear-body coordinates.
LinearRotor modal_rotor(const ReducedRotor& reduced);

/// x of the physical state q (size n_dofs): the M-orthogonal projection
/// (T^T M T) x = T^T M q, exact when q lies in the span of T (always for (L1) with q = 0 at the
/// fixed DOFs). Throws std::invalid_argument for a wrong size.
Eigen::VectorXd to_coordinates(const Rotor& rotor, const LinearRotor& linear,
                               const Eigen::VectorXd& q);

/// Eigenfrequencies [rad/s] of the standing, undamped linear rotor, K x = w^2 M x (symmetric
/// part of K), ascending; dense, for checks of small and medium models.
Eigen::VectorXd standing_frequencies(const RotorMatrices& matrices);

}  // namespace rubsim::rotor
