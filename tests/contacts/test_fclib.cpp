// fclib problem files (contacts/fclib_io.h): every file is read, the condensation of the global
// files matches Siconos' local form, a written problem reads back bit for bit, and Gauss-Seidel
// reaches the Siconos accuracy 1e-8 on the problems where Siconos' NSGS does. Keyed by file name.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "contacts/fclib_io.h"
#include "contacts/prox.h"
#include "contacts/prox_solver.h"
#include "tests/support/tolerances.h"

namespace {

using rubsim::BlockKind;
using rubsim::ContactProblem;
using rubsim::ProxOptions;
using rubsim::ProxWorkspace;
using rubsim::SolveStats;
using rubsim::SolveStatus;

std::string data(const std::string& name) { return std::string(RUBSIM_FCLIB_DIR) + "/" + name; }

struct FclibFile {
  const char* name;
  rubsim::FclibForm form;
  int contacts;
  const char* local_from_global;  ///< Siconos' condensed form, for global files
};

const std::vector<FclibFile>& fclib_files() {
  static const std::vector<FclibFile> files = {
      {"CubeH8.hdf5", rubsim::FclibForm::kGlobal, 1, "CubeH8_local.hdf5"},
      {"LMGC_GlobalFrictionContactProblem00046.hdf5", rubsim::FclibForm::kGlobal, 9,
       "LMGC_GlobalFrictionContactProblem00046_local.hdf5"},
      {"LMGC_100_PR_PerioBox-i00361-60-03000.hdf5", rubsim::FclibForm::kLocal, 60, nullptr},
      {"Box_Stacks-i0122-82-5.hdf5", rubsim::FclibForm::kGlobal, 82,
       "Box_Stacks-i0122-82-5_local.hdf5"},
      {"Capsules-i125-1213.hdf5", rubsim::FclibForm::kLocal, 286, nullptr},
      {"Spheres-i099-356-679.hdf5", rubsim::FclibForm::kGlobal, 356,
       "Spheres-i099-356-679_local.hdf5"},
      {"spheres-in-a-box-98-i10000-256-10.hdf5", rubsim::FclibForm::kGlobal, 256,
       "spheres-in-a-box-98-i10000-256-10_local.hdf5"},
  };
  return files;
}

ProxOptions fclib_options(double tol, int max_iterations) {
  ProxOptions options;
  options.tol_fclib = tol;
  options.max_iterations = max_iterations;
  return options;
}

std::string temp_file(const std::string& stem) {
  return (std::filesystem::temp_directory_path() / ("rubsim-test-fclib-" + stem + ".hdf5"))
      .string();
}

}  // namespace

TEST_CASE("every fclib file is read into a valid ContactProblem", "[contacts][fclib]") {
  for (const FclibFile& file : fclib_files()) {
    INFO(file.name);
    REQUIRE(rubsim::fclib_form(data(file.name)) == file.form);
    const ContactProblem problem = rubsim::read_fclib_problem(data(file.name));
    REQUIRE_NOTHROW(rubsim::validate(problem));
    REQUIRE(static_cast<int>(problem.blocks.size()) == file.contacts);
    REQUIRE(problem.rows() == 3 * file.contacts);
    for (const rubsim::ContactBlock& block : problem.blocks) {
      REQUIRE(block.kind == BlockKind::kFriction3D);
      REQUIRE(block.mu > 0.0);
    }
    // a Delassus matrix has a positive diagonal (each contact can move)
    REQUIRE(Eigen::VectorXd(problem.G.diagonal()).minCoeff() > 0.0);
  }
  REQUIRE_THROWS_WITH(rubsim::read_fclib_problem(data("missing.hdf5")),
                      Catch::Contains("missing.hdf5"));
  REQUIRE_THROWS_WITH(rubsim::read_fclib_local(data("CubeH8.hdf5")),
                      Catch::Contains("no group /fclib_local"));
}

