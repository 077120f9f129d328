// Tests of the scenario's `rotor` section (app/rotor_scenario.h) and of `rubsim modal`
// (app/modal_command.h): the rig preset equals rotor/rigs.h, an explicit Jeffcott-like rotor gives
// sqrt(k/m), bad rotor input is refused with file:line:col, the HDF5 output has its groups.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/modal_command.h"
#include "app/rotor_scenario.h"
#include "app/scenario.h"
#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/simulate.h"
#include "rotor/modal.h"
#include "rotor/rigs.h"

using namespace rubsim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string modal_output(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(RUBSIM_TEST_OUTPUT_DIR) / "modal_test_output";
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::filesystem::remove(p);
  return p.string();
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int run_rubsim(const std::string& args, std::string* err = nullptr) {
  const std::string err_file = modal_output("stderr.txt"), out_file = modal_output("stdout.txt");
  const std::string cmd = std::string("\"") + RUBSIM_EXE + "\" " + args + " > \"" + out_file +
                          "\" 2> \"" + err_file + "\"";
  const int status = std::system(cmd.c_str());
  if (err) *err = read_text(err_file);
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

/// Message of parse_rotor_scenario on `text` ("" if it parses).
std::string rotor_error(const std::string& text) {
  try {
    parse_rotor_scenario(text, "bad.yaml");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

// A stiff, light shaft (rigid in bending at these frequencies) with a 10 kg disk in the middle on
// two 1e5 N/m bearings: translational whirl sqrt(2 k / m).
const char* kJeffcott = R"(rotor:
  name: jeffcott
  sections:
    - {length: 0.2, outer_diameter: 0.02, E: 2.1e14, rho: 1.0, n_elements: 2}
    - {length: 0.2, outer_diameter: 0.02, E: 2.1e14, rho: 1.0, n_elements: 2}
  disks:
    - {z: 0.2, mass: 10.0, J_p: 0.01, J_d: 0.005}
  bearings:
    - {node: 0, k: 1.0e5}
    - {z: 0.4, k: 1.0e5}
  speed: {unit: rpm, a: 1000}
)";

}  // namespace

TEST_CASE("rotor section: rig 12mm equals rotor/rigs.h", "[app][modal]") {
  const RotorScenario s = read_rotor_scenario(std::string(RUBSIM_SOURCE_DIR) + "/examples/rig12.yaml");
  CHECK(s.rig == "12mm");
  const rotor::Rotor direct = rotor::build_rotor(rotor::rig_definition(rotor::rig_12mm_shaft()));
  REQUIRE(s.rotor.n_dofs == direct.n_dofs);
  const std::vector<rotor::Mode> a = rotor::standing_modes(s.rotor), b = rotor::standing_modes(direct);
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].kind == b[i].kind);
    CHECK(a[i].omega == Approx(b[i].omega).epsilon(1e-12).margin(1e-9));
  }
  // The speed: 1500 rpm constant.
  CHECK(s.has_speed);
  CHECK(s.speed(0.3) == Approx(1500.0 * kPi / 30.0).epsilon(1e-14));
  const RotorScenario s40 =
      read_rotor_scenario(std::string(RUBSIM_SOURCE_DIR) + "/examples/rig40.yaml");
  const rotor::Rotor d40 = rotor::build_rotor(rotor::rig_definition(rotor::rig_40mm_shaft()));
  CHECK(rotor::frequencies(rotor::standing_modes(s40.rotor), rotor::ModeKind::kBendingX)[0] ==
        Approx(rotor::frequencies(rotor::standing_modes(d40), rotor::ModeKind::kBendingX)[0])
            .epsilon(1e-12));
  // Ramp in rpm: half way at half the ramp time.
  CHECK(s40.speed(0.025) == Approx(1500.0 * kPi / 30.0).epsilon(1e-12));
}

