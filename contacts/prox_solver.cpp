// Prox Gauss-Seidel and Jacobi on a ContactProblem, equations (Q1)-(Q6) of prox_solver.h.
// Nothing here allocates once the ProxWorkspace is sized: the sparse rows are read with
// InnerIterator, block-local vectors live on the stack.
#include "contacts/prox_solver.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "contacts/prox.h"

namespace rubsim {

namespace {

using RowMajorMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

constexpr int kMaxBlockRows = 6;

/// (Q1) on one row: (G La + b)_j.
inline double row_product(const RowMajorMatrix& G, const Eigen::VectorXd& b,
                          const Eigen::VectorXd& La, int j) {
  double y = b[j];
  for (RowMajorMatrix::InnerIterator it(G, j); it; ++it) y += it.value() * La[it.index()];
  return y;
}

/// (Q1) on all rows, into y.
void full_product(const ContactProblem& problem, const Eigen::VectorXd& La, Eigen::VectorXd& y) {
  for (int j = 0; j < problem.rows(); ++j) y[j] = row_product(problem.G, problem.b, La, j);
}

/// Fills diag, G_ii and r for the active blocks (the r rule of prox_solver.h); returns the number
/// of degenerate rows.
int setup(const ContactProblem& problem, double alpha, ProxWorkspace& work) {
  double max_diag = 0.0;
  for (const ContactBlock& block : problem.blocks) {
    for (int j = block.offset; j < block.offset + block.size; ++j) {
      double* G_ii_row = work.G_ii.row(j).data();
      std::fill(G_ii_row, G_ii_row + kMaxBlockRows, 0.0);
      work.diag[j] = 0.0;
      if (!block.active) continue;
      for (RowMajorMatrix::InnerIterator it(problem.G, j); it; ++it) {
        const int c = static_cast<int>(it.index()) - block.offset;
        if (c >= 0 && c < block.size) G_ii_row[c] += it.value();
      }
      work.diag[j] = G_ii_row[j - block.offset];
      if (work.diag[j] > max_diag) max_diag = work.diag[j];
    }
  }
  const double fallback = max_diag > 0.0 ? alpha / max_diag : alpha;
  const double tiny = kTinyDiagonal * max_diag;
  int tiny_rows = 0;
  auto r_of = [&](double d) {
    if (d > tiny && d > 0.0) return alpha / d;
    if (!(d <= tiny)) return d;  // not a number: keep it, the sweep then reports kDiverged
    ++tiny_rows;
    return fallback;
  };
  for (const ContactBlock& block : problem.blocks) {
    const int o = block.offset;
    if (!block.active) {
      work.r.segment(o, block.size).setZero();
      continue;
    }
    if (block.kind == BlockKind::kFriction3D) {
      work.r[o] = r_of(work.diag[o]);
      // One r_T for both tangents (see the header); a degenerate tangent pair counts twice.
      const int before = tiny_rows;
      const double r_T = r_of(std::max(work.diag[o + 1], work.diag[o + 2]));
      if (tiny_rows > before) ++tiny_rows;
      work.r[o + 1] = r_T;
      work.r[o + 2] = r_T;
    } else {
      for (int j = o; j < o + block.size; ++j) work.r[j] = r_of(work.diag[j]);
    }
  }
  return tiny_rows;
}

/// y += G_ii(:, c) d on the block's rows.
inline void add_column(const ProxWorkspace& work, int o, int size, int c, double d, double* y) {
  for (int k = 0; k < size; ++k) y[k] += work.G_ii(o + k, c) * d;
}

/// One visit of a block: y holds (Q1) on its rows for the current La. Runs up to
/// local_iterations sweeps of (Q2)-(Q4) on the block, keeping y = G La + b on its rows, and
/// returns |La_new - La_old|_inf over the block.
double visit_block(const ContactBlock& block, const ProxWorkspace& work, int local_iterations,
                   double* y, double* La) {
  const int o = block.offset;
  const int size = block.size;
  const double* r = work.r.data() + o;
  double La_start[kMaxBlockRows];
  for (int c = 0; c < size; ++c) La_start[c] = La[c];
  double first_step = 0.0;
  for (int local = 0; local < local_iterations; ++local) {
    double step = 0.0;
    switch (block.kind) {
      case BlockKind::kBilateral:
        for (int c = 0; c < size; ++c) {
          const double d = -r[c] * y[c];  // (Q4)
          La[c] += d;
          add_column(work, o, size, c, d, y);
          step = std::max(step, std::abs(d));
        }
        break;
      case BlockKind::kUnilateral:
      case BlockKind::kFriction2D:
      case BlockKind::kFriction3D: {
        const double d_N = prox_normal(La[0] - r[0] * y[0]) - La[0];  // (Q2)
        La[0] += d_N;
        add_column(work, o, size, 0, d_N, y);
        step = std::abs(d_N);
        if (block.kind == BlockKind::kFriction2D) {
          // (Q3)
          const double d_T = prox_friction_2d(La[1] - r[1] * y[1], block.mu, La[0]) - La[1];
          La[1] += d_T;
          add_column(work, o, size, 1, d_T, y);
          step = std::max(step, std::abs(d_T));
        } else if (block.kind == BlockKind::kFriction3D) {
          const Eigen::Vector2d x(La[1] - r[1] * y[1], La[2] - r[2] * y[2]);
          const Eigen::Vector2d La_T = prox_friction_3d(x, block.mu, La[0]);  // (Q3)
          const double d_T1 = La_T[0] - La[1];
          const double d_T2 = La_T[1] - La[2];
          La[1] = La_T[0];
          La[2] = La_T[1];
          add_column(work, o, size, 1, d_T1, y);
          add_column(work, o, size, 2, d_T2, y);
          step = std::max({step, std::abs(d_T1), std::abs(d_T2)});
        }
        break;
      }
    }
    if (local == 0) first_step = step;
    if (!(step > kLocalRelativeStep * first_step)) break;
  }
  double change = 0.0;
  for (int c = 0; c < size; ++c) change = std::max(change, std::abs(La[c] - La_start[c]));
  return change;
}

struct SweepResult {
  double change = 0.0;   ///< |La_new - La_old|_inf
  double La_inf = 0.0;   ///< |La_new|_inf
  double sum_abs = 0.0;  ///< sum |La_new|: finite iff every entry is
};

/// One Gauss-Seidel or Jacobi sweep over the active blocks.
SweepResult sweep(const ContactProblem& problem, const ProxOptions& options, ProxWorkspace& work,
                  Eigen::VectorXd& La) {
  const bool jacobi = options.method == ProxMethod::kJacobi;
  if (jacobi) full_product(problem, La, work.y);  // (Q1) from the previous iterate
  SweepResult result;
  double y[kMaxBlockRows];
  for (const ContactBlock& block : problem.blocks) {
    if (!block.active) continue;
    const int o = block.offset;
    for (int c = 0; c < block.size; ++c) {
      y[c] = jacobi ? work.y[o + c] : row_product(problem.G, problem.b, La, o + c);  // (Q1)
    }
    const double change = visit_block(block, work, options.local_iterations, y, La.data() + o);
    result.change = std::max(result.change, change);
    for (int c = 0; c < block.size; ++c) {
      const double a = std::abs(La[o + c]);
      result.La_inf = std::max(result.La_inf, a);
      result.sum_abs += a;
    }
  }
  return result;
}

/// (Q5) for one block: accumulates |e_a|^2, given u = G La + b in u.
double block_error_squared(const ContactBlock& block, const Eigen::VectorXd& La,
                           const Eigen::VectorXd& u) {
  const int o = block.offset;
  if (!block.active) return La.segment(o, block.size).squaredNorm();
  switch (block.kind) {
    case BlockKind::kBilateral:
      return u.segment(o, block.size).squaredNorm();
    case BlockKind::kUnilateral: {
      const double e = La[o] - prox_normal(La[o] - u[o]);
      return e * e;
    }
    case BlockKind::kFriction2D: {
      // (X4) on (x_N, x_T, 0), written out in the plane: |x_T| for hypot(x_T, 0) (equal by the
      // C standard), no second tangent.
      const double x_N = La[o] - (u[o] + block.mu * std::abs(u[o + 1])), x_T = La[o + 1] - u[o + 1];
      const double t = std::abs(x_T), mu = block.mu;
      double p_N = x_N, p_T = x_T;
      if (!(x_N >= 0.0 && t <= mu * x_N)) {
        if (mu * t <= -x_N) {
          p_N = p_T = 0.0;
        } else {
          p_N = (x_N + mu * t) / (1.0 + mu * mu);
          p_T = (mu * p_N / t) * x_T;
        }
      }
      return Eigen::Vector2d(La[o] - p_N, La[o + 1] - p_T).squaredNorm();
    }
    case BlockKind::kFriction3D: {
      const double norm_u_T = std::hypot(u[o + 1], u[o + 2]);
      const Eigen::Vector3d La_a = La.segment<3>(o);
      const Eigen::Vector3d u_tilde(u[o] + block.mu * norm_u_T, u[o + 1], u[o + 2]);
      return (La_a - project_coulomb_cone(La_a - u_tilde, block.mu)).squaredNorm();
    }
  }
  return 0.0;
}

/// When to evaluate fclib_error (one product with G, as much work as a sweep) in the tol_fclib
/// test: from the error decay between the last two checks, predict the sweeps still needed and
/// check again after half of them, and never later than sqrt(k) sweeps after sweep k. Checks
/// thus cost O(sqrt(iterations)) products instead of one per sweep, and a solve runs at most
/// sqrt(k) sweeps past the first sweep k that meets the tolerance.
struct FclibCheckSchedule {
  int next = 1;  ///< sweep after which to check
  int k_last = 0;
  double e_last = 0.0;
  void update(int k, double e, double tol) {
    const int cap = std::max(1, static_cast<int>(std::sqrt(static_cast<double>(k))));
    int interval = cap;
    if (k_last > 0 && e < e_last && e > 0.0) {
      const double rate = std::log(e / e_last) / (k - k_last);  // < 0 per sweep
      const double needed = std::log(tol / e) / rate;
      interval = static_cast<int>(std::clamp(0.5 * needed, 1.0, static_cast<double>(cap)));
    }
    k_last = k;
    e_last = e;
    next = k + interval;
  }
};

void ensure_sized(const ContactProblem& problem, ProxWorkspace& work) {
  if (!work.sized_for(problem.rows())) work.resize(problem.rows());
}

/// law_residual for y = G La + b already in y.
double residual_of(const ContactProblem& problem, const Eigen::VectorXd& La,
                   const Eigen::VectorXd& y) {
  double residual = 0.0;
  for (const ContactBlock& block : problem.blocks) {
    const int o = block.offset;
    if (!block.active) {
      residual = std::max(residual, La.segment(o, block.size).lpNorm<Eigen::Infinity>());
      continue;
    }
    switch (block.kind) {
      case BlockKind::kBilateral:
        residual = std::max(residual, y.segment(o, block.size).lpNorm<Eigen::Infinity>());
        break;
      case BlockKind::kUnilateral:
      case BlockKind::kFriction2D:
      case BlockKind::kFriction3D: {
        residual = std::max(residual, std::abs(La[o] - prox_normal(La[o] - y[o])));
        if (block.kind == BlockKind::kFriction2D) {
          const double e = La[o + 1] - prox_friction_2d(La[o + 1] - y[o + 1], block.mu, La[o]);
          residual = std::max(residual, std::abs(e));
        } else if (block.kind == BlockKind::kFriction3D) {
          const Eigen::Vector2d La_T(La[o + 1], La[o + 2]);
          const Eigen::Vector2d x(La[o + 1] - y[o + 1], La[o + 2] - y[o + 2]);
          const Eigen::Vector2d e = La_T - prox_friction_3d(x, block.mu, La[o]);
          residual = std::max(residual, e.lpNorm<Eigen::Infinity>());
        }
        break;
      }
    }
    if (std::isnan(residual)) return residual;
  }
  return residual;
}

/// (Q6) for u = G La + b already in u. max(|b|, |La|, |u|) as the root of the largest squared
/// norm: the same number (the square root is monotonic and correctly rounded), one root.
double fclib_error_of(const ContactProblem& problem, const Eigen::VectorXd& La,
                      const Eigen::VectorXd& u) {
  double sum = 0.0;
  for (const ContactBlock& block : problem.blocks) sum += block_error_squared(block, La, u);
  const double scale =
      std::sqrt(std::max({problem.b.squaredNorm(), La.squaredNorm(), u.squaredNorm()}));
  const double error = std::sqrt(sum);
  return scale > std::numeric_limits<double>::epsilon() ? error / scale : error;
}

}  // namespace

void ProxWorkspace::resize(int m) {
  y.setZero(m);
  La_old.setZero(m);
  r.setZero(m);
  diag.setZero(m);
  G_ii.setZero(m, 6);
}

double law_residual(const ContactProblem& problem, const Eigen::VectorXd& La, ProxWorkspace& work) {
  ensure_sized(problem, work);
  full_product(problem, La, work.y);
  return residual_of(problem, La, work.y);
}

double fclib_error(const ContactProblem& problem, const Eigen::VectorXd& La, ProxWorkspace& work) {
  ensure_sized(problem, work);
  full_product(problem, La, work.y);
  return fclib_error_of(problem, La, work.y);
}

SolveStats solve_prox(const ContactProblem& problem, const ProxOptions& options,
                      Eigen::VectorXd& La, ProxWorkspace& work) {
  validate_layout(problem);
  validate(options);
  const int m = problem.rows();
  if (La.size() != m) La.setZero(m);
  ensure_sized(problem, work);
  for (const ContactBlock& block : problem.blocks) {
    if (!block.active) La.segment(block.offset, block.size).setZero();
  }
  SolveStats stats;
  stats.tiny_diagonal_rows = setup(problem, options.alpha, work);
  const bool fclib_test = options.tol_fclib > 0.0;
  FclibCheckSchedule schedule;
  bool y_current = false;  // work.y = G La + b at the current La (from the last test)
  stats.status = SolveStatus::kMaxIterations;
  for (int k = 1; k <= options.max_iterations; ++k) {
    work.La_old = La;
    const SweepResult sweep_result = sweep(problem, options, work, La);
    y_current = false;
    stats.iterations = k;
    if (!std::isfinite(sweep_result.sum_abs) || !std::isfinite(sweep_result.change)) {
      La = work.La_old;
      stats.status = SolveStatus::kDiverged;
      stats.change = sweep_result.change;
      break;
    }
    stats.change = sweep_result.change;
    if (fclib_test) {
      if (k != schedule.next && k != options.max_iterations) continue;
      stats.fclib_error = fclib_error(problem, La, work);
      y_current = true;
      if (stats.fclib_error <= options.tol_fclib) {
        stats.status = SolveStatus::kConverged;
        break;
      }
      schedule.update(k, stats.fclib_error, options.tol_fclib);
    } else if (sweep_result.change <= options.tol_La * (1.0 + sweep_result.La_inf)) {
      stats.residual = law_residual(problem, La, work);
      y_current = true;
      if (stats.residual <= options.tol_residual) {
        stats.status = SolveStatus::kConverged;
        break;
      }
    }
  }
  // The exit figures at the final La. When the last test was at the final La, work.y still
  // holds G La + b and stats.fclib_error (fclib test) or stats.residual (the other) its figure.
  if (!y_current) full_product(problem, La, work.y);
  if (fclib_test || !y_current) stats.residual = residual_of(problem, La, work.y);
  if (fclib_test && !y_current) stats.fclib_error = fclib_error_of(problem, La, work.y);
  return stats;
}

void validate(const ProxOptions& options) {
  if (!(options.alpha > 0.0 && options.alpha < 2.0)) {
    throw std::invalid_argument("ProxOptions: alpha must be in (0, 2), got " +
                                std::to_string(options.alpha));
  }
  if (!(options.tol_La >= 0.0 && std::isfinite(options.tol_La))) {
    throw std::invalid_argument("ProxOptions: tol_La must be finite and >= 0, got " +
                                std::to_string(options.tol_La) + " N s");
  }
  if (!(options.tol_residual >= 0.0 && std::isfinite(options.tol_residual))) {
    throw std::invalid_argument("ProxOptions: tol_residual must be finite and >= 0, got " +
                                std::to_string(options.tol_residual) + " m/s");
  }
  if (!(options.tol_fclib >= 0.0 && std::isfinite(options.tol_fclib))) {
    throw std::invalid_argument("ProxOptions: tol_fclib must be finite and >= 0, got " +
                                std::to_string(options.tol_fclib));
  }
  if (options.max_iterations < 1) {
    throw std::invalid_argument("ProxOptions: max_iterations must be >= 1, got " +
                                std::to_string(options.max_iterations));
  }
  if (options.local_iterations < 1) {
    throw std::invalid_argument("ProxOptions: local_iterations must be >= 1, got " +
                                std::to_string(options.local_iterations));
  }
}

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged:
      return "converged";
    case SolveStatus::kMaxIterations:
      return "max_iterations";
    case SolveStatus::kDiverged:
      return "diverged";
  }
  return "unknown";
}

}  // namespace rubsim
