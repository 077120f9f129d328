// Run-up / run-down analysis (app/rub_analysis.h RU1-RU4) and the rub history read back from a
// result file (RA1-RA3):
//   - synthetic runs with known regimes: a run-up that goes onto the ring at 110 rad/s and a
//     run-down that leaves it at 90 rad/s give exactly these two jumps and one hysteresis band
//     [90, 110] rad/s; a single revolution of another state is no jump; a run up and down in one
//     history splits at its top speed;
//   - the history read from an HDF5 file equals the one recorded in memory during the run;
//   - the Jeffcott run-up through the critical speed (examples/studies/jeffcott_runup.yaml) goes
//     onto the ring below the critical speed and jumps off above it, where the run-down, on the
//     free orbit, does not touch the ring: hysteresis between the two jump speeds; the speeds lie
//     where the Jeffcott analysis puts them.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "app/rub_analysis.h"
#include "app/scenario.h"
#include "app/sweep.h"
#include "engine/data.h"
#include "engine/simulate.h"
#include "tests/app/sweep_test_support.h"

using namespace rubsim;
using namespace rubsim::sweep_test;
using rotor::RubHistory;
using rotor::RubState;

namespace {

constexpr double kDelta = 1e-3;

/// A history of a speed ramp from Omega0 to Omega1 over T seconds, 200 samples per revolution:
/// on the ring (radius delta, force 10 N, synchronous) where in_contact(Omega), else on a free
/// synchronous orbit of radius delta / 2. `flicker`: the revolution (index) that is partial rub
/// instead (contact on half of it).
template <class InContact>
RubHistory ramp(double Omega0, double Omega1, double T, InContact in_contact, int flicker = -1) {
  RubHistory h;
  h.delta0 = kDelta;
  double gamma = 0.0, t = 0.0;
  const double alpha = (Omega1 - Omega0) / T;
  while (t <= T) {
    const double Omega = Omega0 + alpha * t;
    const int rev = static_cast<int>(gamma / (2.0 * M_PI));
    bool contact = in_contact(Omega);
    if (rev == flicker) contact = std::fmod(gamma, 2.0 * M_PI) < M_PI;
    const double r = contact ? kDelta : 0.5 * kDelta;
    h.t.push_back(t);
    h.gamma.push_back(gamma);
    h.x.push_back(r * std::cos(gamma));
    h.y.push_back(r * std::sin(gamma));
    h.contact.push_back(contact ? 1 : 0);
    h.la_N.push_back(contact ? 10.0 : 0.0);
    const double dt = 2.0 * M_PI / 200.0 / Omega;
    gamma += Omega * dt + 0.5 * alpha * dt * dt;
    t += dt;
  }
  return h;
}

}  // namespace

