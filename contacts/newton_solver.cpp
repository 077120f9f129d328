// Semi-smooth Newton on the Alart-Curnier equations, (N1)-(N8) of newton_solver.h.
#include "contacts/newton_solver.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "contacts/prox.h"

namespace rubsim {

namespace {

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// (P1) into y.
void product(const ContactProblem& problem, const Eigen::VectorXd& La, Eigen::VectorXd& y) {
  for (int j = 0; j < problem.rows(); ++j) {
    double s = problem.b[j];
    for (RowMajorMatrix::InnerIterator it(problem.G, j); it; ++it) s += it.value() * La[it.index()];
    y[j] = s;
  }
}

/// The r rule of prox_solver.h with alpha = 1; returns the number of degenerate rows.
int set_r(const ContactProblem& problem, Eigen::VectorXd& r) {
  const int m = problem.rows();
  double max_diag = 0.0;
  for (int j = 0; j < m; ++j) {
    r[j] = problem.G.coeff(j, j);
    if (r[j] > max_diag) max_diag = r[j];
  }
  const double fallback = max_diag > 0.0 ? 1.0 / max_diag : 1.0;
  const double tiny = kTinyDiagonal * max_diag;
  int tiny_rows = 0;
  auto r_of = [&](double g) {
    if (g > tiny && g > 0.0) return 1.0 / g;
    if (!(g <= tiny)) return g;  // not a number: the first merit is then NaN, kDiverged
    ++tiny_rows;
    return fallback;
  };
  for (const ContactBlock& block : problem.blocks) {
    const int o = block.offset;
    if (!block.active) {
      r.segment(o, block.size).setZero();
      continue;
    }
    if (block.kind == BlockKind::kFriction3D) {
      r[o] = r_of(r[o]);
      const int before = tiny_rows;
      const double r_T = r_of(std::max(r[o + 1], r[o + 2]));
      if (tiny_rows > before) ++tiny_rows;  // a degenerate tangent pair counts twice
      r[o + 1] = r_T;
      r[o + 2] = r_T;
    } else {
      for (int j = o; j < o + block.size; ++j) r[j] = r_of(r[j]);
    }
  }
  return tiny_rows;
}

/// (N1)-(N3) and, if A is given, (N4)'s block A (row stride 6) for one block.
void project_block(const ContactBlock& block, const double* La, const double* y, const double* r,
                   double* Phi, double* A) {
  const int s = block.size;
  if (A) {
    for (std::ptrdiff_t i = 0; i < s; ++i) std::fill(A + 6 * i, A + 6 * i + s, 0.0);
  }
  if (!block.active) {  // P = 0
    for (int i = 0; i < s; ++i) Phi[i] = La[i];
    return;
  }
  double x[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < s; ++i) x[i] = La[i] - r[i] * y[i];  // (N1)
  if (block.kind == BlockKind::kBilateral) {               // P_B = x_B: Phi = R y
    for (int i = 0; i < s; ++i) {
      Phi[i] = La[i] - x[i];
      if (A) A[6 * i + i] = 1.0;
    }
    return;
  }
  // (N2) normal
  const bool closed = x[0] > 0.0;
  const double P_N = closed ? x[0] : 0.0;
  Phi[0] = La[0] - P_N;
  if (A && closed) A[0] = 1.0;
  if (block.kind == BlockKind::kUnilateral) return;
  const double radius = block.mu * P_N;
  if (block.kind == BlockKind::kFriction2D) {
    const double P_T = prox_friction_2d(x[1], block.mu, P_N);
    Phi[1] = La[1] - P_T;
    if (A) {
      if (radius > 0.0 && std::abs(x[1]) <= radius) {
        A[6 + 1] = 1.0;
      } else if (closed) {
        A[6 + 0] = block.mu * (x[1] > 0.0 ? 1.0 : -1.0);  // dP_T/dx_N
      }
    }
    return;
  }
  // kFriction3D: disk of radius mu P_N (N2)
  const double norm_x_T = std::hypot(x[1], x[2]);
  if (radius > 0.0 && norm_x_T <= radius) {
    Phi[1] = La[1] - x[1];
    Phi[2] = La[2] - x[2];
    if (A) {
      A[6 + 1] = 1.0;
      A[12 + 2] = 1.0;
    }
    return;
  }
  if (norm_x_T == 0.0) {  // radius 0 and x_T = 0: P_T = 0 nearby, A_T = 0
    Phi[1] = La[1];
    Phi[2] = La[2];
    return;
  }
  const double n1 = x[1] / norm_x_T, n2 = x[2] / norm_x_T;
  Phi[1] = La[1] - radius * n1;
  Phi[2] = La[2] - radius * n2;
  if (A) {  // (N4) outside the disk
    const double g = radius / norm_x_T;
    A[6 + 1] = g * (1.0 - n1 * n1);
    A[6 + 2] = -g * n1 * n2;
    A[12 + 1] = -g * n1 * n2;
    A[12 + 2] = g * (1.0 - n2 * n2);
    if (closed) {
      A[6 + 0] = block.mu * n1;
      A[12 + 0] = block.mu * n2;
    }
  }
}

/// (N1)-(N3) for all blocks from La and y = G La + b; with_A also fills work.A. Returns psi (N6).
double project_all(const ContactProblem& problem, const Eigen::VectorXd& La,
                   const Eigen::VectorXd& y, const Eigen::VectorXd& r, Eigen::VectorXd& Phi,
                   NewtonWorkspace* work_A) {
  for (const ContactBlock& block : problem.blocks) {
    const int o = block.offset;
    project_block(block, La.data() + o, y.data() + o, r.data() + o, Phi.data() + o,
                  work_A ? work_A->A.row(o).data() : nullptr);
  }
  return 0.5 * Phi.squaredNorm();
}

/// True if the stored pattern key matches G's pattern and the block layout.
bool same_pattern(const ContactProblem& problem, const NewtonWorkspace& work) {
  const int m = problem.rows();
  if (static_cast<int>(work.row_start.size()) != m + 1) return false;
  if (work.pattern_blocks.size() != 2 * problem.blocks.size()) return false;
  for (std::size_t a = 0; a < problem.blocks.size(); ++a) {
    if (work.pattern_blocks[2 * a] != problem.blocks[a].offset ||
        work.pattern_blocks[2 * a + 1] != problem.blocks[a].size) {
      return false;
    }
  }
  std::size_t e = 0;
  for (int j = 0; j < m; ++j) {
    if (work.g_row_start[j] != static_cast<int>(e)) return false;
    for (RowMajorMatrix::InnerIterator it(problem.G, j); it; ++it, ++e) {
      if (e >= work.pattern_inner.size() || work.pattern_inner[e] != it.index()) return false;
    }
  }
  return e == work.pattern_inner.size();
}

/// Builds the pattern of J (G plus the diagonal blocks), its map from G and the pattern key.
void build_pattern(const ContactProblem& problem, NewtonWorkspace& work) {
  const int m = problem.rows();
  work.pattern_blocks.clear();
  work.columns.clear();
  work.block_start.assign(1, 0);
  work.row_start.assign(m + 1, 0);
  work.g_row_start.assign(m + 1, 0);
  work.pattern_inner.clear();
  work.g_position.clear();
  for (const ContactBlock& block : problem.blocks) {
    work.pattern_blocks.push_back(block.offset);
    work.pattern_blocks.push_back(block.size);
    const auto first = static_cast<std::ptrdiff_t>(work.columns.size());
    for (int j = block.offset; j < block.offset + block.size; ++j) {
      work.columns.push_back(j);
      for (RowMajorMatrix::InnerIterator it(problem.G, j); it; ++it) {
        work.columns.push_back(static_cast<int>(it.index()));
      }
    }
    std::sort(work.columns.begin() + first, work.columns.end());
    work.columns.erase(std::unique(work.columns.begin() + first, work.columns.end()),
                       work.columns.end());
    work.block_start.push_back(static_cast<int>(work.columns.size()));
    const int width = static_cast<int>(static_cast<std::ptrdiff_t>(work.columns.size()) - first);
    const auto begin = work.columns.begin() + first;
    for (int j = block.offset; j < block.offset + block.size; ++j) {
      work.row_start[j + 1] = work.row_start[j] + width;
      work.g_row_start[j + 1] = work.g_row_start[j];
      for (RowMajorMatrix::InnerIterator it(problem.G, j); it; ++it) {
        const int c = static_cast<int>(it.index());
        work.pattern_inner.push_back(c);
        work.g_position.push_back(
            static_cast<int>(std::lower_bound(begin, work.columns.end(), c) - begin));
        ++work.g_row_start[j + 1];
      }
    }
  }
  // J by compressed columns, then the map from the row-wise numbering into it.
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(work.row_start[m]);
  for (std::size_t a = 0; a < problem.blocks.size(); ++a) {
    const ContactBlock& block = problem.blocks[a];
    for (int j = block.offset; j < block.offset + block.size; ++j) {
      for (int p = work.block_start[a]; p < work.block_start[a + 1]; ++p) {
        triplets.emplace_back(j, work.columns[p], 0.0);
      }
    }
  }
  work.J.resize(m, m);
  work.J.setFromTriplets(triplets.begin(), triplets.end());
  work.J.makeCompressed();
  work.to_column_major.assign(work.row_start[m], 0);
  const int* outer = work.J.outerIndexPtr();
  const int* inner = work.J.innerIndexPtr();
  for (std::size_t a = 0; a < problem.blocks.size(); ++a) {
    const ContactBlock& block = problem.blocks[a];
    for (int j = block.offset; j < block.offset + block.size; ++j) {
      for (int p = work.block_start[a]; p < work.block_start[a + 1]; ++p) {
        const int c = work.columns[p];
        const int* at = std::lower_bound(inner + outer[c], inner + outer[c + 1], j);
        work.to_column_major[work.row_start[j] + p - work.block_start[a]] =
            static_cast<int>(at - inner);
      }
    }
  }
  work.analysed = false;
}

/// (N4), (N5): J + delta A = I - A + A R G + delta A into work.J's fixed pattern.
void assemble(const ContactProblem& problem, double delta, NewtonWorkspace& work) {
  double* values = work.J.valuePtr();
  std::fill(values, values + work.J.nonZeros(), 0.0);
  for (std::size_t a = 0; a < problem.blocks.size(); ++a) {
    const ContactBlock& block = problem.blocks[a];
    const int o = block.offset;
    const int s = block.size;
    const int base = work.block_start[a];
    // columns o..o+s-1 are contiguous in the sorted union
    const int p0 =
        static_cast<int>(std::lower_bound(work.columns.begin() + base,
                                          work.columns.begin() + work.block_start[a + 1], o) -
                         (work.columns.begin() + base));
    for (int i = o; i < o + s; ++i) {
      const int* to_cm = work.to_column_major.data() + work.row_start[i];
      const double* A_i = work.A.row(i).data();
      for (int lk = 0; lk < s; ++lk) {
        const double coef = A_i[lk] * work.r[o + lk];  // (A R G)(i, :) from row o + lk of G
        if (coef != 0.0) {
          const int* position = work.g_position.data() + work.g_row_start[o + lk];
          for (RowMajorMatrix::InnerIterator it(problem.G, o + lk); it; ++it, ++position) {
            values[to_cm[*position]] += coef * it.value();
          }
        }
        const double identity = i - o == lk ? 1.0 : 0.0;
        values[to_cm[p0 + lk]] += identity - A_i[lk] + delta * A_i[lk];
      }
    }
  }
}

/// Sizes the vectors, builds the pattern of J if it changed and runs the symbolic analysis once
/// per pattern; returns true if it ran the analysis.
bool ensure_sized(const ContactProblem& problem, NewtonWorkspace& work) {
  const int m = problem.rows();
  if (work.y.size() != m) {
    for (Eigen::VectorXd* v : {&work.y, &work.r, &work.Phi, &work.d, &work.rhs, &work.La_trial,
                               &work.y_trial, &work.Phi_trial}) {
      v->setZero(m);
    }
    work.A.setZero(m, 6);
  }
  if (!work.prox.sized_for(m)) work.prox.resize(m);
  if (!same_pattern(problem, work)) build_pattern(problem, work);
  if (work.analysed) return false;
  work.lu.analyzePattern(work.J);
  work.analysed = true;
  return true;
}

/// (N8)
bool converged(const ContactProblem& problem, const NewtonOptions& options,
               const Eigen::VectorXd& La, NewtonWorkspace& work, NewtonStats& stats) {
  bool ok = true;
  if (options.tol_fclib > 0.0) {
    stats.fclib_error = fclib_error(problem, La, work.prox);
    ok = stats.fclib_error <= options.tol_fclib;
  }
  if (ok && options.tol_residual > 0.0) {
    stats.residual = law_residual(problem, La, work.prox);
    ok = stats.residual <= options.tol_residual;
  }
  return ok;
}

}  // namespace

NewtonStats solve_newton(const ContactProblem& problem, const NewtonOptions& options,
                         Eigen::VectorXd& La, NewtonWorkspace& work) {
  validate_layout(problem);
  validate(options);
  const int m = problem.rows();
  if (La.size() != m) La.setZero(m);
  for (const ContactBlock& block : problem.blocks) {
    if (!block.active) La.segment(block.offset, block.size).setZero();
  }
  NewtonStats stats;
  if (m == 0) {  // nothing to solve (and nothing for SparseLU to analyse)
    stats.status = SolveStatus::kConverged;
    return stats;
  }
  stats.analysed = ensure_sized(problem, work);
  if (work.merits.size() != options.nonmonotone_memory) {
    work.merits.setZero(options.nonmonotone_memory);
  }
  stats.tiny_diagonal_rows = set_r(problem, work.r);

  product(problem, La, work.y);
  double psi = project_all(problem, La, work.y, work.r, work.Phi, &work);
  const double norm_Phi_0 = std::sqrt(2.0 * psi);
  work.merits.setConstant(psi);
  int merit_slot = 0;
  stats.status = SolveStatus::kMaxIterations;
  if (!std::isfinite(psi)) {
    stats.status = SolveStatus::kDiverged;
  } else if (converged(problem, options, La, work, stats)) {
    stats.status = SolveStatus::kConverged;
  }
  ProxOptions fallback;
  fallback.max_iterations = options.fallback_sweeps;
  fallback.tol_La = 0.0;
  fallback.tol_residual = 0.0;

  for (int k = 1; k <= options.max_iterations && stats.status == SolveStatus::kMaxIterations; ++k) {
    stats.iterations = k;
    // (N5) regularisation shrinking with the residual
    const double norm_Phi = std::sqrt(2.0 * psi);
    const double delta =
        options.regularisation * (norm_Phi_0 > 0.0 ? std::min(1.0, norm_Phi / norm_Phi_0) : 0.0);
    assemble(problem, delta, work);
    work.lu.factorize(work.J);
    bool accepted = false;
    if (work.lu.info() == Eigen::Success) {
      work.rhs = -work.Phi;
      work.d = work.lu.solve(work.rhs);
      if (work.d.allFinite()) {
        // (N6) non-monotone Armijo backtracking
        const double reference = work.merits.maxCoeff();
        double t = 1.0;
        for (int l = 0; l <= options.max_line_search; ++l, t *= options.beta) {
          work.La_trial = La + t * work.d;
          product(problem, work.La_trial, work.y_trial);
          const double psi_trial =
              project_all(problem, work.La_trial, work.y_trial, work.r, work.Phi_trial, nullptr);
          ++stats.line_search_steps;
          if (psi_trial <= (1.0 - 2.0 * options.sigma * t) * reference) {
            La.swap(work.La_trial);
            work.y.swap(work.y_trial);
            psi = project_all(problem, La, work.y, work.r, work.Phi, &work);
            accepted = true;
            break;
          }
        }
      }
    } else {
      ++stats.factorisation_failures;
    }
    if (!accepted) {  // (N7)
      ++stats.fallbacks;
      solve_prox(problem, fallback, La, work.prox);
      product(problem, La, work.y);
      psi = project_all(problem, La, work.y, work.r, work.Phi, &work);
      work.merits.setConstant(psi);
    }
    merit_slot = (merit_slot + 1) % static_cast<int>(work.merits.size());
    work.merits[merit_slot] = psi;
    if (!std::isfinite(psi)) {
      stats.status = SolveStatus::kDiverged;
    } else if (converged(problem, options, La, work, stats)) {
      stats.status = SolveStatus::kConverged;
    }
  }
  stats.merit = psi;
  stats.fclib_error = fclib_error(problem, La, work.prox);
  stats.residual = law_residual(problem, La, work.prox);
  return stats;
}

double alart_curnier(const ContactProblem& problem, const Eigen::VectorXd& La,
                     NewtonWorkspace& work) {
  validate_layout(problem);
  if (La.size() != problem.rows()) {
    throw std::invalid_argument("alart_curnier: La must have " + std::to_string(problem.rows()) +
                                " rows, got " + std::to_string(La.size()));
  }
  ensure_sized(problem, work);
  set_r(problem, work.r);
  product(problem, La, work.y);
  const double psi = project_all(problem, La, work.y, work.r, work.Phi, &work);
  assemble(problem, 0.0, work);
  return psi;
}

void validate(const NewtonOptions& options) {
  auto fail = [](const std::string& what) {
    throw std::invalid_argument("NewtonOptions: " + what);
  };
  if (!(options.tol_fclib >= 0.0 && std::isfinite(options.tol_fclib))) {
    fail("tol_fclib must be finite and >= 0, got " + std::to_string(options.tol_fclib));
  }
  if (!(options.tol_residual >= 0.0 && std::isfinite(options.tol_residual))) {
    fail("tol_residual must be finite and >= 0, got " + std::to_string(options.tol_residual) +
         " N s");
  }
  if (!(options.tol_fclib > 0.0 || options.tol_residual > 0.0)) {
    fail("tol_fclib or tol_residual must be > 0 (both are 0)");
  }
  if (options.max_iterations < 1) {
    fail("max_iterations must be >= 1, got " + std::to_string(options.max_iterations));
  }
  if (!(options.regularisation >= 0.0 && std::isfinite(options.regularisation))) {
    fail("regularisation must be finite and >= 0, got " + std::to_string(options.regularisation));
  }
  if (!(options.sigma > 0.0 && options.sigma < 0.5)) {
    fail("sigma must be in (0, 0.5), got " + std::to_string(options.sigma));
  }
  if (!(options.beta > 0.0 && options.beta < 1.0)) {
    fail("beta must be in (0, 1), got " + std::to_string(options.beta));
  }
  if (options.max_line_search < 0) {
    fail("max_line_search must be >= 0, got " + std::to_string(options.max_line_search));
  }
  if (options.nonmonotone_memory < 1) {
    fail("nonmonotone_memory must be >= 1, got " + std::to_string(options.nonmonotone_memory));
  }
  if (options.fallback_sweeps < 1) {
    fail("fallback_sweeps must be >= 1, got " + std::to_string(options.fallback_sweeps));
  }
}

}  // namespace rubsim
