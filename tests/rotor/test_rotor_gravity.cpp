// Gravity on rotor bodies (rotor/model/rotor_element.h (R3)): Options::gravity acts on the shaft and
// its disks as the consistent load T^T M R g, in the full and in the Craig-Bampton model; along
// the shaft axis it is refused. Oracle: the static sag of a simply supported uniform shaft under
// its own weight, w = rho A g, at midspan 5 w L^4 / (384 E I) (Euler-Bernoulli; the element's
// shear adds w L^2 / (8 k G A), 0.07 % here).
#include <Eigen/SparseCholesky>
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/data.h"
#include "engine/model_builder.h"
#include "engine/stages.h"
#include "rotor/linear_rotor.h"
#include "rotor/model/rotor_element.h"
#include "rotor/shaft.h"

using namespace rubsim;
using namespace rubsim::rotor;

namespace {

constexpr double kL = 1.0, kD = 0.02, kG = 9.81;  // [m], [m], [m/s^2]
constexpr int kElements = 10;                       // midspan: node 5

Rotor uniform_shaft() {
  RotorDefinition def;
  ShaftSection s;
  s.length = kL;
  s.outer_diameter = kD;
  s.n_elements = kElements;
  def.sections.push_back(s);
  return build_rotor(def);
}

/// The simply supported shaft's fixed DOFs: both ends' translations, the torsion at one end.
std::vector<int> supports(const Rotor& r) {
  std::vector<int> fixed = pinned_dofs(0);
  for (int d : pinned_dofs(r.n_nodes - 1)) fixed.push_back(d);
  fixed.push_back(dof_index(0, NodeDof::kPhi));
  return fixed;
}

/// Static solution K x = h_gravity of the model's rotor body, and the residual h(x) of the
/// engine's smooth force at x (zero in equilibrium).
Eigen::VectorXd static_state(const Model& model, double& residual) {
  const Body& b = model.bodies[0];
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> K(b.K_lin);
  REQUIRE(K.info() == Eigen::Success);
  const Eigen::VectorXd x = K.solve(b.gravity_lin * model.options.gravity);
  Data data = make_data(model);
  data.q.segment(b.q_offset, b.nq) = x;
  compute_h(model, data);
  residual = data.h.norm() / (b.gravity_lin * model.options.gravity).norm();
  return x;
}

double midspan_sag_formula() {
  const double A = M_PI * kD * kD / 4.0, I = M_PI * std::pow(kD, 4) / 64.0;
  const ShaftSection s;
  return 5.0 * s.rho * A * kG * std::pow(kL, 4) / (384.0 * s.E * I);
}

}  // namespace

TEST_CASE("rotor gravity: the static sag of a simply supported shaft is 5 w L^4 / (384 E I)",
          "[rotor][gravity]") {
  const Rotor r = uniform_shaft();
  const int mid = kElements / 2;
  const double expected = midspan_sag_formula();  // 0.306 mm
  SECTION("full model") {
    ModelBuilder b;
    b.set_gravity(Eigen::Vector3d(0.0, -kG, 0.0));
    RotorElementOptions o;
    o.fixed_dofs = supports(r);
    const RotorHandle h = add_rotor(b, "rotor", r, TimeFunction{}, o);
    const Model model = b.build();
    double residual = 1.0;
    const Eigen::VectorXd x = static_state(model, residual);
    const int k = h.linear.coordinate_of[static_cast<size_t>(dof_index(mid, NodeDof::kUy))];
    INFO("midspan sag " << -x(k) << " m, closed form " << expected << " m");
    CHECK(-x(k) == Approx(expected).epsilon(2e-3));
    CHECK(residual < 1e-9);  // the engine's h balances at the static state
    // No sag across the gravity: x direction.
    const int kx = h.linear.coordinate_of[static_cast<size_t>(dof_index(mid, NodeDof::kUx))];
    CHECK(x(kx) == 0.0);
  }
  SECTION("Craig-Bampton model, boundary at midspan") {
    ModelBuilder b;
    b.set_gravity(Eigen::Vector3d(0.0, -kG, 0.0));
    CraigBamptonOptions cb;
    cb.boundary_nodes = {mid};
    cb.n_bending = 6;
    cb.fixed_dofs = supports(r);
    const LinearRotor linear = craig_bampton(r, cb);
    const RotorHandle h = add_rotor(b, "rotor", r, linear, TimeFunction{});
    const Model model = b.build();
    double residual = 1.0;
    const Eigen::VectorXd x = static_state(model, residual);
    const int k = h.linear.coordinate_of[static_cast<size_t>(dof_index(mid, NodeDof::kUy))];
    INFO("reduced midspan sag " << -x(k) << " m, closed form " << expected << " m");
    CHECK(-x(k) == Approx(expected).epsilon(2e-3));
    CHECK(residual < 1e-9);
  }
}

TEST_CASE("rotor gravity: the weight is in the rotor's potential energy and refused along the axis",
          "[rotor][gravity][errors]") {
  const Rotor r = uniform_shaft();
  ModelBuilder b;
  b.set_gravity(Eigen::Vector3d(0.0, -kG, 0.0));
  RotorElementOptions o;
  o.fixed_dofs = supports(r);
  add_rotor(b, "rotor", r, TimeFunction{}, o);
  const Model model = b.build();
  double residual = 1.0;
  const Eigen::VectorXd x = static_state(model, residual);
  Data data = make_data(model);
  data.q = x;
  // At the static state V = 1/2 x^T K x - f^T x = -1/2 f^T x < 0: the shaft came down.
  const Eigen::VectorXd f = model.bodies[0].gravity_lin * model.options.gravity;
  CHECK(potential_energy(model, data) == Approx(-0.5 * f.dot(x)).epsilon(1e-12));
  CHECK(f.dot(x) > 0.0);

  ModelBuilder axial;
  axial.set_gravity(Eigen::Vector3d(0.0, 0.0, -kG));
  CHECK_THROWS_WITH(add_rotor(axial, "rotor", r, TimeFunction{}, o),
                    Catch::Contains("rotor 'rotor'") && Catch::Contains("along the shaft axis z") &&
                        Catch::Contains("no axial DOF"));
}
