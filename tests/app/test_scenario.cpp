// The scenario reader (app/scenario.h) and the `rubsim` program (app/main.cpp):
//   - a scenario read from YAML gives the same Model, step for step, as the one built in C++;
//   - every kind of bad input gives one line naming the file, line and column, the element, the
//     key and the quantity;
//   - the bouncing-ball example reproduces its first apex e^2 h0;
//   - `rubsim run` exits with 0 / 1 (bad input) / 2 (solver failure) and stores the scenario text
//     in the HDF5 root attribute `rubsim model`.
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/scenario.h"
#include "app/sweep.h"
#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"
#include "engine/step.h"
#include "tests/support/models.h"
#include "tests/support/files.h"
#include "tests/support/tolerances.h"

using namespace rubsim;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

const std::string kExamples = std::string(RUBSIM_SOURCE_DIR) + "/examples/";

using test::slurp;

/// A fresh file path in the test's output folder.
std::string output_file(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(RUBSIM_TEST_OUTPUT_DIR) / "app_test_output";
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::filesystem::remove(p);
  return p.string();
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// Runs the rubsim executable with `args`; returns its exit status, stderr in `err`.
int rubsim_exit(const std::string& args, std::string* err = nullptr, std::string* out = nullptr) {
  const std::string err_file = output_file("stderr.txt"), out_file = output_file("stdout.txt");
  const std::string cmd = std::string("\"") + RUBSIM_EXE + "\" " + args + " > \"" + out_file +
                          "\" 2> \"" + err_file + "\"";
  const int status = std::system(cmd.c_str());
  if (err) *err = slurp(err_file);
  if (out) *out = slurp(out_file);
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

/// x with 17 significant digits: reads back as the same double.
std::string exact(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

Model parse(const std::string& text) { return parse_scenario(text, "bad.yaml"); }

double max_diff(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  REQUIRE(a.size() == b.size());
  return a.size() == 0 ? 0.0 : (a - b).cwiseAbs().maxCoeff();
}

/// Same bodies, frames, elements and options; then identical states over `steps` steps.
void require_same_model(const Model& yaml, const Model& cpp, int steps) {
  REQUIRE(yaml.bodies.size() == cpp.bodies.size());
  for (size_t i = 0; i < cpp.bodies.size(); ++i) {
    CAPTURE(cpp.bodies[i].name);
    CHECK(yaml.bodies[i].name == cpp.bodies[i].name);
    CHECK(yaml.bodies[i].kind == cpp.bodies[i].kind);
    CHECK(yaml.bodies[i].m == cpp.bodies[i].m);
    CHECK(yaml.bodies[i].I == cpp.bodies[i].I);
    CHECK(yaml.bodies[i].q0 == cpp.bodies[i].q0);
    CHECK(yaml.bodies[i].u0 == cpp.bodies[i].u0);
    CHECK(yaml.bodies[i].gravity == cpp.bodies[i].gravity);
  }
  for (const Frame& f : cpp.frames) {
    CAPTURE(f.name);
    const int i = yaml.find_frame(f.name);
    REQUIRE(i >= 0);
    const Frame& g = yaml.frames[static_cast<size_t>(i)];
    const std::string body_cpp =
        f.body < 0 ? "ground" : cpp.bodies[static_cast<size_t>(f.body)].name;
    const std::string body_yaml =
        g.body < 0 ? "ground" : yaml.bodies[static_cast<size_t>(g.body)].name;
    CHECK(body_yaml == body_cpp);
    CHECK(g.r == f.r);
    CHECK(g.R == f.R);
  }
  REQUIRE(yaml.springs.size() == cpp.springs.size());
  REQUIRE(yaml.loads.size() == cpp.loads.size());
  REQUIRE(yaml.joints.size() == cpp.joints.size());
  REQUIRE(yaml.contacts.size() == cpp.contacts.size());
  for (size_t i = 0; i < cpp.contacts.size(); ++i) {
    const Contact &a = yaml.contacts[i], &b = cpp.contacts[i];
    CAPTURE(b.name);
    CHECK(a.name == b.name);
    CHECK(a.kind == b.kind);
    CHECK(a.friction == b.friction);
    CHECK(a.mu == b.mu);
    CHECK(a.e == b.e);
    CHECK(a.radius1 == b.radius1);
    CHECK(a.radius2 == b.radius2);
    CHECK(a.normal == b.normal);
    CHECK(yaml.frames[static_cast<size_t>(a.frame1)].name ==
          cpp.frames[static_cast<size_t>(b.frame1)].name);
    CHECK(yaml.frames[static_cast<size_t>(a.frame2)].name ==
          cpp.frames[static_cast<size_t>(b.frame2)].name);
  }
  for (size_t i = 0; i < cpp.joints.size(); ++i) {
    CHECK(yaml.joints[i].kind == cpp.joints[i].kind);
    CHECK(yaml.joints[i].d_viscous == cpp.joints[i].d_viscous);
  }
  CHECK(yaml.options.dt == cpp.options.dt);
  CHECK(yaml.options.t_end == cpp.options.t_end);
  CHECK(yaml.options.gravity == cpp.options.gravity);
  CHECK(yaml.options.output_interval == cpp.options.output_interval);
  CHECK(yaml.nq == cpp.nq);
  CHECK(yaml.nu == cpp.nu);
  CHECK(yaml.n_rows == cpp.n_rows);

  Data a = make_data(yaml), b = make_data(cpp);
  for (int k = 0; k < steps; ++k) {
    step(yaml, a);
    step(cpp, b);
  }
  CHECK(a.t == b.t);
  CHECK(max_diff(a.q, b.q) == 0.0);
  CHECK(max_diff(a.u, b.u) == 0.0);
  CHECK(max_diff(a.La, b.La) == 0.0);
}

// A model with every kind of element the reader knows (planar and spatial bodies, frames on
// ground and on bodies, a spring, loads of several shapes, a rotating load, a revolute joint,
// planar and spatial friction contacts, circle-in-circle and sphere-sphere contacts).
const char* const kEveryElement = R"(
options:
  dt: 1.0e-3
  t_end: 1.0
  gravity: [0, -9.81, 0]
  output_interval: 1.0e-2
  solver: {method: gauss-seidel, tol_La: 1.0e-12, tol_residual: 1.0e-12}
bodies:
  - {name: ball, type: planar, mass: 1.0, inertia: 0.004, position: [0.0, 0.3], angle: 0.1,
     velocity: [0.5, 0.0, 2.0]}
  - name: sphere
    type: spatial
    mass: 0.2
    inertia: [2.0e-4, 3.0e-4, 4.0e-4]
    position: [1.0, 0.06, 0.0]
    orientation: {axis: [0, 0, 2], angle: 0.2}
    velocity: [0.5, 0.0, 0.2]
    angular_velocity: [1.0, 2.0, 3.0]
  - {name: ring, type: planar, mass: 2.0, inertia: 0.02, position: [-1.0, 1.0], gravity: false}
  - {name: disk, type: planar, mass: 0.3, inertia: 2.4e-4, position: [-1.0, 0.99],
     velocity: [0.2, 0.0, 30.0]}
  - {name: arm, type: planar, mass: 0.5, inertia: 0.01, q0: [2.5, -0.5, 0.0]}
frames:
  - {name: mount, body: ground, position: [-1.0, 1.2]}
  - {name: slope, body: ground, orientation: -0.1}
  - {name: ball-rim, body: ball, position: [0.05, 0.0, 0.0]}
  - {name: arm-pivot, body: arm, position: [-0.5, 0.5]}
  - {name: pivot, body: ground, position: [2.0, 0.0]}
springs:
  - {name: mount-spring, frame1: mount, frame2: ring, k: 1.0e4, d: 10.0, l0: 0.2}
loads:
  - {name: push, frame: ball-rim, force: [2.0, 0.0, 0.0], torque: 0.1,
     shape: {kind: pulse, a: 1.0, t0: 0.01, T: 0.05}}
  - {name: spin, frame: sphere, force: [0.5, 0, 0], rotating: {speed: 50.0, phase: 0.3}}
  - {name: wave, frame: disk, force: [0, 1, 0], shape: {kind: sine, a: 0.5, frequency: 5.0, phase: 0.1}}
  - {name: measured, frame: arm, torque: [0, 0, 1], shape: {kind: table, t: [0, 0.5, 1], f: [0, 1, -1]}}
joints:
  - {name: hinge, type: revolute, frame1: arm-pivot, frame2: pivot, viscous: 0.01}
contacts:
  - {name: ball-slope, type: sphere-plane, frame1: ball, frame2: slope, radius1: 0.1,
     friction: planar, mu: 0.3, e: 0.5}
  - {name: sphere-ground, type: sphere-plane, frame1: sphere, frame2: ground, radius1: 0.05,
     normal: [0.05, 1.0, 0.0], friction: spatial, mu: 0.4, e: 0.3}
  - {name: disk-ring, type: circle-in-circle, frame1: disk, frame2: ring, radius1: 0.04,
     radius2: 0.05, friction: planar, mu: 0.2}
  - {name: ball-arm, type: sphere-sphere, frame1: ball, frame2: arm, radius1: 0.1, radius2: 0.2, e: 0.9}
)";

Model every_element_in_cpp() {
  using Vec3 = Eigen::Vector3d;
  ModelBuilder b;
  Options& o = b.options();
  o.dt = 1e-3;
  o.t_end = 1.0;
  o.output_interval = 1e-2;
  o.prox.tol_La = 1e-12;
  o.prox.tol_residual = 1e-12;
  b.set_gravity({0.0, -9.81, 0.0});
  b.add_planar_body("ball", 1.0, 0.004, {0.0, 0.3, 0.1}, {0.5, 0.0, 2.0});
  b.add_spatial_body("sphere", 0.2, Vec3(2e-4, 3e-4, 4e-4).asDiagonal(), {1.0, 0.06, 0.0},
                     Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Vec3::UnitZ())), {0.5, 0.0, 0.2},
                     {1.0, 2.0, 3.0});
  b.set_body_gravity(b.add_planar_body("ring", 2.0, 0.02, {-1.0, 1.0, 0.0}), false);
  b.add_planar_body("disk", 0.3, 2.4e-4, {-1.0, 0.99, 0.0}, {0.2, 0.0, 30.0});
  b.add_planar_body("arm", 0.5, 0.01, {2.5, -0.5, 0.0});
  const int ground = b.add_frame("ground", -1, Vec3::Zero());
  const int mount = b.add_frame("mount", -1, {-1.0, 1.2, 0.0});
  const int slope = b.add_frame("slope", -1, Vec3::Zero(),
                                Eigen::AngleAxisd(-0.1, Vec3::UnitZ()).toRotationMatrix());
  const int rim = b.add_frame("ball-rim", b.find_body("ball"), {0.05, 0.0, 0.0});
  const int arm_pivot = b.add_frame("arm-pivot", b.find_body("arm"), {-0.5, 0.5, 0.0});
  const int pivot = b.add_frame("pivot", -1, {2.0, 0.0, 0.0});
  SpringDamper s;
  s.name = "mount-spring";
  s.frame1 = mount;
  s.frame2 = b.find_frame("ring");
  s.k = 1e4;
  s.d = 10.0;
  s.l0 = 0.2;
  b.add_spring(s);
  ExternalLoad push;
  push.name = "push";
  push.frame = rim;
  push.F0 = {2.0, 0.0, 0.0};
  push.M0 = {0.0, 0.0, 0.1};
  push.shape.kind = TimeFunctionKind::kPulse;
  push.shape.t0 = 0.01;
  push.shape.T = 0.05;
  b.add_load(push);
  ExternalLoad spin;
  spin.name = "spin";
  spin.frame = b.find_frame("sphere");
  spin.F0 = {0.5, 0.0, 0.0};
  spin.rotating = true;
  spin.Omega_F = 50.0;
  spin.phase_F = 0.3;
  b.add_load(spin);
  ExternalLoad wave;
  wave.name = "wave";
  wave.frame = b.find_frame("disk");
  wave.F0 = {0.0, 1.0, 0.0};
  wave.shape.kind = TimeFunctionKind::kSine;
  wave.shape.a = 0.5;
  wave.shape.frequency = 5.0;
  wave.shape.phase = 0.1;
  b.add_load(wave);
  ExternalLoad measured;
  measured.name = "measured";
  measured.frame = b.find_frame("arm");
  measured.M0 = {0.0, 0.0, 1.0};
  measured.shape.kind = TimeFunctionKind::kTable;
  measured.shape.table_t = {0.0, 0.5, 1.0};
  measured.shape.table_f = {0.0, 1.0, -1.0};
  b.add_load(measured);
  Joint hinge;
  hinge.name = "hinge";
  hinge.kind = JointKind::kRevolutePlanar;
  hinge.frame1 = arm_pivot;
  hinge.frame2 = pivot;
  hinge.d_viscous = 0.01;
  b.add_joint(hinge);
  Contact c1;
  c1.name = "ball-slope";
  c1.frame1 = b.find_frame("ball");
  c1.frame2 = slope;
  c1.radius1 = 0.1;
  c1.friction = FrictionKind::kPlanar;
  c1.mu = 0.3;
  c1.e = 0.5;
  b.add_contact(c1);
  Contact c2;
  c2.name = "sphere-ground";
  c2.frame1 = b.find_frame("sphere");
  c2.frame2 = ground;
  c2.radius1 = 0.05;
  c2.normal = {0.05, 1.0, 0.0};
  c2.friction = FrictionKind::kSpatial;
  c2.mu = 0.4;
  c2.e = 0.3;
  b.add_contact(c2);
  Contact c3;
  c3.name = "disk-ring";
  c3.kind = ContactKind::kCircleInCircle;
  c3.frame1 = b.find_frame("disk");
  c3.frame2 = b.find_frame("ring");
  c3.radius1 = 0.04;
  c3.radius2 = 0.05;
  c3.friction = FrictionKind::kPlanar;
  c3.mu = 0.2;
  b.add_contact(c3);
  Contact c4;
  c4.name = "ball-arm";
  c4.kind = ContactKind::kSphereSphere;
  c4.frame1 = b.find_frame("ball");
  c4.frame2 = b.find_frame("arm");
  c4.radius1 = 0.1;
  c4.radius2 = 0.2;
  c4.e = 0.9;
  b.add_contact(c4);
  return b.build();
}

