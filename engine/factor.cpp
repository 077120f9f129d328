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
  cholmod_dense* X = nullptr;
  cholmod_dense* Y = nullptr;
  cholmod_dense* E = nullptr;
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
      if (X) cholmod_free_dense(&X, &common);
      if (Y) cholmod_free_dense(&Y, &common);
      if (E) cholmod_free_dense(&E, &common);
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
    if (s.common.status != CHOLMOD_OK || s.L->minor < s.L->n)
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
    std::memcpy(s.b_buffer.data(), b, sizeof(double) * s.n);
    cholmod_dense B{};
    B.nrow = B.ncol = 0;
    B.nrow = static_cast<size_t>(s.n);
    B.ncol = 1;
    B.nzmax = static_cast<size_t>(s.n);
    B.d = static_cast<size_t>(s.n);
    B.x = s.b_buffer.data();
    B.z = nullptr;
    B.xtype = CHOLMOD_REAL;
    B.dtype = CHOLMOD_DOUBLE;
    cholmod_solve2(CHOLMOD_A, s.L, &B, nullptr, &s.X, nullptr, &s.Y, &s.E, &s.common);
    std::memcpy(x, s.X->x, sizeof(double) * s.n);
  } else {
    umfpack_di_wsolve(UMFPACK_A, s.Ap.data(), s.Ai.data(), s.Ax.data(), s.x_buffer.data(), b,
                      s.numeric, s.control, s.info, s.Wi.data(), s.W.data());
    std::memcpy(x, s.x_buffer.data(), sizeof(double) * s.n);
  }
}

}  // namespace rubsim
