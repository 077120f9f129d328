// Element matrices of rotor/beam_element.h: symmetry and skew symmetry, rigid-body modes and the
// sign convention of the rotations, and an oracle: Gauss quadrature of shape functions built here
// from the DOF definitions (beta_x = -du_y/dz, beta_y = +du_x/dz).
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <catch2/catch.hpp>
#include <cmath>

#include "rotor/beam_element.h"
#include "tests/support/tolerances.h"

using rubsim::rotor::BeamElementProperties;
using rubsim::rotor::ElementMatrix;
using rubsim::rotor::kElementDofs;
namespace rr = rubsim::rotor;
namespace tol = rubsim::tol;

namespace {

using Row = Eigen::Matrix<double, 1, kElementDofs>;

BeamElementProperties hollow_steel(double L) {
  BeamElementProperties p;
  p.L = L;
  p.outer_diameter = 0.04;
  p.inner_diameter = 0.01;
  p.E = 2.1e11;
  p.G = 8.08e10;
  p.rho = 7850.0;
  p.eta = 2e-4;
  return p;
}

double rel_asym(const ElementMatrix& A) { return (A - A.transpose()).norm() / A.norm(); }
double rel_sym(const ElementMatrix& A) { return (A + A.transpose()).norm() / A.norm(); }

// Rigid motions of an element from z = 0 to z = L, node order (u_x, u_y, beta_x, beta_y, phi).
Eigen::Matrix<double, kElementDofs, 5> rigid_modes(double L) {
  Eigen::Matrix<double, kElementDofs, 5> R = Eigen::Matrix<double, kElementDofs, 5>::Zero();
  R(0, 0) = R(5, 0) = 1.0;  // translation x
  R(1, 1) = R(6, 1) = 1.0;  // translation y
  // tilt about +x by 1 rad: u_y = -z, beta_x = 1
  R(2, 2) = R(7, 2) = 1.0;
  R(6, 2) = -L;
  // tilt about +y by 1 rad: u_x = +z, beta_y = 1
  R(3, 3) = R(8, 3) = 1.0;
  R(5, 3) = L;
  R(4, 4) = R(9, 4) = 1.0;  // torsion
  return R;
}

// Shape functions built from the DOF definitions, at xi = z / L.
struct Shape {
  Row ux, uy, bx, by, phi;  // values
  Row ux2, uy2, phi1;       // d2u/dz2 and dphi/dz
};

Shape shape(double L, double xi) {
  // Hermite cubics for (w_a, w'_a, w_b, w'_b) and their z-derivatives.
  const double H[4] = {1 - 3 * xi * xi + 2 * xi * xi * xi, L * (xi - 2 * xi * xi + xi * xi * xi),
                       3 * xi * xi - 2 * xi * xi * xi, L * (-xi * xi + xi * xi * xi)};
  const double H1[4] = {(-6 * xi + 6 * xi * xi) / L, 1 - 4 * xi + 3 * xi * xi,
                        (6 * xi - 6 * xi * xi) / L, -2 * xi + 3 * xi * xi};
  const double H2[4] = {(-6 + 12 * xi) / (L * L), (-4 + 6 * xi) / L, (6 - 12 * xi) / (L * L),
                        (-2 + 6 * xi) / L};
  Shape s;
  s.ux.setZero();
  s.uy.setZero();
  s.bx.setZero();
  s.by.setZero();
  s.phi.setZero();
  s.ux2.setZero();
  s.uy2.setZero();
  s.phi1.setZero();
  for (int node = 0; node < 2; ++node) {
    const int o = 5 * node;
    const int h = 2 * node;  // H index of the node's value; h + 1 its slope
    // u_x = H_w u_x + H_s du_x/dz, du_x/dz = beta_y.
    s.ux(o + 0) = H[h];
    s.ux(o + 3) = H[h + 1];
    s.ux2(o + 0) = H2[h];
    s.ux2(o + 3) = H2[h + 1];
    s.by(o + 0) = H1[h];
    s.by(o + 3) = H1[h + 1];
    // u_y = H_w u_y + H_s du_y/dz, du_y/dz = -beta_x; beta_x = -du_y/dz.
    s.uy(o + 1) = H[h];
    s.uy(o + 2) = -H[h + 1];
    s.uy2(o + 1) = H2[h];
    s.uy2(o + 2) = -H2[h + 1];
    s.bx(o + 1) = -H1[h];
    s.bx(o + 2) = H1[h + 1];
  }
  s.phi(4) = 1 - xi;
  s.phi(9) = xi;
  s.phi1(4) = -1 / L;
  s.phi1(9) = 1 / L;
  return s;
}

}  // namespace