// A minimal valid scenario; the error cases below change one line of it.
const char* const kBall = R"(options:
  dt: 1.0e-4
  t_end: 0.1
bodies:
  - name: ball
    type: planar
    mass: 1.0
    inertia: 0.004
    position: [0.0, 1.1]
contacts:
  - name: floor
    type: sphere-plane
    frame1: ball
    frame2: ground
    radius1: 0.1
)";

/// kBall with the line holding `from` replaced by `to` (whole line, indentation included).
std::string ball_with(const std::string& from, const std::string& to) {
  std::string text = kBall;
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  return text;
}

}  // namespace

TEST_CASE("scenario: a YAML slider-crank is the C++ slider-crank, step for step",
          "[app][scenario]") {
  Options o;
  o.dt = 1e-4;
  o.t_end = 1.0;
  o.output_interval = 1e-3;
  const Model cpp = test::slider_crank(20.0, o);
  // examples/slider_crank.yaml with the separate guide frame of the C++ factory, and the three
  // numbers the factory computes (m r^2 / 12, m l^2 / 12, -r omega / l) written to 17 digits.
  std::string text = slurp(kExamples + "slider_crank.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
  };
  replace("frame1: ground,     frame2: slider}", "frame1: guide, frame2: slider}");
  replace("frames:\n", "frames:\n  - {name: guide, body: ground}\n");
  replace("8.33333333333e-4", exact(cpp.bodies[0].I(2, 2)));
  replace("0.01125", exact(cpp.bodies[1].I(2, 2)));
  replace("-6.66666666666667", exact(cpp.bodies[1].u0(2)));
  const Model yaml = parse_scenario(text, "slider_crank.yaml");
  require_same_model(yaml, cpp, 2000);
}

