#include "rotor/modal.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

namespace rubsim::rotor {
namespace {

using cd = std::complex<double>;
using Eigen::MatrixXd;
using Eigen::VectorXcd;
using Eigen::VectorXd;

// DOFs of one standing-mode group (A1) at one node.
std::vector<NodeDof> group_dofs(ModeKind kind) {
  switch (kind) {
    case ModeKind::kBendingX:
      return {NodeDof::kUx, NodeDof::kBetaY};
    case ModeKind::kBendingY:
      return {NodeDof::kUy, NodeDof::kBetaX};
    case ModeKind::kTorsion:
      return {NodeDof::kPhi};
  }
  return {};
}

// Mask of fixed DOFs; validates the indices.
std::vector<bool> fixed_mask(int n_dofs, const std::vector<int>& fixed_dofs) {
  std::vector<bool> fixed(n_dofs, false);
  for (int d : fixed_dofs) {
    if (d < 0 || d >= n_dofs) {
      std::ostringstream s;
      s << "rotor analysis: fixed DOF " << d << " does not exist (DOFs 0.." << n_dofs - 1 << ")";
      throw std::invalid_argument(s.str());
    }
    fixed[d] = true;
  }
  return fixed;
}

// Free DOFs of a group, in node order.
std::vector<int> group_free_dofs(const Rotor& rotor, ModeKind kind,
                                 const std::vector<bool>& fixed) {
  std::vector<int> idx;
  for (int n = 0; n < rotor.n_nodes; ++n) {
    for (NodeDof d : group_dofs(kind)) {
      const int i = dof_index(n, d);
      if (!fixed[i]) idx.push_back(i);
    }
  }
  return idx;
}

// (A1) modes of one group, shapes expanded to n_dofs.
std::vector<Mode> group_modes(const Rotor& rotor, ModeKind kind, const std::vector<bool>& fixed,
                              const MatrixXd& M, const MatrixXd& K) {
  const std::vector<int> idx = group_free_dofs(rotor, kind, fixed);
  std::vector<Mode> modes;
  if (idx.empty()) return modes;
  const MatrixXd Mg = M(idx, idx);
  const MatrixXd Kg = K(idx, idx);
  const MatrixXd Kg_sym = 0.5 * (Kg + Kg.transpose());
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kg_sym, Mg);
  if (es.info() != Eigen::Success) {
    throw std::runtime_error(
        "standing_modes: mass matrix is not positive definite on the free DOFs");
  }
  for (Eigen::Index j = 0; j < es.eigenvalues().size(); ++j) {
    Mode m;
    m.omega = std::sqrt(std::max(es.eigenvalues()(j), 0.0));
    m.kind = kind;
    m.shape = VectorXd::Zero(rotor.n_dofs);
    for (std::size_t k = 0; k < idx.size(); ++k) m.shape(idx[k]) = es.eigenvectors()(k, j);
    modes.push_back(std::move(m));
  }
  return modes;
}

Eigen::SparseMatrix<double> project(const Eigen::SparseMatrix<double>& X, const MatrixXd& T) {
  const MatrixXd Xr = T.transpose() * (X * T);
  const double ref = Xr.cwiseAbs().maxCoeff();
  return Xr.sparseView(ref, 1e-13);
}

// ---- Campbell ----------------------------------------------------------------------------------

// The problem (A3) in some coordinates x, with physical displacement P x.
struct QuadraticProblem {
  MatrixXd M, K, D, G, K_c;  // n x n
  MatrixXd P;                // n_dofs x n
  int n_nodes = 0;
  std::vector<bool> is_phi;  // size n: coordinate belongs to the torsion group
};

struct ModeAtSpeed {
  cd s;
  VectorXcd v;         // physical displacement, unit norm
  double torsion = 0;  // fraction of the kinetic energy x^H M x in the torsion coordinates
};

// Torsion and bending coordinates are not coupled by M (full or reduced), so the kinetic energy
// splits into the two groups.
double torsion_fraction(const VectorXcd& x, const MatrixXd& M, const std::vector<bool>& is_phi) {
  const VectorXd a = x.real(), b = x.imag();
  VectorXd a_phi = a, b_phi = b;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!is_phi[i]) a_phi(i) = b_phi(i) = 0.0;
  }
  // x^H M x = a^T M a + b^T M b for symmetric M.
  const double e = a.dot(M * a) + b.dot(M * b);
  const double e_phi = a_phi.dot(M * a_phi) + b_phi.dot(M * b_phi);
  return e > 0.0 ? e_phi / e : 0.0;
}