TEST_CASE("rotor section: explicit Jeffcott-like rotor gives sqrt(2k/m)", "[app][modal]") {
  const RotorScenario s = parse_rotor_scenario(kJeffcott, "jeffcott.yaml");
  CHECK(s.rotor.n_nodes == 5);
  REQUIRE(s.definition.disks.size() == 1);
  CHECK(s.definition.disks[0].node == 2);
  CHECK(s.definition.bearings[1].node == 4);
  const double expected = std::sqrt(2.0 * 1.0e5 / 10.0);
  const std::vector<double> fx =
      rotor::frequencies(rotor::standing_modes(s.rotor), rotor::ModeKind::kBendingX);
  REQUIRE(!fx.empty());
  CHECK(std::abs(fx[0] / expected - 1.0) < 0.01);
  // Through the modal analysis as `rubsim modal` does it.
  ModalSettings settings;
  settings.speeds_rpm = parse_speed_range("0:3000:7");
  settings.modes = 2;
  const ModalResult r = analyse_modal(s, settings);
  REQUIRE(!r.campbell.tracks.empty());
  CHECK(std::abs(r.campbell.tracks[0].omega[0] / expected - 1.0) < 0.01);
  CHECK(r.campbell.speeds.size() == 7);
}

TEST_CASE("rotor section: bad input gives file:line:col messages", "[app][modal]") {
  // Unknown key in a section, listing the allowed keys.
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: 0.1, outer_diamter: 0.01}\n"),
             StartsWith("bad.yaml:3:21: rotor: sections[0]: unknown key 'outer_diamter'") &&
                 Contains("did you mean 'outer_diameter'") && Contains("allowed keys: length"));
  // Unknown key of the rotor itself.
  CHECK_THAT(rotor_error("rotor:\n  rig: 12mm\n  sped: 3\n"),
             StartsWith("bad.yaml:3:3: rotor: unknown key 'sped'"));
  // Unknown rig.
  CHECK_THAT(rotor_error("rotor:\n  rig: 20mm\n"),
             StartsWith("bad.yaml:2:8: rotor: rig: expected one of 12mm, 40mm"));
  // Negative length: build_rotor's message placed at the section.
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: -0.1, outer_diameter: 0.01}\n"),
             StartsWith("bad.yaml:3:7: rotor 'rotor': shaft section 0: length must be > 0"));
  // A disk on a node that does not exist.
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: 0.1, outer_diameter: 0.01}\n"
                         "  disks:\n    - {node: 7, mass: 1}\n"),
             StartsWith("bad.yaml:5:14: rotor: disks[0]: node: node 7 does not exist"));
  // A disk at a position that is no node.
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: 0.1, outer_diameter: 0.01}\n"
                         "  disks:\n    - {z: 0.05, mass: 1}\n"),
             StartsWith("bad.yaml:5:11: rotor: disks[0]: z [m]: no node at z = 0.05 m"));
  // A bearing stiffness that is no number; a NaN one.
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: 0.1, outer_diameter: 0.01}\n"
                         "  bearings:\n    - {node: 0, k: stiff}\n"),
             StartsWith("bad.yaml:5:20: rotor: bearings[0]: k [N/m]: expected a number"));
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: 0.1, outer_diameter: 0.01}\n"
                         "  bearings:\n    - {node: 0, k_xx: .nan}\n"),
             StartsWith("bad.yaml:5:23: rotor: bearings[0]: k_xx [N/m]: must be finite"));
  // Isotropic and matrix entries together.
  CHECK_THAT(rotor_error("rotor:\n  sections:\n    - {length: 0.1, outer_diameter: 0.01}\n"
                         "  bearings:\n    - {node: 0, k: 1, k_xy: 2}\n"),
             StartsWith("bad.yaml:5:29: rotor: bearings[0]: k_xy [N/m]: give either `k`"));
  // A speed table not increasing in time.
  CHECK_THAT(rotor_error("rotor:\n  rig: 12mm\n  speed: {unit: rpm, kind: table, t: [0, 1, 0.5], "
                         "f: [0, 1, 2]}\n"),
             StartsWith("bad.yaml:3:10: ") && Contains("rotor: speed"));
  // Preset with explicit parts.
  CHECK_THAT(rotor_error("rotor:\n  rig: 12mm\n  disks: []\n"),
             StartsWith("bad.yaml:3:3: rotor: unknown key 'disks' for a rig rotor"));
  // No rotor at all.
  CHECK_THAT(rotor_error("bodies: []\n"), StartsWith("bad.yaml:1:1: scenario: no `rotor` section"));
  // The whole-scenario reader refuses the same way.
  CHECK_THROWS_WITH(parse_scenario("rotor:\n  rig: 12mm\n  sped: 3\n", "bad.yaml"),
                    StartsWith("bad.yaml:3:3: rotor: unknown key 'sped'"));
}

