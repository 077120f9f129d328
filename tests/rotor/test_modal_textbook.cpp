// Modal analysis (rotor/modal.h (A1)-(A6)) of textbook rotors for any mass distribution: a heavy
// disk on a shaft of negligible mass (densities 1e-3 .. 1e-6 of steel) on stiff supports
// (1e13 N/m, the spectrum then spans 1e8 in frequency), each against its closed form, with the
// formula in the test; the spinning simply supported Rayleigh shaft (exact whirl frequencies and
// both critical speeds); a coarse Campbell grid against a fine one.
//
// Bounds for the shaft's own mass (Dunkerley's bound on the fundamental of the split mass
// matrix M = M_disk + M_shaft: 1 / omega^2 <= 1 / omega_disk^2 + 1 / omega_shaft^2, so the
// closed form of the massless shaft is high by at most (omega / omega_shaft)^2 / 2 relative):
// tol = (omega / omega_shaft)^2 + kRotorMasslessRoundOff, omega_shaft the shaft's own lowest
// frequency of the same symmetry (pinned-pinned: k = n pi / L, the Rayleigh beam
// omega^2 = E I k^4 / (rho A + rho I k^2); cantilever: 1.875^2 sqrt(E I / (rho A L^4))).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <vector>

#include "rotor/modal.h"
#include "tests/rotor/rotor_models.h"
#include "tests/support/tolerances.h"

namespace rr = rubsim::rotor;
namespace rt = rubsim::test;
namespace tol = rubsim::tol;
using rr::ModeKind;
using rr::Whirl;
using rt::kPi;
using cd = std::complex<double>;

namespace {

constexpr double kSteel = 7850.0;  // [kg/m^3]
constexpr double kSupport = 1e13;  // stiff support [N/m], [N m/rad]
constexpr double kE = 2.1e11;      // [Pa]
const double kDensityRatios[] = {1e-3, 1e-4, 1e-5, 1e-6};

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = a + (b - a) * i / (n - 1);
  return v;
}

