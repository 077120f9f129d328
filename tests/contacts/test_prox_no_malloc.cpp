// solve_prox, law_residual and fclib_error allocate nothing once the ProxWorkspace is sized
// (design section 2: no heap allocation inside a step after the first one).
//
// This file and the kernel sources it is linked with are compiled with EIGEN_RUNTIME_NO_MALLOC
// (tests/contacts/CMakeLists.txt), so any Eigen allocation while set_is_malloc_allowed(false)
// aborts; a replaced global operator new counts every other heap allocation (std::vector,
// std::string).
#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "contacts/fclib_io.h"
#include "contacts/prox_solver.h"

#ifndef EIGEN_RUNTIME_NO_MALLOC
#error "test_prox_no_malloc.cpp must be compiled with EIGEN_RUNTIME_NO_MALLOC"
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// AddressSanitizer brings its own operator new (the nothrow and array forms Catch2 uses
// included) and reports a mismatch against a replacement: under ASan (RUBSIM_SANITIZE) only
// Eigen's no-malloc check runs, as in tests/engine/test_h5_series.cpp.
#if !defined(__SANITIZE_ADDRESS__)
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#endif

TEST_CASE("solve_prox does not allocate once the workspace is sized", "[contacts][solver]") {
  const rubsim::ContactProblem problem =
      rubsim::read_fclib_problem(std::string(RUBSIM_FCLIB_DIR) + "/Box_Stacks-i0122-82-5.hdf5");
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  rubsim::ProxWorkspace work;
  work.resize(problem.rows());
  for (const rubsim::ProxMethod method :
       {rubsim::ProxMethod::kGaussSeidel, rubsim::ProxMethod::kJacobi}) {
    for (const double tol_fclib : {0.0, 1e-8}) {
      rubsim::ProxOptions options;
      options.method = method;
      options.alpha = method == rubsim::ProxMethod::kJacobi ? 0.3 : 1.0;
      options.max_iterations = 200;
      options.local_iterations = 5;
      options.tol_fclib = tol_fclib;
      La.setZero();
      const long before = g_allocations.load();
      Eigen::internal::set_is_malloc_allowed(false);
      const rubsim::SolveStats stats = rubsim::solve_prox(problem, options, La, work);
      const double residual = rubsim::law_residual(problem, La, work);
      const double error = rubsim::fclib_error(problem, La, work);
      Eigen::internal::set_is_malloc_allowed(true);
      REQUIRE(g_allocations.load() == before);
      REQUIRE(stats.iterations > 0);
      REQUIRE(std::isfinite(residual));
      REQUIRE(std::isfinite(error));
    }
  }
#if !defined(__SANITIZE_ADDRESS__)
  const long at_end = g_allocations.load();
  std::vector<double> probe(16, 1.0);  // the counter is live: a heap allocation is counted
  REQUIRE(g_allocations.load() > at_end);
  REQUIRE(probe.back() == 1.0);
#endif
}
