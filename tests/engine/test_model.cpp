// Model building: layout, and bad input gives one clear error naming the element and quantity.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

#include "contacts/fclib_io.h"
#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"
#include "engine/step.h"
#include "tests/support/models.h"

using namespace rubsim;
using Catch::Matchers::Contains;

TEST_CASE("DOF and row layout", "[engine][model]") {
  const Model m = test::kitchen_sink(Options());
  CHECK(m.nu == 4 + 3 * 4 + 6 + 6);
  CHECK(m.nq == 4 + 3 * 4 + 7 + 7);
  int rows = 0;
  for (size_t j = 0; j < m.joints.size(); ++j) rows += m.joint_rows[j];
  for (size_t c = 0; c < m.contacts.size(); ++c) rows += m.contact_rows[c];
  CHECK(rows == m.n_rows);
}

TEST_CASE("bad input names the element and the quantity", "[engine][model][errors]") {
  SECTION("negative mass") {
    ModelBuilder b;
    b.add_planar_body("wheel", -2.0, 1.0, Eigen::Vector3d::Zero());
    REQUIRE_THROWS_WITH(b.build(), Contains("wheel") && Contains("mass") && Contains("-2"));
  }
  SECTION("theta outside [0.5, 1]") {
    ModelBuilder b;
    b.add_planar_body("wheel", 1.0, 1.0, Eigen::Vector3d::Zero());
    b.options().theta = 0.3;
    REQUIRE_THROWS_WITH(b.build(), Contains("theta") && Contains("0.3"));
  }
  SECTION("step does not divide the output interval") {
    ModelBuilder b;
    b.add_planar_body("wheel", 1.0, 1.0, Eigen::Vector3d::Zero());
    b.options().dt = 3e-4;
    b.options().output_interval = 1e-3;
    REQUIRE_THROWS_WITH(b.build(), Contains("output interval") && Contains("multiple"));
  }
  SECTION("non-positive step") {
    ModelBuilder b;
    b.add_planar_body("wheel", 1.0, 1.0, Eigen::Vector3d::Zero());
    b.options().dt = 0.0;
    REQUIRE_THROWS_WITH(b.build(), Contains("step dt"));
  }
  SECTION("ring smaller than the disk") {
    ModelBuilder b;
    b.add_planar_body("disk", 1.0, 1.0, Eigen::Vector3d::Zero());
    Contact c;
    c.name = "rub";
    c.kind = ContactKind::kCircleInCircle;
    c.frame1 = b.find_frame("disk");
    c.frame2 = b.add_frame("ring", -1, Eigen::Vector3d::Zero());
    c.radius1 = 0.05;
    c.radius2 = 0.04;
    b.add_contact(c);
    REQUIRE_THROWS_WITH(b.build(), Contains("rub") && Contains("clearance"));
  }
  SECTION("restitution above 1 and a frame that does not exist") {
    ModelBuilder b;
    b.add_planar_body("ball", 1.0, 1.0, Eigen::Vector3d::Zero());
    Contact c;
    c.name = "floor";
    c.frame1 = b.find_frame("ball");
    c.frame2 = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
    c.e = 1.5;
    b.add_contact(c);
    REQUIRE_THROWS_WITH(b.build(), Contains("floor") && Contains("restitution"));
    ModelBuilder b2;
    b2.add_planar_body("ball", 1.0, 1.0, Eigen::Vector3d::Zero());
    Joint j;
    j.name = "hinge";
    j.frame1 = 0;
    j.frame2 = 7;
    b2.add_joint(j);
    REQUIRE_THROWS_WITH(b2.build(), Contains("hinge") && Contains("frame2"));
  }
  SECTION("duplicate names") {
    ModelBuilder b;
    b.add_planar_body("a", 1.0, 1.0, Eigen::Vector3d::Zero());
    b.add_planar_body("a", 1.0, 1.0, Eigen::Vector3d::Zero());
    REQUIRE_THROWS_WITH(b.build(), Contains("'a'") && Contains("twice"));
  }
}

TEST_CASE("non-convergence is a reported status, the stop policy throws with statistics",
          "[engine][policy]") {
  Options o;
  o.dt = 1e-3;
  o.prox.max_iterations = 1;
  o.prox.tol_La = o.prox.tol_residual = 1e-15;
  SECTION("warn: counted") {
    const Model model = test::block_on_incline(0.3, 0.4, 0.0, o);
    Data data = make_data(model);
    for (int k = 0; k < 10; ++k) step(model, data);
    CHECK(data.run_stats.nonconverged_steps > 0);
  }
  SECTION("stop: throws SolverError naming the iterations and residual") {
    o.policy = NonConvergencePolicy::kStop;
    const Model model = test::block_on_incline(0.3, 0.4, 0.0, o);
    Data data = make_data(model);
    REQUIRE_THROWS_WITH([&] { for (int k = 0; k < 10; ++k) step(model, data); }(),
                        Contains("iterations") && Contains("residual"));
  }
}