std::vector<ModeAtSpeed> modes_at_speed(const QuadraticProblem& p, const Eigen::LLT<MatrixXd>& llt,
                                        double Omega, double omega_min) {
  const Eigen::Index n = p.M.rows();
  MatrixXd A = MatrixXd::Zero(2 * n, 2 * n);
  A.topRightCorner(n, n).setIdentity();
  A.bottomLeftCorner(n, n) = -llt.solve(p.K + Omega * p.K_c);
  A.bottomRightCorner(n, n) = -llt.solve(p.D + Omega * p.G);
  // Real Schur first; it fails for some speeds of the nominally mounted rig (a near-defective
  // pair), then the complex Schur form of the same matrix.
  VectorXcd lambda;
  Eigen::MatrixXcd V;
  Eigen::EigenSolver<MatrixXd> es(A, true);
  if (es.info() == Eigen::Success) {
    lambda = es.eigenvalues();
    V = es.eigenvectors();
  } else {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> ces(A.cast<cd>(), true);
    if (ces.info() != Eigen::Success)
      throw std::runtime_error("campbell: eigenvalue iteration did not converge at Omega = " +
                               std::to_string(Omega) + " rad/s");
    lambda = ces.eigenvalues();
    V = ces.eigenvectors();
  }
  // Round-off floor: a rigid-body mode (a Jordan block at s = 0) comes out as |s| of order
  // sqrt(eps ||A||); 10 times that is not a vibration mode.
  const double floor =
      10.0 * std::sqrt(std::numeric_limits<double>::epsilon() * A.lpNorm<Eigen::Infinity>());
  std::vector<ModeAtSpeed> modes;
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    const cd s = lambda(j);
    if (!(s.imag() > omega_min) || std::abs(s) <= floor) continue;
    const VectorXcd x = V.col(j).head(n);
    VectorXcd v = p.P.cast<cd>() * x;
    const double nv = v.norm();
    if (nv > 0.0) v /= nv;
    modes.push_back({s, std::move(v), torsion_fraction(x, p.M, p.is_phi)});
  }
  // Lowest undamped natural frequency |s| first: heavily damped high modes (Kelvin-Voigt damping
  // makes them overdamped-like with small Im s) stay at the end.
  std::sort(modes.begin(), modes.end(), [](const ModeAtSpeed& a, const ModeAtSpeed& b) {
    return std::abs(a.s) < std::abs(b.s);
  });
  return modes;
}

double mac(const VectorXcd& a, const VectorXcd& b) {
  return std::norm(a.dot(b)) / (a.squaredNorm() * b.squaredNorm());
}

// (A4) whirl sense from the node orbits.
Whirl whirl_of(const VectorXcd& v, int n_nodes, const CampbellOptions& o) {
  const cd i(0.0, 1.0);
  double pf = 0.0, pb = 0.0;
  for (int n = 0; n < n_nodes; ++n) {
    if (o.whirl_node >= 0 && n != o.whirl_node) continue;
    const cd X = v(dof_index(n, NodeDof::kUx)), Y = v(dof_index(n, NodeDof::kUy));
    pf += std::norm(X + i * Y);
    pb += std::norm(X - i * Y);
  }
  if (!(pf + pb > 0.0) || std::abs(pf - pb) < o.whirl_margin * (pf + pb)) return Whirl::kNone;
  return pf > pb ? Whirl::kForward : Whirl::kBackward;
}

