// The textbook rotor of Friswell, Penny, Garvey, Lees, Dynamics of Rotating Machines (Cambridge
// University Press, 2010), Example 5.9.1, against the book's frequencies (issue 3): a steel shaft
// of 1.5 m and 0.05 m diameter (E = 211 GPa, G = 81.2 GPa, rho = 7810 kg/m^3) in 6 equal
// Euler-Bernoulli elements with rotary inertia and gyroscopic terms, two rigid disks of 0.07 m
// thickness and 0.28 m / 0.35 m diameter, bored 0.05 m (mass and inertias of the annulus, the
// shaft running through them carries its own mass), at 0.5 m and 1.0 m, isotropic bearings of
// 1 MN/m at both ends, no damping.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "rotor/modal.h"
#include "rotor/rigs.h"
#include "tests/rotor/rotor_models.h"
#include "tests/support/tolerances.h"

namespace rr = rubsim::rotor;
namespace tol = rubsim::tol;
using rr::ModeKind;
using rr::Whirl;

namespace {

double rel(double a, double b) { return std::abs(a - b) / std::abs(b); }

rr::Rotor friswell_rotor() {
  const double rho = 7810.0;
  rr::RotorDefinition def;
  rr::ShaftSection s;
  s.length = 1.5;
  s.outer_diameter = 0.05;
  s.E = 211e9;
  s.G = 81.2e9;
  s.rho = rho;
  s.n_elements = 6;  // 0.25 m elements: disks at nodes 2 and 4
  def.sections = {s};
  const std::vector<double> z = rr::node_positions(def.sections);
  def.disks = {rr::disk_from_geometry(rr::node_at(z, 0.5), 0.28, 0.05, 0.07, rho),
               rr::disk_from_geometry(rr::node_at(z, 1.0), 0.35, 0.05, 0.07, rho)};
  def.bearings = {rr::isotropic_bearing(rr::node_at(z, 0.0), 1e6, 0.0),
                  rr::isotropic_bearing(rr::node_at(z, 1.5), 1e6, 0.0)};
  return rr::build_rotor(def);
}

}  // namespace

TEST_CASE("friswell 5.9.1: disks from the annulus 0.28 / 0.35 m x 0.07 m, bore 0.05 m",
          "[rotor][modal][friswell]") {
  const rr::Rotor r = friswell_rotor();
  REQUIRE(r.n_nodes == 7);
  REQUIRE(r.definition.disks.size() == 2);
  const rr::Disk& d1 = r.definition.disks[0];
  const rr::Disk& d2 = r.definition.disks[1];
  CHECK(d1.node == 2);
  CHECK(d2.node == 4);
  // m = rho pi (D^2 - d^2) t / 4: 32.59 kg and 51.51 kg.
  CHECK(d1.m == Approx(7810.0 * rubsim::test::kPi * (0.28 * 0.28 - 0.05 * 0.05) * 0.07 / 4));
  CHECK(d2.m == Approx(7810.0 * rubsim::test::kPi * (0.35 * 0.35 - 0.05 * 0.05) * 0.07 / 4));
  CHECK(d1.m == Approx(32.59).epsilon(1e-3));
  CHECK(d2.m == Approx(51.51).epsilon(1e-3));
}

TEST_CASE("friswell 5.9.1: standing bending and torsion frequencies", "[rotor][modal][friswell]") {
  const rr::Rotor r = friswell_rotor();
  const std::vector<rr::Mode> modes = rr::standing_modes(r);
  const std::vector<double> book = {86.714, 274.747, 717.107};  // [rad/s]
  for (ModeKind k : {ModeKind::kBendingX, ModeKind::kBendingY}) {
    const std::vector<double> w = rr::frequencies(modes, k);
    REQUIRE(w.size() >= book.size());
    for (std::size_t j = 0; j < book.size(); ++j) {
      INFO("plane " << static_cast<int>(k) << " mode " << j + 1 << ": " << w[j] << " rad/s, book "
                    << book[j] << ", rel. " << rel(w[j], book[j]));
      CHECK(rel(w[j], book[j]) <= tol::kRotorTextbook);
    }
  }
  // Free torsion ends: a rigid rotation, then the first elastic torsion mode.
  const std::vector<double> wt = rr::frequencies(modes, ModeKind::kTorsion);
  REQUIRE(wt.size() >= 2);
  CHECK(wt[0] < 1e-6 * wt[1]);
  INFO("torsion " << wt[1] << " rad/s, book 650.41, rel. " << rel(wt[1], 650.41));
  CHECK(rel(wt[1], 650.41) <= tol::kRotorTextbook);
}

TEST_CASE("friswell 5.9.1: backward and forward whirl at 4000 rpm", "[rotor][modal][friswell]") {
  const rr::Rotor r = friswell_rotor();
  const double Omega = rr::rpm(4000.0);
  std::vector<double> speeds;
  for (int i = 0; i <= 20; ++i) speeds.push_back(Omega * i / 20.0);
  rr::CampbellOptions o;
  o.n_modes = 8;  // 3 bending pairs, the elastic torsion mode, one more
  const rr::CampbellDiagram c = rr::campbell(r, speeds, o);
  const std::size_t last = speeds.size() - 1;

  std::vector<std::pair<double, Whirl>> bending;
  std::vector<double> torsion;
  for (const rr::CampbellTrack& t : c.tracks) {
    if (t.torsional) {
      torsion.push_back(t.omega[last]);
      continue;
    }
    REQUIRE(t.label != Whirl::kNone);
    CHECK(t.whirl[last] == t.label);
    bending.emplace_back(t.omega[last], t.whirl[last]);
  }
  std::sort(bending.begin(), bending.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  const std::vector<double> book = {85.442, 87.855, 252.108, 295.297, 600.508, 827.713};
  REQUIRE(bending.size() >= book.size());
  for (std::size_t j = 0; j < book.size(); ++j) {
    INFO("mode " << j + 1 << ": " << bending[j].first << " rad/s, book " << book[j] << ", rel. "
                 << rel(bending[j].first, book[j]));
    CHECK(rel(bending[j].first, book[j]) <= tol::kRotorTextbook);
    CHECK(bending[j].second == (j % 2 == 0 ? Whirl::kBackward : Whirl::kForward));
  }
  // The torsion mode does not depend on the speed.
  REQUIRE(torsion.size() >= 1);
  CHECK(rel(*std::min_element(torsion.begin(), torsion.end()), 650.41) <= tol::kRotorTextbook);
}
