// The uncontrolled rub scenarios as scenario files (examples/rig*_uncontrolled.yaml, the
// `rub_scenario` section of app/rotor_scenario.h) and the rub state of a run written to HDF5
// (rotor/model/rub_observer.h RubStateObserver, docs/hdf5-layout.md "Rub state"):
//   - each example file builds the model of its C++ preset: the same states, step for step
//     (method equivalence: two routes to one model);
//   - strict errors with file:line:col, as the rest of the reader;
//   - observers/rub_state and observers/rotor_phase of a short hammer run read back equal the
//     in-memory classification, the state codes say backward whirl, and the unwrapped phase angle
//     falls by |r_w| turns per revolution [T Fig. 2.22 b].
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/rotor_scenario.h"
#include "app/scenario.h"
#include "elements/cascade.h"
#include "elements/regularised.h"
#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/simulate.h"
#include "engine/step.h"
#include "rotor/model/rub_observer.h"
#include "rotor/model/rub_scenarios.h"
#include "tests/support/files.h"

using namespace rubsim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kExamples = std::string(RUBSIM_SOURCE_DIR) + "/examples/";

using test::slurp;

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/// Text of an example with every "t0: 1.0" of an excitation moved to t0.
std::string with_t0(std::string text, const std::string& t0) {
  for (std::size_t at = text.find("t0: 1.0"); at != std::string::npos;
       at = text.find("t0: 1.0", at + 1))
    text.replace(at, 7, "t0: " + t0);
  return text;
}

std::string output_file(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(RUBSIM_BINARY_DIR) / "rub_yaml_test_output";
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::filesystem::remove(p);
  return p.string();
}

}  // namespace

TEST_CASE("rub yaml: every example file is its C++ preset, step for step", "[rotor][rub][yaml]") {
  for (rotor::RubScenarioKind kind : rotor::rub_scenario_kinds()) {
    const std::string name = rotor::to_string(kind);
    INFO(name);
    const std::string path = kExamples + name + ".yaml";
    REQUIRE(std::filesystem::exists(path));
    // Excitation moved to 0.02 s (the 40 mm case's ramp starts at 0 anyway), 0.08 s.
    ScenarioOverrides over;
    over.t_end = 0.08;
    const Model yaml = parse_scenario(with_t0(slurp(path), "0.02"), path, over);
    // The numerical choices are the file's (its step, output and reduction, fixed by the
    // convergence study of docs/benchmarks.md); the model must be the preset's.
    rotor::RubScenarioOptions so;
    so.t_load = 0.02;
    so.t_end = 0.08;
    so.dt = yaml.options.dt;
    so.output_interval = yaml.options.output_interval;
    const bool reduced = name == "rig12_500rpm_uncontrolled" || name == "rig12_11Hz_pulse_uncontrolled";
    so.cb_bending = reduced ? 12 : 0;  // the file's `reduction:`
    const rotor::RubScenario preset = rotor::make_rub_scenario(kind, so);
    const Model& cpp = preset.rig.model;
    REQUIRE(yaml.nq == cpp.nq);
    REQUIRE(yaml.bodies.size() == cpp.bodies.size());
    REQUIRE(yaml.contacts.size() == cpp.contacts.size());
    // The same frames (a reduced rotor has only its boundary nodes'); the file adds `ground`.
    REQUIRE(yaml.frames.size() == cpp.frames.size() + 1);
    CHECK(yaml.frames.front().name == "ground");
    for (std::size_t i = 0; i < cpp.frames.size(); ++i) CHECK(yaml.frames[i + 1].name == cpp.frames[i].name);
    Data a = make_data(yaml), b = make_data(cpp);
    bool touched = false;
    while (a.t < 0.08 - 1e-12) {
      step(yaml, a);
      step(cpp, b);
      touched = touched || b.active[static_cast<size_t>(preset.rig.contact)];
    }
    CHECK((a.q - b.q).lpNorm<Eigen::Infinity>() == 0.0);
    CHECK((a.u - b.u).lpNorm<Eigen::Infinity>() == 0.0);
    if (kind != rotor::RubScenarioKind::kRig40SynchronousLoad2233rpm) CHECK(touched);
  }
}

