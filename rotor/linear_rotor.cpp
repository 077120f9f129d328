#include "rotor/linear_rotor.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rubsim::rotor {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using Sparse = Eigen::SparseMatrix<double>;

std::vector<bool> fixed_mask(const char* who, int n_dofs, const std::vector<int>& fixed_dofs) {
  std::vector<bool> fixed(static_cast<std::size_t>(n_dofs), false);
  for (int d : fixed_dofs) {
    if (d < 0 || d >= n_dofs) {
      std::ostringstream s;
      s << who << ": fixed DOF " << d << " does not exist (DOFs 0.." << n_dofs - 1 << ")";
      throw std::invalid_argument(s.str());
    }
    fixed[static_cast<std::size_t>(d)] = true;
  }
  return fixed;
}

// Selection matrix S (n x idx.size()) with S(idx[k], k) = 1: S^T X S picks rows and columns.
Sparse selection(int n, const std::vector<int>& idx) {
  std::vector<Eigen::Triplet<double>> t;
  for (std::size_t k = 0; k < idx.size(); ++k) t.emplace_back(idx[k], static_cast<int>(k), 1.0);
  Sparse S(n, static_cast<Eigen::Index>(idx.size()));
  S.setFromTriplets(t.begin(), t.end());
  return S;
}

// Rows and columns idx of a sparse matrix, dense.
MatrixXd block(const Sparse& X, const std::vector<int>& idx) {
  const Sparse S = selection(static_cast<int>(X.rows()), idx);
  return MatrixXd(Sparse(S.transpose() * X * S));
}

bool is_symmetric(const Sparse& X) {
  const double n = X.norm();
  return (Sparse(X.transpose()) - X).norm() <= 1e-14 * n;
}
bool is_skew(const Sparse& X) {
  const double n = X.norm();
  return (Sparse(X.transpose()) + X).norm() <= 1e-14 * n;
}

// T^T X T, small entries pruned, exact (skew) symmetry restored where X has it.
Sparse project(const Sparse& X, const Sparse& T) {
  MatrixXd Xr = MatrixXd(T.transpose() * (X * T));
  if (X.nonZeros() > 0 && is_symmetric(X)) Xr = 0.5 * (Xr + Xr.transpose()).eval();
  if (X.nonZeros() > 0 && is_skew(X)) Xr = 0.5 * (Xr - Xr.transpose()).eval();
  const double ref = Xr.size() > 0 ? Xr.cwiseAbs().maxCoeff() : 0.0;
  return ref > 0.0 ? Sparse(Xr.sparseView(ref, 1e-13)) : Sparse(Xr.rows(), Xr.cols());
}

void project_all(const RotorMatrices& m, LinearRotor& r) {
  r.matrices.M = project(m.M, r.T);
  r.matrices.K = project(m.K, r.T);
  r.matrices.D = project(m.D, r.T);
  r.matrices.G = project(m.G, r.T);
  r.matrices.K_c = project(m.K_c, r.T);
  r.matrices.N_B = project(m.N_B, r.T);
}

// Which standing-mode group a node DOF belongs to (A1).
CoordinateKind group_of(int dof) {
  switch (static_cast<NodeDof>(dof % kNodeDofs)) {
    case NodeDof::kUx:
    case NodeDof::kBetaY:
      return CoordinateKind::kBendingX;
    case NodeDof::kUy:
    case NodeDof::kBetaX:
      return CoordinateKind::kBendingY;
    case NodeDof::kPhi:
      return CoordinateKind::kTorsion;
  }
  return CoordinateKind::kTorsion;
}

const char* group_name(CoordinateKind kind) {
  switch (kind) {
    case CoordinateKind::kBendingX:
      return "x-plane bending";
    case CoordinateKind::kBendingY:
      return "y-plane bending";
    case CoordinateKind::kTorsion:
      return "torsion";
    case CoordinateKind::kPhysical:
      return "physical";
  }
  return "?";
}

}  // namespace

bool LinearRotor::node_is_physical(int node) const {
  if (node < 0 || node >= n_nodes) return false;
  for (int k = 0; k < kNodeDofs; ++k) {
    const std::size_t i = static_cast<std::size_t>(kNodeDofs * node + k);
    if (coordinate_of[i] < 0 && !fixed[i]) return false;
  }
  return true;
}