// Positive roots of a w^2 + b w + c = 0 (a > 0, c < 0: one positive root).
double positive_root(double a, double b, double c) {
  return (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

// Jeffcott rotor: a disk (m, I_p, I_d) at the middle of a simply supported shaft (L, d) of
// density rho, 4 elements (interior nodes of negligible mass), supports k_b at both ends.
struct Jeffcott {
  double L = 0.5, d = 0.02, m = 51.0, I_p = 0.2, I_d = 0.3, rho = kSteel;
  double EI() const { return kE * kPi * std::pow(d, 4) / 64.0; }
  double A() const { return kPi * d * d / 4.0; }
  double I() const { return kPi * std::pow(d, 4) / 64.0; }
  // Disk translation: shaft flexibility L^3 / (48 E I) plus the supports' 1 / (2 k_b).
  double k_lateral() const { return 1.0 / (L * L * L / (48 * EI()) + 1.0 / (2 * kSupport)); }
  // Disk tilt: shaft flexibility L / (12 E I) plus the supports' 2 / (k_b L^2).
  double k_theta() const { return 1.0 / (L / (12 * EI()) + 2.0 / (kSupport * L * L)); }
  // Shaft alone, pinned-pinned Rayleigh beam, n half waves [rad/s].
  double omega_shaft(int n) const {
    const double k = n * kPi / L;
    return std::sqrt(EI() * std::pow(k, 4) / (rho * A() + rho * I() * k * k));
  }
  rr::Rotor rotor() const {
    rr::RotorDefinition def;
    rr::ShaftSection s;
    s.length = L / 2;
    s.outer_diameter = d;
    s.E = kE;
    s.rho = rho;
    s.n_elements = 2;
    def.sections = {s, s};
    rr::Disk disk;
    disk.node = 2;
    disk.m = m;
    disk.J_p = I_p;
    disk.J_d = I_d;
    def.disks = {disk};
    def.bearings = {rr::isotropic_bearing(0, kSupport, 0.0),
                    rr::isotropic_bearing(4, kSupport, 0.0)};
    return rr::build_rotor(def);
  }
};

// Tilt whirl of the disk: I_d w^2 -/+ I_p Omega w - k_theta = 0 (s = +1 forward, -1 backward).
double tilt_whirl(const Jeffcott& j, double Omega, double s) {
  return positive_root(j.I_d, -s * j.I_p * Omega, -j.k_theta());
}

// Overhung disk at the tip of a cantilever of length L whose root sits on a translational and a
// tilt support k_b. Tip flexibilities (u, theta) = alpha (F, M):
//   alpha_11 = L^3 / (3 E I) + 1 / k_b + L^2 / k_b,  alpha_12 = L^2 / (2 E I) + L / k_b,
//   alpha_22 = L / (E I) + 1 / k_b;
// K = alpha^-1; whirl: (k11 - m w^2)(k22 - I_d w^2 + s I_p Omega w) - k12^2 = 0.
struct Overhung {
  double L = 0.3, d = 0.02, m = 0.0, I_p = 0.0, I_d = 0.0, rho = kSteel;
  Overhung() {
    const rr::Disk disk = rr::disk_from_geometry(0, 0.2, 0.0, 0.03, kSteel);
    m = disk.m;
    I_p = disk.J_p;
    I_d = disk.J_d;
  }
  double EI() const { return kE * kPi * std::pow(d, 4) / 64.0; }
  Eigen::Matrix2d K() const {
    Eigen::Matrix2d a;
    a(0, 0) = L * L * L / (3 * EI()) + 1.0 / kSupport + L * L / kSupport;
    a(0, 1) = a(1, 0) = L * L / (2 * EI()) + L / kSupport;
    a(1, 1) = L / EI() + 1.0 / kSupport;
    return a.inverse();
  }
  double omega_shaft() const {
    return 1.8751040687 * 1.8751040687 * std::sqrt(EI() / (rho * kPi * d * d / 4 * std::pow(L, 4)));
  }
  rr::Rotor rotor() const {
    rr::RotorDefinition def;
    rr::ShaftSection s;
    s.length = L;
    s.outer_diameter = d;
    s.E = kE;
    s.rho = rho;
    s.n_elements = 3;
    def.sections = {s};
    rr::Disk disk;
    disk.node = 3;
    disk.m = m;
    disk.J_p = I_p;
    disk.J_d = I_d;
    def.disks = {disk};
    rr::Bearing b = rr::isotropic_bearing(0, kSupport, 0.0);
    b.k_tilt = kSupport;
    def.bearings = {b};
    return rr::build_rotor(def);
  }
  // Positive real roots w of the whirl quartic at speed Omega.
  std::vector<double> whirl(double Omega, double s) const {
    const Eigen::Matrix2d k = K();
    const double a4 = m * I_d, a3 = -s * m * I_p * Omega;
    const double a2 = -(k(0, 0) * I_d + k(1, 1) * m), a1 = s * k(0, 0) * I_p * Omega;
    const double a0 = k(0, 0) * k(1, 1) - k(0, 1) * k(0, 1);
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
  // Synchronous critical speeds (w = Omega): (k11 - m W^2)(k22 - (I_d - s I_p) W^2) = k12^2, a
  // quadratic in W^2; positive roots.
  std::vector<double> critical(double s) const {
    const Eigen::Matrix2d k = K();
    const double J = I_d - s * I_p;
    const double a = m * J, b = -(k(0, 0) * J + k(1, 1) * m),
                 c = k(0, 0) * k(1, 1) - k(0, 1) * k(0, 1);
    std::vector<double> r;
    const double disc = b * b - 4 * a * c;
    for (double sign : {-1.0, 1.0}) {
      const double W2 = (-b + sign * std::sqrt(disc)) / (2 * a);
      if (W2 > 0.0) r.push_back(std::sqrt(W2));
    }
    std::sort(r.begin(), r.end());
    return r;
  }
};

double nearest_rel(const std::vector<double>& exact, double x) {
  double best = 1e300;
  for (double e : exact) best = std::min(best, rel(x, e));
  return best;
}

}  // namespace

TEST_CASE(
    "modal textbook: Jeffcott rotor on a shaft of negligible mass, lateral sqrt(48 EI / (m L^3)) "
    "and the tilt split I_d w^2 -/+ I_p Omega w - k_theta = 0",
    "[rotor][modal][textbook]") {
  for (double ratio : kDensityRatios) {
    Jeffcott j;
    j.rho = ratio * kSteel;
    const rr::Rotor r = j.rotor();
    const double w_lat = std::sqrt(j.k_lateral() / j.m);  // sqrt(48 E I / (m L^3)), stiff supports
    const double w_tilt = std::sqrt(j.k_theta() / j.I_d);
    const double tol_lat = std::pow(w_lat / j.omega_shaft(1), 2) + tol::kRotorMasslessRoundOff;
    const double tol_tilt = std::pow(w_tilt / j.omega_shaft(2), 2) + tol::kRotorMasslessRoundOff;
    INFO("density " << ratio << " of steel: tolerances " << tol_lat << ", " << tol_tilt);

    // Standing table: the lowest two modes of each plane, then only modes far above.
    const std::vector<rr::Mode> modes = rr::standing_modes(r);
    for (ModeKind k : {ModeKind::kBendingX, ModeKind::kBendingY}) {
      const std::vector<double> w = rr::frequencies(modes, k);
      CHECK(rel(w[0], w_lat) <= tol_lat);
      CHECK(rel(w[1], w_tilt) <= tol_tilt);
      CHECK(w[2] > 100.0 * w_tilt);
    }
    // Torsion: one rigid rotation (free ends), reported as 0.
    CHECK(rr::frequencies(modes, ModeKind::kTorsion)[0] == 0.0);

    // Campbell: lateral B/F (speed independent), tilt B/F, at 9 speeds up to 1.2 x the forward
    // tilt critical speed sqrt(k_theta / (I_d - I_p)).
    const double W_tilt_f = std::sqrt(j.k_theta() / (j.I_d - j.I_p));
    const double W_tilt_b = std::sqrt(j.k_theta() / (j.I_d + j.I_p));
    const std::vector<double> speeds = linspace(0.0, 1.2 * W_tilt_f, 9);
    rr::CampbellOptions o;
    o.n_modes = 4;
    const rr::CampbellDiagram c = rr::campbell(r, speeds, o);
    REQUIRE(c.tracks.size() == 4);
    CHECK(c.warnings.empty());
    REQUIRE(c.notes.size() == 1);  // the free torsion's s = 0 pair
    int n_lateral = 0, n_tilt_f = 0, n_tilt_b = 0;
    for (const rr::CampbellTrack& t : c.tracks) {
      const bool lateral = rel(t.omega[0], w_lat) <= tol_lat;
      n_lateral += lateral;
      n_tilt_f += !lateral && t.label == Whirl::kForward;
      n_tilt_b += !lateral && t.label == Whirl::kBackward;
      for (std::size_t k = 0; k < speeds.size(); ++k) {
        INFO("speed " << speeds[k] << " rad/s, omega " << t.omega[k] << ", zeta " << t.zeta[k]);
        CHECK(std::abs(t.zeta[k]) <= tol::kRotorMasslessRoundOff);  // undamped
        if (lateral) {
          CHECK(rel(t.omega[k], w_lat) <= tol_lat);
        } else {
          REQUIRE(t.label != Whirl::kNone);
          const double s = t.label == Whirl::kForward ? 1.0 : -1.0;
          CHECK(rel(t.omega[k], tilt_whirl(j, speeds[k], s)) <= tol_tilt);
          if (k > 0) CHECK(t.whirl[k] == t.label);
        }
      }
    }
    CHECK(n_lateral == 2);
    CHECK(n_tilt_f == 1);
    CHECK(n_tilt_b == 1);

    // Critical speeds: lateral twice at w_lat (forward and backward), tilt backward at
    // sqrt(k_theta / (I_d + I_p)), forward at sqrt(k_theta / (I_d - I_p)).
    const std::vector<rr::CriticalSpeed> crit = rr::critical_speeds(c);
    REQUIRE(crit.size() == 4);
    CHECK(rel(crit[0].Omega, w_lat) <= tol_lat);
    CHECK(rel(crit[1].Omega, w_lat) <= tol_lat);
    CHECK(crit[0].whirl != crit[1].whirl);
    CHECK(rel(crit[2].Omega, W_tilt_b) <= tol_tilt);
    CHECK(crit[2].whirl == Whirl::kBackward);
    CHECK(rel(crit[3].Omega, W_tilt_f) <= tol_tilt);
    CHECK(crit[3].whirl == Whirl::kForward);
  }
}

TEST_CASE(
    "modal textbook: overhung disk on a shaft of negligible mass, whirl equation from the tip "
    "flexibilities",
    "[rotor][modal][textbook]") {
  for (double ratio : kDensityRatios) {
    Overhung oh;
    oh.rho = ratio * kSteel;
    const rr::Rotor r = oh.rotor();
    const std::vector<double> w0 = oh.whirl(0.0, 1.0);
    REQUIRE(w0.size() == 2);
    // Both modes bounded by the shaft's own fundamental (conservative for the second).
    const double tol_w = std::pow(w0[1] / oh.omega_shaft(), 2) + tol::kRotorMasslessRoundOff;
    INFO("density " << ratio << " of steel: tolerance " << tol_w);

    const std::vector<rr::Mode> modes = rr::standing_modes(r);
    for (ModeKind k : {ModeKind::kBendingX, ModeKind::kBendingY}) {
      const std::vector<double> w = rr::frequencies(modes, k);
      CHECK(rel(w[0], w0[0]) <= tol_w);
      CHECK(rel(w[1], w0[1]) <= tol_w);
    }

    const std::vector<double> speeds = linspace(0.0, 1500.0, 7);
    rr::CampbellOptions o;
    o.n_modes = 4;
    const rr::CampbellDiagram c = rr::campbell(r, speeds, o);
    REQUIRE(c.tracks.size() == 4);
    CHECK(c.warnings.empty());
    int n_forward = 0, n_backward = 0;
    for (const rr::CampbellTrack& t : c.tracks) {
      REQUIRE(t.label != Whirl::kNone);
      n_forward += t.label == Whirl::kForward;
      n_backward += t.label == Whirl::kBackward;
      for (std::size_t k = 0; k < speeds.size(); ++k) {
        INFO("speed " << speeds[k] << " omega " << t.omega[k]);
        CHECK(std::abs(t.zeta[k]) <= tol::kRotorMasslessRoundOff);
        if (k > 0) REQUIRE(t.whirl[k] == t.label);
        const double s = t.label == Whirl::kForward ? 1.0 : -1.0;
        CHECK(nearest_rel(oh.whirl(speeds[k], s), t.omega[k]) <= tol_w);
      }
    }
    CHECK(n_forward == 2);
    CHECK(n_backward == 2);

    // Critical speeds in the range, each against the quadratic in W^2.
    std::vector<double> expected;
    for (double s : {1.0, -1.0}) {
      for (double W : oh.critical(s)) {
        if (W <= speeds.back()) expected.push_back(W);
      }
    }
    const std::vector<rr::CriticalSpeed> crit = rr::critical_speeds(c);
    REQUIRE(crit.size() == expected.size());
    REQUIRE(!crit.empty());
    for (const rr::CriticalSpeed& x : crit) {
      const double s = x.whirl == Whirl::kForward ? 1.0 : -1.0;
      INFO("critical speed " << x.Omega << " rad/s");
      CHECK(nearest_rel(oh.critical(s), x.Omega) <= tol_w);
    }
  }
}

TEST_CASE(
    "modal textbook: spinning simply supported Rayleigh shaft, exact whirl frequencies and both "
    "critical speeds",
    "[rotor][modal][textbook]") {
  // Mode k = pi / L: (rho A + rho I k^2) w^2 -/+ rho I_p k^2 Omega w - E I k^4 = 0 (forward -),
  // critical speeds (w = Omega): forward sqrt(E I k^4 / (rho A - rho I k^2)),
  // backward sqrt(E I k^4 / (rho A + 3 rho I k^2)).
  const double d = 0.05, L = 1.5, E = 2.11e11, rho = 7810.0;
  rr::RotorDefinition def = rt::uniform_beam(L, d, 48);
  def.sections[0].E = E;
  def.sections[0].rho = rho;
  const rr::Rotor r = rr::build_rotor(def);
  std::vector<int> fixed = rr::pinned_dofs(0), b2 = rr::pinned_dofs(48);
  fixed.insert(fixed.end(), b2.begin(), b2.end());
  const double A = kPi * d * d / 4, I = kPi * std::pow(d, 4) / 64, k = kPi / L;
  const double a = rho * A + rho * I * k * k, beta = rho * 2 * I * k * k,
               cc = E * I * std::pow(k, 4);
  const double W_f = std::sqrt(cc / (rho * A - rho * I * k * k));
  const double W_b = std::sqrt(cc / (rho * A + 3 * rho * I * k * k));
  const std::vector<double> speeds = linspace(0.0, 1.5 * W_f, 5);
  rr::CampbellOptions o;
  o.n_modes = 2;
  const rr::CampbellDiagram c = rr::campbell(r, speeds, o, fixed);
  REQUIRE(c.tracks.size() == 2);
  for (const rr::CampbellTrack& t : c.tracks) {
    REQUIRE(t.label != Whirl::kNone);
    const double s = t.label == Whirl::kForward ? 1.0 : -1.0;
    for (std::size_t j = 0; j < speeds.size(); ++j) {
      const double exact = positive_root(a, -s * beta * speeds[j], -cc);
      INFO("speed " << speeds[j] << ": " << t.omega[j] << " vs " << exact);
      CHECK(rel(t.omega[j], exact) <= tol::kRotorRayleighShaft);
    }
  }
  const std::vector<rr::CriticalSpeed> crit = rr::critical_speeds(c);
  REQUIRE(crit.size() == 2);
  CHECK(crit[0].whirl == Whirl::kBackward);
  CHECK(rel(crit[0].Omega, W_b) <= tol::kRotorRayleighShaft);
  CHECK(crit[1].whirl == Whirl::kForward);
  CHECK(rel(crit[1].Omega, W_f) <= tol::kRotorRayleighShaft);
}

namespace {

// Coarse (3 speeds) against fine (41 speeds) Campbell diagram over [0, top]: the same
// eigenproblem at the common speeds, so equal to round-off, and the same root-found critical
// speeds. Returns the number of speeds the coarse diagram added.
std::size_t check_coarse_equals_fine(const rr::Rotor& r, double top, int n_modes) {
  rr::CampbellOptions o;
  o.n_modes = n_modes;
  const rr::CampbellDiagram coarse = rr::campbell(r, linspace(0.0, top, 3), o);
  const rr::CampbellDiagram fine = rr::campbell(r, linspace(0.0, top, 41), o);
  REQUIRE(coarse.tracks.size() == static_cast<std::size_t>(n_modes));
  REQUIRE(fine.tracks.size() == coarse.tracks.size());
  CHECK(coarse.warnings.empty());
  for (std::size_t t = 0; t < coarse.tracks.size(); ++t) {
    CHECK(coarse.tracks[t].label == fine.tracks[t].label);
    for (std::size_t k = 0; k < 3; ++k) {
      INFO("track " << t << " speed " << k);
      CHECK(rel(coarse.tracks[t].omega[k], fine.tracks[t].omega[20 * k]) <= tol::kRotorRoundOff);
      CHECK(coarse.tracks[t].whirl[k] == fine.tracks[t].whirl[20 * k]);
    }
  }
  const std::vector<rr::CriticalSpeed> a = rr::critical_speeds(coarse);
  const std::vector<rr::CriticalSpeed> b = rr::critical_speeds(fine);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].track == b[i].track);
    CHECK(rel(a[i].Omega, b[i].Omega) <= tol::kRotorCriticalRoot);
  }
  return coarse.refined.size();
}

}  // namespace

