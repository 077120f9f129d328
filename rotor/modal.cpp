#include "rotor/modal.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <Eigen/SparseLU>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <iomanip>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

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

// omega^2 below this fraction of the reference c is a rigid-body mode (A1).
constexpr double kRigidStanding = 1e-12;

// (A1a) eigenpairs of M x = mu (K + c M) x as omega^2 = 1 / mu - c, ascending; c is raised
// until K + c M is positive definite. Returns false if that never happens.
bool shifted_inverse(const MatrixXd& Mg, const MatrixXd& Kg, double& c, VectorXd& w2, MatrixXd& X) {
  for (int attempt = 0; attempt < 8; ++attempt, c *= 10.0) {
    const MatrixXd B = Kg + c * Mg;
    Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Mg, B);
    if (es.info() != Eigen::Success) continue;
    const Eigen::Index n = Mg.rows();
    w2.resize(n);
    X.resize(n, n);
    for (Eigen::Index j = 0; j < n; ++j) {  // mu descending = omega^2 ascending
      const Eigen::Index i = n - 1 - j;
      const double mu = es.eigenvalues()(i);
      w2(j) = mu > 0.0 ? 1.0 / mu - c : std::numeric_limits<double>::infinity();
      X.col(j) = es.eigenvectors().col(i);
    }
    return true;
  }
  return false;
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
  const Eigen::Index n = Mg.rows();
  // (A1b) direct form.
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(Kg_sym, Mg);
  if (es.info() != Eigen::Success) {
    throw std::runtime_error(
        "standing_modes: mass matrix is not positive definite on the free DOFs");
  }
  VectorXd w2 = es.eigenvalues();
  MatrixXd X = es.eigenvectors();
  const double w2_max = std::max(w2.maxCoeff(), 0.0);
  // (A1a) shifted inverse form, c from the Rayleigh bound min_i K_ii / M_ii >= omega_1^2, then
  // once more at the lowest elastic omega^2 if that lies far below.
  double c = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (Kg_sym(i, i) > 0.0 && Mg(i, i) > 0.0) c = std::min(c, Kg_sym(i, i) / Mg(i, i));
  }
  VectorXd w2_low;
  MatrixXd X_low;
  bool low = std::isfinite(c) && shifted_inverse(Mg, Kg_sym, c, w2_low, X_low);
  if (low) {
    double c1 = 0.0;
    for (Eigen::Index j = 0; j < n && c1 == 0.0; ++j) {
      if (w2_low(j) > kRigidStanding * c) c1 = w2_low(j);
    }
    if (c1 > 0.0 && c1 < 1e-2 * c) {
      c = c1;
      low = shifted_inverse(Mg, Kg_sym, c, w2_low, X_low);
    }
  }
  if (low) {
    const double split = std::sqrt(c * w2_max);
    for (Eigen::Index j = 0; j < n; ++j) {
      if (w2_low(j) < split) {
        w2(j) = w2_low(j);
        X.col(j) = X_low.col(j);
      }
    }
  }
  const double ref = low ? c : w2_max;
  for (Eigen::Index j = 0; j < n; ++j) {
    Mode m;
    m.omega = w2(j) > kRigidStanding * ref ? std::sqrt(w2(j)) : 0.0;
    m.kind = kind;
    m.shape = VectorXd::Zero(rotor.n_dofs);
    VectorXd x = X.col(j);
    x /= std::sqrt(x.dot(Mg * x));  // x^T M_g x = 1
    for (std::size_t k = 0; k < idx.size(); ++k) m.shape(idx[k]) = x(static_cast<Eigen::Index>(k));
    modes.push_back(std::move(m));
  }
  std::stable_sort(modes.begin(), modes.end(),
                   [](const Mode& a, const Mode& b) { return a.omega < b.omega; });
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
  double c = 1.0;            // reference frequency of (A3) [rad/s]
  int n_rigid = 0;           // rigid-body standing modes (each a double eigenvalue s = 0)
};