TEST_CASE("rub yaml: the active bearing's synchronous orbit filter (C26) keys",
          "[rotor][rub][yaml][controller]") {
  const std::string path = kExamples + "rig40_2233rpm_controlled.yaml";
  const std::string good = slurp(path);
  ScenarioOverrides over;
  over.t_end = 1e-3;
  auto cascade = [](const Model& m) -> const control::CascadeController& {
    REQUIRE(m.controllers.size() == 1);
    const auto* c =
        dynamic_cast<const control::CascadeController*>(m.controllers[0].controller.get());
    REQUIRE(c != nullptr);
    return *c;
  };
  {
    const Model m = parse_scenario(good, path, over);
    const control::CascadeOptions& o = cascade(m).options();
    CHECK(o.orbit_filter == control::OrbitFilter::kSynchronous);
    CHECK(o.synchronous_filter.tau == 0.0055);
    CHECK(o.synchronous_filter.sections == 2);
  }
  // Off: the default, and the keys of its parameters refused without it.
  const std::string off = replaced(good, "orbit_filter: synchronous", "orbit_filter: off");
  CHECK_THROWS_WITH(parse_scenario(off, "bad.yaml", over),
                    Contains("orbit_filter_tau") && Contains("orbit_filter: synchronous"));
  const std::string plain =
      replaced(replaced(off, "orbit_filter_tau: 0.0055", ""), "orbit_filter_sections: 2", "");
  CHECK(cascade(parse_scenario(plain, "plain.yaml", over)).options().orbit_filter ==
        control::OrbitFilter::kOff);
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "orbit_filter: synchronous", "orbit_filter: 1x"),
                                   "bad.yaml", over),
                    StartsWith("bad.yaml:") && Contains("orbit_filter") && Contains("synchronous"));
  CHECK_THROWS_WITH(
      parse_scenario(replaced(good, "orbit_filter_tau: 0.0055", "orbit_filter_tau: 0"), "bad.yaml",
                     over),
      Contains("orbit_filter_tau [s]") && Contains("> 0 s"));
  CHECK_THROWS_WITH(
      parse_scenario(replaced(good, "orbit_filter_sections: 2", "orbit_filter_sections: 5"),
                     "bad.yaml", over),
      Contains("orbit_filter_sections") && Contains("1 ... 4"));
}

TEST_CASE("rub yaml: a preset with overrides, and the analysis finds the rub contact",
          "[rotor][rub][yaml]") {
  const std::string text = R"(options: {dt: 1.0e-4, t_end: 0.01}
rub_scenario:
  case: rig12_600rpm_hammer_uncontrolled
  t_load: 0.005
  ring: {support: fixed}
  contact: {mu: 0.3, edge_planes: true}
)";
  const Model m = parse_scenario(text, "preset.yaml");
  CHECK(m.find_body("ring") < 0);  // fixed ring: a ground frame
  REQUIRE(m.contacts.size() == 3);  // mid-plane and the two edge planes
  CHECK(m.contacts[0].mu == 0.3);
  CHECK(m.find_frame("ring/edge-") >= 0);
  CHECK(m.loads.size() == 1);
  CHECK(m.loads[0].shape.t0 == 0.005);
  const Data md = make_data(m);
  const rotor::RubStateObserver::State* rub = rotor::find_rub_state(m, md);
  REQUIRE(rub != nullptr);
  CHECK(rub->recipe.contacts.size() == 3);
  CHECK(rub->recipe.delta0 == Approx(0.3e-3));
  CHECK(rub->recipe.disk_frame == m.contacts[0].frame1);
}

