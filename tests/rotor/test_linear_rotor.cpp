// Linear-body coordinates of a rotor (rotor/linear_rotor.h): the constrained full model, the
// Craig-Bampton reduction (exact with every interior mode, its structure, frequencies and a
// forced response below the cut-off), the free-interface modal coordinates, bad input.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "rotor/linear_rotor.h"
#include "rotor/modal.h"
#include "rotor/rigs.h"
#include "tests/rotor/rotor_models.h"
#include "tests/support/tolerances.h"

namespace rr = rubsim::rotor;
namespace tol = rubsim::tol;
using Eigen::MatrixXd;

namespace {

struct Rig12 {
  rr::RigData rig = rr::rig_12mm_shaft();
  rr::Rotor rotor;
  rr::RigNodes nodes;
  explicit Rig12(double max_element_length = 0.0) {
    if (max_element_length > 0.0) rig.max_element_length = max_element_length;
    rr::RotorDefinition def = rr::rig_definition(rig);
    rotor = rr::build_rotor(def);
    nodes = rr::rig_nodes(rig, rotor);
  }
};

// Nodes not in the boundary list.
int interior_count(const rr::Rotor& rotor, const std::vector<int>& boundary) {
  int n = 0;
  for (int node = 0; node < rotor.n_nodes; ++node)
    if (std::find(boundary.begin(), boundary.end(), node) == boundary.end()) ++n;
  return n;
}

}  // namespace

TEST_CASE("linear rotor: constrained full model keeps the free DOFs", "[rotor][linear]") {
  const rubsim::test::Jeffcott j;
  const rr::Rotor rotor = rr::build_rotor(j.definition());
  const std::vector<int> fixed = j.fixed();
  const rr::LinearRotor c = rr::constrained_rotor(rotor, fixed);
  CHECK(c.n_x() == rotor.n_dofs - static_cast<int>(fixed.size()));
  const MatrixXd M(rotor.matrices.M), K(rotor.matrices.K), G(rotor.matrices.G);
  for (int i = 0; i < rotor.n_dofs; ++i) {
    const int ci = c.coordinate_of[static_cast<std::size_t>(i)];
    CHECK((ci < 0) == c.fixed[static_cast<std::size_t>(i)]);
    for (int k = 0; k < rotor.n_dofs; ++k) {
      const int ck = c.coordinate_of[static_cast<std::size_t>(k)];
      if (ci < 0 || ck < 0) continue;
      CHECK(c.matrices.M.coeff(ci, ck) == M(i, k));
      CHECK(c.matrices.K.coeff(ci, ck) == K(i, k));
      CHECK(c.matrices.G.coeff(ci, ck) == G(i, k));
    }
  }
  CHECK(c.node_is_physical(0));
  CHECK(c.node_is_physical(j.n_half));
  CHECK_THROWS_WITH(rr::constrained_rotor(rotor, {-1}), Catch::Contains("fixed DOF -1"));
}

TEST_CASE("linear rotor: Craig-Bampton with every interior mode is exact", "[rotor][linear][cb]") {
  const Rig12 r(0.05);
  rr::CraigBamptonOptions o;
  o.boundary_nodes = {r.nodes.magnetic_bearing_disk, r.nodes.auxiliary_bearing_disk};
  const int n_i = interior_count(r.rotor, o.boundary_nodes);
  o.n_bending = 2 * n_i;  // (u, beta) per interior node and plane
  o.n_torsion = n_i;
  const rr::LinearRotor cb = rr::craig_bampton(r.rotor, o);
  CHECK(cb.n_x() == r.rotor.n_dofs);
  const Eigen::VectorXd f_full = rr::standing_frequencies(rr::constrained_rotor(r.rotor).matrices);
  const Eigen::VectorXd f_cb = rr::standing_frequencies(cb.matrices);
  // Eigenvalue round-off of the dense solver is eps * lambda_max for every mode: compare
  // lambda = omega^2 against the largest.
  const double lambda_max = f_full.maxCoeff() * f_full.maxCoeff();
  const double err = (f_cb.cwiseAbs2() - f_full.cwiseAbs2()).cwiseAbs().maxCoeff() / lambda_max;
  CHECK(err <= tol::kRotorEigenRoundOff);
  // Physical DOFs of the similarity transformation: the unbalance response is the same.
  const double Omega = 100.0;
  Eigen::VectorXcd F = Eigen::VectorXcd::Zero(r.rotor.n_dofs);
  F(rr::dof_index(r.nodes.big_disk, rr::NodeDof::kUx)) = 1.0;
  F(rr::dof_index(r.nodes.big_disk, rr::NodeDof::kUy)) = std::complex<double>(0.0, -1.0);
  const Eigen::VectorXcd Q = rr::harmonic_response(r.rotor.matrices, Omega, Omega, F);
  const Eigen::VectorXcd Q_r = rr::harmonic_response(
      cb.matrices, Omega, Omega, cb.T.transpose().cast<std::complex<double>>() * F);
  const Eigen::VectorXcd Q_cb = cb.T.cast<std::complex<double>>() * Q_r;
  CHECK((Q_cb - Q).cwiseAbs().maxCoeff() <= tol::kRotorReductionExact * Q.cwiseAbs().maxCoeff());
}