TEST_CASE("scenario: every element kind read from YAML equals the C++ model", "[app][scenario]") {
  const Model yaml = parse_scenario(kEveryElement, "every_element.yaml");
  const Model cpp = every_element_in_cpp();
  require_same_model(yaml, cpp, 500);
  CHECK(yaml.description == kEveryElement);
  CHECK(yaml.loads[0].M0 == Eigen::Vector3d(0.0, 0.0, 0.1));
  CHECK(yaml.loads[1].rotating);
  CHECK(yaml.loads[3].shape.table_f == std::vector<double>{0.0, 1.0, -1.0});
  CHECK(yaml.options.prox.tol_La == 1e-12);
}

TEST_CASE("scenario: defaults are the engine's, ground is the world frame", "[app][scenario]") {
  const Model m = parse(kBall);
  const Options defaults;
  CHECK(m.options.theta == defaults.theta);
  CHECK(m.options.explicit_forces_at == defaults.explicit_forces_at);
  CHECK(m.options.output_interval == defaults.output_interval);
  CHECK(m.options.prox.max_iterations == defaults.prox.max_iterations);
  CHECK(m.options.gravity == Eigen::Vector3d::Zero());
  const int ground = m.find_frame("ground");
  REQUIRE(ground >= 0);
  CHECK(m.frames[static_cast<size_t>(ground)].body == -1);
  CHECK(m.frames[static_cast<size_t>(ground)].r == Eigen::Vector3d::Zero());
  CHECK(m.contacts[0].normal == Eigen::Vector3d::UnitY());
  CHECK(m.contacts[0].friction == FrictionKind::kNone);
  const ScenarioOverrides over{0.05, 2e-4};
  const Model o = parse_scenario(kBall, "ball.yaml", over);
  CHECK(o.options.t_end == 0.05);
  CHECK(o.options.dt == 2e-4);
  CHECK(default_output_path("examples/bouncing_ball.yaml") == "bouncing_ball.h5");
  // the theta scheme's evaluation point of the explicit forces (docs/decisions/0004)
  const Model b =
      parse(ball_with("  t_end: 0.1", "  t_end: 0.1\n  explicit_forces_at: begin-of-step"));
  CHECK(b.options.explicit_forces_at == ExplicitForcesAt::kBeginOfStep);
  REQUIRE_THROWS_WITH(parse(ball_with("  t_end: 0.1", "  t_end: 0.1\n  explicit_forces_at: late")),
                      Contains("explicit_forces_at"));
}