TEST_CASE("rub yaml: bad input gives one line with the place and the quantity",
          "[rotor][rub][yaml][errors]") {
  const std::string good = R"(options: {dt: 1.0e-4, t_end: 0.01}
rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 500}
  ring: {support: mounted, k: 1.6e7}
  contact: {law: set-valued, mu: 0.5}
  excitations:
    - {name: exciter, kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 50}
)";
  REQUIRE_NOTHROW(parse_scenario(good, "bad.yaml"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "k: 1.6e7", "kk: 1.6e7"), "bad.yaml"),
                    StartsWith("bad.yaml:5:28: rub_scenario: ring: unknown key 'kk'") &&
                        Contains("did you mean 'k'?"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "k: 1.6e7", "k: -1"), "bad.yaml"),
                    StartsWith("bad.yaml:5:31: rub_scenario: ring: k [N/m]: must be > 0 N/m"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, ", force: 50", ""), "bad.yaml"),
                    StartsWith("bad.yaml:8:7: rub_scenario: excitations[0] 'exciter': missing "
                               "required key 'force [N]'"));
  CHECK_THROWS_WITH(
      parse_scenario(replaced(good, "at: magnetic-bearing-disk", "at: big-disc"), "bad.yaml"),
      StartsWith("bad.yaml:8:51: rub_scenario: excitations[0] 'exciter': at: expected one of "
                 "magnetic-bearing-disk, auxiliary-bearing-disk, big-disk, got 'big-disc'") &&
          Contains("did you mean 'big-disk'?"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "mu: 0.5", "mu: 0.5, e: 0.1, c_c: 1e9"),
                                   "bad.yaml"),
                    StartsWith("bad.yaml:6:47: rub_scenario: contact: unknown key 'c_c' for a "
                               "set-valued rub contact"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "rig: 12mm", "case: rig12_500rpm"), "bad.yaml"),
                    StartsWith("bad.yaml:3:9: rub_scenario: case: expected one of "
                               "rig12_500rpm_uncontrolled"));
  // The rotor reduction: modes >= 1, known keys, and no excitation on a node it removes.
  const std::string reduced = replaced(good, "  excitations:", "  reduction: {bending_modes: 12}\n  excitations:");
  REQUIRE_NOTHROW(parse_scenario(reduced, "bad.yaml"));
  CHECK_THROWS_WITH(parse_scenario(replaced(reduced, "bending_modes: 12", "bending_modes: 0"), "bad.yaml"),
                    StartsWith("bad.yaml:7:30: rub_scenario: reduction: bending_modes: must be >= 1"));
  CHECK_THROWS_WITH(parse_scenario(replaced(reduced, "bending_modes: 12", "modes: 12"), "bad.yaml"),
                    StartsWith("bad.yaml:7:15: rub_scenario: reduction: unknown key 'modes'"));
  CHECK_THROWS_WITH(parse_scenario(replaced(reduced, "bending_modes: 12", "method: none, bending_modes: 12"),
                                   "bad.yaml"),
                    Contains("method: none takes no bending_modes"));
  // Spin-locked loads act through the rows of T (interior nodes too); a pulse needs a node frame.
  REQUIRE_NOTHROW(parse_scenario(replaced(reduced, "at: magnetic-bearing-disk", "at: big-disk"), "bad.yaml"));
  CHECK_THROWS_WITH(parse_scenario(replaced(reduced, "kind: synchronous-load, at: magnetic-bearing-disk, t0: 1.0, force: 50",
                                            "kind: pulse, at: big-disk, t0: 1.0, force: [500, 0], T: 2.0e-3"),
                                   "bad.yaml"),
                    Contains("rub_scenario") && Contains("node"));
  CHECK_THROWS_WITH(
      parse_scenario(replaced(good, "rub_scenario:", "rotor: {rig: 12mm}\nrub_scenario:"),
                     "bad.yaml"),
      Contains("either a `rotor` or a `rub_scenario`"));
}

TEST_CASE("rub yaml: the rub state of a hammer run in HDF5 is the classification, backward "
          "whirl [T 4.2.5]", "[rotor][rub][yaml][hdf5]") {
  const std::string path = kExamples + "rig12_600rpm_hammer_uncontrolled.yaml";
  ScenarioOverrides over;
  over.t_end = 0.45;  // 4 revolutions after the hammer at 0.05 s
  const Model model = parse_scenario(with_t0(slurp(path), "0.05"), path, over);
  const std::string h5 = output_file("hammer.h5");
  Data data = make_data(model);
  REQUIRE(rotor::find_rub_state(model, data) != nullptr);
  RunOptions run;
  run.output_path = h5;
  simulate(model, data, run);
  const std::string summary = run_rub_summary(model, data);
  CHECK_THAT(summary, Contains("final backward whirl"));
  const rotor::RubClassification c = rotor::find_rub_state(model, data)->classifier->result();
  REQUIRE(c.revolutions.size() == 4);

  const Eigen::MatrixXd states = read_series(h5, "observers/rub_state");
  const std::vector<std::string> labels = read_column_labels(h5, "observers/rub_state");
  REQUIRE(labels.size() == 9);
  CHECK(labels[0] == "time");
  CHECK(labels[2] == "state [-]");
  const std::vector<std::string> names =
      read_string_array_attribute(h5, "observers/rub_state", "State Names");
  REQUIRE(states.rows() == 4);
  for (int j = 0; j < 4; ++j) {
    const rotor::RevolutionStats& r = c.revolutions[static_cast<size_t>(j)];
    CHECK(states(j, 0) == r.t_begin);
    CHECK(states(j, 1) == r.t_end);
    CHECK(states(j, 2) == static_cast<double>(r.state));
    CHECK(states(j, 5) == r.whirl_ratio);
    CHECK(states(j, 6) == r.peak_force);
  }
  CHECK(names[static_cast<size_t>(states(3, 2))] == "backward whirl");
  CHECK(states(3, 3) > 0.95);   // contact fraction
  CHECK(states(3, 5) < -10.0);  // whirl against the spin

  // The phase of the rotor centre: wrapped into (-pi, pi], unwrapped falling by r_w turns.
  const Eigen::MatrixXd phase = read_series(h5, "observers/rotor_phase");
  REQUIRE(phase.rows() ==
          static_cast<Eigen::Index>(rotor::find_rub_state(model, data)->samples));
  CHECK(phase.col(3).maxCoeff() <= 3.14159265358979323846);
  CHECK(phase.col(3).minCoeff() > -3.14159265358979323846);
  const rotor::RevolutionStats& last = c.revolutions.back();
  const double dpsi = phase(last.end_sample, 4) - phase(last.first_sample, 4);
  const double dgamma = phase(last.end_sample, 5) - phase(last.first_sample, 5);
  CHECK(dgamma == Approx(2.0 * 3.14159265358979323846).epsilon(1e-3));
  CHECK(dpsi / dgamma == Approx(last.whirl_ratio).epsilon(1e-12));
  // The run's own series are still there.
  CHECK(read_series(h5, "links/rub").rows() == phase.rows());
}

