// Assembly of rotor/shaft.h: rigid-body mass and inertia of a stepped shaft with disks, rigid
// modes, the structure of D, G, K_c, N_B, the unbalance force against the inertia of the
// eccentric mass, refinement and input validation.
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <limits>

#include "rotor/shaft.h"
#include "tests/support/tolerances.h"

namespace rr = rubsim::rotor;
namespace tol = rubsim::tol;
using rr::dof_index;
using rr::NodeDof;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Stepped shaft: 0.2 m solid 30 mm (4 elements), 0.3 m hollow 40/20 mm of another material
// (max element 0.07 m -> 5 elements), two disks, one bearing.
rr::RotorDefinition stepped() {
  rr::RotorDefinition d;
  rr::ShaftSection a;
  a.length = 0.2;
  a.outer_diameter = 0.03;
  a.n_elements = 4;
  a.eta = 1e-4;
  rr::ShaftSection b;
  b.length = 0.3;
  b.outer_diameter = 0.04;
  b.inner_diameter = 0.02;
  b.rho = 2700.0;
  b.E = 7e10;
  b.G = 2.6e10;
  b.eta = 3e-4;
  b.max_element_length = 0.07;
  d.sections = {a, b};
  d.disks.push_back({2, 3.0, 0.02, 0.012, 1e-4, 0.3});
  d.disks.push_back({7, 1.5, 0.005, 0.004, 0.0, 0.0});
  return d;
}

Eigen::VectorXd rigid(const rr::Rotor& r, NodeDof which, double z0 = 0.0) {
  Eigen::VectorXd t = Eigen::VectorXd::Zero(r.n_dofs);
  for (int n = 0; n < r.n_nodes; ++n) {
    const double dz = r.z[n] - z0;
    switch (which) {
      case NodeDof::kUx:
        t(dof_index(n, NodeDof::kUx)) = 1;
        break;
      case NodeDof::kUy:
        t(dof_index(n, NodeDof::kUy)) = 1;
        break;
      case NodeDof::kBetaX:  // tilt about +x: u_y = -dz, beta_x = 1
        t(dof_index(n, NodeDof::kUy)) = -dz;
        t(dof_index(n, NodeDof::kBetaX)) = 1;
        break;
      case NodeDof::kBetaY:  // tilt about +y: u_x = +dz, beta_y = 1
        t(dof_index(n, NodeDof::kUx)) = dz;
        t(dof_index(n, NodeDof::kBetaY)) = 1;
        break;
      case NodeDof::kPhi:
        t(dof_index(n, NodeDof::kPhi)) = 1;
        break;
    }
  }
  return t;
}

}  // namespace

TEST_CASE("shaft: node positions follow the refinement of each section", "[rotor][shaft]") {
  const rr::Rotor r = rr::build_rotor(stepped());
  REQUIRE(r.n_nodes == 10);  // 4 + ceil(0.3 / 0.07) = 4 + 5 elements
  CHECK(r.n_dofs == 50);
  CHECK(r.z[4] == Approx(0.2));
  CHECK(r.z[9] == Approx(0.5));
  CHECK(r.z[5] - r.z[4] == Approx(0.06));
  CHECK(r.section_first_node == std::vector<int>{0, 4});
  CHECK(rr::node_at(r.z, 0.2) == 4);
  CHECK_THROWS_AS(rr::node_at(r.z, 0.21), std::invalid_argument);
  // L = n * max_length gives n elements.
  rr::ShaftSection s;
  s.length = 0.3;
  s.outer_diameter = 0.01;
  s.max_element_length = 0.1;
  CHECK(rr::node_positions({s}).size() == 4);
}