TEST_CASE("run-up analysis: jumps onto and off the ring, the hysteresis band between them",
          "[app][runup]") {
  const RubHistory up = ramp(50.0, 150.0, 20.0, [](double w) { return w >= 110.0; });
  const RubHistory down = ramp(150.0, 50.0, 20.0, [](double w) { return w >= 90.0; });
  RunUpOptions options;
  options.bin_width = 2.0;
  const RunUpAnalysis a = analyse_run_up(up, down, options);
  REQUIRE(a.up.jumps.size() == 1);
  REQUIRE(a.down.jumps.size() == 1);
  const RubJump& on = a.up.jumps[0];
  const RubJump& off = a.down.jumps[0];
  CHECK(on.from == RubState::kNoContact);
  CHECK(on.to == RubState::kFullAnnularRub);
  CHECK(on.Omega_before < 110.0);
  CHECK(on.Omega_after == Approx(110.0).margin(1.0));  // one revolution at ~110 rad/s: 0.5 rad/s
  CHECK(on.radius_before < 0.75 * kDelta);  // the revolution of the switch, partly on the ring
  CHECK(on.radius_after == Approx(kDelta).epsilon(1e-12));
  CHECK(on.force_after == Approx(10.0).epsilon(1e-12));
  CHECK(off.from == RubState::kFullAnnularRub);
  CHECK(off.to == RubState::kNoContact);
  CHECK(off.Omega_before == Approx(90.0).margin(1.0));
  // One band: between 90 and 110 rad/s the run-up is off the ring, the run-down on it.
  REQUIRE(a.bands.size() == 1);
  CHECK(a.bands[0].up == RubState::kNoContact);
  CHECK(a.bands[0].down == RubState::kFullAnnularRub);
  CHECK(a.bands[0].Omega_low == Approx(90.0).margin(options.bin_width));
  CHECK(a.bands[0].Omega_high == Approx(110.0).margin(options.bin_width));
  CHECK(a.bin_Omega.size() == a.bin_up.size());
  CHECK_THAT(format_run_up(a),
             Catch::Matchers::Contains("up no contact, down synchronous full annular rub"));
  CHECK_THAT(run_up_csv(a),
             Catch::Matchers::StartsWith("run,revolution,t_begin [s],Omega [rad/s],state"));

  // A single revolution of partial rub inside the free run is a flicker, no jump.
  const RubHistory flickered = ramp(
      50.0, 150.0, 20.0, [](double w) { return w >= 110.0; }, 40);
  const SpeedCurve c = speed_curve(flickered);
  CHECK(c.revolutions[40].stats.state == RubState::kPartialRub);
  CHECK(c.jumps.size() == 1);

  // One run up and down: split at the top speed, the two halves share that sample.
  RubHistory both = up;
  const RubHistory tail = ramp(150.0, 50.0, 20.0, [](double w) { return w >= 90.0; });
  for (std::size_t k = 1; k < tail.t.size(); ++k) {
    both.t.push_back(up.t.back() + tail.t[k]);
    both.gamma.push_back(up.gamma.back() + tail.gamma[k]);
    both.x.push_back(tail.x[k]);
    both.y.push_back(tail.y[k]);
    both.contact.push_back(tail.contact[k]);
    both.la_N.push_back(tail.la_N[k]);
  }
  const auto [first, second] = split_at_top_speed(both);
  CHECK(first.t.back() == second.t.front());
  CHECK(first.t.back() == Approx(up.t.back()).margin(0.01));
  CHECK_THROWS_WITH(analyse_run_up(up, ramp(10.0, 20.0, 5.0, [](double) { return false; })),
                    Catch::Matchers::Contains("cover no common speed range"));
}

TEST_CASE("rub history from a result file equals the one recorded during the run", "[app][runup]") {
  const std::string dir = fresh_dir("history");
  const Model model = parse_scenario(jeffcott(120.0, 0.2, 0.2), "jeffcott");
  RubSpec spec;
  spec.disk_frame = "disk";
  spec.ring_frame = "ring";
  spec.contact = "rub";
  spec.clearance = kDelta;
  RubHistory live;
  RunOptions run;
  run.output_path = dir + "/run.h5";
  run.observer = [&](const Model& m, const Data& d) {
    live.t.push_back(d.t);
    live.x.push_back(d.q(0));  // the disk's centre; the ring frame is the world origin
    live.y.push_back(d.q(1));
    live.gamma.push_back(d.q(2));
    live.la_N.push_back(std::max(0.0, average_force(m, d, m.contact_row[0])));  // (S11a)
  };
  Data data = make_data(model);
  simulate(model, data, run);
  const RubHistory h = rub_history_from_h5(run.output_path, spec);  // model from the file
  REQUIRE(h.t.size() == live.t.size());
  CHECK(h.t == live.t);
  CHECK(h.gamma == live.gamma);
  CHECK(h.la_N == live.la_N);
  CHECK(h.x == live.x);
  CHECK(h.y == live.y);
  spec.t_from = 0.1;
  CHECK(rub_history_from_h5(run.output_path, model, spec).t.front() >= 0.1);
  spec.contact = "none";
  CHECK_THROWS_WITH(
      rub_history_from_h5(run.output_path, model, spec),
      Catch::Matchers::Contains("rub: contact: unknown contact 'none'; contacts: rub"));
  // `rubsim runup` on such a file, or on a file that is no HDF5: bad input (exit 1), one line
  const std::string rub = "\"{disk_frame: disk, ring_frame: ring, contact: none, clearance: 1e-3}\"";
  std::string err;
  CHECK(shell(rubsim_exe() + " runup \"" + run.output_path + "\" --rub " + rub, nullptr, &err) == 1);
  CHECK_THAT(err, Catch::Matchers::StartsWith("rubsim: error: ") &&
                      Catch::Matchers::Contains("unknown contact 'none'"));
  const std::string text = dir + "/not_hdf5.h5";
  std::ofstream(text) << "not an HDF5 file\n";
  CHECK(shell(rubsim_exe() + " runup \"" + text + "\" --rub " + rub, nullptr, &err) == 1);
  CHECK_THAT(err, Catch::Matchers::StartsWith("rubsim: error: cannot open HDF5 file"));
}

