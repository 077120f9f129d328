// The step pipeline: no allocation after the first step, dense and sparse Delassus paths give the
// same step, Gauss-Seidel and Jacobi agree, the three integrators converge to one solution; the
// lean step (decision 0005): only the frames something reads, gaps and statistics unchanged.
#include <catch2/catch.hpp>

#include "tests/support/malloc_counter.h"
#include <cmath>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/model_builder.h"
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

/// The Jeffcott rotor in a ring of tests/support/models.h at dt = 1e-4 s, no output.
Model ring_rotor(int unread, std::shared_ptr<const ForceElement> element = nullptr) {
  Options o;
  o.dt = 1e-4;
  o.output_interval = 0.0;
  return test::jeffcott_ring(o, unread, std::move(element));
}

/// A force element that adds nothing; it names the frames it reads only when given some.
struct Idle : ForceElement {
  std::vector<int> frames;
  bool names_frames = false;
  std::string name() const override { return "idle"; }
  void add_h(const Model&, const Data&, Eigen::VectorXd&) const override {}
  bool frames_read(std::vector<int>& out) const override {
    out.insert(out.end(), frames.begin(), frames.end());
    return names_frames;
  }
};

}  // namespace

TEST_CASE("the step evaluates only the frames something reads, with the same results",
          "[engine][frames]") {
  const Model m0 = ring_rotor(0), m3 = ring_rotor(3);
  const int disk = m3.find_frame("disk-centre");
  CHECK(m3.step_frames == std::vector<int>{disk});  // the ring is ground: evaluated once
  CHECK(m0.step_frames == std::vector<int>{m0.find_frame("disk-centre")});
  Data d0 = make_data(m0), d3 = make_data(m3);
  const int unread = m3.find_frame("unread1");
  const Eigen::Vector3d r_initial = d3.frames[static_cast<size_t>(unread)].r;
  bool same = true;
  int active = 0;
  for (int k = 0; k < 3000; ++k) {
    step(m0, d0);
    step(m3, d3);
    same = same && d0.q == d3.q && d0.u == d3.u && d0.La == d3.La && d0.g_end == d3.g_end;
    active += d3.step_stats.active_contacts;
  }
  CHECK(same);  // bit for bit: the unread frames change nothing
  CHECK(active == 3000);  // in permanent contact, friction acting
  CHECK(d3.La(1) != 0.0);
  // The unread frames were not evaluated by the step; evaluate_frames brings every frame up.
  CHECK(d3.frames[static_cast<size_t>(unread)].r == r_initial);
  evaluate_frames(m3, d3);
  const FrameState& F = d3.frames[static_cast<size_t>(unread)];
  CHECK(F.r.x() == 0.2 + d3.q(0));
  CHECK(F.r.y() == d3.q(1));
  CHECK(F.v.head<2>() == d3.u);
  CHECK(F.ndof == 2);
}

TEST_CASE("a force element that does not name its frames makes the step evaluate every frame",
          "[engine][frames]") {
  auto idle = std::make_shared<Idle>();
  const Model all = ring_rotor(3, idle);
  CHECK(all.step_frames.size() == 4);  // the 3 unread frames and the disk, not the ground ring
  auto named = std::make_shared<Idle>();
  named->names_frames = true;
  named->frames = {1};
  const Model some = ring_rotor(3, named);
  CHECK(some.step_frames == std::vector<int>{1, some.find_frame("disk-centre")});
  auto bad = std::make_shared<Idle>();
  bad->names_frames = true;
  bad->frames = {7};
  CHECK_THROWS_AS(ring_rotor(3, bad), ModelError);
}

TEST_CASE("the position-level gaps are the rows' gaps", "[engine][frames]") {
  // constraint_positions (S9) computes g_N without normals and tangents: the same numbers as the
  // rows of evaluate_constraints at the same state, for sphere-plane, circle-in-circle and
  // sphere-sphere contacts.
  const Model model = test::kitchen_sink(sink_options());
  Data data = make_data(model);
  Eigen::VectorXd g(model.n_rows);
  int compared = 0;
  bool same = true;
  for (int k = 0; k < 600; ++k) {
    step(model, data);
    if (k % 50 != 0) continue;
    evaluate_frames(model, data);
    evaluate_constraints(model, data);
    constraint_positions(model, data, g);
    for (size_t c = 0; c < model.contacts.size(); ++c) {
      const int r = model.contact_row[c];
      same = same && g(r) == data.rows[static_cast<size_t>(r)].g;
      ++compared;
    }
  }
  CHECK(same);
  CHECK(compared == 12 * static_cast<int>(model.contacts.size()));
}

TEST_CASE("the solver statistics of a step are the figures at its impulses", "[engine][prox]") {
  // solve_prox reports the law residual and the fclib error at the La it returns without
  // recomputing what its last convergence test computed: the same numbers as fresh evaluations.
  for (double tol_fclib : {0.0, 1e-8}) {
    CAPTURE(tol_fclib);
    Options o = sink_options();
    o.prox.tol_fclib = tol_fclib;
    const Model model = test::kitchen_sink(o);
    Data data = make_data(model);
    ProxWorkspace fresh;
    bool same = true;
    for (int k = 0; k < 500; ++k) {
      step(model, data);
      const SolveStats& s = data.step_stats.solve;
      same = same && s.residual == law_residual(data.problem, data.La, fresh);
      if (tol_fclib > 0.0)
        same = same && s.fclib_error == fclib_error(data.problem, data.La, fresh);
    }
    CHECK(same);
    CHECK(data.run_stats.nonconverged_steps == 0);
  }
}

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

TEST_CASE("the three integrators converge to the same pendulum solution as dt shrinks, at first "
          "order or better", "[engine][order]") {
  // Pendulum on a revolute joint (a bilateral constraint, no contact) swinging for 0.5 s from
  // 1.2 rad. Error of (phi, omega) at 0.5 s against a fine theta = 0.5 reference.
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