struct ModeAtSpeed {
  cd s;
  VectorXcd x;         // coordinates, x^H M x = 1
  VectorXcd v;         // physical displacement P x
  double torsion = 0;  // fraction of the kinetic energy x^H M x in the torsion coordinates
};

struct Spectrum {
  double Omega = 0.0;
  std::vector<ModeAtSpeed> modes;  // ascending |s|
  int n_rigid = 0;                 // eigenvalues removed below the rigid-body floor
  int n_unresolved = 0;            // eigenvalues removed above 1e12 c
  double floor = 0.0;              // the rigid-body floor [rad/s]
};

// Torsion and bending coordinates are not coupled by M (full or reduced), so the kinetic energy
// splits into the two groups.
double torsion_fraction(const VectorXcd& x, const MatrixXd& M, const std::vector<bool>& is_phi) {
  VectorXcd x_phi = x;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!is_phi[i]) x_phi(i) = 0.0;
  }
  const double e = std::real(x.dot(M * x));
  const double e_phi = std::real(x_phi.dot(M * x_phi));
  return e > 0.0 ? e_phi / e : 0.0;
}

constexpr double kUnresolvedMu = 1e-12;  // |mu| below: |s| > 1e12 c, not resolved (A3)

// (A3) all eigenvalues with Im s > omega_min at one speed, by shift-invert (A3a).
Spectrum modes_at_speed(const QuadraticProblem& p, double Omega, double omega_min) {
  const Eigen::Index n = p.M.rows();
  const double c = p.c;
  const MatrixXd Mh = c * c * p.M;
  const MatrixXd Ch = c * (p.D + Omega * p.G);
  const MatrixXd Kh = p.K + Omega * p.K_c;
  // sigma^ = 1 (Q^ nonsingular for PSD K); other shifts only if the LU says it is singular.
  double sigma = 1.0;
  Eigen::PartialPivLU<MatrixXd> lu;
  for (double trial : {1.0, 1.37, 0.73}) {
    sigma = trial;
    lu.compute(sigma * sigma * Mh + sigma * Ch + Kh);
    if (lu.rcond() > 0.0) break;  // not exactly singular
  }
  const MatrixXd X = lu.solve(Ch + sigma * Mh);
  const MatrixXd Y = lu.solve(Mh);
  MatrixXd B(2 * n, 2 * n);
  B.topLeftCorner(n, n) = -X;
  B.topRightCorner(n, n) = -Y;
  B.bottomLeftCorner(n, n) = MatrixXd::Identity(n, n) - sigma * X;
  B.bottomRightCorner(n, n) = -sigma * Y;
  // Real Schur first; it fails for some speeds of the nominally mounted rig (a near-defective
  // pair), then the complex Schur form of the same matrix.
  VectorXcd mu;
  Eigen::MatrixXcd V;
  Eigen::EigenSolver<MatrixXd> es(B, true);
  if (es.info() == Eigen::Success) {
    mu = es.eigenvalues();
    V = es.eigenvectors();
  } else {
    Eigen::ComplexEigenSolver<Eigen::MatrixXcd> ces(B.cast<cd>(), true);
    if (ces.info() != Eigen::Success)
      throw std::runtime_error("campbell: eigenvalue iteration did not converge at Omega = " +
                               std::to_string(Omega) + " rad/s");
    mu = ces.eigenvalues();
    V = ces.eigenvectors();
  }
  Spectrum out;
  out.Omega = Omega;
  // A rigid-body mode is a Jordan block at s = 0: its computed eigenvalues spread by
  // sqrt(eps ||B||) around mu = -1 / sigma^, i.e. |s^| of that order.
  const double floor_h = 100.0 * std::sqrt(std::numeric_limits<double>::epsilon() *
                                           std::max(1.0, B.lpNorm<Eigen::Infinity>()));
  out.floor = floor_h * c;
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    if (std::abs(mu(j)) < kUnresolvedMu) {
      ++out.n_unresolved;
      continue;
    }
    const cd sh = sigma + 1.0 / mu(j);
    if (std::abs(sh) < floor_h) {
      ++out.n_rigid;
      continue;
    }
    const cd s = c * sh;
    if (!(s.imag() > omega_min)) continue;
    VectorXcd x = V.col(j).head(n);
    const double e = std::real(x.dot(p.M * x));
    if (e > 0.0) x /= std::sqrt(e);
    VectorXcd v = p.P.cast<cd>() * x;
    const double t = torsion_fraction(x, p.M, p.is_phi);
    out.modes.push_back({s, std::move(x), std::move(v), t});
  }
  // Lowest undamped natural frequency |s| first: heavily damped high modes (Kelvin-Voigt damping
  // makes them overdamped-like with small Im s) stay at the end.
  std::sort(out.modes.begin(), out.modes.end(), [](const ModeAtSpeed& a, const ModeAtSpeed& b) {
    return std::abs(a.s) < std::abs(b.s);
  });
  return out;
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