TEST_CASE("rub scenarios: the rig's force elements name their frames, so the step skips the unread "
          "node frames with the same trajectory", "[rotor][rub][frames]") {
  // Hammer case: full FE rotor (a frame on each of its nodes), drive coupling, spin-locked forces.
  rotor::RubScenarioOptions so;
  so.t_load = 0.005;
  so.t_end = 0.03;
  const rotor::RubScenario sc = rotor::make_rub_scenario(rotor::RubScenarioKind::kRig12HammerImpact600rpm, so);
  const Model& lean = sc.rig.model;
  int on_bodies = 0;
  for (const Frame& f : lean.frames) on_bodies += f.body >= 0 ? 1 : 0;
  INFO("step frames " << lean.step_frames.size() << " of " << on_bodies << " on bodies");
  CHECK(static_cast<int>(lean.step_frames.size()) < on_bodies / 2);
  auto has = [&](int frame) {
    return std::find(lean.step_frames.begin(), lean.step_frames.end(), frame) != lean.step_frames.end();
  };
  CHECK(has(sc.recipe.disk_frame));  // the rub contact's node
  // The same model with every frame evaluated: the same bits.
  Model full = lean;
  full.step_frames.clear();
  for (int f = 0; f < static_cast<int>(full.frames.size()); ++f)
    if (full.frames[static_cast<size_t>(f)].body >= 0) full.step_frames.push_back(f);
  Data a = make_data(lean), b = make_data(full);
  bool touched = false;
  while (a.t < so.t_end - 1e-12) {
    step(lean, a);
    step(full, b);
    touched = touched || a.active[static_cast<size_t>(sc.rig.contact)];
  }
  CHECK(touched);
  CHECK((a.q - b.q).lpNorm<Eigen::Infinity>() == 0.0);
  CHECK((a.u - b.u).lpNorm<Eigen::Infinity>() == 0.0);
}