// (L1)
LinearRotor constrained_rotor(const Rotor& rotor, const std::vector<int>& fixed_dofs) {
  LinearRotor r;
  r.n_nodes = rotor.n_nodes;
  r.n_dofs = rotor.n_dofs;
  r.fixed = fixed_mask("constrained_rotor", rotor.n_dofs, fixed_dofs);
  r.coordinate_of.assign(static_cast<std::size_t>(rotor.n_dofs), -1);
  std::vector<Eigen::Triplet<double>> t;
  int n_x = 0;
  for (int i = 0; i < rotor.n_dofs; ++i) {
    if (r.fixed[static_cast<std::size_t>(i)]) continue;
    r.coordinate_of[static_cast<std::size_t>(i)] = n_x;
    t.emplace_back(i, n_x, 1.0);
    ++n_x;
  }
  if (n_x == 0) throw std::invalid_argument("constrained_rotor: every DOF is fixed");
  r.T.resize(rotor.n_dofs, n_x);
  r.T.setFromTriplets(t.begin(), t.end());
  r.kind.assign(static_cast<std::size_t>(n_x), CoordinateKind::kPhysical);
  r.omega = VectorXd::Zero(n_x);
  // A selection: T^T X T is exact, no pruning or symmetrisation needed.
  const RotorMatrices& m = rotor.matrices;
  r.matrices.M = r.T.transpose() * m.M * r.T;
  r.matrices.K = r.T.transpose() * m.K * r.T;
  r.matrices.D = r.T.transpose() * m.D * r.T;
  r.matrices.G = r.T.transpose() * m.G * r.T;
  r.matrices.K_c = r.T.transpose() * m.K_c * r.T;
  r.matrices.N_B = r.T.transpose() * m.N_B * r.T;
  return r;
}

// (L2)
LinearRotor craig_bampton(const Rotor& rotor, const CraigBamptonOptions& o) {
  const char* who = "craig_bampton";
  if (o.n_bending < 0 || o.n_torsion < 0) {
    std::ostringstream s;
    s << who << ": mode counts must be >= 0, got n_bending = " << o.n_bending
      << ", n_torsion = " << o.n_torsion;
    throw std::invalid_argument(s.str());
  }
  LinearRotor r;
  r.n_nodes = rotor.n_nodes;
  r.n_dofs = rotor.n_dofs;
  r.fixed = fixed_mask(who, rotor.n_dofs, o.fixed_dofs);
  std::vector<bool> boundary(static_cast<std::size_t>(rotor.n_dofs), false);
  for (int node : o.boundary_nodes) {
    if (node < 0 || node >= rotor.n_nodes) {
      std::ostringstream s;
      s << who << ": boundary node " << node << " does not exist (nodes 0.." << rotor.n_nodes - 1
        << ")";
      throw std::invalid_argument(s.str());
    }
    if (boundary[static_cast<std::size_t>(kNodeDofs * node)]) {
      std::ostringstream s;
      s << who << ": boundary node " << node << " listed twice";
      throw std::invalid_argument(s.str());
    }
    for (int k = 0; k < kNodeDofs; ++k)
      boundary[static_cast<std::size_t>(kNodeDofs * node + k)] = true;
  }
  // Boundary DOFs in node order, interior DOFs in node order (free DOFs only).
  std::vector<int> B, I;
  for (int i = 0; i < rotor.n_dofs; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    if (r.fixed[s]) continue;
    (boundary[s] ? B : I).push_back(i);
  }
  const int n_B = static_cast<int>(B.size()), n_I = static_cast<int>(I.size());
  const RotorMatrices& m = rotor.matrices;

  // Static constraint modes Psi = -K_II^-1 K_IB.
  MatrixXd Psi = MatrixXd::Zero(n_I, n_B);
  if (n_I > 0 && n_B > 0) {
    const Sparse sel_I = selection(rotor.n_dofs, I), sel_B = selection(rotor.n_dofs, B);
    Sparse K_II = sel_I.transpose() * m.K * sel_I;
    const MatrixXd K_IB = MatrixXd(sel_I.transpose() * m.K * sel_B);
    K_II.makeCompressed();
    Eigen::SparseLU<Sparse> lu;
    lu.compute(K_II);
    if (lu.info() != Eigen::Success)
      throw std::runtime_error(std::string(who) +
                               ": interior stiffness K_II is singular: every part of the shaft "
                               "must be held by a boundary node, a fixed DOF or a bearing");
    Psi = -lu.solve(K_IB);
    if (!Psi.allFinite())
      throw std::runtime_error(std::string(who) + ": interior stiffness K_II is singular");
  }

  // Fixed-interface modes per group, mass-normalised on M_II.
  struct Column {
    VectorXd phi;  // size n_I
    double omega;
    CoordinateKind kind;
  };
  std::vector<Column> modes;
  for (CoordinateKind g :
       {CoordinateKind::kBendingX, CoordinateKind::kBendingY, CoordinateKind::kTorsion}) {
    const int wanted = g == CoordinateKind::kTorsion ? o.n_torsion : o.n_bending;
    if (wanted == 0) continue;
    std::vector<int> local, global;  // positions in I, DOF indices
    for (int k = 0; k < n_I; ++k)
      if (group_of(I[static_cast<std::size_t>(k)]) == g) {
        local.push_back(k);
        global.push_back(I[static_cast<std::size_t>(k)]);
      }
    if (static_cast<int>(local.size()) < wanted) {
      std::ostringstream s;
      s << who << ": asked for " << wanted << " " << group_name(g) << " modes, the interior has "
        << local.size() << " DOFs of that group";
      throw std::invalid_argument(s.str());
    }
    const MatrixXd Mg = block(m.M, global);
    const MatrixXd Kg = block(m.K, global);
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(0.5 * (Kg + Kg.transpose()), Mg);
    if (es.info() != Eigen::Success)
      throw std::runtime_error(std::string(who) +
                               ": interior mass matrix is not positive definite (" + group_name(g) +
                               ")");
    for (int j = 0; j < wanted; ++j) {
      Column c;
      c.phi = VectorXd::Zero(n_I);
      for (std::size_t k = 0; k < local.size(); ++k)
        c.phi(local[k]) = es.eigenvectors()(static_cast<Eigen::Index>(k), j);
      c.omega = std::sqrt(std::max(es.eigenvalues()(j), 0.0));
      c.kind = g;
      modes.push_back(std::move(c));
    }
  }

  // T = [E 0; Psi Phi] in the rows of B and I.
  const int n_x = n_B + static_cast<int>(modes.size());
  if (n_x == 0) throw std::invalid_argument(std::string(who) + ": no coordinates retained");
  MatrixXd T = MatrixXd::Zero(rotor.n_dofs, n_x);
  r.coordinate_of.assign(static_cast<std::size_t>(rotor.n_dofs), -1);
  r.kind.assign(static_cast<std::size_t>(n_x), CoordinateKind::kPhysical);
  r.omega = VectorXd::Zero(n_x);
  for (int k = 0; k < n_B; ++k) {
    T(B[static_cast<std::size_t>(k)], k) = 1.0;
    r.coordinate_of[static_cast<std::size_t>(B[static_cast<std::size_t>(k)])] = k;
  }
  for (int k = 0; k < n_I; ++k) T.row(I[static_cast<std::size_t>(k)]).head(n_B) = Psi.row(k);
  for (std::size_t j = 0; j < modes.size(); ++j) {
    const int c = n_B + static_cast<int>(j);
    for (int k = 0; k < n_I; ++k) T(I[static_cast<std::size_t>(k)], c) = modes[j].phi(k);
    r.kind[static_cast<std::size_t>(c)] = modes[j].kind;
    r.omega(c) = modes[j].omega;
  }
  r.T = T.sparseView();
  project_all(m, r);
  return r;
}