TEST_CASE("rotor section: the scenario reader builds the rotor as a linear body spinning at the "
          "section's speed, and a run of it advances", "[app][modal]") {
  Model model = parse_scenario(kJeffcott, "jeffcott.yaml");
  const int rotor_body = model.find_body("jeffcott");
  REQUIRE(rotor_body >= 0);
  const Body& b = model.bodies[static_cast<size_t>(rotor_body)];
  const RotorScenario s = parse_rotor_scenario(kJeffcott, "jeffcott.yaml");
  CHECK(b.kind == BodyKind::kLinear);
  CHECK(b.nu == s.rotor.n_dofs);
  REQUIRE(b.spins);
  CHECK(b.spin(0.0) == Approx(1000.0 * 2.0 * kPi / 60.0));  // {unit: rpm, a: 1000}
  model.options.t_end = 0.01;
  Data data = make_data(model);
  const RunSummary summary = simulate(model, data, RunOptions{});
  CHECK(summary.steps == std::lround(0.01 / model.options.dt));
  CHECK(data.t == Approx(0.01));
}

TEST_CASE("rubsim modal writes HDF5 and CSV with the expected groups", "[app][modal]") {
  const std::string out = modal_output("rig12_modal.h5");
  std::string err;
  REQUIRE(run_rubsim("modal \"" + std::string(RUBSIM_SOURCE_DIR) +
                         "/examples/rig12.yaml\" -o \"" + out + "\" --speeds 0:6000:13 --modes 3",
                     &err) == 0);
  CHECK(err.empty());
  const Eigen::MatrixXd standing = read_series(out, "modal/standing");
  REQUIRE(standing.rows() == 9);  // 3 bending x, 3 bending y, 3 torsion
  CHECK(read_column_labels(out, "modal/standing")[2] == "frequency [Hz]");
  const rotor::Rotor direct = rotor::build_rotor(rotor::rig_definition(rotor::rig_12mm_shaft()));
  const double f1 =
      rotor::frequencies(rotor::standing_modes(direct), rotor::ModeKind::kBendingX)[0] / (2 * kPi);
  CHECK(standing(0, 2) == Approx(f1).epsilon(1e-10));
  const Eigen::MatrixXd campbell = read_series(out, "modal/campbell");
  CHECK(campbell.rows() == 13);
  const std::vector<std::string> labels = read_column_labels(out, "modal/campbell");
  REQUIRE(labels.size() == 2 + 3 * 3);
  CHECK(labels[1] == "speed [rpm]");
  CHECK(campbell(12, 1) == Approx(6000.0));
  CHECK(read_string_array_attribute(out, "modal/campbell", "Track Label").size() == 3);
  CHECK(read_series(out, "modal/shapes").rows() == direct.n_nodes);
  CHECK(read_series(out, "modal/critical").cols() == 5);
  CHECK(std::filesystem::exists(campbell_csv_path(out)));
  CHECK(std::filesystem::exists(standing_csv_path(out)));
  CHECK_THAT(read_string_attribute(out, "", "rubsim model"), Contains("rig: 12mm"));

  // Bad command-line input: exit 1 with one line.
  CHECK(run_rubsim("modal \"" + std::string(RUBSIM_SOURCE_DIR) + "/examples/rig12.yaml\" -o \"" +
                       out + "\" --speeds 100:0:3",
                   &err) == 1);
  CHECK_THAT(err, StartsWith("rubsim: error: --speeds '100:0:3'"));
  // A scenario without a rotor.
  CHECK(run_rubsim("modal \"" + std::string(RUBSIM_SOURCE_DIR) + "/examples/oscillator.yaml\" -o \"" +
                       out + "\"",
                   &err) == 1);
  CHECK_THAT(err, Contains("no `rotor` section"));
}

