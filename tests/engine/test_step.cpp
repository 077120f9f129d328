// The step pipeline: no allocation after the first step, dense and sparse Delassus paths give the
// same step, Gauss-Seidel and Jacobi agree, the three integrators converge to one solution.
#include <catch2/catch.hpp>

#include "tests/support/malloc_counter.h"
#include <cmath>
#include <cstdlib>
#include <vector>

#include "engine/data.h"
#include "engine/stages.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/tolerances.h"


using namespace rubsim;

namespace {

Options sink_options() {
  Options o;
  o.dt = 1e-4;
  o.prox.tol_La = 1e-13;
  o.prox.tol_residual = 1e-13;
  o.prox.max_iterations = 100000;
  return o;
}

}  // namespace

TEST_CASE("no heap allocation inside a step after the first", "[engine][alloc]") {
  for (IntegratorKind integrator : {IntegratorKind::kMoreauJeanTheta, IntegratorKind::kMoreauMidpoint,
                                    IntegratorKind::kHalfExplicit}) {
    for (DelassusMethod delassus : {DelassusMethod::kSparse, DelassusMethod::kDense}) {
      CAPTURE(to_string(integrator), static_cast<int>(delassus));
      Options o = sink_options();
      o.integrator = integrator;
      o.delassus = delassus;
      const Model model = test::kitchen_sink(o);
      Data data = make_data(model);
      step(model, data);
      int active_max = 0;
      test::count_mallocs(true);
      Eigen::internal::set_is_malloc_allowed(false);  // Eigen asserts on its own allocations
      for (int k = 0; k < 3000; ++k) {
        step(model, data);
        active_max = std::max(active_max, data.step_stats.active_contacts);
      }
      Eigen::internal::set_is_malloc_allowed(true);
      test::count_mallocs(false);
      CHECK(test::malloc_count() == 0);
      CHECK(active_max >= 3);  // the contacts really closed during the checked steps
      CHECK(data.u.allFinite());
    }
  }
}

TEST_CASE("dense and sparse Delassus paths give the same step", "[engine][delassus]") {
  Options o = sink_options();
  Options od = o;
  od.delassus = DelassusMethod::kDense;
  const Model ms = test::kitchen_sink(o), md = test::kitchen_sink(od);
  Data ds = make_data(ms), dd = make_data(md);
  double max_G_diff = 0.0;
  for (int k = 0; k < 2000; ++k) {
    step(ms, ds);
    step(md, dd);
    Eigen::MatrixXd Gs(ds.problem.G), Gd(dd.problem.G);
    max_G_diff = std::max(max_G_diff, (Gs - Gd).cwiseAbs().maxCoeff() / (1.0 + Gd.cwiseAbs().maxCoeff()));
  }
  CHECK(max_G_diff <= tol::kDelassusPaths);
  CHECK((ds.u - dd.u).cwiseAbs().maxCoeff() <= tol::kDelassusPaths * (1.0 + dd.u.cwiseAbs().maxCoeff()));
  CHECK((ds.q - dd.q).cwiseAbs().maxCoeff() <= tol::kDelassusPaths);
}

TEST_CASE("Gauss-Seidel and Jacobi agree at tight tolerance", "[engine][prox]") {
  Options o = sink_options();
  Options oj = o;
  oj.prox.method = ProxMethod::kJacobi;
  oj.prox.alpha = 0.5;
  const Model mg = test::kitchen_sink(o), mj = test::kitchen_sink(oj);
  Data dg = make_data(mg), dj = make_data(mj);
  for (int k = 0; k < 1000; ++k) {
    step(mg, dg);
    step(mj, dj);
  }
  CHECK(dg.run_stats.nonconverged_steps == 0);
  CHECK(dj.run_stats.nonconverged_steps == 0);
  CHECK((dg.u - dj.u).cwiseAbs().maxCoeff() <= tol::kStepSolverAgreement * (1.0 + dg.u.cwiseAbs().maxCoeff()));
}

TEST_CASE("the three integrators converge to the same solution as dt shrinks", "[engine][order]") {
  // Pendulum (bilateral constraint) with a floor contact it rests on after 0.5 s: persistent
  // contact and joint, no impact. Error at T against a fine theta = 0.5 reference.
  auto final_state = [](IntegratorKind integrator, double dt) {
    Options o;
    o.dt = dt;
    o.output_interval = 0.0;
    o.integrator = integrator;
    o.prox.tol_La = o.prox.tol_residual = 1e-14;
    const Model model = test::pendulum(1.2, o);
    Data data = make_data(model);
    const long n = std::lround(0.5 / dt);
    for (long k = 0; k < n; ++k) step(model, data);
    return Eigen::Vector2d(data.q(2), data.u(2));
  };
  const Eigen::Vector2d ref = final_state(IntegratorKind::kMoreauJeanTheta, 1e-5);
  for (IntegratorKind integrator : {IntegratorKind::kMoreauJeanTheta, IntegratorKind::kMoreauMidpoint,
                                    IntegratorKind::kHalfExplicit}) {
    CAPTURE(to_string(integrator));
    double err[3];
    const double dts[3] = {4e-3, 2e-3, 1e-3};
    for (int i = 0; i < 3; ++i) err[i] = (final_state(integrator, dts[i]) - ref).norm();
    const double order = std::log2(err[1] / err[2]);
    CAPTURE(err[0], err[1], err[2], order);
    CHECK(err[2] < err[1]);
    CHECK(err[1] < err[0]);
    CHECK(order >= tol::kMinOrder);
    CHECK(err[2] <= tol::kIntegratorAgreement);
  }
}

TEST_CASE("the allocation counter sees malloc, calloc and realloc", "[engine][alloc]") {
  test::count_mallocs(true);
  std::vector<double> v(100);
  void* p = std::calloc(4, 8);
  p = std::realloc(p, 64);
  test::count_mallocs(false);
  std::free(p);
  CHECK(test::malloc_count() >= 3);
  CHECK(v.size() == 100);
}