TEST_CASE("modal textbook: Campbell on a coarse grid equals the fine grid at the grid speeds",
          "[rotor][modal][textbook]") {
  SECTION("overhung disk on a shaft of negligible mass, 0 to 4000 rpm") {
    // The backward tilt track falls by a quarter, the forward one rises by 40 % between grid
    // speeds.
    Overhung oh;
    oh.rho = 1e-3 * kSteel;
    check_coarse_equals_fine(oh.rotor(), 4000.0 * kPi / 30.0, 4);
  }
  SECTION("two disks on orthotropic damped bearings, internal damping, 0 to 3000 rad/s") {
    // The falling backward track of the third pair crosses the torsion track, others veer: the
    // coarse grid is bisected where the MAC would be ambiguous.
    rr::RotorDefinition def = rt::uniform_beam(0.6, 0.02, 12);
    def.sections[0].eta = 1e-4;
    def.disks.push_back(rr::disk_from_geometry(4, 0.15, 0.02, 0.02, kSteel));
    def.disks.push_back(rr::disk_from_geometry(9, 0.10, 0.02, 0.03, kSteel));
    for (int n : {0, 12}) {
      rr::Bearing b = rr::isotropic_bearing(n, 1e6, 150.0);
      b.k_yy = 1.5e6;
      def.bearings.push_back(b);
    }
    CHECK(check_coarse_equals_fine(rr::build_rotor(def), 3000.0, 8) > 0);
  }
}