namespace {

// A 51 kg disk (I_p = 0.2, I_d = 0.3 kg m^2) in the middle of a simply supported steel shaft
// (L = 0.5 m, d = 20 mm) of density rho, supports of 1e13 N/m, free torsion.
std::string heavy_disk(double rho) {
  std::ostringstream s;
  s << "rotor:\n  name: jeffcott\n  sections:\n"
    << "    - {length: 0.25, outer_diameter: 0.02, rho: " << rho << ", n_elements: 2}\n"
    << "    - {length: 0.25, outer_diameter: 0.02, rho: " << rho << ", n_elements: 2}\n"
    << "  disks:\n    - {z: 0.25, mass: 51.0, J_p: 0.2, J_d: 0.3}\n"
    << "  bearings:\n    - {node: 0, k: 1.0e13}\n    - {z: 0.5, k: 1.0e13}\n";
  return s.str();
}

}  // namespace

TEST_CASE(
    "rubsim modal: heavy disk on a shaft of negligible mass, standing table, Campbell tracks and "
    "critical speeds against the closed form",
    "[app][modal]") {
  // Massless-shaft closed forms with the supports' flexibility (k_b = 1e13 N/m):
  //   lateral  w = sqrt(k / m),        1 / k = L^3 / (48 E I) + 1 / (2 k_b)
  //   tilt     I_d w^2 -/+ I_p Omega w - k_theta = 0,  1 / k_theta = L / (12 E I) + 2 / (k_b L^2)
  //   critical speeds: w_lat (forward and backward), sqrt(k_theta / (I_d +/- I_p)).
  // The shaft's mass shifts them by at most (w / w_shaft)^2 (Dunkerley), w_shaft of the shaft
  // alone pinned-pinned (n half waves: E I k^4 / (rho A + rho I k^2), k = n pi / L).
  const double L = 0.5, d = 0.02, E = 2.1e11, m = 51.0, I_p = 0.2, I_d = 0.3, k_b = 1e13;
  const double I = kPi * std::pow(d, 4) / 64, A = kPi * d * d / 4;
  const double k_lat = 1.0 / (L * L * L / (48 * E * I) + 1.0 / (2 * k_b));
  const double k_th = 1.0 / (L / (12 * E * I) + 2.0 / (k_b * L * L));
  const double w_lat = std::sqrt(k_lat / m), w_tilt = std::sqrt(k_th / I_d);
  auto tilt = [&](double Omega, double s) {
    return (s * I_p * Omega + std::sqrt(I_p * I_p * Omega * Omega + 4 * I_d * k_th)) / (2 * I_d);
  };
  for (double ratio : {1e-3, 1e-4, 1e-5, 1e-6}) {
    const double rho = 7850.0 * ratio;
    auto w_shaft = [&](int n) {
      const double k = n * kPi / L;
      return std::sqrt(E * I * std::pow(k, 4) / (rho * A + rho * I * k * k));
    };
    const double tol_lat = std::pow(w_lat / w_shaft(1), 2) + 1e-9;
    const double tol_tilt = std::pow(w_tilt / w_shaft(2), 2) + 1e-9;
    INFO("density " << rho << " kg/m^3");
    const RotorScenario s = parse_rotor_scenario(heavy_disk(rho), "heavy_disk.yaml");
    ModalSettings settings;
    settings.speeds_rpm = parse_speed_range("0:7000:3");  // coarse: 0, 3500, 7000 rpm
    settings.modes = 4;
    const ModalResult r = analyse_modal(s, settings);
    // Standing table: per plane lateral, then tilt.
    std::vector<double> x;
    for (const rotor::Mode& mode : r.standing)
      if (mode.kind == rotor::ModeKind::kBendingX) x.push_back(mode.omega);
    REQUIRE(x.size() >= 2);
    CHECK(std::abs(x[0] / w_lat - 1) <= tol_lat);
    CHECK(std::abs(x[1] / w_tilt - 1) <= tol_tilt);
    // Campbell: 2 lateral tracks, a backward and a forward tilt track, undamped.
    REQUIRE(r.campbell.tracks.size() == 4);
    CHECK(r.warnings.empty());
    int n_lat = 0;
    for (const rotor::CampbellTrack& t : r.campbell.tracks) {
      const bool lateral = std::abs(t.omega[0] / w_lat - 1) <= tol_lat;
      n_lat += lateral;
      for (std::size_t k = 0; k < 3; ++k) {
        const double Omega = r.campbell.speeds[k];
        CHECK(std::abs(t.zeta[k]) <= 1e-9);
        const double exact =
            lateral ? w_lat : tilt(Omega, t.label == rotor::Whirl::kForward ? 1.0 : -1.0);
        CHECK(std::abs(t.omega[k] / exact - 1) <= (lateral ? tol_lat : tol_tilt));
      }
    }
    CHECK(n_lat == 2);
    REQUIRE(r.critical.size() == 4);
    CHECK(std::abs(r.critical[0].Omega / w_lat - 1) <= tol_lat);
    CHECK(std::abs(r.critical[1].Omega / w_lat - 1) <= tol_lat);
    CHECK(std::abs(r.critical[2].Omega / std::sqrt(k_th / (I_d + I_p)) - 1) <= tol_tilt);
    CHECK(std::abs(r.critical[3].Omega / std::sqrt(k_th / (I_d - I_p)) - 1) <= tol_tilt);
    // The printed report: the free torsion's rigid-body pair as a note, no warning.
    std::ostringstream out;
    print_modal(out, s, r);
    CHECK_THAT(out.str(), Contains("note: campbell: 2 eigenvalues at s = 0"));
    CHECK_THAT(out.str(), !Contains("warning:"));
  }
}