namespace {
// A force that becomes not-a-number from t_bad on, as an explicit force blown up by a too stiff
// law would: the solve that follows cannot converge, and the report must name this element.
class FailingForce : public ForceElement {
 public:
  explicit FailingForce(double t_bad) : t_bad_(t_bad) {}
  std::string name() const override { return "failing force"; }
  void add_h(const Model&, const Data& data, Eigen::VectorXd& h) const override {
    if (data.t >= t_bad_) h(0) += std::numeric_limits<double>::quiet_NaN();
  }

 private:
  double t_bad_;
};
}  // namespace

TEST_CASE("a solve on a non-finite free motion names the force element, not the solver",
          "[engine][policy]") {
  Options o;
  o.dt = 1e-3;
  ModelBuilder b;
  b.options() = o;
  b.set_gravity({0.0, -test::kG, 0.0});
  const int bob = b.add_planar_body("bob", 1.0, 0.01, {0.0, -1.0, 0.0});
  Joint j;
  j.name = "pivot";
  j.kind = JointKind::kRevolutePlanar;
  j.frame1 = b.add_frame("bob-pivot", bob, {0.0, 1.0, 0.0});
  j.frame2 = b.add_frame("ground", -1, Eigen::Vector3d::Zero());
  b.add_joint(j);
  b.add_force_element(std::make_shared<FailingForce>(0.005));
  const Model model = b.build();
  Data data = make_data(model);
  REQUIRE_THROWS_WITH([&] { for (int k = 0; k < 10; ++k) step(model, data); }(),
                      Contains("free motion b is not finite") &&
                          Contains("force element 'failing force' gives a non-finite force"));
  CHECK(data.t < 0.0075);  // stopped at the step where the force went bad
}

TEST_CASE("simulate stops a diverging run with the time and the body", "[engine][policy]") {
  // A body under a force that grows without bound (e^(t / 1 ms)): finite numbers all the way,
  // but no motion; the run must stop once a speed passes kDivergedSpeed, not write 1e200.
  ModelBuilder b;
  b.options().dt = 1e-4;
  b.options().t_end = 1.0;
  const int body = b.add_planar_body("runaway", 1.0, 0.01, Eigen::Vector3d::Zero());
  (void)body;
  class Growing : public ForceElement {
   public:
    std::string name() const override { return "growing"; }
    void add_h(const Model&, const Data& data, Eigen::VectorXd& h) const override {
      h(0) += std::exp(data.t / 1e-3);
    }
  };
  b.add_force_element(std::make_shared<Growing>());
  const Model model = b.build();
  Data data = make_data(model);
  REQUIRE_THROWS_WITH(simulate(model, data, RunOptions{}),
                      Contains("the state diverged") && Contains("body 'runaway'"));
  // e^(t / 1 ms) 1 ms = 1e12 m/s at t = ln(1e15) ms = 34.5 ms
  CHECK(data.t == Approx(0.0345).margin(1e-3));
}

TEST_CASE("retry policy: a step the prox solver leaves unconverged is finished by Newton",
          "[engine][policy]") {
  Options o;
  o.dt = 1e-3;
  o.prox.max_iterations = 2;
  o.prox.tol_La = o.prox.tol_residual = 1e-12;
  o.policy = NonConvergencePolicy::kRetry;
  const Model model = test::ball_column(20, 0.3, o);
  Data data = make_data(model);
  for (int k = 0; k < 50; ++k) step(model, data);
  CHECK(data.run_stats.nonconverged_steps == 0);
  CHECK(data.step_stats.retried);
  // Statics of the column: the bottom contact carries the whole weight.
  CHECK(data.La(0) / o.dt == Approx(20 * 0.1 * test::kG).epsilon(1e-6));
}

TEST_CASE("unconverged steps are dumped as fclib problems and replay to the same problem",
          "[engine][policy][fclib]") {
  Options o;
  o.dt = 1e-3;
  o.prox.max_iterations = 2;
  o.prox.tol_La = o.prox.tol_residual = 1e-12;
  const std::string prefix = std::string(RUBSIM_BINARY_DIR) + "/dump-column-";
  o.dump_unconverged = prefix;
  o.max_dumps = 2;
  const Model model = test::ball_column(10, 0.3, o);
  Data data = make_data(model);
  step(model, data);
  REQUIRE(data.run_stats.nonconverged_steps == 1);
  REQUIRE(data.run_stats.dumps == 1);
  const ContactProblem replay = read_fclib_problem(prefix + "step000001.hdf5");
  CHECK(Eigen::MatrixXd(replay.G).isApprox(Eigen::MatrixXd(data.problem.G), 1e-15));
  CHECK(replay.b.isApprox(data.problem.b, 1e-15));
  REQUIRE(replay.blocks.size() == data.problem.blocks.size());
  // Solved to convergence, the replay gives the column's statics: the bottom carries 10 m g.
  ProxOptions tight;
  tight.max_iterations = 100000;
  Eigen::VectorXd La = Eigen::VectorXd::Zero(replay.rows());
  ProxWorkspace work;
  work.resize(replay.rows());
  CHECK(solve_prox(replay, tight, La, work).status == SolveStatus::kConverged);
  CHECK(La(0) / o.dt == Approx(10 * 0.1 * test::kG).epsilon(1e-6));
  for (int k = 0; k < 5; ++k) step(model, data);
  CHECK(data.run_stats.dumps == 2);  // capped by max_dumps
}