// (A5) thresholds of an accepted tracking step.
constexpr double kMacAccept = 0.9;
constexpr double kMacMargin = 0.5;
constexpr double kJump = 0.5;
constexpr double kDegenerate = 1e-6;  // relative |s_i - s_j| of a degenerate pair (above the
                                      // round-off of (A3a) on the textbook rotors, 1e-9)

// A track's mode at one speed, with the M-orthonormal basis of its degenerate cluster.
struct TrackState {
  ModeAtSpeed mode;
  Eigen::MatrixXcd cluster;  // n x k, k >= 1 (k = 1: the mode itself)
  bool lost = false;
};

// M-orthonormal bases of the degenerate clusters of a spectrum, one per mode.
std::vector<Eigen::MatrixXcd> clusters(const Spectrum& sp, const MatrixXd& M) {
  const std::size_t nm = sp.modes.size();
  std::vector<Eigen::MatrixXcd> out(nm);
  for (std::size_t a = 0; a < nm; ++a) {
    std::vector<std::size_t> members;
    for (std::size_t b = 0; b < nm; ++b) {
      if (std::abs(sp.modes[b].s - sp.modes[a].s) <= kDegenerate * std::abs(sp.modes[a].s))
        members.push_back(b);
    }
    Eigen::MatrixXcd U(sp.modes[a].x.size(), 0);
    for (std::size_t b : members) {
      VectorXcd u = sp.modes[b].x;
      for (Eigen::Index k = 0; k < U.cols(); ++k) u -= U.col(k) * U.col(k).dot(M * u);
      const double e = std::real(u.dot(M * u));
      if (!(e > 1e-12)) continue;
      U.conservativeResize(Eigen::NoChange, U.cols() + 1);
      U.col(U.cols() - 1) = u / std::sqrt(e);
    }
    out[a] = U;
  }
  return out;
}

// (A5) energy fraction of b (x^H M x = 1) in the subspace U (M-orthonormal columns).
double mac(const Eigen::MatrixXcd& U, const VectorXcd& b, const MatrixXd& M) {
  return (U.adjoint() * (M * b)).squaredNorm();
}