TEST_CASE("rotor section: beam theory and shear coefficient per section", "[app][modal]") {
  const std::string head = "rotor:\n  sections:\n    - {length: 0.1, outer_diameter: 0.05, ";
  // Default: the Rayleigh element, bit for bit the element without the key.
  const RotorScenario a = parse_rotor_scenario(head + "n_elements: 2}\n", "a.yaml");
  const RotorScenario b = parse_rotor_scenario(head + "n_elements: 2, beam: rayleigh}\n", "b.yaml");
  CHECK(a.definition.sections[0].beam == rotor::BeamTheory::kRayleigh);
  CHECK(Eigen::MatrixXd(a.rotor.matrices.M - b.rotor.matrices.M).norm() == 0.0);
  const RotorScenario t = parse_rotor_scenario(
      head + "n_elements: 2, beam: timoshenko, shear_coefficient: 0.8}\n", "t.yaml");
  CHECK(t.definition.sections[0].beam == rotor::BeamTheory::kTimoshenko);
  CHECK(t.rotor.elements[0].kappa == 0.8);
  const RotorScenario e = parse_rotor_scenario(head + "beam: euler-bernoulli}\n", "e.yaml");
  CHECK(e.rotor.elements[0].theory == rotor::BeamTheory::kEulerBernoulli);
  // Bad values: file:line:col, the section and the quantity.
  CHECK_THAT(rotor_error(head + "beam: timoshenk}\n"),
             StartsWith("bad.yaml:3:49: rotor: sections[0]: beam: expected one of rayleigh, "
                        "euler-bernoulli, timoshenko") &&
                 Contains("did you mean 'timoshenko'"));
  CHECK_THAT(rotor_error(head + "shear_coefficient: 0.8}\n"),
             StartsWith("bad.yaml:3:62: rotor: sections[0]: shear_coefficient") &&
                 Contains("needs 'beam: timoshenko'"));
  CHECK_THAT(rotor_error(head + "beam: timoshenko, shear_coefficient: 1.5}\n"),
             StartsWith("bad.yaml:3:80: rotor: sections[0]: shear_coefficient") &&
                 Contains("must be in (0, 1], got 1.5"));
  CHECK_THAT(rotor_error(head + "beam: timoshenko, G: 5.0e10}\n"),
             StartsWith("bad.yaml:3:7: rotor 'rotor': shaft section 0: Cowper's shear "
                        "coefficient needs Poisson's ratio") &&
                 Contains("got 1.1"));
}