TEST_CASE("shaft: total mass, rotary and polar inertia of the assembled rotor", "[rotor][shaft]") {
  const rr::RotorDefinition def = stepped();
  const rr::Rotor r = rr::build_rotor(def);
  const auto& M = r.matrices.M;
  double m = 0, Jp = 0, Jx = 0;
  const double z0 = 0.17;  // tilt axis
  double z_start = 0;
  for (const rr::ShaftSection& s : def.sections) {
    const rr::CrossSection c = rr::cross_section(s.outer_diameter, s.inner_diameter);
    const double z1 = z_start + s.length;
    m += s.rho * c.A * s.length;
    Jp += s.rho * c.I_p * s.length;
    Jx += s.rho * c.A * (std::pow(z1 - z0, 3) - std::pow(z_start - z0, 3)) / 3.0 +
          s.rho * c.I * s.length;
    z_start = z1;
  }
  for (const rr::Disk& d : def.disks) {
    m += d.m;
    Jp += d.J_p;
    Jx += d.m * std::pow(r.z[d.node] - z0, 2) + d.J_d;
  }
  const Eigen::VectorXd tx = rigid(r, NodeDof::kUx), ty = rigid(r, NodeDof::kUy);
  const Eigen::VectorXd ax = rigid(r, NodeDof::kBetaX, z0), ay = rigid(r, NodeDof::kBetaY, z0);
  const Eigen::VectorXd tp = rigid(r, NodeDof::kPhi);
  CHECK(tx.dot(M * tx) == Approx(m).epsilon(tol::kRotorAssembly));
  CHECK(ty.dot(M * ty) == Approx(m).epsilon(tol::kRotorAssembly));
  CHECK(ax.dot(M * ax) == Approx(Jx).epsilon(tol::kRotorAssembly));
  CHECK(ay.dot(M * ay) == Approx(Jx).epsilon(tol::kRotorAssembly));
  CHECK(tp.dot(M * tp) == Approx(Jp).epsilon(tol::kRotorAssembly));
  // Gyroscopic coupling of the rigid tilts: +J_p,total (beta_x row, beta_y column).
  CHECK(ax.dot(r.matrices.G * ay) == Approx(Jp).epsilon(tol::kRotorAssembly));
  CHECK(ay.dot(r.matrices.G * ax) == Approx(-Jp).epsilon(tol::kRotorAssembly));
}

TEST_CASE("shaft: rigid motions of the free shaft are in the null space of K, D and K_c",
          "[rotor][shaft]") {
  const rr::Rotor r = rr::build_rotor(stepped());
  const double nK = Eigen::MatrixXd(r.matrices.K).norm();
  for (NodeDof w : {NodeDof::kUx, NodeDof::kUy, NodeDof::kBetaX, NodeDof::kBetaY, NodeDof::kPhi}) {
    const Eigen::VectorXd t = rigid(r, w, 0.1);
    CHECK((r.matrices.K * t).norm() <= tol::kRotorElementNullSpace * nK * t.norm());
    CHECK((r.matrices.D * t).norm() <= tol::kRotorElementNullSpace * nK * 3e-4 * t.norm());
    CHECK((r.matrices.K_c * t).norm() <= tol::kRotorElementNullSpace * nK * 3e-4 * t.norm());
  }
}

TEST_CASE("shaft: structure of D, G, K_c, N_B and the bearing terms", "[rotor][shaft]") {
  rr::RotorDefinition def = stepped();
  const rr::Rotor free = rr::build_rotor(def);
  const Eigen::MatrixXd G(free.matrices.G), Kc(free.matrices.K_c), N(free.matrices.N_B);
  CHECK((G + G.transpose()).norm() <= tol::kRotorElementSymmetry * G.norm());
  CHECK((Kc + Kc.transpose()).norm() <= tol::kRotorElementSymmetry * Kc.norm());
  CHECK((N - G).norm() == 0.0);
  const Eigen::MatrixXd M(free.matrices.M), K(free.matrices.K);
  CHECK((M - M.transpose()).norm() <= tol::kRotorElementSymmetry * M.norm());
  CHECK((K - K.transpose()).norm() <= tol::kRotorElementSymmetry * K.norm());

  rr::Bearing b;
  b.node = 9;
  b.k_xx = 1e6;
  b.k_xy = 2e5;
  b.k_yx = -1e5;
  b.k_yy = 2e6;
  b.d_xx = 100;
  b.d_yy = 300;
  b.k_tilt = 50;
  b.k_phi = 7;
  def.bearings.push_back(b);
  const rr::Rotor r = rr::build_rotor(def);
  const Eigen::MatrixXd dK = Eigen::MatrixXd(r.matrices.K) - K;
  const Eigen::MatrixXd dD = Eigen::MatrixXd(r.matrices.D) - Eigen::MatrixXd(free.matrices.D);
  const int ux = dof_index(9, NodeDof::kUx), uy = dof_index(9, NodeDof::kUy);
  CHECK(dK(ux, ux) == 1e6);
  CHECK(dK(ux, uy) == 2e5);  // f_x = -k_xy u_y [T 2.31]
  CHECK(dK(uy, ux) == -1e5);
  CHECK(dK(uy, uy) == 2e6);
  CHECK(dK(dof_index(9, NodeDof::kBetaX), dof_index(9, NodeDof::kBetaX)) == 50);
  CHECK(dK(dof_index(9, NodeDof::kPhi), dof_index(9, NodeDof::kPhi)) == 7);
  CHECK(dK.cwiseAbs().sum() == Approx(1e6 + 2e5 + 1e5 + 2e6 + 2 * 50 + 7));
  CHECK(dD(ux, ux) == 100);
  CHECK(dD(uy, uy) == 300);
  CHECK(dD.cwiseAbs().sum() == Approx(400));
}