TEST_CASE("linear rotor: Craig-Bampton structure (boundary physical, modes mass-normalised)",
          "[rotor][linear][cb]") {
  const Rig12 r;
  rr::CraigBamptonOptions o;
  o.boundary_nodes = {r.nodes.auxiliary_bearing_disk, r.nodes.magnetic_bearing_disk};
  o.n_bending = 4;
  o.n_torsion = 2;
  const rr::LinearRotor cb = rr::craig_bampton(r.rotor, o);
  const int n_B = 10, n_m = 2 * 4 + 2;
  REQUIRE(cb.n_x() == n_B + n_m);
  const MatrixXd M(cb.matrices.M), K(cb.matrices.K), T(cb.T);
  const MatrixXd Mmm = M.bottomRightCorner(n_m, n_m);
  CHECK((Mmm - MatrixXd::Identity(n_m, n_m)).cwiseAbs().maxCoeff() <= tol::kRotorReductionExact);
  const MatrixXd Kmm = K.bottomRightCorner(n_m, n_m);
  const double k_ref = K.cwiseAbs().maxCoeff();
  CHECK((Kmm - MatrixXd(cb.omega.tail(n_m).cwiseAbs2().asDiagonal())).cwiseAbs().maxCoeff() <=
        tol::kRotorReductionExact * k_ref);
  CHECK(K.topRightCorner(n_B, n_m).cwiseAbs().maxCoeff() <= tol::kRotorReductionExact * k_ref);
  // Boundary DOFs are the first coordinates, in node order, rows of T are unit vectors.
  for (int node : {r.nodes.magnetic_bearing_disk, r.nodes.auxiliary_bearing_disk}) {
    CHECK(cb.node_is_physical(node));
    for (int d = 0; d < rr::kNodeDofs; ++d) {
      const int i = rr::kNodeDofs * node + d;
      const int c = cb.coordinate_of[static_cast<std::size_t>(i)];
      REQUIRE(c >= 0);
      CHECK(c < n_B);
      CHECK(T.row(i).cwiseAbs().sum() == 1.0);
      CHECK(T(i, c) == 1.0);
    }
  }
  CHECK(!cb.node_is_physical(r.nodes.big_disk));
  // The projected gyroscopic matrix stays exactly skew.
  const MatrixXd G(cb.matrices.G);
  CHECK((G + G.transpose()).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("linear rotor: Craig-Bampton agrees with the full model below the cut-off",
          "[rotor][linear][cb]") {
  const Rig12 r;
  rr::CraigBamptonOptions o;
  o.boundary_nodes = {r.nodes.magnetic_bearing_disk, r.nodes.auxiliary_bearing_disk};
  o.n_bending = 4;
  o.n_torsion = 2;
  const rr::LinearRotor cb = rr::craig_bampton(r.rotor, o);
  // Cut-off: the highest retained fixed-interface bending mode.
  double w_cut = 0.0;
  for (int k = 0; k < cb.n_x(); ++k)
    if (cb.kind[static_cast<std::size_t>(k)] == rr::CoordinateKind::kBendingX)
      w_cut = std::max(w_cut, cb.omega(k));
  const std::vector<rr::Mode> modes = rr::standing_modes(r.rotor);
  const std::vector<double> fx = rr::frequencies(modes, rr::ModeKind::kBendingX);
  const Eigen::VectorXd f_cb = rr::standing_frequencies(cb.matrices);
  // x and y planes are identical (isotropic): every bending frequency appears twice in f_cb.
  std::vector<double> bending_cb;
  for (Eigen::Index k = 0; k < f_cb.size(); ++k) bending_cb.push_back(f_cb(k));
  int compared = 0;
  double err_max = 0.0;
  for (double w : fx) {
    if (w > 0.5 * w_cut) break;
    // nearest reduced frequency
    double best = 1e300;
    for (double wc : bending_cb) best = std::abs(wc - w) < std::abs(best - w) ? wc : best;
    const double err = best / w - 1.0;
    CAPTURE(w, best, w_cut);
    CHECK(err >=
          -tol::kRotorReductionExact);  // Rayleigh-Ritz: reduced frequencies are upper bounds
    err_max = std::max(err_max, err);
    ++compared;
  }
  CHECK(compared >= 3);
  CHECK(err_max <= tol::kRotorCraigBamptonFrequency);

  // Forced unbalance response at 500 rpm (big disk eccentric), physical node displacements.
  rr::RotorDefinition def = r.rotor.definition;
  for (rr::Disk& d : def.disks)
    if (d.node == r.nodes.big_disk) d.eccentricity = 1e-4;
  const rr::Rotor unbalanced = rr::build_rotor(def);
  const rr::LinearRotor cb_u = rr::craig_bampton(unbalanced, o);
  const double Omega = rr::rpm(500.0);
  const Eigen::VectorXcd F = rr::unbalance_phasor(unbalanced, Omega);
  const Eigen::VectorXcd Q_full = rr::unbalance_response(unbalanced, Omega);
  const Eigen::VectorXcd F_r = cb_u.T.transpose().cast<std::complex<double>>() * F;
  const Eigen::VectorXcd Q_r = rr::harmonic_response(cb_u.matrices, Omega, Omega, F_r);
  const Eigen::VectorXcd Q_cb = cb_u.T.cast<std::complex<double>>() * Q_r;
  double q_err = 0.0;
  for (int node :
       {r.nodes.auxiliary_bearing_disk, r.nodes.big_disk, r.nodes.magnetic_bearing_disk}) {
    const int i = rr::dof_index(node, rr::NodeDof::kUx);
    q_err = std::max(q_err, std::abs(Q_cb(i) - Q_full(i)) / std::abs(Q_full(i)));
  }
  CAPTURE(q_err);
  CHECK(q_err <= tol::kRotorCraigBamptonFrequency);
}

TEST_CASE("linear rotor: free-interface modal coordinates (reduce_modal)", "[rotor][linear]") {
  const Rig12 r;
  const rr::ReducedRotor red = rr::reduce_modal(r.rotor, 3, 1);
  const rr::LinearRotor m = rr::modal_rotor(red);
  CHECK(m.n_x() == 7);
  const MatrixXd M(m.matrices.M);
  CHECK((M - MatrixXd::Identity(7, 7)).cwiseAbs().maxCoeff() <= tol::kRotorReductionExact);
  for (int node = 0; node < r.rotor.n_nodes; ++node) CHECK(!m.node_is_physical(node));
  // to_coordinates inverts T on its span.
  Eigen::VectorXd x(7);
  x << 1e-4, -2e-4, 3e-5, 4e-4, 1e-5, 0.0, 2e-3;
  const Eigen::VectorXd q = m.T * x;
  CHECK((rr::to_coordinates(r.rotor, m, q) - x).cwiseAbs().maxCoeff() <= 1e-12);
}

TEST_CASE("linear rotor: bad Craig-Bampton input is refused", "[rotor][linear][cb]") {
  const Rig12 r;
  rr::CraigBamptonOptions o;
  o.boundary_nodes = {r.rotor.n_nodes};
  CHECK_THROWS_WITH(rr::craig_bampton(r.rotor, o),
                    Catch::Contains("boundary node") && Catch::Contains("does not exist"));
  o.boundary_nodes = {2, 2};
  CHECK_THROWS_WITH(rr::craig_bampton(r.rotor, o), Catch::Contains("listed twice"));
  o.boundary_nodes = {2};
  o.n_bending = -1;
  CHECK_THROWS_WITH(rr::craig_bampton(r.rotor, o), Catch::Contains("mode counts"));
  o.n_bending = 1000;
  CHECK_THROWS_WITH(rr::craig_bampton(r.rotor, o), Catch::Contains("x-plane bending modes"));
  o.n_bending = 2;
  o.fixed_dofs = {-3};
  CHECK_THROWS_WITH(rr::craig_bampton(r.rotor, o), Catch::Contains("fixed DOF -3"));
}