TEST_CASE("beam element: M, K, D_R symmetric, G, K_c, N_B skew", "[rotor][element]") {
  for (double L : {0.01, 0.1, 0.7}) {
    const BeamElementProperties p = hollow_steel(L);
    CHECK(rel_asym(rr::mass_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_asym(rr::stiffness_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_asym(rr::internal_damping_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_sym(rr::gyroscopic_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_sym(rr::circulatory_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_sym(rr::angular_acceleration_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rr::angular_acceleration_e(p) == rr::gyroscopic_e(p));
    // Mass positive definite.
    Eigen::SelfAdjointEigenSolver<ElementMatrix> es(rr::mass_e(p));
    CHECK(es.eigenvalues().minCoeff() > 0.0);
  }
}

TEST_CASE("beam element: exactly the five rigid-body modes are in the null space of K",
          "[rotor][element]") {
  const double L = 0.2;
  const BeamElementProperties p = hollow_steel(L);
  const ElementMatrix K = rr::stiffness_e(p);
  const auto R = rigid_modes(L);
  for (int j = 0; j < 5; ++j) {
    INFO("rigid mode " << j);
    CHECK((K * R.col(j)).norm() <= tol::kRotorElementNullSpace * K.norm() * R.col(j).norm());
    // Neither internal damping nor its circulatory part acts on a rigid motion.
    CHECK((rr::circulatory_e(p) * R.col(j)).norm() <=
          tol::kRotorElementNullSpace * rr::circulatory_e(p).norm() * R.col(j).norm());
  }
  // Rank 5: 10 DOFs minus 5 rigid motions.
  Eigen::SelfAdjointEigenSolver<ElementMatrix> es(K);
  const double lmax = es.eigenvalues().cwiseAbs().maxCoeff();
  int zeros = 0;
  for (int i = 0; i < kElementDofs; ++i) {
    if (std::abs(es.eigenvalues()(i)) <= tol::kRotorElementNullSpace * lmax) ++zeros;
  }
  CHECK(zeros == 5);
  // The sign convention: a tilt about +x with beta_x = +du_y/dz (the wrong sign) strains the beam.
  Eigen::Matrix<double, kElementDofs, 1> wrong = R.col(2);
  wrong(6) = +L;
  CHECK((K * wrong).norm() > 1e-3 * K.norm() * wrong.norm());
}

TEST_CASE("beam element: matrices equal Gauss quadrature of the shape functions",
          "[rotor][element]") {
  const double L = 0.13;
  const BeamElementProperties p = hollow_steel(L);
  const rr::CrossSection c = rr::cross_section(p.outer_diameter, p.inner_diameter);
  // 5-point Gauss-Legendre on [0, 1]: exact for polynomials of degree 9 (the integrands are of
  // degree <= 6).
  const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                        0.9061798459386640};
  const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                        0.4786286704993665, 0.2369268850561891};
  ElementMatrix M = ElementMatrix::Zero(), K = ElementMatrix::Zero(), G = ElementMatrix::Zero(),
                Kc = ElementMatrix::Zero();
  for (int g = 0; g < 5; ++g) {
    const Shape s = shape(L, 0.5 * (xg[g] + 1.0));
    const double dz = 0.5 * wg[g] * L;
    M += dz * (p.rho * c.A * (s.ux.transpose() * s.ux + s.uy.transpose() * s.uy) +
               p.rho * c.I * (s.bx.transpose() * s.bx + s.by.transpose() * s.by) +
               p.rho * c.I_p * s.phi.transpose() * s.phi);
    K += dz * (p.E * c.I * (s.ux2.transpose() * s.ux2 + s.uy2.transpose() * s.uy2) +
               p.G * c.I_p * s.phi1.transpose() * s.phi1);
    // Gyroscopic moments of a spinning slice: J_p (beta_x row: +Omega beta_y', beta_y row:
    // -Omega beta_x').
    G += dz * p.rho * c.I_p * (s.bx.transpose() * s.by - s.by.transpose() * s.bx);
    // Rotating Kelvin-Voigt damping: x-row +Omega eta E I u_y'', y-row -Omega eta E I u_x''.
    Kc += dz * p.eta * p.E * c.I * (s.ux2.transpose() * s.uy2 - s.uy2.transpose() * s.ux2);
  }
  CHECK((rr::mass_e(p) - M).norm() <= tol::kRotorElementQuadrature * M.norm());
  CHECK((rr::stiffness_e(p) - K).norm() <= tol::kRotorElementQuadrature * K.norm());
  CHECK((rr::gyroscopic_e(p) - G).norm() <= tol::kRotorElementQuadrature * G.norm());
  CHECK((rr::circulatory_e(p) - Kc).norm() <= tol::kRotorElementQuadrature * Kc.norm());
  CHECK((rr::internal_damping_e(p) - p.eta * K).norm() <=
        tol::kRotorElementQuadrature * p.eta * K.norm());
}

TEST_CASE("beam element: rigid-body mass and inertia of one element", "[rotor][element]") {
  const double L = 0.3;
  const BeamElementProperties p = hollow_steel(L);
  const rr::CrossSection c = rr::cross_section(p.outer_diameter, p.inner_diameter);
  const ElementMatrix M = rr::mass_e(p);
  const auto R = rigid_modes(L);
  const double m = p.rho * c.A * L;
  CHECK(R.col(0).dot(M * R.col(0)) == Approx(m).epsilon(tol::kRotorElementQuadrature));
  // Tilt about x through z = 0: int rho A z^2 dz + rho I L.
  CHECK(R.col(2).dot(M * R.col(2)) ==
        Approx(m * L * L / 3.0 + p.rho * c.I * L).epsilon(tol::kRotorElementQuadrature));
  CHECK(R.col(4).dot(M * R.col(4)) ==
        Approx(p.rho * c.I_p * L).epsilon(tol::kRotorElementQuadrature));
  // Gyroscopic coupling of the two tilts: the polar inertia rho I_p L.
  CHECK(R.col(2).dot(rr::gyroscopic_e(p) * R.col(3)) ==
        Approx(p.rho * c.I_p * L).epsilon(tol::kRotorElementQuadrature));
}

TEST_CASE("beam element: Timoshenko and Euler-Bernoulli options keep symmetry and rigid modes",
          "[rotor][element][timoshenko]") {
  for (rr::BeamTheory theory : {rr::BeamTheory::kEulerBernoulli, rr::BeamTheory::kTimoshenko}) {
    BeamElementProperties p = hollow_steel(0.05);  // short and thick: Phi = 0.5
    p.theory = theory;
    CHECK(rel_asym(rr::mass_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_asym(rr::stiffness_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_sym(rr::gyroscopic_e(p)) <= tol::kRotorElementSymmetry);
    CHECK(rel_sym(rr::circulatory_e(p)) <= tol::kRotorElementSymmetry);
    // The rigid motions (with beta = du/dz, no shear strain) are in the null space of K.
    const Eigen::Matrix<double, kElementDofs, 5> R = rigid_modes(p.L);
    const ElementMatrix K = rr::stiffness_e(p);
    CHECK((K * R).norm() <= tol::kRotorElementNullSpace * K.norm() * R.norm());
    // Translational mass of a rigid translation is rho A L whatever the theory.
    const rr::CrossSection c = rr::cross_section(p.outer_diameter, p.inner_diameter);
    const double m = R.col(0).dot(rr::mass_e(p) * R.col(0));
    CHECK(std::abs(m - p.rho * c.A * p.L) <= tol::kRotorElementQuadrature * m);
  }
  // Euler-Bernoulli: no rotary inertia, the same gyroscopic matrix as the default.
  BeamElementProperties eb = hollow_steel(0.1), ray = hollow_steel(0.1);
  eb.theory = rr::BeamTheory::kEulerBernoulli;
  CHECK(rr::rotary_mass_e(eb).norm() == 0.0);
  CHECK((rr::gyroscopic_e(eb) - rr::gyroscopic_e(ray)).norm() == 0.0);
  // Timoshenko: the gyroscopic block is the rotary inertia with I_p = 2 I (E14).
  BeamElementProperties ti = hollow_steel(0.05);
  ti.theory = rr::BeamTheory::kTimoshenko;
  const ElementMatrix Mr = rr::rotary_mass_e(ti), G = rr::gyroscopic_e(ti);
  // Entry (u_x a, u_y b) of G is rho I_p times the Hermite entry (w_a, w_b) of (E14), entry
  // (u_y a, u_y b) of M_r rho I times the same.
  CHECK(std::abs(G(0, 6) - 2.0 * Mr(1, 6)) <= tol::kRotorElementQuadrature * std::abs(Mr(1, 6)));
}

TEST_CASE("beam element: Timoshenko cantilever tip deflection P L^3 / (3 E I) + P L / (kappa G A)",
          "[rotor][element][timoshenko]") {
  // One element is exact for a tip load (cubic bending, constant shear).
  BeamElementProperties p = hollow_steel(0.06);
  p.theory = rr::BeamTheory::kTimoshenko;
  const rr::CrossSection c = rr::cross_section(p.outer_diameter, p.inner_diameter);
  const double kappa = rr::shear_coefficient(p);
  const ElementMatrix K = rr::stiffness_e(p);
  // Free DOFs of node b in the x plane: u_x (5), beta_y (8); load P on u_x.
  Eigen::Matrix2d Kbb;
  Kbb << K(5, 5), K(5, 8), K(8, 5), K(8, 8);
  const double P = 1000.0;
  const Eigen::Vector2d u = Kbb.inverse() * Eigen::Vector2d(P, 0.0);
  const double exact = P * std::pow(p.L, 3) / (3 * p.E * c.I) + P * p.L / (kappa * p.G * c.A);
  CHECK(std::abs(u(0) - exact) <= tol::kRotorElementQuadrature * 10.0 * exact);
  // Tip rotation P L^2 / (2 E I): shear does not rotate the section.
  const double rot = P * p.L * p.L / (2 * p.E * c.I);
  CHECK(std::abs(u(1) - rot) <= tol::kRotorElementQuadrature * 10.0 * rot);
  // The shear part matters here (thick and short).
  CHECK(P * p.L / (kappa * p.G * c.A) > 0.1 * exact);
}

TEST_CASE("beam element: Cowper's shear coefficient of circular tubes",
          "[rotor][element][timoshenko]") {
  // Solid: 6 (1 + nu) / (7 + 6 nu); thin-walled tube (m -> 1): 2 (1 + nu) / (4 + 3 nu)
  // [Cowper, J. Appl. Mech. 33 (1966) 335, Table 1].
  for (double nu : {0.0, 0.3, 0.5}) {
    CHECK(rr::cowper_shear_coefficient(nu, 0.1, 0.0) == Approx(6 * (1 + nu) / (7 + 6 * nu)));
    CHECK(rr::cowper_shear_coefficient(nu, 0.1, 0.1) == Approx(2 * (1 + nu) / (4 + 3 * nu)));
  }
  BeamElementProperties p = hollow_steel(0.1);
  p.theory = rr::BeamTheory::kTimoshenko;
  CHECK(rr::shear_coefficient(p) ==
        Approx(rr::cowper_shear_coefficient(p.E / (2 * p.G) - 1, 0.04, 0.01)));
  p.kappa = 0.75;
  CHECK(rr::shear_coefficient(p) == 0.75);
  // Phi = 12 E I / (kappa G A L^2); zero for the other theories.
  const rr::CrossSection c = rr::cross_section(p.outer_diameter, p.inner_diameter);
  CHECK(rr::shear_parameter(p) == Approx(12 * p.E * c.I / (0.75 * p.G * c.A * p.L * p.L)));
  p.theory = rr::BeamTheory::kRayleigh;
  CHECK(rr::shear_parameter(p) == 0.0);
}