TEST_CASE("run-up of a Jeffcott rotor through its critical speed: jumps and hysteresis",
          "[app][runup][physics]") {
  const std::string dir = fresh_dir("runup");
  const std::string scenario =
      std::string(RUBSIM_SOURCE_DIR) + "/examples/studies/jeffcott_runup.yaml";
  const std::string h5 = dir + "/runup.h5", csv = dir + "/runup.csv";
  REQUIRE(shell(rubsim_exe() + " run " + quoted(scenario) + " -o " + quoted(h5) + " --quiet") == 0);
  std::string out;
  const std::string rub =
      "{disk_frame: jeffcott/node1, ring_frame: ring, contact: rub, clearance: 0.5e-3}";
  REQUIRE(shell(rubsim_exe() + " runup " + quoted(h5) + " --rub '" + rub + "' -o " + quoted(csv),
                &out) == 0);
  CHECK_THAT(out, Catch::Matchers::Contains("hysteresis (run-up and run-down disagree)"));
  CHECK(fs::file_size(csv) > 1000);

  const auto [up, down] = split_at_top_speed(rub_history_from_h5(h5, parse_rub_spec(rub, "rub")));
  const RunUpAnalysis a = analyse_run_up(up, down);
  // The jumps onto and off the ring (between no contact and contact).
  auto find = [](const SpeedCurve& c, bool onto) -> const RubJump* {
    for (const RubJump& j : c.jumps)
      if ((j.from == RubState::kNoContact) == onto && (j.to == RubState::kNoContact) != onto)
        return &j;
    return nullptr;
  };
  // First bending frequency of examples/studies/jeffcott_runup.yaml from Rayleigh's estimate:
  // a steel shaft (E 2.1e11 Pa, rho 7850 kg/m^3, d 12 mm, L 0.5 m) pinned at both ends with the
  // 2 kg disk at mid-span, k = 48 E I / L^3, effective mass m_d + 17/35 m_shaft: 192.5 rad/s.
  const double E = 2.1e11, rho = 7850.0, d_shaft = 0.012, L_shaft = 0.5, m_disk = 2.0;
  const double I_area = M_PI * std::pow(d_shaft, 4) / 64.0;
  const double m_shaft = rho * M_PI * d_shaft * d_shaft / 4.0 * L_shaft;
  const double omega_n = std::sqrt(48.0 * E * I_area / std::pow(L_shaft, 3) /
                                   (m_disk + 17.0 / 35.0 * m_shaft));
  REQUIRE(omega_n == Approx(192.5).margin(0.1));
  const RubJump* up_on = find(a.up, true);
  const RubJump* up_off = nullptr;
  for (const RubJump& j : a.up.jumps)
    if (j.to == RubState::kNoContact) up_off = &j;
  const RubJump* down_on = find(a.down, true);
  REQUIRE(up_on);
  REQUIRE(up_off);
  REQUIRE(down_on);
  const double eta_up_on = up_on->Omega_after / omega_n,
               eta_up_off = up_off->Omega_before / omega_n,
               eta_down_on = down_on->Omega_after / omega_n;
  CAPTURE(eta_up_on, eta_up_off, eta_down_on);
  // Going up: onto the ring where the free orbit eps eta^2 / |1 - eta^2| (eps = 0.5, light
  // damping) reaches the clearance, eta = 1 / sqrt(1 + eps) = 0.82 (the ramp's lag adds a
  // little), in full annular rub to the fold of its root (between 1.5 and 2 for mu = 0.8),
  // then off. Going down: the free orbit touches the ring at eta = 1 / sqrt(1 - eps) = 1.41
  // (reached late on the falling ramp).
  CHECK(eta_up_on > 0.78);
  CHECK(eta_up_on < 0.9);
  CHECK(up_off->from == RubState::kFullAnnularRub);
  CHECK(eta_up_off > 1.5);
  CHECK(eta_up_off < 2.0);
  CHECK(eta_down_on > 1.2);
  CHECK(eta_down_on < 1.45);
  // The hysteresis band: on the ring going up, off it going down, between the two jumps.
  bool band = false;
  for (const HysteresisBand& b : a.bands)
    if (b.up == RubState::kFullAnnularRub && b.down == RubState::kNoContact &&
        b.Omega_low < 1.45 * omega_n && b.Omega_high > 1.5 * omega_n)
      band = true;
  CHECK(band);
}