CampbellDiagram campbell_impl(const QuadraticProblem& p, const std::vector<double>& speeds,
                              const CampbellOptions& o) {
  if (speeds.empty()) throw std::invalid_argument("campbell: needs at least one speed");
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    if (!std::isfinite(speeds[k])) {
      std::ostringstream s;
      s << "campbell: speed " << k << " must be finite, got " << speeds[k] << " rad/s";
      throw std::invalid_argument(s.str());
    }
  }
  if (o.n_modes <= 0) throw std::invalid_argument("campbell: n_modes must be > 0");
  if (o.whirl_node >= p.n_nodes) {
    throw std::invalid_argument("campbell: whirl_node " + std::to_string(o.whirl_node) +
                                " does not exist");
  }
  const Eigen::LLT<MatrixXd> llt(p.M);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("campbell: mass matrix is not positive definite on the free DOFs");
  }

  CampbellDiagram diagram;
  diagram.speeds = speeds;
  std::vector<VectorXcd> last;  // last physical vector of each track
  std::vector<int> torsional_votes;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const std::vector<ModeAtSpeed> modes = modes_at_speed(p, llt, speeds[k], o.omega_min);
    if (k == 0) {
      const std::size_t n = std::min<std::size_t>(o.n_modes, modes.size());
      diagram.tracks.resize(n);
      last.resize(n);
      torsional_votes.assign(n, 0);
    }
    // (A5) greedy assignment of the tracks to the modes by decreasing MAC.
    const std::size_t nt = diagram.tracks.size();
    std::vector<int> assigned(nt, -1);
    if (k == 0) {
      std::iota(assigned.begin(), assigned.end(), 0);
    } else {
      std::vector<bool> taken(modes.size(), false);
      for (std::size_t round = 0; round < nt; ++round) {
        double best = -1.0;
        int bt = -1, bm = -1;
        for (std::size_t t = 0; t < nt; ++t) {
          if (assigned[t] >= 0) continue;
          for (std::size_t m = 0; m < modes.size(); ++m) {
            if (taken[m]) continue;
            const double c = mac(last[t], modes[m].v);
            if (c > best) {
              best = c;
              bt = static_cast<int>(t);
              bm = static_cast<int>(m);
            }
          }
        }
        if (bt < 0) break;
        assigned[bt] = bm;
        taken[bm] = true;
      }
    }
    for (std::size_t t = 0; t < nt; ++t) {
      CampbellTrack& track = diagram.tracks[t];
      if (assigned[t] < 0) {
        track.omega.push_back(nan);
        track.zeta.push_back(nan);
        track.whirl.push_back(Whirl::kNone);
        continue;
      }
      const ModeAtSpeed& m = modes[assigned[t]];
      track.omega.push_back(m.s.imag());
      track.zeta.push_back(-m.s.real() / std::abs(m.s));
      const bool torsional = m.torsion > 0.5;
      torsional_votes[t] += torsional ? 1 : -1;
      track.whirl.push_back(torsional ? Whirl::kNone : whirl_of(m.v, p.n_nodes, o));
      last[t] = m.v;
    }
  }

  for (std::size_t t = 0; t < diagram.tracks.size(); ++t) {
    CampbellTrack& track = diagram.tracks[t];
    const auto nf = std::count(track.whirl.begin(), track.whirl.end(), Whirl::kForward);
    const auto nb = std::count(track.whirl.begin(), track.whirl.end(), Whirl::kBackward);
    track.label = nf > nb ? Whirl::kForward : (nb > nf ? Whirl::kBackward : Whirl::kNone);
    track.torsional = torsional_votes[t] > 0;
  }
  return diagram;
}

Eigen::SparseMatrix<cd> complex_matrix(const Eigen::SparseMatrix<double>& re,
                                       const Eigen::SparseMatrix<double>& im) {
  return re.cast<cd>() + cd(0.0, 1.0) * im.cast<cd>();
}