TEST_CASE("rub yaml: the active bearing's keys reach the cascade, bad values name the key",
          "[rotor][rub][yaml][errors]") {
  const std::string good = R"(options: {dt: 2.0e-5, t_end: 0.01}
rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 500}
  ring: {clearance: 0.3e-3}
  contact: {law: set-valued, mu: 0.5}
  active_bearing:
    law: feedback-linearisation
    r_limit: 0.12e-3
    target_rate_min: -10
    target_rate_max: 100
    disturbance_feedforward: true
    current_compensation: false
    model_error: {mass: 0.2, gain: -0.1}
    poles: {a: -200, b: 40}
    contact_poles: {a: -305, b: 295, real: true}
)";
  const Model m = parse_scenario(good, "bad.yaml");
  REQUIRE(m.controllers.size() == 1);
  const auto* cascade =
      dynamic_cast<const control::CascadeController*>(m.controllers[0].controller.get());
  REQUIRE(cascade != nullptr);
  const control::CascadeOptions& o = cascade->options();
  CHECK(o.trajectory.r_limit == 0.12e-3);
  CHECK(o.trajectory.target_rate_min == -10.0);
  CHECK(o.trajectory.target_rate_max == 100.0);
  CHECK(o.disturbance_feedforward);
  CHECK(!o.current_compensation);  // i = F / k_i,lin
  for (const control::PolePair& p : o.poles) CHECK((p.a == -200.0 && p.b == 40.0 && !p.real));
  CHECK(o.contact_gains);
  for (const control::PolePair& p : o.contact_poles)
    CHECK((p.a == -305.0 && p.b == 295.0 && p.real));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "b: 295", "b: 400"), "bad.yaml"),
                    Contains("contact_poles") && Contains("a + b < 0"));
  // model_error: the controller's M and k_i,lin against the plant's own linkage model
  const Model nominal = parse_scenario(
      replaced(replaced(good, "    model_error: {mass: 0.2, gain: -0.1}\n", ""),
               "    current_compensation: false\n", ""),
      "bad.yaml");
  const auto& o0 =
      dynamic_cast<const control::CascadeController&>(*nominal.controllers[0].controller).options();
  CHECK(o0.current_compensation);  // the default: the [T 2.79] surface
  CHECK(o.model.M.isApprox(1.2 * o0.model.M));
  CHECK(o.model.k_i_lin == Approx(0.9 * o0.model.k_i_lin));
  CHECK(o.model.C.isApprox(o0.model.C));

  // the linkage's masses: plant body and controller model from the same parameters
  const Model heavy = parse_scenario(
      replaced(good, "    law: feedback-linearisation\n",
               "    law: feedback-linearisation\n    m_AuxB: 2.4\n    m_ActT: 1.0\n"),
      "bad.yaml");
  const auto body_mass = [](const Model& model, const std::string& name) {
    for (const Body& b : model.bodies)
      if (b.name == name) return b.m;
    return -1.0;
  };
  CHECK(body_mass(heavy, "active_bearing/ring") == 2.4);
  CHECK(body_mass(heavy, "active_bearing/armature60") == 1.0);
  CHECK(body_mass(m, "active_bearing/ring") == 1.2);
  const auto& oh =
      dynamic_cast<const control::CascadeController&>(*heavy.controllers[0].controller).options();
  // (BM1) of the heavier linkage, with the same relative model error 1.2: about 1.4 kg more on
  // each actuator's diagonal (1.2 kg of ring through J, 0.2 kg of armature)
  CHECK(oh.model.M(0, 0) > o.model.M(0, 0) + 1.2 * 0.5);
  CHECK(oh.model.M(1, 1) > o.model.M(1, 1) + 1.2 * 0.5);
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "    law: feedback-linearisation\n",
                                            "    law: feedback-linearisation\n    m_AuxB: 0\n"),
                                   "bad.yaml"),
                    Contains("m_AuxB [kg]") && Contains("must be > 0"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "mass: 0.2", "mass: -1.5"), "bad.yaml"),
                    Contains("model_error") && Contains("mass") && Contains("> -1"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "a: -200", "a: 200"), "bad.yaml"),
                    Contains("poles") && Contains("a [1/s]") && Contains("must be < 0"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "mass: 0.2", "masses: 0.2"), "bad.yaml"),
                    Contains("unknown key 'masses'"));
  CHECK_THROWS_WITH(parse_scenario(replaced(good, "target_rate_min: -10", "target_rate_min: 5"),
                                   "bad.yaml"),
                    Contains("target_rate_min [rad/s]") && Contains("must be <= 0"));
  CHECK_THROWS_WITH(
      parse_scenario(replaced(good, "law: feedback-linearisation", "law: pid"), "bad.yaml"),
      Contains("disturbance_feedforward") && Contains("feedback linearisation"));
}

