#include "engine/factor.h"

#include <cholmod.h>
#include <umfpack.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace rubsim {

struct SparseFactor::Impl {
  std::string owner;
  bool symmetric = true;
  int n = 0;
  // CHOLMOD
  cholmod_common common{};
  bool common_started = false;
  cholmod_sparse* A = nullptr;
  cholmod_factor* L = nullptr;
  std::vector<double> b_buffer;
  // UMFPACK
  std::vector<int> Ap, Ai;
  std::vector<double> Ax;
  void* symbolic = nullptr;
  void* numeric = nullptr;
  std::vector<int> Wi;
  std::vector<double> W, x_buffer;
  double control[UMFPACK_CONTROL];
  double info[UMFPACK_INFO];

  ~Impl() { release(); }

  void release() {
    if (common_started) {
      if (A) cholmod_free_sparse(&A, &common);
      if (L) cholmod_free_factor(&L, &common);
      cholmod_finish(&common);
      common_started = false;
    }
    if (numeric) umfpack_di_free_numeric(&numeric);
    if (symbolic) umfpack_di_free_symbolic(&symbolic);
  }

  // Copies the values of A into the CHOLMOD matrix (lower triangle, stype = -1).
  void copy_lower(const Eigen::SparseMatrix<double>& M) {
    auto* p = static_cast<int*>(A->p);
    auto* i = static_cast<int*>(A->i);
    auto* x = static_cast<double*>(A->x);
    int k = 0;
    for (int col = 0; col < M.outerSize(); ++col) {
      p[col] = k;
      for (Eigen::SparseMatrix<double>::InnerIterator it(M, col); it; ++it) {
        if (it.row() < col) continue;
        i[k] = static_cast<int>(it.row());
        x[k] = it.value();
        ++k;
      }
    }
    p[M.outerSize()] = k;
  }
};

SparseFactor::SparseFactor() : impl_(std::make_unique<Impl>()) {}
SparseFactor::~SparseFactor() = default;
SparseFactor::SparseFactor(SparseFactor&&) noexcept = default;
SparseFactor& SparseFactor::operator=(SparseFactor&&) noexcept = default;

int SparseFactor::size() const { return impl_->n; }
bool SparseFactor::symmetric() const { return impl_->symmetric; }

void SparseFactor::analyze(const Eigen::SparseMatrix<double>& A_in, bool symmetric,
                           const std::string& owner) {
  Impl& s = *impl_;
  s.release();
  s.owner = owner;
  s.symmetric = symmetric;
  Eigen::SparseMatrix<double> A = A_in;
  A.makeCompressed();
  s.n = static_cast<int>(A.rows());
  if (A.rows() != A.cols() || s.n == 0)
    throw std::runtime_error(owner + ": iteration matrix must be square and non-empty");
  if (symmetric) {
    cholmod_start(&s.common);
    s.common_started = true;
    s.common.print = 0;
    // Leave the factor as a packed simplicial LL^T so that solve() can run its own triangular
    // sweeps: cholmod_solve2 allocates temporaries on every call.
    s.common.final_ll = 1;
    s.common.final_super = 0;
    s.common.final_pack = 1;
    s.common.final_monotonic = 1;
    int nnz_lower = 0;
    for (int col = 0; col < A.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(A, col); it; ++it)
        if (it.row() >= col) ++nnz_lower;
    s.A = cholmod_allocate_sparse(s.n, s.n, nnz_lower, 1, 1, -1, CHOLMOD_REAL, &s.common);
    s.copy_lower(A);
    s.L = cholmod_analyze(s.A, &s.common);
    if (!s.L) throw std::runtime_error(owner + ": CHOLMOD analysis failed");
    s.b_buffer.assign(s.n, 0.0);
  } else {
    s.Ap.assign(A.outerIndexPtr(), A.outerIndexPtr() + s.n + 1);
    s.Ai.assign(A.innerIndexPtr(), A.innerIndexPtr() + A.nonZeros());
    s.Ax.assign(A.valuePtr(), A.valuePtr() + A.nonZeros());
    umfpack_di_defaults(s.control);
    s.control[UMFPACK_PRL] = 0;
    // No iterative refinement: the spinning Mhat is mass-dominated and well conditioned, and the
    // refinement sweeps cost ~70 % of a 1000-element shaft's step (measured, bench_rotor).
    s.control[UMFPACK_IRSTEP] = 0;
    const int status = umfpack_di_symbolic(s.n, s.n, s.Ap.data(), s.Ai.data(), s.Ax.data(),
                                           &s.symbolic, s.control, s.info);
    if (status != UMFPACK_OK)
      throw std::runtime_error(owner + ": UMFPACK symbolic analysis failed, status " +
                               std::to_string(status));
    s.Wi.assign(s.n, 0);
    s.W.assign(5 * static_cast<size_t>(s.n), 0.0);
    s.x_buffer.assign(s.n, 0.0);
  }
}