// (A2) basis of the lowest wanted[g] modes of each group g (x, y, torsion); wanted[g] < 0: all.
ReducedRotor reduce_impl(const Rotor& rotor, const std::array<int, 3>& wanted,
                         const std::vector<int>& fixed_dofs) {
  const std::vector<bool> fixed = fixed_mask(rotor.n_dofs, fixed_dofs);
  const MatrixXd M(rotor.matrices.M), K(rotor.matrices.K);
  ReducedRotor r;
  r.n_nodes = rotor.n_nodes;
  std::vector<Mode> cols;
  const ModeKind kinds[3] = {ModeKind::kBendingX, ModeKind::kBendingY, ModeKind::kTorsion};
  const char* names[3] = {"x-plane bending", "y-plane bending", "torsion"};
  for (int g = 0; g < 3; ++g) {
    std::vector<Mode> modes = group_modes(rotor, kinds[g], fixed, M, K);
    const int n = wanted[g] < 0 ? static_cast<int>(modes.size()) : wanted[g];
    if (static_cast<int>(modes.size()) < n) {
      std::ostringstream s;
      s << "reduce_modal: asked for " << n << " " << names[g] << " modes, the rotor has "
        << modes.size();
      throw std::invalid_argument(s.str());
    }
    for (int j = 0; j < n; ++j) cols.push_back(std::move(modes[j]));
  }
  const int n_r = static_cast<int>(cols.size());
  r.T.resize(rotor.n_dofs, n_r);
  r.omega.resize(n_r);
  for (int j = 0; j < n_r; ++j) {
    r.T.col(j) = cols[j].shape;
    r.omega(j) = cols[j].omega;
    r.kind.push_back(cols[j].kind);
  }
  const RotorMatrices& m = rotor.matrices;
  r.matrices.M = project(m.M, r.T);
  r.matrices.K = project(m.K, r.T);
  r.matrices.D = project(m.D, r.T);
  r.matrices.G = project(m.G, r.T);
  r.matrices.K_c = project(m.K_c, r.T);
  r.matrices.N_B = project(m.N_B, r.T);
  return r;
}

}  // namespace

std::vector<Mode> standing_modes(const Rotor& rotor, const std::vector<int>& fixed_dofs) {
  const std::vector<bool> fixed = fixed_mask(rotor.n_dofs, fixed_dofs);
  const MatrixXd M(rotor.matrices.M), K(rotor.matrices.K);
  std::vector<Mode> modes;
  for (ModeKind kind : {ModeKind::kBendingX, ModeKind::kBendingY, ModeKind::kTorsion}) {
    std::vector<Mode> g = group_modes(rotor, kind, fixed, M, K);
    modes.insert(modes.end(), std::make_move_iterator(g.begin()), std::make_move_iterator(g.end()));
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [](const Mode& a, const Mode& b) { return a.omega < b.omega; });
  return modes;
}

std::vector<double> frequencies(const std::vector<Mode>& modes, ModeKind kind) {
  std::vector<double> w;
  for (const Mode& m : modes) {
    if (m.kind == kind) w.push_back(m.omega);
  }
  return w;
}

ReducedRotor reduce_modal(const Rotor& rotor, int n_bending, int n_torsion,
                          const std::vector<int>& fixed_dofs) {
  if (n_bending < 0 || n_torsion < 0 || n_bending + n_torsion == 0) {
    std::ostringstream s;
    s << "reduce_modal: mode counts must be >= 0 and not both 0, got n_bending = " << n_bending
      << ", n_torsion = " << n_torsion;
    throw std::invalid_argument(s.str());
  }
  return reduce_impl(rotor, {n_bending, n_bending, n_torsion}, fixed_dofs);
}

CampbellDiagram campbell(const Rotor& rotor, const std::vector<double>& speeds,
                         const CampbellOptions& options, const std::vector<int>& fixed_dofs) {
  // The complete standing-mode basis of the free DOFs (a similarity transformation, so the
  // eigenvalues are those of the full model): the first-order form in modal coordinates is far
  // better conditioned than in nodal ones (measured: 1e-9 instead of 1e-5 relative on the low
  // modes of a 13-node rotor with internal damping).
  return campbell(reduce_impl(rotor, {-1, -1, -1}, fixed_dofs), speeds, options);
}

CampbellDiagram campbell(const ReducedRotor& reduced, const std::vector<double>& speeds,
                         const CampbellOptions& options) {
  const RotorMatrices& m = reduced.matrices;
  QuadraticProblem p;
  p.M = MatrixXd(m.M);
  p.K = MatrixXd(m.K);
  p.D = MatrixXd(m.D);
  p.G = MatrixXd(m.G);
  p.K_c = MatrixXd(m.K_c);
  p.P = reduced.T;
  p.n_nodes = reduced.n_nodes;
  for (ModeKind k : reduced.kind) p.is_phi.push_back(k == ModeKind::kTorsion);
  return campbell_impl(p, speeds, options);
}