TEST_CASE("rub yaml: the active bearing's ring takes the scenario's contact law",
          "[rotor][rub][yaml][errors]") {
  // Before session 7 the controlled scenario built a set-valued rub whatever `contact: law` said.
  const std::string hc = R"(options: {dt: 1.0e-5, t_end: 0.01}
rub_scenario:
  rig: 12mm
  speed: {unit: rpm, kind: constant, a: 500}
  ring: {clearance: 0.3e-3}
  contact: {law: hunt-crossley, friction: planar, mu: 0.3, c_c: 2.0e9, alpha: 0.5, v_eps: 2.0e-3,
            slip: spin}
  active_bearing: {law: feedback-linearisation}
)";
  const Model m = parse_scenario(hc, "hc.yaml");
  for (const Contact& c : m.contacts) CHECK(c.name != "rub");  // no set-valued rub beside it
  const HuntCrossleyContact* rub = find_hunt_crossley_contact(m, "rub");
  REQUIRE(rub != nullptr);
  const HuntCrossleyParameters& p = rub->parameters();
  CHECK(p.c_c == 2.0e9);
  CHECK(p.alpha == 0.5);
  CHECK(p.mu == 0.3);
  CHECK(p.v_eps == 2.0e-3);
  CHECK(p.slip == FrictionSlip::kSpin);
  const int ring_body = m.frames[static_cast<size_t>(p.frame2)].body;
  REQUIRE(ring_body >= 0);
  CHECK(m.bodies[static_cast<size_t>(ring_body)].name == "active_bearing/ring");
  // (H3) by default
  const Model points = parse_scenario(replaced(hc, "\n            slip: spin}", "}"), "hc.yaml");
  CHECK(find_hunt_crossley_contact(points, "rub")->parameters().slip ==
        FrictionSlip::kContactPoints);
  CHECK_THROWS_WITH(parse_scenario(replaced(hc, "slip: spin", "slip: whirl"), "hc.yaml"),
                    Contains("slip") && Contains("contact-points, spin"));
  CHECK_THROWS_WITH(
      parse_scenario(replaced(hc, "contact: {law: hunt-crossley, friction: planar, mu: 0.3, c_c: "
                                  "2.0e9, alpha: 0.5, v_eps: 2.0e-3,\n            slip: spin}",
                              "contact: {law: set-valued, mu: 0.3, slip: spin}"),
                     "hc.yaml"),
      Contains("unknown key 'slip'"));
  CHECK_THROWS_WITH(parse_scenario(replaced(hc, "slip: spin}", "slip: spin, edge_planes: true}"),
                                   "hc.yaml"),
                    Contains("edge_planes") && Contains("active bearing"));
}

TEST_CASE("rub yaml: the controlled 500 rpm rub under [T]'s contact model settles at the "
          "set-valued force", "[rotor][rub][yaml][controlled]") {
  // examples/rig12_500rpm_controlled.yaml as it is (Signorini-Coulomb, dt 1e-4) and with the
  // thesis' SIMULINK contact [T 2.74-2.77]: Hunt-Crossley c_c = 1e10 N/m^1.5, alpha = 5 s/m, at
  // dt 1e-5, friction on (H3) or on [T 2.75]'s rotation-only slip (H3a). Two contact laws, one
  // steady state: synchronous full annular rub held by the cascade at f_perm plus its yield,
  // the same mean force (18.55 N set-valued, 18.37 N Hunt-Crossley: the contact's compliance),
  // and (H3) = (H3a) there, as the synchronous whirl leaves only the spin in the slip.
  const std::string path = kExamples + "rig12_500rpm_controlled.yaml";
  auto last_revolution = [&](const std::string& text) {
    const Model model = parse_scenario(text, path);
    Data data = make_data(model);
    REQUIRE(rotor::find_rub_state(model, data) != nullptr);
    simulate(model, data, RunOptions{});
    const rotor::RubClassification c = rotor::find_rub_state(model, data)->classifier->result();
    REQUIRE(!c.revolutions.empty());
    return c.revolutions.back();
  };
  const std::string set_valued = slurp(path);
  auto hunt_crossley = [&](const std::string& slip) {
    std::string text = replaced(set_valued, "    law: set-valued\n", "    law: hunt-crossley\n");
    text = replaced(text, "    e: 0.0\n",
                    "    c_c: 1.0e10\n    alpha: 5.0\n    slip: " + slip + "\n");
    return replaced(text, "dt: 1.0e-4", "dt: 1.0e-5");
  };
  const rotor::RevolutionStats sv = last_revolution(set_valued);
  const rotor::RevolutionStats spin = last_revolution(hunt_crossley("spin"));
  const rotor::RevolutionStats points = last_revolution(hunt_crossley("contact-points"));
  INFO("last revolution mean force: set-valued " << sv.mean_force << " N, Hunt-Crossley (H3a) "
                                                 << spin.mean_force << " N, (H3) "
                                                 << points.mean_force << " N");
  for (const rotor::RevolutionStats* r : {&sv, &spin, &points}) {
    CHECK(r->state == rotor::RubState::kFullAnnularRub);
    CHECK(r->contact_fraction == 1.0);
    CHECK(r->whirl_ratio == Approx(1.0).margin(0.01));
  }
  CHECK(spin.mean_force == Approx(sv.mean_force).epsilon(0.03));
  CHECK(spin.peak_force == Approx(sv.peak_force).epsilon(0.03));
  CHECK(points.mean_force == Approx(spin.mean_force).epsilon(1e-3));
}

