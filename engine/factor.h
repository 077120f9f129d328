// Sparse factorisation of an iteration matrix Mhat (S3), reused across steps.
//
// Symmetric positive definite Mhat: CHOLMOD analysis (fill-reducing ordering) and factorisation
// into a packed simplicial LL^T; the triangular sweeps of solve() run on that factor in place.
// Unsymmetric Mhat (gyroscopic or circulatory terms): UMFPACK LU.
// analyze() runs the symbolic analysis once per sparsity pattern; factorize() the numeric
// factorisation when the values change; solve() allocates nothing after its first call.
#pragma once

#include <Eigen/SparseCore>
#include <memory>
#include <string>
#include <vector>

namespace rubsim {

class SparseFactor {
 public:
  SparseFactor();
  ~SparseFactor();
  SparseFactor(SparseFactor&&) noexcept;
  SparseFactor& operator=(SparseFactor&&) noexcept;
  SparseFactor(const SparseFactor&) = delete;
  SparseFactor& operator=(const SparseFactor&) = delete;

  /// Symbolic analysis of the pattern of A (n x n, compressed). `symmetric` selects CHOLMOD.
  /// `owner` names the body in error messages.
  void analyze(const Eigen::SparseMatrix<double>& A, bool symmetric, const std::string& owner);
  /// Numeric factorisation of A (same pattern as analyze). Throws std::runtime_error naming the
  /// owner when A is not positive definite (CHOLMOD) or singular (UMFPACK).
  void factorize(const Eigen::SparseMatrix<double>& A);
  /// x = A^-1 b; b and x of size n, may alias. No allocation after the first call.
  void solve(const double* b, double* x);
  int size() const;
  bool symmetric() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rubsim