TEST_CASE("scenario: the complete example of docs/scenario-format.md reads",
          "[app][scenario][docs]") {
  const std::string doc = slurp(std::string(RUBSIM_SOURCE_DIR) + "/docs/scenario-format.md");
  const std::string start = "## A complete example\n\n```yaml\n";
  const size_t begin = doc.find(start);
  REQUIRE(begin != std::string::npos);
  const size_t end = doc.find("```", begin + start.size());
  REQUIRE(end != std::string::npos);
  const Model m = parse_scenario(doc.substr(begin + start.size(), end - begin - start.size()),
                                 "scenario-format.md");
  CHECK(m.bodies.size() == 1);
  CHECK(m.springs.size() == 1);
  CHECK(m.loads.size() == 1);
  CHECK(m.joints.size() == 1);
  CHECK(m.contacts.size() == 1);
}

TEST_CASE("scenario: bad input gives one line with the place and the quantity",
          "[app][scenario][errors]") {
  // kBall lines: 5 "  - name: ball", 7 "    mass: 1.0", 9 "    position", 14 "    frame2: ground".
  SECTION("misspelt key") {
    REQUIRE_THROWS_WITH(parse(ball_with("    mass: 1.0", "    mas: 1.0")),
                        StartsWith("bad.yaml:7:5: bodies[0] 'ball': unknown key 'mas'") &&
                            Contains("did you mean 'mass'?") &&
                            Contains("allowed keys: name, type, mass"));
  }
  SECTION("missing required key") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("    mass: 1.0\n", "")),
        StartsWith("bad.yaml:5:5: bodies[0] 'ball': missing required key 'mass [kg]'"));
  }
  SECTION("wrong type") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("    mass: 1.0", "    mass: heavy")),
        StartsWith("bad.yaml:7:11: bodies[0] 'ball': mass [kg]: expected a number, got 'heavy'"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("[0.0, 1.1]", "[1.1]")),
        StartsWith("bad.yaml:9:15: bodies[0] 'ball': position [m]: expected 2 numbers, got 1"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("[0.0, 1.1]", "[0.0, up]")),
        StartsWith("bad.yaml:9:21: bodies[0] 'ball': position [m]: expected a number, got 'up'"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("  t_end: 0.1", "  t_end: [0.1]")),
        StartsWith("bad.yaml:3:10: options: t_end [s]: expected a number, got a list"));
  }
  SECTION("unknown frame") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("frame2: ground", "frame2: grund")),
        StartsWith("bad.yaml:14:13: contacts[0] 'floor': frame2: unknown frame 'grund'") &&
            Contains("did you mean 'ground'?") && Contains("ball, ground"));
  }
  SECTION("unknown choice") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("type: sphere-plane", "type: sphere-plain")),
        StartsWith("bad.yaml:12:11: contacts[0] 'floor': type: expected one of sphere-plane, "
                   "circle-in-circle, sphere-sphere, got 'sphere-plain'") &&
            Contains("did you mean 'sphere-plane'?"));
  }
  SECTION("negative mass: the builder's message, placed at the element") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("    mass: 1.0", "    mass: -1.0")),
        StartsWith("bad.yaml:5:5: planar body 'ball': mass must be > 0 kg, got -1 kg"));
  }
  SECTION("a step that does not divide the output interval") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("  dt: 1.0e-4", "  dt: 3.0e-4")),
        StartsWith("bad.yaml:2:3: options: output_interval [s]: 0.001 s is not an integer "
                   "multiple of the step dt = 0.0003 s"));
    REQUIRE_THROWS_WITH(parse(ball_with("  dt: 1.0e-4", "  dt: 1.0e-4\n  output_interval: 2.5e-4")),
                        StartsWith("bad.yaml:3:3: options: output_interval [s]: 0.00025 s"));
    REQUIRE_THROWS_WITH(
        parse_scenario(kBall, "bad.yaml", ScenarioOverrides{std::nullopt, 3e-4}),
        Contains("not an integer multiple") && Contains("dt = 0.0003 s from the command line"));
  }
  SECTION("an output interval longer than the run (it would write the initial row only)") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("  dt: 1.0e-4", "  dt: 1.0e-4\n  output_interval: 1.0e300")),
        StartsWith("bad.yaml:3:3: options: output_interval [s]: 1e+300 s is longer than the run, "
                   "t_end - t0 = "));
    REQUIRE_THROWS_WITH(parse_scenario(kBall, "bad.yaml", ScenarioOverrides{5e-4, std::nullopt}),
                        Contains("longer than the run") &&
                            Contains("t_end = 0.0005 s from the command line"));
  }
  SECTION("options the engine refuses, placed at the options section") {
    REQUIRE_THROWS_WITH(parse(ball_with("  t_end: 0.1", "  t_end: 0.1\n  theta: 0.3")),
                        StartsWith("bad.yaml:2:3: options: theta must be in [0.5, 1], got 0.3"));
  }
  SECTION("a missing file") {
    REQUIRE_THROWS_WITH(read_scenario("/nonexistent/scenario.yaml"),
                        Contains("cannot open scenario file '/nonexistent/scenario.yaml'"));
  }
  SECTION("YAML syntax") {
    REQUIRE_THROWS_WITH(parse(ball_with("[0.0, 1.1]", "[0.0, 1.1")),
                        StartsWith("bad.yaml:") && Contains("YAML syntax error"));
  }
  SECTION("repeated key, repeated name, unknown section, reserved name") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("    mass: 1.0", "    mass: 1.0\n    mass: 2.0")),
        StartsWith(
            "bad.yaml:8:5: bodies[0] 'ball': key 'mass' given twice (first at bad.yaml:7:5)"));
    REQUIRE_THROWS_WITH(
        parse(std::string(kBall) +
              "  - {name: floor, type: sphere-plane, frame1: ball, frame2: ground}\n"),
        StartsWith(
            "bad.yaml:16:12: contacts[1] 'floor': name: a contact named 'floor' exists already"));
    REQUIRE_THROWS_WITH(parse(ball_with("contacts:", "contact:")),
                        StartsWith("bad.yaml:10:1: scenario: unknown key 'contact'") &&
                            Contains("did you mean 'contacts'?"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("  - name: ball", "  - name: ground")),
        StartsWith("bad.yaml:5:11: bodies[0] 'ground': name: 'ground' is reserved"));
  }
  SECTION("element rules of the reader") {
    REQUIRE_THROWS_WITH(
        parse(ball_with("    radius1: 0.1", "    radius1: 0.1\n    mu: 0.3")),
        StartsWith(
            "bad.yaml:16:9: contacts[0] 'floor': mu [-]: has no effect with friction: none"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("    radius1: 0.1", "    radius1: 0.1\n    friction: planar")),
        StartsWith("bad.yaml:11:5: contacts[0] 'floor': missing required key 'mu [-]'"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("    radius1: 0.1", "    radius2: 0.1")),
        StartsWith("bad.yaml:15:5: contacts[0] 'floor': unknown key 'radius2' for a "
                   "sphere-plane contact"));
    REQUIRE_THROWS_WITH(
        parse(ball_with("    inertia: 0.004", "    inertia: [1, 2, 3]")),
        StartsWith(
            "bad.yaml:8:14: bodies[0] 'ball': inertia [kg m^2]: a planar body takes one number"));
    REQUIRE_THROWS_WITH(parse(std::string(kBall) + "frames:\n  - {name: f, body: bal}\n"),
                        StartsWith("bad.yaml:17:21: frames[0] 'f': body: unknown body 'bal'") &&
                            Contains("did you mean 'ball'?"));
    REQUIRE_THROWS_WITH(
        parse(std::string(kBall) +
              "frames:\n  - {name: f, body: ground, orientation: [1, 0, 0, 1]}\n"),
        StartsWith("bad.yaml:17:42: frames[0] 'f': orientation: the quaternion (w, x, y, z) must "
                   "have unit norm"));
    REQUIRE_THROWS_WITH(
        parse(std::string(kBall) + "loads:\n  - {name: p, frame: ball, force: [1, 0, 0],\n"
                                   "     shape: {kind: pulse, t0: 0.1, T: -0.5}}\n"),
        StartsWith("bad.yaml:18:13: loads[0] 'p': shape: time function 'pulse': duration T must be "
                   "> 0 s, got -0.5"));
    REQUIRE_THROWS_WITH(  // a pulse of no duration carries no impulse: refused, not silently nothing
        parse(std::string(kBall) + "loads:\n  - {name: p, frame: ball, force: [1, 0, 0],\n"
                                   "     shape: {kind: pulse, t0: 0.1, T: 0}}\n"),
        Contains("time function 'pulse': duration T must be > 0 s, got 0 s"));
    REQUIRE_THROWS_WITH(
        parse(std::string(kBall) + "loads:\n  - {name: p, frame: ball, force: [1, 0, 0],\n"
                                   "     shape: {kind: pulse, frequency: 3}}\n"),
        StartsWith("bad.yaml:18:27: loads[0] 'p': shape: unknown key 'frequency' for a pulse time "
                   "function"));
    REQUIRE_THROWS_WITH(parse("bodies: []\n"), Contains("model: no bodies"));
  }
  SECTION("every message is one line") {
    for (const std::string& text :
         {ball_with("    mass: 1.0", "    mas: 1.0"), ball_with("    mass: 1.0", "    mass: -1.0"),
          ball_with("[0.0, 1.1]", "[0.0, 1.1"), ball_with("frame2: ground", "frame2: grund")}) {
      try {
        parse(text);
        FAIL("no error");
      } catch (const ScenarioError& e) {
        CHECK(std::string(e.what()).find('\n') == std::string::npos);
      }
    }
  }
}