// (A5) greedy assignment of states to the modes of `sp`; `ok` tells whether the step is
// accepted. assigned[t] = -1: no mode left.
std::vector<int> assign(const std::vector<TrackState>& states, const Spectrum& sp,
                        const MatrixXd& M, bool& ok, double& worst_mac) {
  const std::size_t nt = states.size(), nm = sp.modes.size();
  MatrixXd C = MatrixXd::Zero(static_cast<Eigen::Index>(nt), static_cast<Eigen::Index>(nm));
  for (std::size_t t = 0; t < nt; ++t) {
    if (states[t].lost) continue;
    for (std::size_t m = 0; m < nm; ++m) C(t, m) = mac(states[t].cluster, sp.modes[m].x, M);
  }
  std::vector<int> assigned(nt, -1);
  std::vector<bool> taken(nm, false);
  for (std::size_t round = 0; round < nt; ++round) {
    double best = -1.0;
    int bt = -1, bm = -1;
    for (std::size_t t = 0; t < nt; ++t) {
      if (assigned[t] >= 0 || states[t].lost) continue;
      for (std::size_t m = 0; m < nm; ++m) {
        if (!taken[m] && C(t, m) > best) {
          best = C(t, m);
          bt = static_cast<int>(t);
          bm = static_cast<int>(m);
        }
      }
    }
    if (bt < 0) break;
    assigned[bt] = bm;
    taken[bm] = true;
  }
  ok = true;
  worst_mac = 1.0;
  for (std::size_t t = 0; t < nt; ++t) {
    if (states[t].lost) continue;
    const int m = assigned[t];
    if (m < 0) {
      ok = false;
      worst_mac = 0.0;
      continue;
    }
    const cd s_b = sp.modes[m].s, s_a = states[t].mode.s;
    // The next candidate, leaving out the modes degenerate with m at b and those taken by the
    // tracks degenerate with t at a (interchangeable there: their values are equal).
    double second = 0.0;
    for (std::size_t k = 0; k < nm; ++k) {
      if (static_cast<int>(k) == m) continue;
      if (std::abs(sp.modes[k].s - s_b) <= kDegenerate * std::abs(s_b)) continue;
      bool mate = false;
      for (std::size_t u = 0; u < nt && !mate; ++u) {
        mate = u != t && assigned[u] == static_cast<int>(k) && !states[u].lost &&
               std::abs(states[u].mode.s - s_a) <= kDegenerate * std::abs(s_a);
      }
      if (!mate) second = std::max(second, C(t, k));
    }
    worst_mac = std::min(worst_mac, C(t, m));
    // A track degenerate at a (a pair splitting, e.g. from Omega = 0) may take either member:
    // the values at a are equal; the margin applies to tracks with one mode at a.
    const bool split = states[t].cluster.cols() > 1;
    if (C(t, m) < kMacAccept || (!split && C(t, m) - second < kMacMargin) ||
        std::abs(s_b - s_a) > kJump * std::max(std::abs(s_a), std::abs(s_b)))
      ok = false;
  }
  return assigned;
}

struct Tracker {
  const QuadraticProblem& p;
  const CampbellOptions& o;
  std::vector<double> refined;
  std::vector<std::string> warnings;
  int max_rigid = 0, max_unresolved = 0, min_rigid = std::numeric_limits<int>::max();
  double floor = 0.0;

  Spectrum solve(double Omega) {
    Spectrum sp = modes_at_speed(p, Omega, o.omega_min);
    max_rigid = std::max(max_rigid, sp.n_rigid);
    min_rigid = std::min(min_rigid, sp.n_rigid);
    max_unresolved = std::max(max_unresolved, sp.n_unresolved);
    floor = std::max(floor, sp.floor);
    return sp;
  }

  // New states of the tracks at the modes `assigned` of `sp`.
  std::vector<TrackState> advance(const std::vector<TrackState>& states, const Spectrum& sp,
                                  const std::vector<int>& assigned) {
    const std::vector<Eigen::MatrixXcd> cl = clusters(sp, p.M);
    std::vector<TrackState> next = states;
    for (std::size_t t = 0; t < states.size(); ++t) {
      if (states[t].lost) continue;
      if (assigned[t] < 0) {
        next[t].lost = true;
        continue;
      }
      next[t].mode = sp.modes[assigned[t]];
      next[t].cluster = cl[assigned[t]];
    }
    return next;
  }

