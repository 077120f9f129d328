// Analysis of rotor/modal.h against analytic solutions: uniform Euler-Bernoulli and Rayleigh
// beams, torsion, the Jeffcott rotor (critical speed, unbalance response, internal-damping
// instability), the gyroscopic whirl split of an overhung disk, Campbell critical speed against
// the forced-response peak, and modal reduction against the full model.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>

#include "rotor/modal.h"
#include "tests/rotor/rotor_models.h"
#include "tests/support/tolerances.h"

namespace rr = rubsim::rotor;
namespace rt = rubsim::test;
namespace tol = rubsim::tol;
using rr::ModeKind;
using rr::NodeDof;
using rr::Whirl;
using rt::kPi;
using cd = std::complex<double>;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
  return v;
}

// Elastic bending frequencies of a plane (rigid-body modes below 1e-6 of the largest skipped).
std::vector<double> elastic(const std::vector<rr::Mode>& modes, ModeKind kind) {
  const std::vector<double> w = rr::frequencies(modes, kind);
  std::vector<double> e;
  for (double x : w) {
    if (x > 1e-6 * w.back()) e.push_back(x);
  }
  return e;
}

// Positive real roots of the overhung-disk frequency equation (analytic, 2 DOF per plane):
// (k11 - m w^2)(k22 - J_d w^2 + s J_p Omega w) - k12^2 = 0, s = +1 forward, -1 backward.
std::vector<double> overhung_roots(const rt::Overhung& o, double Omega, double s) {
  const double EI = o.EI(), L = o.L;
  const double k11 = 12 * EI / (L * L * L), k12 = -6 * EI / (L * L), k22 = 4 * EI / L;
  // a4 w^4 + a3 w^3 + a2 w^2 + a1 w + a0
  const double a4 = o.m * o.J_d, a3 = -s * o.m * o.J_p * Omega;
  const double a2 = -(k11 * o.J_d + k22 * o.m), a1 = s * k11 * o.J_p * Omega;
  const double a0 = k11 * k22 - k12 * k12;
  Eigen::Matrix4d C = Eigen::Matrix4d::Zero();  // companion matrix
  C(0, 0) = -a3 / a4;
  C(0, 1) = -a2 / a4;
  C(0, 2) = -a1 / a4;
  C(0, 3) = -a0 / a4;
  C(1, 0) = C(2, 1) = C(3, 2) = 1.0;
  Eigen::EigenSolver<Eigen::Matrix4d> es(C);
  std::vector<double> r;
  for (int i = 0; i < 4; ++i) {
    const cd z = es.eigenvalues()(i);
    if (std::abs(z.imag()) < 1e-9 * std::abs(z) && z.real() > 0) r.push_back(z.real());
  }
  std::sort(r.begin(), r.end());
  return r;
}