TEST_CASE("scenario: the bouncing-ball example reaches its first apex e^2 h0",
          "[app][scenario][physics]") {
  const std::string path = kExamples + "bouncing_ball.yaml";
  ScenarioOverrides over;
  over.t_end = 1.0;  // the first apex is at 0.81 s
  const Model model = read_scenario(path, over);
  REQUIRE(model.contacts.size() == 1);
  const Contact& c = model.contacts[0];
  const double R = c.radius1, e = c.e;
  const double h0 = model.bodies[0].q0(1) - R;  // the floor is the plane y = 0 of ground
  Data data = make_data(model);
  RunOptions run;
  run.output_path = output_file("bouncing_ball.h5");
  const RunSummary summary = simulate(model, data, run);
  CHECK(summary.steps == std::lround(1.0 / model.options.dt));
  // objects/ball columns: time, x, y, phi, vx, vy, omega.
  const Eigen::MatrixXd ball = read_series(run.output_path, "objects/ball");
  bool bounced = false;
  double apex = 0.0;
  for (Eigen::Index i = 1; i < ball.rows(); ++i) {
    if (ball(i - 1, 5) < 0.0 && ball(i, 5) > 0.0) bounced = true;
    if (bounced) apex = std::max(apex, ball(i, 2) - R);
  }
  REQUIRE(bounced);
  CHECK(apex == Approx(e * e * h0).margin(tol::kBallApex));
  CHECK(read_string_attribute(run.output_path, "", "rubsim model") == slurp(path));
}

