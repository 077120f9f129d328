// The plain friction-contact problem that every prox solver works on.
//
// Velocity-level problem of one time step (design section 4, [T 5.10-5.13]):
//
//   (P1)  y = G La + b                       relative velocities after the step, gd+
//   (P2)  bilateral row:     y_B = 0,  La_B in R                                   [T 5.10]
//   (P3)  unilateral normal: y_N >= 0, La_N >= 0, y_N La_N = 0 (Newton/Moreau)     [T 5.11]
//   (P4)  Coulomb friction:  |La_T| <= mu La_N; y_T != 0 => La_T = -mu La_N y_T/|y_T|
//                            (planar: La_T scalar; spatial: La_T in R^2)           [T 5.12, 5.13]
//
// The Newton impact term e gd_N- and any gap stabilisation are already folded into b by the
// caller, so the kernel sees the plain complementarity form above (y_N is xi_N of [T 5.11]).
// G is m x m, symmetric positive semi-definite for a physical problem; rows of a block are
// contiguous and ordered normal first, then tangents.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

namespace rubsim {

/// Kind of a block of rows in a ContactProblem; the size of the block follows from the kind.
enum class BlockKind {
  kBilateral,   ///< `size` rows (1..6) of equality constraints, La_B free     (P2)
  kUnilateral,  ///< 1 row: frictionless Signorini / Newton impact          (P3)
  kFriction2D,  ///< 2 rows: normal + one tangent (planar Coulomb interval)  (P3, P4)
  kFriction3D,  ///< 3 rows: normal + two tangents (spatial Coulomb disk)    (P3, P4)
};

/// Number of rows a block of kind `kind` occupies; 0 for kBilateral, whose size the block gives.
int block_rows(BlockKind kind);

/// Name of a block kind, for messages ("friction3d").
const char* to_string(BlockKind kind);

/// One contact or joint in the problem.
struct ContactBlock {
  BlockKind kind = BlockKind::kUnilateral;
  int offset = 0;      ///< first row in G, b, La
  int size = 1;        ///< rows; must match block_rows(kind) except for kBilateral
  double mu = 0.0;     ///< friction coefficient [-], friction blocks only
  bool active = true;  ///< inactive blocks are skipped and their La is forced to zero
};

/// Sparse friction-contact problem {G, b, mu, blocks}: find La with (P1)-(P4).
struct ContactProblem {
  Eigen::SparseMatrix<double, Eigen::RowMajor> G;  ///< m x m Delassus matrix [1/kg] (translational rows)
  Eigen::VectorXd b;                               ///< m free relative velocities [m/s]
  std::vector<ContactBlock> blocks;                ///< contiguous, covering rows 0..m-1
  int rows() const { return static_cast<int>(b.size()); }
};

/// Checks the layout (G is m x m, b has m rows, blocks contiguous from row 0 to m-1, each size
/// matching its kind, bilateral 1..6 rows) and the data (finite G and b, friction blocks with a
/// finite mu >= 0). Throws std::invalid_argument naming the block (or row) and the quantity.
/// Allocates only to build the message of a failure.
void validate(const ContactProblem& problem);

/// The layout part of validate() alone (no check of values), O(number of blocks): what
/// solve_prox() checks before touching memory. Throws std::invalid_argument like validate().
void validate_layout(const ContactProblem& problem);

}  // namespace rubsim