  // (A5) states at Omega_b from states at Omega_a, bisecting until every step is accepted.
  // `path` receives the states at every speed evaluated after Omega_a, in order.
  std::vector<TrackState> step(const std::vector<TrackState>& states, double Omega_a,
                               double Omega_b, int depth,
                               std::vector<std::pair<double, std::vector<TrackState>>>* path) {
    const Spectrum sp = solve(Omega_b);
    bool ok = false;
    double worst = 0.0;
    const std::vector<int> a = assign(states, sp, p.M, ok, worst);
    if (!ok && depth < o.max_refinement) {
      const double mid = 0.5 * (Omega_a + Omega_b);
      refined.push_back(mid);
      const std::vector<TrackState> s_mid = step(states, Omega_a, mid, depth + 1, path);
      return step(s_mid, mid, Omega_b, depth + 1, path);
    }
    if (!ok) {
      std::ostringstream w;
      w << "campbell: tracking between Omega = " << Omega_a << " and " << Omega_b
        << " rad/s is ambiguous at the finest bisection (lowest MAC " << worst << ")";
      warnings.push_back(w.str());
    }
    std::vector<TrackState> next = advance(states, sp, a);
    if (path) path->emplace_back(Omega_b, next);
    return next;
  }
};

// (A6) Illinois iteration for the root of omega_t(Omega) - order Omega between two evaluated
// states of track t (f changes sign).
CriticalSpeed root_on_track(Tracker& tr, std::size_t t, double order, double Wa,
                            std::vector<TrackState> Sa, double Wb, std::vector<TrackState> Sb) {
  auto f_of = [&](const std::vector<TrackState>& S, double W) {
    return S[t].mode.s.imag() - order * W;
  };
  double fa = f_of(Sa, Wa), fb = f_of(Sb, Wb);
  int side = 0;
  for (int it = 0; it < 100 && std::abs(Wb - Wa) > 1e-10 * std::max(std::abs(Wa), std::abs(Wb));
       ++it) {
    const double W = (fa * Wb - fb * Wa) / (fa - fb);
    // Continue track t alone from the nearer end.
    const bool from_a = std::abs(W - Wa) <= std::abs(W - Wb);
    const std::vector<TrackState>& S0 = from_a ? Sa : Sb;
    std::vector<TrackState> one(S0.size());
    for (std::size_t k = 0; k < S0.size(); ++k) one[k].lost = true;
    one[t] = S0[t];
    const std::vector<TrackState> S = tr.step(one, from_a ? Wa : Wb, W, 0, nullptr);
    if (S[t].lost) break;
    const double f = f_of(S, W);
    if (f == 0.0) {
      Wa = Wb = W;
      Sa = Sb = S;
      break;
    }
    if ((f > 0.0) == (fa > 0.0)) {
      Wa = W;
      Sa = S;
      fa = f;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      Wb = W;
      Sb = S;
      fb = f;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
  }
  const bool take_a = std::abs(fa) <= std::abs(fb);
  const double W = (fa * Wb - fb * Wa) / (fa - fb);
  CriticalSpeed c;
  c.track = static_cast<int>(t);
  c.Omega = std::isfinite(W) ? W : (take_a ? Wa : Wb);
  c.order = order;
  // The whirl of the mode at the root; for a degenerate pair (any combination is a mode) the
  // caller takes the track's label.
  const TrackState& end = (take_a ? Sa : Sb)[t];
  c.whirl = end.mode.torsion > 0.5 || end.cluster.cols() > 1
                ? Whirl::kNone
                : whirl_of(end.mode.v, tr.p.n_nodes, tr.o);
  return c;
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
  for (double k : o.critical_orders) {
    if (!(k > 0.0) || !std::isfinite(k)) {
      std::ostringstream s;
      s << "campbell: critical speed order must be > 0, got " << k;
      throw std::invalid_argument(s.str());
    }
  }
  if (o.max_refinement < 0) throw std::invalid_argument("campbell: max_refinement must be >= 0");
  const Eigen::LLT<MatrixXd> llt(p.M);
  if (llt.info() != Eigen::Success) {
    throw std::runtime_error("campbell: mass matrix is not positive definite on the free DOFs");
  }

  Tracker tr{p, o, {}, {}, 0, 0, std::numeric_limits<int>::max(), 0.0};
  CampbellDiagram diagram;
  diagram.speeds = speeds;
  diagram.omega_ref = p.c;
  diagram.critical_orders = o.critical_orders;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // First speed: the n_modes lowest |s|.
  const Spectrum first = tr.solve(speeds[0]);
  const std::size_t nt = std::min<std::size_t>(o.n_modes, first.modes.size());
  std::vector<TrackState> states(nt);
  {
    const std::vector<Eigen::MatrixXcd> cl = clusters(first, p.M);
    for (std::size_t t = 0; t < nt; ++t) {
      states[t].mode = first.modes[t];
      states[t].cluster = cl[t];
    }
  }
  diagram.tracks.resize(nt);
  // Every evaluated speed along the path with the states there (for the critical speeds).
  std::vector<std::pair<double, std::vector<TrackState>>> path{{speeds[0], states}};
  std::vector<std::size_t> grid_index{0};  // position in `path` of each grid speed
  for (std::size_t k = 1; k < speeds.size(); ++k) {
    states = tr.step(states, speeds[k - 1], speeds[k], 0, &path);
    grid_index.push_back(path.size() - 1);
  }

  std::vector<int> torsional_votes(nt, 0);
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    const std::vector<TrackState>& S = path[grid_index[k]].second;
    for (std::size_t t = 0; t < nt; ++t) {
      CampbellTrack& track = diagram.tracks[t];
      if (S[t].lost) {
        track.omega.push_back(nan);
        track.zeta.push_back(nan);
        track.whirl.push_back(Whirl::kNone);
        continue;
      }
      const ModeAtSpeed& m = S[t].mode;
      track.omega.push_back(m.s.imag());
      track.zeta.push_back(-m.s.real() / std::abs(m.s));
      const bool torsional = m.torsion > 0.5;
      torsional_votes[t] += torsional ? 1 : -1;
      track.whirl.push_back(torsional ? Whirl::kNone : whirl_of(m.v, p.n_nodes, o));
    }
  }
  for (std::size_t t = 0; t < nt; ++t) {
    CampbellTrack& track = diagram.tracks[t];
    const auto nf = std::count(track.whirl.begin(), track.whirl.end(), Whirl::kForward);
    const auto nb = std::count(track.whirl.begin(), track.whirl.end(), Whirl::kBackward);
    track.label = nf > nb ? Whirl::kForward : (nb > nf ? Whirl::kBackward : Whirl::kNone);
    track.torsional = torsional_votes[t] > 0;
  }

  // (A6) critical speeds: sign changes of omega_t - k Omega between evaluated speeds.
  for (double order : o.critical_orders) {
    std::vector<CriticalSpeed> found;
    for (std::size_t t = 0; t < nt; ++t) {
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        const TrackState& a = path[k].second[t];
        const TrackState& b = path[k + 1].second[t];
        if (a.lost || b.lost) continue;
        const double fa = a.mode.s.imag() - order * path[k].first;
        const double fb = b.mode.s.imag() - order * path[k + 1].first;
        if (!((fa > 0.0 && fb <= 0.0) || (fa < 0.0 && fb >= 0.0))) continue;
        if (fb == 0.0 && k + 2 < path.size()) continue;  // counted at the next interval
        CriticalSpeed c = root_on_track(tr, t, order, path[k].first, path[k].second,
                                        path[k + 1].first, path[k + 1].second);
        if (c.whirl == Whirl::kNone) c.whirl = diagram.tracks[t].label;
        c.torsional = diagram.tracks[t].torsional;
        found.push_back(c);
      }
    }
    std::sort(found.begin(), found.end(),
              [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.Omega < b.Omega; });
    diagram.critical.insert(diagram.critical.end(), found.begin(), found.end());
  }

  // Removed eigenvalues and tracking, reported.
  std::sort(tr.refined.begin(), tr.refined.end());
  diagram.refined = tr.refined;
  diagram.warnings = tr.warnings;
  const auto num = [](double x) {
    std::ostringstream s;
    s << std::setprecision(4) << x;
    return s.str();
  };
  if (tr.max_rigid > 0) {
    const std::string what = "campbell: " +
                             (tr.min_rigid == tr.max_rigid ? std::to_string(tr.max_rigid)
                                                           : std::to_string(tr.min_rigid) + " to " +
                                                                 std::to_string(tr.max_rigid)) +
                             " eigenvalues at s = 0 (|s| < " + num(tr.floor) +
                             " rad/s) removed per speed as rigid-body modes; the standing rotor "
                             "has " +
                             std::to_string(p.n_rigid) + " rigid-body mode(s), 2 eigenvalues each";
    if (tr.max_rigid <= 2 * p.n_rigid)
      diagram.notes.push_back(what);
    else
      diagram.warnings.push_back(what + ": vibration modes below the floor may be lost");
  }
  if (tr.max_unresolved > 0) {
    diagram.warnings.push_back("campbell: " + std::to_string(tr.max_unresolved) +
                               " eigenvalues above " + num(p.c / kUnresolvedMu) +
                               " rad/s are not resolved (DOFs of negligible mass); not tracked");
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

namespace {

// c of (A3) and the rigid-body count from the standing modes.
void set_reference(QuadraticProblem& p, const std::vector<double>& omega) {
  double c = 0.0;
  p.n_rigid = 0;
  for (double w : omega) {
    if (w > 0.0)
      c = c > 0.0 ? std::min(c, w) : w;
    else
      ++p.n_rigid;
  }
  p.c = c > 0.0 ? c : 1.0;
}

}  // namespace

CampbellDiagram campbell(const Rotor& rotor, const std::vector<double>& speeds,
                         const CampbellOptions& options, const std::vector<int>& fixed_dofs) {
  // Nodal coordinates of the free DOFs; shift-invert (A3a) resolves the low modes whatever the
  // spread of the spectrum, so no change of basis is needed.
  const std::vector<bool> fixed = fixed_mask(rotor.n_dofs, fixed_dofs);
  std::vector<int> idx;
  for (int i = 0; i < rotor.n_dofs; ++i) {
    if (!fixed[i]) idx.push_back(i);
  }
  const RotorMatrices& m = rotor.matrices;
  QuadraticProblem p;
  p.M = MatrixXd(m.M)(idx, idx);
  p.K = MatrixXd(m.K)(idx, idx);
  p.D = MatrixXd(m.D)(idx, idx);
  p.G = MatrixXd(m.G)(idx, idx);
  p.K_c = MatrixXd(m.K_c)(idx, idx);
  p.P = MatrixXd::Zero(rotor.n_dofs, static_cast<Eigen::Index>(idx.size()));
  for (std::size_t k = 0; k < idx.size(); ++k) {
    p.P(idx[k], static_cast<Eigen::Index>(k)) = 1.0;
    p.is_phi.push_back(idx[k] % kNodeDofs == static_cast<int>(NodeDof::kPhi));
  }
  p.n_nodes = rotor.n_nodes;
  std::vector<double> omega;
  for (const Mode& mode : standing_modes(rotor, fixed_dofs)) omega.push_back(mode.omega);
  set_reference(p, omega);
  return campbell_impl(p, speeds, options);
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
  set_reference(
      p, std::vector<double>(reduced.omega.data(), reduced.omega.data() + reduced.omega.size()));
  return campbell_impl(p, speeds, options);
}

std::vector<CriticalSpeed> critical_speeds(const CampbellDiagram& diagram, double order) {
  // The orders computed are those of CampbellOptions::critical_orders; a tracked order with no
  // crossing gives an empty list, so the order is looked up in the options' record.
  std::vector<CriticalSpeed> out;
  bool known = false;
  for (double k : diagram.critical_orders) known = known || k == order;
  if (!known) {
    std::ostringstream s;
    s << "critical_speeds: order " << order
      << " was not computed; add it to CampbellOptions::critical_orders";
    throw std::invalid_argument(s.str());
  }
  for (const CriticalSpeed& c : diagram.critical) {
    if (c.order == order) out.push_back(c);
  }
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