// Maximum of f on [a, b] by golden-section search (f unimodal there).
template <class F>
double argmax(F f, double a, double b, double tol_x) {
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - g * (b - a), d = a + g * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > tol_x) {
    if (fc > fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - g * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + g * (b - a);
      fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

}  // namespace

TEST_CASE("modal: pinned-pinned beam converges at order 4 to the Rayleigh beam", "[rotor][modal]") {
  const double L = 1.0, d = 0.02, E = 2.1e11, rho = 7850.0;
  const double A = kPi * d * d / 4, I = kPi * d * d * d * d / 64;
  std::vector<std::vector<double>> err;
  for (int n : {4, 8, 16, 32}) {
    const rr::Rotor r = rr::build_rotor(rt::uniform_beam(L, d, n));
    std::vector<int> fixed = rr::pinned_dofs(0), b = rr::pinned_dofs(n);
    fixed.insert(fixed.end(), b.begin(), b.end());
    const auto modes = rr::standing_modes(r, fixed);
    const std::vector<double> wx = rr::frequencies(modes, ModeKind::kBendingX);
    const std::vector<double> wy = rr::frequencies(modes, ModeKind::kBendingY);
    std::vector<double> e;
    for (int j = 1; j <= 3; ++j) {
      const double k = j * kPi / L;
      // Exact: omega^2 = E I k^4 / (rho A + rho I k^2) (Euler-Bernoulli with rotary inertia).
      const double w = std::sqrt(E * I * std::pow(k, 4) / (rho * A + rho * I * k * k));
      e.push_back(rel(wx[j - 1], w));
      CHECK(rel(wy[j - 1], wx[j - 1]) <= tol::kRotorRoundOff);
    }
    err.push_back(e);
  }
  for (int j = 0; j < 3; ++j) {
    INFO("mode " << j + 1 << ": errors " << err[0][j] << " " << err[1][j] << " " << err[2][j] << " "
                 << err[3][j]);
    CHECK(err[2][j] < tol::kRotorBeamFrequency);  // 16 elements
  }
  // Observed order of the third mode between 8 and 16 elements.
  const double order = std::log2(err[1][2] / err[2][2]);
  INFO("order " << order);
  CHECK(std::abs(order - 4.0) <= tol::kRotorConvergenceOrder);
}

TEST_CASE("modal: free-free and clamped-free beams match Euler-Bernoulli", "[rotor][modal]") {
  // Slender (d / L = 1 / 100): rotary inertia shifts these modes by < 1e-4.
  const double L = 1.0, d = 0.01, E = 2.1e11, rho = 7850.0;
  const double A = kPi * d * d / 4, I = kPi * d * d * d * d / 64;
  const double scale = std::sqrt(E * I / (rho * A * std::pow(L, 4)));
  const int n = 24;
  const rr::Rotor r = rr::build_rotor(rt::uniform_beam(L, d, n));

  SECTION("free-free: two rigid modes per plane, one in torsion") {
    const auto modes = rr::standing_modes(r);
    for (ModeKind k : {ModeKind::kBendingX, ModeKind::kBendingY, ModeKind::kTorsion}) {
      const std::vector<double> w = rr::frequencies(modes, k);
      const std::vector<double> e = elastic(modes, k);
      CHECK(w.size() - e.size() == (k == ModeKind::kTorsion ? 1u : 2u));
    }
    const std::vector<double> w = elastic(modes, ModeKind::kBendingX);
    CHECK(rel(w[0], std::pow(4.7300407449, 2) * scale) < tol::kRotorBeamFrequency);
    CHECK(rel(w[1], std::pow(7.8532046241, 2) * scale) < tol::kRotorBeamFrequency);
  }
  SECTION("clamped-free") {
    const auto modes = rr::standing_modes(r, rr::clamped_dofs(0));
    const std::vector<double> w = rr::frequencies(modes, ModeKind::kBendingY);
    CHECK(rel(w[0], std::pow(1.8751040687, 2) * scale) < tol::kRotorBeamFrequency);
    CHECK(rel(w[1], std::pow(4.6940911330, 2) * scale) < tol::kRotorBeamFrequency);
  }
}

TEST_CASE("modal: torsion of a free-free shaft converges at order 2 to (n pi / L) sqrt(G / rho)",
          "[rotor][modal]") {
  const double L = 0.8, d = 0.03, G = 8.08e10, rho = 7850.0;
  std::vector<double> e1, e2;
  for (int n : {32, 64}) {
    const auto modes = rr::standing_modes(rr::build_rotor(rt::uniform_beam(L, d, n)));
    const std::vector<double> w = rr::frequencies(modes, ModeKind::kTorsion);
    CHECK(w[0] < 1e-6 * w[1]);  // rigid rotation
    e1.push_back(rel(w[1], kPi / L * std::sqrt(G / rho)));
    e2.push_back(rel(w[2], 2 * kPi / L * std::sqrt(G / rho)));
  }
  CHECK(e1[1] < tol::kRotorBeamFrequency);
  CHECK(e2[1] < tol::kRotorBeamFrequency);
  CHECK(std::abs(std::log2(e2[0] / e2[1]) - 2.0) <= tol::kRotorConvergenceOrder);
}

TEST_CASE(
    "modal: Jeffcott rotor critical speed sqrt(k / m), standing and from the Campbell "
    "diagram",
    "[rotor][modal]") {
  const rt::Jeffcott j;
  const rr::Rotor r = rr::build_rotor(j.definition());
  const double wn = std::sqrt(j.k() / j.m);
  const auto modes = rr::standing_modes(r, j.fixed());
  CHECK(rel(rr::frequencies(modes, ModeKind::kBendingX)[0], wn) <= tol::kRotorMasslessShaft);
  CHECK(rel(rr::frequencies(modes, ModeKind::kBendingY)[0], wn) <= tol::kRotorMasslessShaft);

  rr::CampbellOptions o;
  o.n_modes = 2;
  const rr::CampbellDiagram c = rr::campbell(r, linspace(0.0, 2.0 * wn, 21), o, j.fixed());
  const auto crit = rr::critical_speeds(c);
  REQUIRE(crit.size() == 2);  // forward and backward translation, no gyroscopic coupling
  CHECK(rel(crit[0].Omega, wn) <= tol::kRotorMasslessShaft);
  CHECK(rel(crit[1].Omega, wn) <= tol::kRotorMasslessShaft);
  CHECK(((crit[0].whirl == Whirl::kForward && crit[1].whirl == Whirl::kBackward) ||
         (crit[0].whirl == Whirl::kBackward && crit[1].whirl == Whirl::kForward)));
}

TEST_CASE("modal: Jeffcott unbalance response is m e w^2 / (k - m w^2 + i d w), forward circular",
          "[rotor][modal]") {
  rt::Jeffcott j;
  j.d_ext = 30.0;
  const rr::Rotor r = rr::build_rotor(j.definition());
  const double wn = std::sqrt(j.k() / j.m);
  const int ux = rr::dof_index(1, NodeDof::kUx), uy = rr::dof_index(1, NodeDof::kUy);
  for (double eta : {0.3, 0.9, 1.0, 1.05, 2.5}) {
    const double w = eta * wn;
    const Eigen::VectorXcd Q = rr::unbalance_response(r, w, j.fixed());
    const cd expected = j.m * j.e * w * w / cd(j.k() - j.m * w * w, j.d_ext * w);
    INFO("Omega / omega_n = " << eta);
    CHECK(std::abs(Q(ux) - expected) <= tol::kRotorMasslessShaft * std::abs(expected));
    CHECK(std::abs(Q(uy) + cd(0, 1) * expected) <= tol::kRotorMasslessShaft * std::abs(expected));
  }
}

TEST_CASE("modal: internal damping destabilises forward whirl above omega_n (1 + c_e / c_i)",
          "[rotor][modal]") {
  // Complex coordinate z = u_x + i u_y of the disk:
  //   m z'' + (c_e + c_i) z' + (k - i Omega c_i) z = 0,  c_i = eta k   [T 2.43, 2.48]
  // forward: the root with Im s > 0; backward: the conjugate of the root with Im s < 0.
  rt::Jeffcott j;
  j.eta = 1e-4;
  const double ci = j.eta * j.k();
  j.d_ext = 0.5 * ci;
  const rr::Rotor r = rr::build_rotor(j.definition());
  const double wn = std::sqrt(j.k() / j.m);
  const double threshold = wn * (1.0 + j.d_ext / ci);
  const std::vector<double> speeds = {0.0, 0.5 * threshold, 0.97 * threshold, 1.03 * threshold,
                                      1.5 * threshold};
  rr::CampbellOptions o;
  o.n_modes = 2;
  const rr::CampbellDiagram c = rr::campbell(r, speeds, o, j.fixed());
  REQUIRE(c.tracks.size() == 2);
  for (std::size_t k = 1; k < speeds.size(); ++k) {
    const cd b = j.d_ext + ci, kk = cd(j.k(), -speeds[k] * ci);
    const cd root = std::sqrt(b * b - 4.0 * j.m * kk);
    cd s1 = (-b + root) / (2.0 * j.m), s2 = (-b - root) / (2.0 * j.m);
    if (s1.imag() < 0) std::swap(s1, s2);
    const cd s_f = s1, s_b = std::conj(s2);
    for (const rr::CampbellTrack& t : c.tracks) {
      const cd expected = t.whirl[k] == Whirl::kForward ? s_f : s_b;
      REQUIRE(t.whirl[k] != Whirl::kNone);
      const double w = t.omega[k], zeta = t.zeta[k];
      const cd s(-zeta * w / std::sqrt(1 - zeta * zeta), w);
      INFO("speed " << speeds[k] << " whirl " << static_cast<int>(t.whirl[k]));
      CHECK(std::abs(s - expected) <= tol::kRotorMasslessShaft * std::abs(expected));
    }
  }
  // Stability changes sign at the threshold, for the forward whirl only.
  for (const rr::CampbellTrack& t : c.tracks) {
    if (t.label == Whirl::kForward) {
      CHECK(t.zeta[2] > 0.0);
      CHECK(t.zeta[3] < 0.0);
    } else {
      CHECK(t.zeta[4] > 0.0);
    }
  }
}

TEST_CASE("modal: spinning pinned-pinned Rayleigh shaft whirl frequencies (exact)",
          "[rotor][modal]") {
  // d = 0.05 m, L = 1.5 m, E = 211 GPa, rho = 7810 kg/m^3, 4000 rpm, first mode: with k = pi / L,
  // a = rho A + rho I k^2, b = rho J k^2 Omega (J = 2 I), c = E I k^4:
  // omega = (sqrt(b^2 + 4 a c) +- b) / (2 a); 284.6144 (B), 285.1882 (F) rad/s.
  const double d = 0.05, L = 1.5, E = 2.11e11, rho = 7810.0, Omega = 4000.0 * 2 * kPi / 60;
  rr::RotorDefinition def = rt::uniform_beam(L, d, 48);
  def.sections[0].E = E;
  def.sections[0].rho = rho;
  const rr::Rotor r = rr::build_rotor(def);
  std::vector<int> fixed = rr::pinned_dofs(0), b2 = rr::pinned_dofs(48);
  fixed.insert(fixed.end(), b2.begin(), b2.end());
  rr::CampbellOptions o;
  o.n_modes = 2;
  const rr::CampbellDiagram c = rr::campbell(r, {Omega}, o, fixed);
  const double A = kPi * d * d / 4, I = kPi * std::pow(d, 4) / 64, k = kPi / L;
  const double a = rho * A + rho * I * k * k, b = rho * 2 * I * k * k * Omega,
               cc = E * I * std::pow(k, 4);
  const double wb = (std::sqrt(b * b + 4 * a * cc) - b) / (2 * a);
  const double wf = (std::sqrt(b * b + 4 * a * cc) + b) / (2 * a);
  CHECK(wb == Approx(284.6144).epsilon(1e-6));
  CHECK(wf == Approx(285.1882).epsilon(1e-6));
  REQUIRE(c.tracks.size() == 2);
  CHECK(c.tracks[0].whirl[0] == Whirl::kBackward);
  CHECK(c.tracks[1].whirl[0] == Whirl::kForward);
  CHECK(rel(c.tracks[0].omega[0], wb) <= tol::kRotorRayleighShaft);
  CHECK(rel(c.tracks[1].omega[0], wf) <= tol::kRotorRayleighShaft);
}

TEST_CASE("modal: gyroscopic whirl split of an overhung disk against the 2-DOF solution",
          "[rotor][modal]") {
  const rt::Overhung oh;
  const rr::Rotor r = rr::build_rotor(oh.definition());
  const std::vector<double> speeds = linspace(0.0, 1500.0, 16);
  rr::CampbellOptions o;
  o.n_modes = 4;
  const rr::CampbellDiagram c = rr::campbell(r, speeds, o, oh.fixed());
  REQUIRE(c.tracks.size() == 4);
  int n_forward = 0, n_backward = 0;
  for (const rr::CampbellTrack& t : c.tracks) {
    n_forward += t.label == Whirl::kForward;
    n_backward += t.label == Whirl::kBackward;
    for (std::size_t k = 1; k < speeds.size(); ++k) {
      REQUIRE(t.whirl[k] == t.label);
      // Forward frequencies rise with speed, backward frequencies fall.
      if (t.label == Whirl::kForward) CHECK(t.omega[k] > t.omega[k - 1]);
      if (t.label == Whirl::kBackward) CHECK(t.omega[k] < t.omega[k - 1]);
      const std::vector<double> exact =
          overhung_roots(oh, speeds[k], t.label == Whirl::kForward ? 1.0 : -1.0);
      double best = 1e300;
      for (double x : exact) best = std::min(best, rel(t.omega[k], x));
      INFO("speed " << speeds[k] << " omega " << t.omega[k]);
      CHECK(best <= tol::kRotorMasslessShaft);
    }
  }
  CHECK(n_forward == 2);
  CHECK(n_backward == 2);
}

TEST_CASE("modal: Campbell synchronous critical speed matches the unbalance-response peak",
          "[rotor][modal]") {
  rt::Overhung oh;
  oh.d_ext = 5.0;
  const rr::Rotor r = rr::build_rotor(oh.definition());
  const std::vector<int> fixed = oh.fixed();
  const double w0 = rr::frequencies(rr::standing_modes(r, fixed), ModeKind::kBendingX)[0];
  rr::CampbellOptions o;
  o.n_modes = 4;
  const rr::CampbellDiagram c = rr::campbell(r, linspace(0.0, 2.0 * w0, 41), o, fixed);
  const auto crit = rr::critical_speeds(c);
  const auto fw = std::find_if(crit.begin(), crit.end(), [](const rr::CriticalSpeed& x) {
    return x.whirl == Whirl::kForward;
  });
  REQUIRE(fw != crit.end());
  CHECK(fw->Omega > w0);  // gyroscopic stiffening of the forward whirl

  const int ux = rr::dof_index(1, NodeDof::kUx), uy = rr::dof_index(1, NodeDof::kUy);
  auto amplitude = [&](double W) { return std::abs(rr::unbalance_response(r, W, fixed)(ux)); };
  const double peak = argmax(amplitude, 0.9 * fw->Omega, 1.1 * fw->Omega, 1e-6 * fw->Omega);
  INFO("Campbell " << fw->Omega << " rad/s, response peak " << peak << " rad/s");
  CHECK(rel(peak, fw->Omega) <= tol::kRotorCriticalSpeed);

  // Unbalance of an isotropic rotor excites forward whirl only: circular forward orbit, also at
  // the backward critical speed.
  for (const rr::CriticalSpeed& x : crit) {
    const Eigen::VectorXcd Q = rr::unbalance_response(r, x.Omega, fixed);
    const cd i(0, 1);
    CHECK(std::abs(Q(ux) - i * Q(uy)) <= tol::kRotorRoundOff * std::abs(Q(ux) + i * Q(uy)));
  }
}

namespace {

// Rotor on orthotropic damped bearings with internal damping and two disks.
rr::Rotor reduction_rotor() {
  rr::RotorDefinition def = rt::uniform_beam(0.6, 0.02, 12);
  def.sections[0].eta = 1e-4;
  def.disks.push_back(rr::disk_from_geometry(4, 0.15, 0.02, 0.02, 7850.0));
  def.disks.push_back(rr::disk_from_geometry(9, 0.10, 0.02, 0.03, 7850.0));
  for (int n : {0, 12}) {
    rr::Bearing b = rr::isotropic_bearing(n, 1e6, 150.0);
    b.k_yy = 1.5e6;
    def.bearings.push_back(b);
  }
  return rr::build_rotor(def);
}

}  // namespace

TEST_CASE(
    "modal: reduction with all modes reproduces the full model, with few modes its low "
    "modes",
    "[rotor][modal]") {
  const rr::Rotor r = reduction_rotor();
  const std::vector<double> speeds = {0.0, 400.0, 800.0};
  rr::CampbellOptions o;
  o.n_modes = 8;
  const rr::CampbellDiagram full = rr::campbell(r, speeds, o);

  SECTION("all modes") {
    const rr::ReducedRotor red = rr::reduce_modal(r, 2 * r.n_nodes, r.n_nodes);
    REQUIRE(red.T.cols() == r.n_dofs);
    const Eigen::MatrixXd Mr(red.matrices.M);
    CHECK((Mr - Eigen::MatrixXd::Identity(r.n_dofs, r.n_dofs)).norm() <= tol::kRotorReductionExact);
    const rr::CampbellDiagram c = rr::campbell(red, speeds, o);
    REQUIRE(c.tracks.size() == full.tracks.size());
    for (std::size_t t = 0; t < c.tracks.size(); ++t) {
      for (std::size_t k = 0; k < speeds.size(); ++k) {
        CHECK(rel(c.tracks[t].omega[k], full.tracks[t].omega[k]) <= tol::kRotorReductionExact);
        CHECK(std::abs(c.tracks[t].zeta[k] - full.tracks[t].zeta[k]) <= tol::kRotorReductionExact);
      }
    }
  }
  SECTION("few modes: exact at rest, close below the cut-off at speed") {
    const rr::ReducedRotor red = rr::reduce_modal(r, 4, 1);
    REQUIRE(red.T.cols() == 9);
    const Eigen::MatrixXd Mr(red.matrices.M), Kr(red.matrices.K);
    CHECK((Mr - Eigen::MatrixXd::Identity(9, 9)).norm() <= tol::kRotorReductionExact);
    // K_r = diag(omega^2) [T 2.49, 2.50].
    const Eigen::MatrixXd W2 = red.omega.array().square().matrix().asDiagonal();
    CHECK((Kr - W2).norm() <= tol::kRotorReductionExact * W2.norm());
    const auto modes = rr::standing_modes(r);
    const std::vector<double> wx = rr::frequencies(modes, ModeKind::kBendingX);
    const std::vector<double> wy = rr::frequencies(modes, ModeKind::kBendingY);
    for (int j = 0; j < 4; ++j) {
      CHECK(rel(red.omega(j), wx[j]) <= tol::kRotorReductionExact);
      CHECK(rel(red.omega(4 + j), wy[j]) <= tol::kRotorReductionExact);
    }
    // The x and y planes differ (orthotropic bearings), so the basis is per plane.
    CHECK(rel(wx[0], wy[0]) > 1e-3);
    // At speed: the two lowest bending modes (4 tracks) below the cut-off (4th mode per plane).
    rr::CampbellOptions o4;
    o4.n_modes = 4;
    const rr::CampbellDiagram c = rr::campbell(red, speeds, o4);
    for (std::size_t t = 0; t < 4; ++t) {
      for (std::size_t k = 0; k < speeds.size(); ++k) {
        INFO("track " << t << " speed " << speeds[k] << ": " << c.tracks[t].omega[k] << " vs "
                      << full.tracks[t].omega[k]);
        CHECK(rel(c.tracks[t].omega[k], full.tracks[t].omega[k]) <= tol::kRotorReductionTruncated);
      }
    }
    // Forces at physical nodes and displacements back: the reduced unbalance response below the
    // cut-off equals the full one.
    rr::RotorDefinition def = r.definition;
    def.disks[0].eccentricity = 1e-4;
    const rr::Rotor ru = rr::build_rotor(def);
    const double W = 0.6 * wx[0];
    const Eigen::VectorXcd Qf = rr::unbalance_response(ru, W);
    const Eigen::VectorXcd Fr = red.T.transpose().cast<cd>() * rr::unbalance_phasor(ru, W);
    const Eigen::VectorXcd Qr = red.T.cast<cd>() * rr::harmonic_response(red.matrices, W, W, Fr);
    const int ux = rr::dof_index(4, NodeDof::kUx);
    CHECK(std::abs(Qr(ux) - Qf(ux)) <= tol::kRotorReductionTruncated * std::abs(Qf(ux)));
  }
  SECTION("asking for more modes than the rotor has is refused") {
    CHECK_THROWS_WITH(rr::reduce_modal(r, 27, 0),
                      "reduce_modal: asked for 27 x-plane bending modes, the rotor has 26");
  }
}