void SparseFactor::factorize(const Eigen::SparseMatrix<double>& A_in) {
  Impl& s = *impl_;
  Eigen::SparseMatrix<double> A = A_in;
  A.makeCompressed();
  if (s.symmetric) {
    s.copy_lower(A);
    cholmod_factorize(s.A, s.L, &s.common);
    if (s.common.status != CHOLMOD_OK || s.L->minor < s.L->n || !s.L->is_ll || s.L->is_super)
      throw std::runtime_error(s.owner + ": iteration matrix is not positive definite (CHOLMOD "
                               "stopped at column " + std::to_string(s.L->minor) + " of " +
                               std::to_string(s.n) + ")");
  } else {
    std::copy(A.valuePtr(), A.valuePtr() + A.nonZeros(), s.Ax.begin());
    if (s.numeric) umfpack_di_free_numeric(&s.numeric);
    const int status = umfpack_di_numeric(s.Ap.data(), s.Ai.data(), s.Ax.data(), s.symbolic,
                                          &s.numeric, s.control, s.info);
    if (status != UMFPACK_OK)
      throw std::runtime_error(s.owner + ": iteration matrix is singular (UMFPACK status " +
                               std::to_string(status) + ")");
  }
}

void SparseFactor::solve(const double* b, double* x) {
  Impl& s = *impl_;
  if (s.symmetric) {
    // A(p, p) = L L^T:  x(p) = L^-T L^-1 b(p), L packed by columns, diagonal first.
    const int* perm = static_cast<const int*>(s.L->Perm);
    const int* Lp = static_cast<const int*>(s.L->p);
    const int* Li = static_cast<const int*>(s.L->i);
    const double* Lx = static_cast<const double*>(s.L->x);
    double* z = s.b_buffer.data();
    for (int k = 0; k < s.n; ++k) z[k] = b[perm[k]];
    for (int j = 0; j < s.n; ++j) {
      z[j] /= Lx[Lp[j]];
      for (int k = Lp[j] + 1; k < Lp[j + 1]; ++k) z[Li[k]] -= Lx[k] * z[j];
    }
    for (int j = s.n - 1; j >= 0; --j) {
      double v = z[j];
      for (int k = Lp[j] + 1; k < Lp[j + 1]; ++k) v -= Lx[k] * z[Li[k]];
      z[j] = v / Lx[Lp[j]];
    }
    for (int k = 0; k < s.n; ++k) x[perm[k]] = z[k];
  } else {
    umfpack_di_wsolve(UMFPACK_A, s.Ap.data(), s.Ai.data(), s.Ax.data(), s.x_buffer.data(), b,
                      s.numeric, s.control, s.info, s.Wi.data(), s.W.data());
    std::memcpy(x, s.x_buffer.data(), sizeof(double) * s.n);
  }
}

}  // namespace rubsim