TEST_CASE("rubsim run: exit codes, output file and the stored scenario", "[app][cli]") {
  SECTION("a bad scenario exits with 1 and one error line") {
    const std::string bad = output_file("bad.yaml");
    write_file(bad, ball_with("    mass: 1.0", "    mas: 1.0"));
    std::string err;
    CHECK(rubsim_exit("run \"" + bad + "\" -o \"" + output_file("bad.h5") + "\"", &err) == 1);
    CHECK_THAT(err,
               StartsWith("rubsim: error: " + bad + ":7:5: bodies[0] 'ball': unknown key 'mas'"));
    CHECK(std::count(err.begin(), err.end(), '\n') == 1);
    CHECK_FALSE(std::filesystem::exists(output_file("bad.h5")));
  }
  SECTION("a missing file, a bad flag, a bad override exit with 1") {
    std::string err;
    CHECK(rubsim_exit("run /nonexistent/scenario.yaml", &err) == 1);
    CHECK_THAT(err,
               Contains("rubsim: error: cannot open scenario file '/nonexistent/scenario.yaml'"));
    CHECK(rubsim_exit("run \"" + kExamples + "bouncing_ball.yaml\" --dt fast", &err) == 1);
    CHECK_THAT(err, StartsWith("rubsim: error: "));
    CHECK(rubsim_exit("run \"" + kExamples + "bouncing_ball.yaml\" --dt 3e-4 -o \"" +
                          output_file("o.h5") + "\"",
                      &err) == 1);
    CHECK_THAT(err, Contains("not an integer multiple") && Contains("from the command line"));
    CHECK(rubsim_exit("", &err) == 1);
  }
  SECTION("-o writes the HDF5 file with the scenario text in the root attribute") {
    const std::string scenario = kExamples + "bouncing_ball.yaml";
    const std::string h5 = output_file("ball_cli.h5");
    std::string err, out;
    CHECK(rubsim_exit("run \"" + scenario + "\" -o \"" + h5 + "\" --t-end 0.05", &err, &out) == 0);
    CHECK_THAT(out, Contains("steps:                 500 (to t = 0.05 s)") &&
                        Contains("output:                " + h5));
    REQUIRE(std::filesystem::exists(h5));
    CHECK(read_string_attribute(h5, "", "rubsim model") == slurp(scenario));
    const Eigen::MatrixXd ball = read_series(h5, "objects/ball");
    CHECK(ball(ball.rows() - 1, 0) == Approx(0.05));
  }
  SECTION(
      "--quiet prints nothing; the default output is <scenario name>.h5 in the current folder") {
    const std::filesystem::path dir =
        std::filesystem::path(output_file("quiet.txt")).parent_path() / "cwd";
    std::filesystem::create_directories(dir);
    std::filesystem::remove(dir / "bouncing_ball.h5");
    const std::string out_file = output_file("quiet.txt");
    const std::string cmd = "cd \"" + dir.string() + "\" && \"" + RUBSIM_EXE +
                            "\" run --quiet --t-end 0.01 \"" + kExamples +
                            "bouncing_ball.yaml\" > \"" + out_file + "\" 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
    CHECK(slurp(out_file).empty());
    CHECK(std::filesystem::exists(dir / "bouncing_ball.h5"));
  }
  SECTION("a solver failure under policy stop exits with 2") {
    std::string text = slurp(kExamples + "slider_crank.yaml");
    text.replace(text.find("options:\n"), 9,
                 "options:\n  policy: stop\n  solver: {max_iterations: 1, tol_La: 1.0e-14, "
                 "tol_residual: 1.0e-14}\n");
    const std::string file = output_file("failing.yaml");
    write_file(file, text);
    std::string err;
    CHECK(rubsim_exit("run --quiet \"" + file + "\" -o \"" + output_file("failing.h5") + "\"",
                      &err) == 2);
    CHECK_THAT(err, StartsWith("rubsim: error: "));
  }
  SECTION("--version") {
    std::string out;
    CHECK(rubsim_exit("--version", nullptr, &out) == 0);
    CHECK_THAT(out, StartsWith("rubsim "));
  }
}