std::vector<CriticalSpeed> critical_speeds(const CampbellDiagram& diagram, double order) {
  std::vector<CriticalSpeed> out;
  const std::vector<double>& W = diagram.speeds;
  for (std::size_t t = 0; t < diagram.tracks.size(); ++t) {
    const CampbellTrack& track = diagram.tracks[t];
    for (std::size_t k = 0; k + 1 < W.size(); ++k) {
      const double f0 = track.omega[k] - order * W[k];
      const double f1 = track.omega[k + 1] - order * W[k + 1];
      if (!std::isfinite(f0) || !std::isfinite(f1)) continue;
      if (!((f0 > 0.0 && f1 <= 0.0) || (f0 < 0.0 && f1 >= 0.0))) continue;
      CriticalSpeed c;
      c.track = static_cast<int>(t);
      c.Omega = W[k] - f0 * (W[k + 1] - W[k]) / (f1 - f0);  // (A6)
      const Whirl w = std::abs(f0) < std::abs(f1) ? track.whirl[k] : track.whirl[k + 1];
      c.whirl = w != Whirl::kNone ? w : track.label;
      c.torsional = track.torsional;
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(),
            [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.Omega < b.Omega; });
  return out;
}

Eigen::VectorXcd harmonic_response(const RotorMatrices& m, double Omega, double w,
                                   const Eigen::VectorXcd& F, const std::vector<int>& fixed_dofs) {
  const int n = static_cast<int>(m.M.rows());
  if (F.size() != n) {
    throw std::invalid_argument("harmonic_response: force has size " + std::to_string(F.size()) +
                                ", the rotor has " + std::to_string(n) + " DOFs");
  }
  const std::vector<bool> fixed = fixed_mask(n, fixed_dofs);
  // (A7) dynamic stiffness.
  const Eigen::SparseMatrix<double> re = m.K + Omega * m.K_c - w * w * m.M;
  const Eigen::SparseMatrix<double> im = w * (m.D + Omega * m.G);
  const Eigen::SparseMatrix<cd> A = complex_matrix(re, im);

  // Restrict to the free DOFs.
  std::vector<int> map(n, -1);
  int nf = 0;
  for (int i = 0; i < n; ++i) {
    if (!fixed[i]) map[i] = nf++;
  }
  std::vector<Eigen::Triplet<cd>> t;
  for (int j = 0; j < A.outerSize(); ++j) {
    for (Eigen::SparseMatrix<cd>::InnerIterator it(A, j); it; ++it) {
      const int r = map[it.row()], c = map[it.col()];
      if (r >= 0 && c >= 0) t.emplace_back(r, c, it.value());
    }
  }
  Eigen::SparseMatrix<cd> Af(nf, nf);
  Af.setFromTriplets(t.begin(), t.end());
  Af.makeCompressed();
  VectorXcd Ff(nf);
  for (int i = 0; i < n; ++i) {
    if (map[i] >= 0) Ff(map[i]) = F(i);
  }
  Eigen::SparseLU<Eigen::SparseMatrix<cd>> lu;
  lu.compute(Af);
  if (lu.info() != Eigen::Success) {
    throw std::runtime_error("harmonic_response: dynamic stiffness is singular at Omega = " +
                             std::to_string(Omega) + " rad/s, w = " + std::to_string(w) + " rad/s");
  }
  const VectorXcd Qf = lu.solve(Ff);
  VectorXcd Q = VectorXcd::Zero(n);
  for (int i = 0; i < n; ++i) {
    if (map[i] >= 0) Q(i) = Qf(map[i]);
  }
  return Q;
}

Eigen::VectorXcd unbalance_response(const Rotor& rotor, double Omega,
                                    const std::vector<int>& fixed_dofs) {
  return harmonic_response(rotor.matrices, Omega, Omega, unbalance_phasor(rotor, Omega),
                           fixed_dofs);
}

}  // namespace rubsim::rotor