TEST_CASE("rub yaml: the 40 mm controlled example at 2233 rpm ends in synchronous full annular "
          "rub, above [T 4.1.1]'s 20-120 N (a known deviation), regression values",
          "[rotor][rub][yaml][controlled]") {
  // examples/rig40_2233rpm_controlled.yaml (1.6 s): the cascade on the orbit's 1x component
  // (C26) with the compliant contact loop (C9a), real poles -10 and -1000 1/s, as it is
  // (exciter phase 0) and at 1.0 and 3.0 rad. [T 4.1.1]: synchronous full annular rub at
  // "between 20 N and 120 N". The rub state is [T]'s; the force is not (docs/validation.md):
  // the bounds below are regression values around today's figures, not [T]'s, and the last
  // check fails if the model ever reaches [T]'s band, so that a change either way is seen.
  const std::string path = kExamples + "rig40_2233rpm_controlled.yaml";
  for (const std::string phase : {"0", "1.0", "3.0"}) {
    INFO("exciter phase " << phase << " rad");
    const Model model = parse_scenario(replaced(slurp(path), "order: 1, phase: 0, ramp: 0}",
                                                "order: 1, phase: " + phase + ", ramp: 0}"),
                                       path);
    Data data = make_data(model);
    REQUIRE(rotor::find_rub_state(model, data) != nullptr);
    simulate(model, data, RunOptions{});
    const rotor::RubClassification c = rotor::find_rub_state(model, data)->classifier->result();
    REQUIRE(c.revolutions.size() >= 20);
    int full = 0;
    for (const rotor::RevolutionStats& r : c.revolutions)
      if (r.state == rotor::RubState::kFullAnnularRub) ++full;
    INFO("revolutions " << c.revolutions.size() << ", full annular rub " << full);
    CHECK(full >= 16);  // regression: measured 18, 19, 20 of the revolutions
    const rotor::RevolutionStats& last = c.revolutions.back();
    CHECK(last.state == rotor::RubState::kFullAnnularRub);  // [T 4.1.1]'s state
    CHECK(last.contact_fraction == 1.0);
    CHECK(last.whirl_ratio == Approx(1.0).margin(0.05));
    // regression: measured 295, 347, 304 N (the uncontrolled twin's last revolution: 463 N)
    CHECK(last.peak_force < 400.0);
    CHECK(last.peak_force > 120.0);  // known deviation: above [T 4.1.1]'s 20-120 N
    const auto& cascade =
        dynamic_cast<const control::CascadeController&>(*model.controllers[0].controller);
    const auto& st = static_cast<const control::CascadeState&>(*data.controllers[0].state);
    CHECK(cascade.options().contact_gains);
    CHECK(st.trajectory.activations == 1);
  }
}

TEST_CASE("rub yaml: the controlled 11 Hz pulse locks into rolling backward whirl, not [T 2.6.2]'s "
          "synchronous full annular rub under 40 N (a known deviation)",
          "[rotor][rub][yaml][controlled]") {
  // examples/rig12_11Hz_pulse_controlled.yaml (1.6 s). [T 2.6.2, Figs. 2.23, 2.24]: controlled,
  // "synchronous full annular rub", "under 40 N - after the first impact". rubsim
  // (docs/validation.md): within 30 ms of the first impact the rotor rolls on the light linkage
  // ring, r_w = -R / delta_0 (rolling without slip), at 16.0 kN mean in the last revolution. The
  // checks fail if the model ever reaches [T]'s regime or force, or leaves today's figures.
  const std::string path = kExamples + "rig12_11Hz_pulse_controlled.yaml";
  const Model model = parse_scenario(slurp(path), path);
  Data data = make_data(model);
  REQUIRE(rotor::find_rub_state(model, data) != nullptr);
  simulate(model, data, RunOptions{});
  const rotor::RubClassification c = rotor::find_rub_state(model, data)->classifier->result();
  REQUIRE(!c.revolutions.empty());
  const rotor::RevolutionStats& last = c.revolutions.back();
  CAPTURE(last.whirl_ratio, last.mean_force, last.peak_force);
  // Rolling: the whirl ratio of a disk rolling in the ring, -R / delta_0 (measured -133).
  int rub_contact = -1;
  for (size_t k = 0; k < model.contacts.size(); ++k)
    if (model.contacts[k].name == "rub") rub_contact = static_cast<int>(k);
  REQUIRE(rub_contact >= 0);
  const Contact& contact = model.contacts[static_cast<size_t>(rub_contact)];
  const double rolling = -contact.radius1 / (contact.radius2 - contact.radius1);
  CHECK(last.state == rotor::RubState::kBackwardWhirl);  // [T]: full annular rub
  CHECK(last.whirl_ratio == Approx(rolling).epsilon(0.05));
  CHECK(last.mean_force > 40.0);  // [T]: under 40 N
  // regression: measured 16.0 kN mean (18.1 kN peak) in the last revolution, r_w -132.8
  CHECK(last.mean_force == Approx(16.0e3).epsilon(0.25));
}