TEST_CASE("rubsim check: reads and builds without running, sweeps case by case", "[app][cli]") {
  SECTION("a scenario: the model's sizes and the run's steps, no output file") {
    const std::string scenario = kExamples + "rig12_500rpm_controlled.yaml";
    const Model model = read_scenario(scenario);
    std::string err, out;
    CHECK(rubsim_exit("check \"" + scenario + "\"", &err, &out) == 0);
    CHECK(err.empty());
    CHECK_THAT(out, StartsWith(scenario + ": the model builds\n"));
    CHECK_THAT(out, Contains("bodies " + std::to_string(model.bodies.size()) + " (nq " +
                             std::to_string(model.nq) + ", nu " + std::to_string(model.nu) + ")"));
    CHECK_THAT(out, Contains(std::to_string(model.n_rows) + " constraint rows"));
    CHECK_THAT(out, Contains("controllers 'cascade' (T_c 0.0002 s, 2 steps)"));
    CHECK_THAT(out, Contains(": 16000 steps; an output row every 2 steps (8001 rows)"));
  }
  SECTION("overrides as for run, and the first file that cannot be built exits with 1") {
    std::string err, out;
    CHECK(rubsim_exit("check \"" + kExamples + "bouncing_ball.yaml\" --dt 5e-5", &err, &out) == 0);
    CHECK_THAT(out, Contains("dt 5e-05 s, t = 0 .. 3 s: 60000 steps"));
    const std::string bad = output_file("bad_check.yaml");
    write_file(bad, ball_with("    mass: 1.0", "    mass: -1.0"));
    CHECK(rubsim_exit("check \"" + kExamples + "oscillator.yaml\" \"" + bad + "\"", &err, &out) ==
          1);
    CHECK_THAT(out, StartsWith(kExamples + "oscillator.yaml: the model builds"));
    CHECK_THAT(err, StartsWith("rubsim: error: " + bad + ":5:5: planar body 'ball': mass must be "
                               "> 0 kg, got -1 kg"));
  }
  SECTION("a sweep file: every case is built") {
    const std::string sweep = kExamples + "studies/rig12_robustness.sweep.yaml";
    const size_t cases = sweep_cases(read_sweep(sweep)).size();
    REQUIRE(cases > 1);
    std::string err, out;
    CHECK(rubsim_exit("check \"" + sweep + "\"", &err, &out) == 0);
    CHECK(out == sweep + ": sweep of " + std::to_string(cases) + " cases; every case builds\n");
    CHECK(rubsim_exit("check \"" + sweep + "\" --dt 1e-5", &err) == 1);
    CHECK_THAT(err, Contains("--t-end and --dt apply to scenario files, not to sweeps"));
    // a case that cannot be built: named with its values, the error placed in the base file
    const std::string bad = output_file("bad_case.sweep.yaml");
    write_file(bad, "base: " + kExamples + "bouncing_ball.yaml\nparameters:\n"
                    "  - {name: m, path: \"bodies[ball].mass\", values: [1.0, -2.0]}\n");
    CHECK(rubsim_exit("check \"" + bad + "\"", &err) == 1);
    CHECK_THAT(err, StartsWith("rubsim: error: " + bad + ": case_0001 (") &&
                        Contains(kExamples + "bouncing_ball.yaml:") &&
                        Contains("mass must be > 0 kg, got -2 kg"));
  }
}