TEST_CASE("shaft: unbalance force is minus the inertia force of the eccentric mass [T 2.51]",
          "[rotor][shaft]") {
  const rr::Rotor r = rr::build_rotor(stepped());
  const rr::Disk& d = r.definition.disks[0];
  // Spin angle gamma(t) = gamma0 + Omega0 t + Omega_dot t^2 / 2; centre of mass at
  // e (cos, sin)(gamma + phase); f = -m a_cm, a_cm by central differences.
  const double gamma0 = 0.4, Omega0 = 150.0, Omega_dot = 900.0, h = 1e-5;
  auto pos = [&](double t) -> Eigen::Vector2d {
    const double Phi = gamma0 + Omega0 * t + 0.5 * Omega_dot * t * t + d.phase;
    return Eigen::Vector2d(std::cos(Phi), std::sin(Phi)) * d.eccentricity;
  };
  for (double t : {0.0, 0.013, 0.1}) {
    const Eigen::Vector2d a = (pos(t + h) - 2 * pos(t) + pos(t - h)) / (h * h);
    const double gamma = gamma0 + Omega0 * t + 0.5 * Omega_dot * t * t;
    const Eigen::VectorXd f = rr::unbalance_force(r, gamma, Omega0 + Omega_dot * t, Omega_dot);
    const Eigen::Vector2d fd(f(dof_index(d.node, NodeDof::kUx)),
                             f(dof_index(d.node, NodeDof::kUy)));
    CHECK((fd + d.m * a).norm() <= tol::kRotorFiniteDifference * fd.norm());
    CHECK(f.norm() == Approx(fd.norm()));  // the second disk has no unbalance
  }
  // Constant speed: Re(F e^{i Omega t}) = f(Omega t).
  const Eigen::VectorXcd F = rr::unbalance_phasor(r, Omega0);
  for (double t : {0.0, 0.002, 0.0171}) {
    const Eigen::VectorXd f = rr::unbalance_force(r, Omega0 * t, Omega0, 0.0);
    const Eigen::VectorXd fp = (F * std::exp(std::complex<double>(0, Omega0 * t))).real();
    CHECK((f - fp).norm() <= tol::kRotorAssembly * f.norm());
  }
}

TEST_CASE("shaft: disk inertias from geometry", "[rotor][shaft]") {
  const rr::Disk d = rr::disk_from_geometry(3, 0.2, 0.04, 0.03, 7850.0);
  const double m = 7850.0 * kPi * (0.04 - 0.0016) * 0.03 / 4.0;
  CHECK(d.node == 3);
  CHECK(d.m == Approx(m));
  CHECK(d.J_p == Approx(m * (0.04 + 0.0016) / 8.0));
  CHECK(d.J_d == Approx(d.J_p / 2.0 + m * 0.03 * 0.03 / 12.0));
}

TEST_CASE("shaft: bad input is refused with a message naming the element and the quantity",
          "[rotor][shaft]") {
  rr::RotorDefinition d = stepped();
  d.sections[1].outer_diameter = -0.012;
  CHECK_THROWS_WITH(rr::build_rotor(d),
                    "shaft section 1: outer diameter must be > 0, got -0.012 m");
  d = stepped();
  d.sections[0].length = 0.0;
  CHECK_THROWS_WITH(rr::build_rotor(d), "shaft section 0: length must be > 0, got 0 m");
  d = stepped();
  d.sections[1].inner_diameter = 0.05;
  CHECK_THROWS_WITH(rr::build_rotor(d),
                    "shaft section 1: inner diameter must be < outer diameter 0.04 m, got 0.05 m");
  d = stepped();
  d.sections[0].rho = std::nan("");
  CHECK_THROWS_WITH(rr::build_rotor(d), "shaft section 0: density rho must be > 0, got nan kg/m^3");
  d = stepped();
  d.disks[1].node = 10;
  CHECK_THROWS_WITH(rr::build_rotor(d),
                    "disk 1: node 10 does not exist (the shaft has nodes 0..9)");
  d = stepped();
  d.disks[0].J_d = -1.0;
  CHECK_THROWS_WITH(rr::build_rotor(d),
                    "disk 0: diametral inertia J_d must be >= 0, got -1 kg m^2");
  d = stepped();
  d.bearings.push_back(rr::isotropic_bearing(0, std::nan(""), 0.0));
  CHECK_THROWS_WITH(rr::build_rotor(d), "bearing 0: k_xx must be >= 0, got nan N/m");
  d = stepped();
  rr::Bearing b = rr::isotropic_bearing(1, 1e6, 0.0);
  b.k_xy = std::numeric_limits<double>::infinity();
  d.bearings.push_back(b);
  CHECK_THROWS_WITH(rr::build_rotor(d), "bearing 0: k_xy must be finite, got inf N/m");
  d.sections.clear();
  CHECK_THROWS_WITH(rr::build_rotor(d), "shaft: needs at least one section");
}
