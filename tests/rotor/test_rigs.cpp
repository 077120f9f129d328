// The two test-rig rotors of [T 3, appendices B, C] against the measured standing-rotor
// frequencies [T Tables 3.1, 3.2]. The comparison table is in docs/rig-parameters.md; the
// calibration is rotor/tools/rig_frequency_fit.cpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "rotor/modal.h"
#include "rotor/rigs.h"
#include "tests/support/tolerances.h"

namespace rr = rubsim::rotor;
namespace tol = rubsim::tol;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> bending_hz(const rr::RigData& rig) {
  const rr::Rotor r = rr::build_rotor(rr::rig_definition(rig));
  std::vector<double> f = rr::frequencies(rr::standing_modes(r), rr::ModeKind::kBendingX);
  for (double& x : f) x /= 2 * kPi;
  return f;
}

void compare(const char* name, const rr::RigData& rig, const std::vector<double>& measured) {
  const std::vector<double> f = bending_hz(rig);
  for (std::size_t i = 0; i < measured.size(); ++i) {
    const double err = (f[i] - measured[i]) / measured[i];
    INFO(name << " bending mode " << i + 1 << ": " << f[i] << " Hz, measured " << measured[i]
              << " Hz, " << 100 * err << " %");
    CHECK(std::abs(err) <= tol::kRotorRigFrequency);
  }
}

/// (F3) of rotor/tools/rig_frequency_fit.cpp: rms of ln(f / f_measured) over the five measured
/// frequencies [T Tables 3.1, 3.2].
double rms_log_misfit(const rr::RigData& rig40, const rr::RigData& rig12) {
  const std::vector<double> f40 = bending_hz(rig40), f12 = bending_hz(rig12);
  const double f[5] = {f40[0], f40[1], f12[0], f12[1], f12[2]};
  const double measured[5] = {110.0, 367.0, 24.0, 97.0, 231.0};
  double s = 0.0;
  for (int i = 0; i < 5; ++i) s += std::pow(std::log(f[i] / measured[i]), 2);
  return std::sqrt(s / 5);
}

}  // namespace

TEST_CASE("rigs: standing eigenfrequencies against the measured [T Tables 3.1, 3.2]",
          "[rotor][rigs]") {
  compare("40 mm shaft", rr::rig_40mm_shaft(), {110.0, 367.0});
  compare("12 mm shaft", rr::rig_12mm_shaft(), {24.0, 97.0, 231.0});
}

TEST_CASE("rigs: the calibrated parameters are a minimum of the log-frequency misfit",
          "[rotor][rigs]") {
  // The four calibrated quantities (docs/rig-parameters.md): the mounting's k and k_tilt (both
  // rigs), the 12 mm rig's big-disk position and diameter. Moving any of them away from the
  // preset, in either direction, makes the fit to [T Tables 3.1, 3.2] worse.
  const double preset = rms_log_misfit(rr::rig_40mm_shaft(), rr::rig_12mm_shaft());
  INFO("preset rms " << preset);
  struct Move {
    const char* name;
    void (*apply)(rr::RigData&, double sign);
  };
  const Move moves[] = {
      {"k x 1.1", [](rr::RigData& r, double s) { r.k_bearing *= std::pow(1.1, s); }},
      {"k_tilt x 1.2", [](rr::RigData& r, double s) { r.k_tilt_bearing *= std::pow(1.2, s); }},
  };
  for (const Move& m : moves) {
    for (double sign : {-1.0, 1.0}) {
      rr::RigData r40 = rr::rig_40mm_shaft(), r12 = rr::rig_12mm_shaft();
      m.apply(r40, sign);
      m.apply(r12, sign);
      const double moved = rms_log_misfit(r40, r12);
      INFO(m.name << ", sign " << sign << ": rms " << moved);
      CHECK(moved > preset);
    }
  }
  for (double sign : {-1.0, 1.0}) {  // the 12 mm rig's big disk: its position and diameter (J_d)
    rr::RigData r12 = rr::rig_12mm_shaft();
    r12.big_disk.z += 0.005 * sign;
    const double moved_z = rms_log_misfit(rr::rig_40mm_shaft(), r12);
    r12 = rr::rig_12mm_shaft();
    r12.big_disk.outer_diameter += 0.010 * sign;
    const double moved_D = rms_log_misfit(rr::rig_40mm_shaft(), r12);
    INFO("sign " << sign << ": big disk +- 5 mm: rms " << moved_z << ", D_big12 +- 10 mm: rms "
                 << moved_D);
    CHECK(moved_z > preset);
    CHECK(moved_D > preset);
  }
}

TEST_CASE("rigs: frequencies are converged in the mesh", "[rotor][rigs]") {
  for (rr::RigData rig : {rr::rig_40mm_shaft(), rr::rig_12mm_shaft()}) {
    const std::vector<double> coarse = bending_hz(rig);
    rig.max_element_length /= 4;
    const std::vector<double> fine = bending_hz(rig);
    for (int i = 0; i < 3; ++i) CHECK(std::abs(coarse[i] / fine[i] - 1) <= tol::kRotorRigMesh);
  }
}

TEST_CASE("rigs: with the nominal 6000 N/mm mounting the 40 mm rotor stays below 110 Hz",
          "[rotor][rigs]") {
  // Why the mounting is calibrated (README): the rigid rotor on two 6000 N/mm springs bounces at
  // sqrt(2 k / m_total) / (2 pi); the flexible rotor lies below that.
  rr::RigData rig = rr::rig_40mm_shaft();
  rig.k_bearing = rr::kNominalBearingStiffness;
  rig.k_tilt_bearing = 0.0;
  const rr::Rotor r = rr::build_rotor(rr::rig_definition(rig));
  Eigen::VectorXd t = Eigen::VectorXd::Zero(r.n_dofs);
  for (int n = 0; n < r.n_nodes; ++n) t(rr::dof_index(n, rr::NodeDof::kUx)) = 1;
  const double m = t.dot(r.matrices.M * t);  // total mass
  const double bounce = std::sqrt(2 * rig.k_bearing / m) / (2 * kPi);
  const std::vector<double> f = bending_hz(rig);
  CHECK(bounce < 130.0);
  CHECK(f[0] < bounce);
  CHECK(f[0] < 0.8 * 110.0);
}

TEST_CASE("rigs: bad rig layouts are refused", "[rotor][rigs]") {
  rr::RigData rig = rr::rig_12mm_shaft();
  rig.big_disk.z = rig.auxiliary_bearing_disk.z;
  CHECK_THROWS_WITH(rr::rig_definition(rig),
                    "rig: big disk and auxiliary-bearing disk are at the same position z = 0.28 m");
  rig = rr::rig_12mm_shaft();
  rig.big_disk.z = 0.7;
  CHECK_THROWS_WITH(rr::rig_definition(rig),
                    "rig: big disk position must be in [0, 0.59] m, got 0.7 m");
}

TEST_CASE("rigs: Campbell at 140 rpm of the nominally mounted 12 mm rig (real Schur fails there)",
          "[rotor][rigs][campbell]") {
  rubsim::rotor::RigData r = rubsim::rotor::rig_12mm_shaft();
  r.k_bearing = 6e6;
  r.k_tilt_bearing = 0.0;
  const rubsim::rotor::Rotor rotor = rubsim::rotor::build_rotor(rubsim::rotor::rig_definition(r));
  rubsim::rotor::CampbellOptions o;
  const auto d = rubsim::rotor::campbell(rotor, {140.0 * 2.0 * M_PI / 60.0}, o);
  CHECK(d.tracks.size() >= 4);
}