TEST_CASE("condensed global files match Siconos' local form", "[contacts][fclib]") {
  for (const FclibFile& file : fclib_files()) {
    if (!file.local_from_global) continue;
    INFO(file.name);
    const rubsim::FclibLocal ours = rubsim::condense(rubsim::read_fclib_global(data(file.name)));
    const rubsim::FclibLocal siconos =
        rubsim::read_fclib_local(data(std::string("local_from_global/") + file.local_from_global));
    const Eigen::MatrixXd W_ours(ours.W), W_siconos(siconos.W);
    REQUIRE(W_ours.rows() == W_siconos.rows());
    const double W_scale = W_siconos.cwiseAbs().maxCoeff();
    const double q_scale = siconos.q.cwiseAbs().maxCoeff();
    CAPTURE((W_ours - W_siconos).cwiseAbs().maxCoeff() / W_scale);
    CAPTURE((ours.q - siconos.q).cwiseAbs().maxCoeff() / q_scale);
    REQUIRE((W_ours - W_siconos).cwiseAbs().maxCoeff() <= rubsim::tol::kCondensation * W_scale);
    REQUIRE((ours.q - siconos.q).cwiseAbs().maxCoeff() <= rubsim::tol::kCondensation * q_scale);
    REQUIRE(ours.mu == siconos.mu);
  }
}

TEST_CASE("a written problem reads back exactly", "[contacts][fclib]") {
  SECTION("an fclib problem stays an fclib problem") {
    const ContactProblem problem =
        rubsim::read_fclib_problem(data("LMGC_100_PR_PerioBox-i00361-60-03000.hdf5"));
    const std::string path = temp_file("perio");
    rubsim::write_fclib_local(path, problem, "PerioBox round trip");
    const rubsim::FclibLocal local = rubsim::read_fclib_local(path);
    std::remove(path.c_str());
    REQUIRE(local.spacedim == 3);
    REQUIRE(local.title == "PerioBox round trip");
    const ContactProblem back = rubsim::to_contact_problem(local);
    REQUIRE(Eigen::MatrixXd(back.G - problem.G).cwiseAbs().maxCoeff() == 0.0);
    REQUIRE(back.G.nonZeros() == problem.G.nonZeros());
    REQUIRE(back.b == problem.b);
    REQUIRE(back.blocks.size() == problem.blocks.size());
    for (std::size_t a = 0; a < back.blocks.size(); ++a) {
      REQUIRE(back.blocks[a].mu == problem.blocks[a].mu);
      REQUIRE(back.blocks[a].kind == BlockKind::kFriction3D);
    }
  }
  SECTION("a mixed engine problem keeps its block layout") {
    ContactProblem problem;
    Eigen::MatrixXd G = Eigen::MatrixXd::Identity(7, 7);
    G(0, 3) = G(3, 0) = 0.25;
    G(2, 6) = G(6, 2) = -0.125;
    problem.G = G.sparseView();
    problem.b = Eigen::VectorXd::LinSpaced(7, -1.0, 0.5);
    problem.blocks = {{BlockKind::kBilateral, 0, 2, 0.0, true},
                      {BlockKind::kUnilateral, 2, 1, 0.0, false},
                      {BlockKind::kFriction2D, 3, 2, 0.4, true},
                      {BlockKind::kFriction2D, 5, 2, 0.2, true}};
    const std::string path = temp_file("mixed");
    rubsim::write_fclib_local(path, problem);
    const ContactProblem back = rubsim::read_fclib_problem(path);
    std::remove(path.c_str());
    REQUIRE(Eigen::MatrixXd(back.G) == G);
    REQUIRE(back.b == problem.b);
    REQUIRE(back.blocks.size() == problem.blocks.size());
    for (std::size_t a = 0; a < back.blocks.size(); ++a) {
      REQUIRE(back.blocks[a].kind == problem.blocks[a].kind);
      REQUIRE(back.blocks[a].offset == problem.blocks[a].offset);
      REQUIRE(back.blocks[a].size == problem.blocks[a].size);
      REQUIRE(back.blocks[a].mu == problem.blocks[a].mu);
      REQUIRE(back.blocks[a].active == problem.blocks[a].active);
    }
  }
}