// (L3)
LinearRotor modal_rotor(const ReducedRotor& reduced) {
  LinearRotor r;
  r.n_nodes = reduced.n_nodes;
  r.n_dofs = static_cast<int>(reduced.T.rows());
  r.T = reduced.T.sparseView();
  r.matrices = reduced.matrices;
  r.coordinate_of.assign(static_cast<std::size_t>(r.n_dofs), -1);
  r.fixed.assign(static_cast<std::size_t>(r.n_dofs), false);
  for (int i = 0; i < r.n_dofs; ++i)
    r.fixed[static_cast<std::size_t>(i)] = reduced.T.row(i).cwiseAbs().maxCoeff() == 0.0;
  for (ModeKind k : reduced.kind) {
    r.kind.push_back(k == ModeKind::kBendingX   ? CoordinateKind::kBendingX
                     : k == ModeKind::kBendingY ? CoordinateKind::kBendingY
                                                : CoordinateKind::kTorsion);
  }
  r.omega = reduced.omega;
  return r;
}

Eigen::VectorXd to_coordinates(const Rotor& rotor, const LinearRotor& linear,
                               const Eigen::VectorXd& q) {
  if (q.size() != rotor.n_dofs || linear.n_dofs != rotor.n_dofs) {
    std::ostringstream s;
    s << "to_coordinates: state has " << q.size() << " entries, the rotor " << rotor.n_dofs
      << " DOFs and the coordinates " << linear.n_dofs;
    throw std::invalid_argument(s.str());
  }
  Eigen::SimplicialLDLT<Sparse> ldlt(linear.matrices.M);
  if (ldlt.info() != Eigen::Success)
    throw std::runtime_error("to_coordinates: reduced mass matrix is not positive definite");
  const VectorXd rhs = linear.T.transpose() * (rotor.matrices.M * q);
  return ldlt.solve(rhs);
}

Eigen::VectorXd standing_frequencies(const RotorMatrices& matrices) {
  const MatrixXd M(matrices.M), K(matrices.K);
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(0.5 * (K + K.transpose()), M);
  if (es.info() != Eigen::Success)
    throw std::runtime_error("standing_frequencies: mass matrix is not positive definite");
  return es.eigenvalues().cwiseMax(0.0).cwiseSqrt();
}

}  // namespace rubsim::rotor