TEST_CASE(
    "modal textbook: simply supported Timoshenko and Euler-Bernoulli beams against their closed "
    "forms, at rest and spinning",
    "[rotor][modal][textbook][timoshenko]") {
  // Short thick steel shaft (L / d = 5): shear lowers the first mode by ~3 %.
  // Pinned-pinned, w = W sin(k z), psi = P cos(k z), k = n pi / L (Timoshenko):
  //   (kappa G A k^2 - rho A w^2)(E I k^2 + kappa G A - rho I w^2 + s rho I_p Omega w)
  //     - (kappa G A k)^2 = 0,   s = +1 forward, -1 backward,
  // the lower root in w; Euler-Bernoulli without rotary inertia: w = k^2 sqrt(E I / (rho A)).
  const double L = 0.5, d = 0.1, E = 2.1e11, G = 8.08e10, rho = 7850.0;
  const double A = kPi * d * d / 4, I = kPi * std::pow(d, 4) / 64;
  const double nu = E / (2 * G) - 1;
  const double kappa = 6 * (1 + nu) / (7 + 6 * nu);  // Cowper, solid section
  const int n_el = 32;
  std::vector<int> fixed = rr::pinned_dofs(0), b2 = rr::pinned_dofs(n_el);
  fixed.insert(fixed.end(), b2.begin(), b2.end());
  auto timoshenko = [&](int n, double Omega, double s) {
    const double k = n * kPi / L, kGA = kappa * G * A;
    // Lowest positive root of the quartic in w by bisection on [0, w_EB] (the determinant is
    // positive at w = 0 and the Timoshenko root lies below the Euler-Bernoulli one).
    auto det = [&](double w) {
      return (kGA * k * k - rho * A * w * w) *
                 (E * I * k * k + kGA - rho * I * w * w + s * rho * 2 * I * Omega * w) -
             kGA * kGA * k * k;
    };
    double lo = 0.0, hi = k * k * std::sqrt(E * I / (rho * A)) * 1.5;
    for (int it = 0; it < 200; ++it) {
      const double mid = 0.5 * (lo + hi);
      (det(mid) > 0.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };

  // At rest, 32 and 64 elements: within the 0.1 % and converging at order 2 (the element's
  // Phi = 12 E I / (kappa G A h^2) grows as the mesh is refined, its interpolation tends to
  // linear in w and psi).
  std::vector<double> err;
  for (int n_mesh : {n_el, 2 * n_el}) {
    rr::RotorDefinition def = rt::uniform_beam(L, d, n_mesh);
    def.sections[0].beam = rr::BeamTheory::kTimoshenko;
    std::vector<int> f = rr::pinned_dofs(0), f2 = rr::pinned_dofs(n_mesh);
    f.insert(f.end(), f2.begin(), f2.end());
    const std::vector<double> w =
        rr::frequencies(rr::standing_modes(rr::build_rotor(def), f), ModeKind::kBendingX);
    for (int n = 1; n <= 3; ++n) {
      INFO(n_mesh << " elements, mode " << n << ": " << w[n - 1] << " rad/s, closed form "
                  << timoshenko(n, 0.0, 1.0));
      if (n_mesh == 2 * n_el)
        CHECK(rel(w[n - 1], timoshenko(n, 0.0, 1.0)) <= tol::kRotorBeamFrequency);
    }
    err.push_back(rel(w[2], timoshenko(3, 0.0, 1.0)));
    if (n_mesh == n_el) {
      const double w_rayleigh =
          std::sqrt(E * I * std::pow(kPi / L, 4) / (rho * A + rho * I * std::pow(kPi / L, 2)));
      CHECK(rel(w[0], w_rayleigh) > 0.02);  // the test sees shear
    }
  }
  INFO("mode 3 errors " << err[0] << ", " << err[1]);
  CHECK(std::abs(std::log2(err[0] / err[1]) - 2.0) <= tol::kRotorConvergenceOrder);

  rr::RotorDefinition def = rt::uniform_beam(L, d, n_el);
  def.sections[0].beam = rr::BeamTheory::kTimoshenko;
  const rr::Rotor r = rr::build_rotor(def);
  const std::vector<double> w = rr::frequencies(rr::standing_modes(r, fixed), ModeKind::kBendingX);

  // Spinning at 1.5 w_1: forward and backward of the first mode.
  const double Omega = 1.5 * w[0];
  rr::CampbellOptions o;
  o.n_modes = 2;
  const rr::CampbellDiagram c = rr::campbell(r, {0.0, Omega}, o, fixed);
  REQUIRE(c.tracks.size() == 2);
  for (const rr::CampbellTrack& t : c.tracks) {
    REQUIRE(t.whirl[1] != Whirl::kNone);
    const double s = t.whirl[1] == Whirl::kForward ? 1.0 : -1.0;
    INFO("whirl " << s << ": " << t.omega[1] << " vs " << timoshenko(1, Omega, s));
    CHECK(rel(t.omega[1], timoshenko(1, Omega, s)) <= tol::kRotorBeamFrequency);
  }

  // Euler-Bernoulli without rotary inertia.
  def.sections[0].beam = rr::BeamTheory::kEulerBernoulli;
  const std::vector<double> w_eb =
      rr::frequencies(rr::standing_modes(rr::build_rotor(def), fixed), ModeKind::kBendingY);
  for (int n = 1; n <= 3; ++n) {
    const double k = n * kPi / L;
    CHECK(rel(w_eb[n - 1], k * k * std::sqrt(E * I / (rho * A))) <= tol::kRotorBeamFrequency);
  }
}

TEST_CASE("modal textbook: removed eigenvalues are reported, supports of 1e25 N/m stay exact",
          "[rotor][modal][textbook]") {
  Jeffcott j;
  j.rho = 1e-3 * kSteel;
  rr::CampbellOptions o;
  o.n_modes = 4;
  // Free torsion: one standing rigid-body mode, its s = 0 pair removed at every speed (a note).
  const rr::CampbellDiagram c = rr::campbell(j.rotor(), {0.0, 100.0}, o);
  REQUIRE(c.notes.size() == 1);
  CHECK_THAT(c.notes[0], Catch::Matchers::StartsWith("campbell: 2 eigenvalues at s = 0"));
  CHECK(c.warnings.empty());
  // Supports of 1e25 N/m (Q(c) spans 1e19 in scale): still the closed form
  // w = sqrt(k / m), 1 / k = L^3 / (48 E I) + 1 / (2 k_b), within the shaft's mass effect, every
  // backward error (A3b) below 1e-8, so no warning.
  rr::RotorDefinition def = j.rotor().definition;
  for (rr::Bearing& b : def.bearings) b.k_xx = b.k_yy = 1e25;
  const rr::CampbellDiagram stiff = rr::campbell(rr::build_rotor(def), {0.0}, o);
  CHECK(stiff.warnings.empty());
  const double k = 1.0 / (j.L * j.L * j.L / (48 * j.EI()) + 1.0 / (2 * 1e25));
  const double w_lat = std::sqrt(k / j.m);
  const double tol_lat = std::pow(w_lat / j.omega_shaft(1), 2) + tol::kRotorMasslessRoundOff;
  CHECK(rel(stiff.tracks[0].omega[0], w_lat) <= tol_lat);
}
