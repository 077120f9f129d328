// Friction-contact problems in the fclib HDF5 layout (the Frictional Contact Library of INRIA,
// read and written by Siconos; shared/fclib/README.md), so that peers' problem collections become
// test inputs and hard problems of a run become regression tests (design section 4).
//
//   (F1) local form FC(W, q, mu):  u = W r + q, per contact a block of spacedim rows (normal
//        first, then tangents), r in the Coulomb cone, u + [mu |u_T|, 0, 0] in its dual cone,
//        orthogonal to r (De Saxce's modified velocity)
//   (F2) global form:               M v = H r + f,  u = H^T v + w
//   (F3) condensation of (F2):      W = H^T M^-1 H,  q = H^T M^-1 f + w
//   (F4) mapping to ContactProblem: G = W, b = q, La = r, one kFriction3D block per contact
//        (kFriction2D for spacedim 2), mu per contact
//
// Matrix storage in the files, by the integer `nz` of the matrix group (fclib 3.1's files; the
// header comment of fclib.h states the triplet indices the other way round):
//   nz = -1 compressed columns: p holds n+1 column pointers, i the row indices;
//   nz = -2 compressed rows:    p holds m+1 row pointers,   i the column indices;
//   nz >= 0 triplets:           the first nz entries of p (column) and i (row) indices;
// only the first nz (or p[last]) of nzmax entries count. Indices are 0-based.
//
// The accuracy measure of fclib / Siconos is fclib_error() in prox_solver.h, equations (Q5), (Q6).
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <string>
#include <vector>

#include "contacts/contact_problem.h"

namespace rubsim {

/// (F1) the local form as stored in /fclib_local.
struct FclibLocal {
  Eigen::SparseMatrix<double> W;  ///< n x n Delassus matrix, n = spacedim * contacts
  Eigen::VectorXd q;              ///< n free relative velocities
  Eigen::VectorXd mu;             ///< one friction coefficient per contact [-]
  int spacedim = 3;               ///< 2 or 3 (0 in rubsim files with mixed block kinds)
  /// Block layout stored by write_fclib_local() under /rubsim/blocks; empty for fclib's own
  /// files, whose layout follows from spacedim. mu then holds one entry per block.
  std::vector<ContactBlock> blocks;
  std::string title;  ///< /fclib_local/info/title, if stored
};

/// (F2) the global form as stored in /fclib_global.
struct FclibGlobal {
  Eigen::SparseMatrix<double> M;  ///< ndof x ndof mass (iteration) matrix
  Eigen::SparseMatrix<double> H;  ///< ndof x n contact Jacobian (transposed)
  Eigen::VectorXd f;              ///< ndof
  Eigen::VectorXd w;              ///< n
  Eigen::VectorXd mu;             ///< one friction coefficient per contact [-]
  int spacedim = 3;
};

enum class FclibForm { kLocal, kGlobal };

/// Which form the file holds (/fclib_local or /fclib_global). Throws std::runtime_error naming
/// the file if it cannot be opened or holds neither group.
FclibForm fclib_form(const std::string& path);

/// Reads /fclib_local. Throws std::runtime_error naming the file and dataset on a missing
/// dataset, an unknown storage code, an index out of range or inconsistent sizes.
FclibLocal read_fclib_local(const std::string& path);

/// Reads /fclib_global; throws like read_fclib_local().
FclibGlobal read_fclib_global(const std::string& path);

/// (F3) by a sparse LU factorisation of M (M may be slightly non-symmetric). Throws
/// std::runtime_error if M is singular or the sizes do not match.
FclibLocal condense(const FclibGlobal& global);

/// (F4); uses local.blocks where present. Throws std::invalid_argument if the sizes do not fit.
ContactProblem to_contact_problem(const FclibLocal& local);

/// Reads either form and returns (F4) of the local (or condensed global) problem.
ContactProblem read_fclib_problem(const std::string& path);

/// Writes problem to path (created or truncated) in the fclib local layout: W = G stored by
/// compressed columns (nz = -1, which fclib's own merit function requires), q = b, mu, spacedim,
/// info/{title, description, math_info}, plus /rubsim/blocks/{kind, offset, size, active} with
/// the exact block layout. A problem made only of kFriction3D (or only kFriction2D) blocks is a
/// valid fclib problem with spacedim 3 (2); any other gets spacedim 0 and is readable by rubsim
/// only. Inactive blocks keep their rows and are flagged in /rubsim/blocks/active only (fclib
/// readers see them as active). Throws std::runtime_error naming the file on an HDF5 failure.
void write_fclib_local(const std::string& path, const ContactProblem& problem,
                       const std::string& title = "rubsim contact problem");

}  // namespace rubsim