TEST_CASE("fclib_error is the Siconos measure", "[contacts][fclib]") {
  // One contact, W = I, q = (-1, 0, 0): the solution is r = (1, 0, 0), u = 0.
  ContactProblem problem;
  problem.G = Eigen::MatrixXd::Identity(3, 3).sparseView();
  problem.b = Eigen::Vector3d(-1.0, 0.0, 0.0);
  problem.blocks = {{BlockKind::kFriction3D, 0, 3, 0.5, true}};
  ProxWorkspace work;
  REQUIRE(rubsim::fclib_error(problem, Eigen::Vector3d(1.0, 0.0, 0.0), work) == 0.0);
  // r = 0: u = q, e = 0 - P_C(-(-1, 0, 0)) = -(1, 0, 0); scale max(|q|, |r|, |u|) = 1
  REQUIRE(rubsim::fclib_error(problem, Eigen::Vector3d::Zero(), work) == Approx(1.0));
  // r = (1, 0.5, 0) on the cone's edge, u = (0, 0.5, 0): the modified velocity
  // (mu |u_T|, u_T) = (0.25, 0.5, 0) makes e = r - P_C(r - (0.25, 0.5, 0)) nonzero
  const Eigen::Vector3d r(1.0, 0.5, 0.0);
  const Eigen::Vector3d x = r - Eigen::Vector3d(0.25, 0.5, 0.0);
  const double expected = (r - rubsim::project_coulomb_cone(x, 0.5)).norm() /
                          std::max({problem.b.norm(), r.norm(), 0.5});
  REQUIRE(rubsim::fclib_error(problem, r, work) == Approx(expected).epsilon(1e-14));
}

TEST_CASE("Gauss-Seidel reaches fclib error 1e-8 on the fclib problems", "[contacts][fclib]") {
  for (const FclibFile& file : fclib_files()) {
    if (std::string(file.name).rfind("spheres-in-a-box", 0) == 0) continue;
    INFO(file.name);
    const ContactProblem problem = rubsim::read_fclib_problem(data(file.name));
    Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
    ProxWorkspace work;
    const SolveStats stats =
        rubsim::solve_prox(problem, fclib_options(rubsim::tol::kFclibError, 100000), La, work);
    INFO("iterations " << stats.iterations << ", error " << stats.fclib_error);
    REQUIRE(stats.status == SolveStatus::kConverged);
    REQUIRE(stats.fclib_error <= rubsim::tol::kFclibError);
    REQUIRE(rubsim::fclib_error(problem, La, work) == stats.fclib_error);
  }
}

TEST_CASE("spheres-in-a-box: Gauss-Seidel stays finite and its error decreases",
          "[contacts][fclib]") {
  // Siconos' NSGS stalls at 2.5e-6 here (256 contacts on 98 spheres: W is rank deficient).
  const ContactProblem problem =
      rubsim::read_fclib_problem(data("spheres-in-a-box-98-i10000-256-10.hdf5"));
  Eigen::VectorXd La = Eigen::VectorXd::Zero(problem.rows());
  ProxWorkspace work;
  const double error_0 = rubsim::fclib_error(problem, La, work);
  double previous = error_0;
  for (const int iterations : {100, 1000}) {
    La.setZero();
    const SolveStats stats =
        rubsim::solve_prox(problem, fclib_options(1e-12, iterations), La, work);
    INFO(iterations << " iterations: error " << stats.fclib_error << " from " << error_0);
    REQUIRE(stats.status != SolveStatus::kDiverged);
    REQUIRE(La.allFinite());
    REQUIRE(stats.fclib_error < previous);
    previous = stats.fclib_error;
  }
  REQUIRE(previous < 1e-3 * error_0);
}