TEST_CASE("rub yaml: at the model's 3x-critical speed the 40 mm rig is held at [T 4.1.1]'s force",
          "[rotor][rub][yaml][controlled]") {
  // examples/studies/rig40_resonance_{un,}controlled.yaml (1.6 s each): the drive's 3rd order on
  // the first mode, as [T 3.1.2] has it at 2230-2240 rpm. Uncontrolled: partial rub with
  // impacts of [T]'s size; controlled ([T Table 2.4]'s poles, the 1x filter (C26)): permanent
  // contact detunes the resonance, synchronous full annular rub at "between 20 N and 120 N",
  // the deflection "below 0.16 mm".
  struct Result {
    rotor::RubClassification c;
    double late_deflection = 0.0, late_min_force = 1e30, late_max_force = 0.0;
    long activations = -1;
  };
  auto run = [](const std::string& name, const std::string& exciter_phase = "0") {
    const std::string path = kExamples + "studies/" + name;
    const Model model = parse_scenario(
        replaced(slurp(path), "order: 1, phase: 0, ramp: 0}",
                 "order: 1, phase: " + exciter_phase + ", ramp: 0}"),
        path);
    const int disk = model.find_frame("rotor/node15");
    REQUIRE(disk >= 0);
    int rub_contact = -1;
    for (size_t k = 0; k < model.contacts.size(); ++k)
      if (model.contacts[k].name == "rub") rub_contact = static_cast<int>(k);
    REQUIRE(rub_contact >= 0);
    Result r;
    Data data = make_data(model);
    RunOptions o;
    o.observer = [&](const Model& m, const Data& d) {
      if (d.t < 1.3) return;  // the last 0.3 s
      const Eigen::Vector3d p = d.frames[static_cast<size_t>(disk)].r;
      r.late_deflection = std::max(r.late_deflection, std::hypot(p.x(), p.y()));
      const double la = average_force(m, d, m.contact_row[static_cast<size_t>(rub_contact)]);
      r.late_min_force = std::min(r.late_min_force, la);
      r.late_max_force = std::max(r.late_max_force, la);
    };
    simulate(model, data, o);
    r.c = rotor::find_rub_state(model, data)->classifier->result();
    if (!model.controllers.empty())
      r.activations =
          static_cast<const control::CascadeState&>(*data.controllers[0].state).trajectory.activations;
    return r;
  };
  const Result u = run("rig40_resonance_uncontrolled.yaml");
  const Result c = run("rig40_resonance_controlled.yaml");
  const rotor::RubSummary su = rotor::summarize(u.c.revolutions);
  INFO("uncontrolled peak " << su.peak_force << " N; controlled last 0.3 s " << c.late_min_force
                            << " - " << c.late_max_force << " N, deflection "
                            << c.late_deflection * 1e3 << " mm");
  CHECK(u.c.revolutions.back().state == rotor::RubState::kPartialRub);
  CHECK(su.peak_force > 400.0);  // 517 N ([T]: up to 600 N)
  const rotor::RevolutionStats& last = c.c.revolutions.back();
  CHECK(last.state == rotor::RubState::kFullAnnularRub);
  CHECK(last.contact_fraction == 1.0);
  CHECK(c.activations == 1);
  CHECK(c.late_min_force > 10.0);    // 23 N: the contact is never lost
  CHECK(c.late_max_force < 120.0);   // 56 N ([T]: 20-120 N)
  CHECK(c.late_deflection > 0.05e-3);  // the rotor is deflected: the 1x of the 500 N load
  CHECK(c.late_deflection < 0.16e-3);  // 0.099 mm ([T]: below 0.16 mm)
  // The same at an exciter phase where rig40_2233rpm_controlled.yaml ended in partial rub with
  // the contact loop it had until session 7.
  const Result c3 = run("rig40_resonance_controlled.yaml", "3.0");
  CHECK(c3.c.revolutions.back().state == rotor::RubState::kFullAnnularRub);
  CHECK(c3.late_min_force > 10.0);
  CHECK(c3.late_max_force < 120.0);   // 58 N
  CHECK(c3.late_deflection < 0.16e-3);
}
