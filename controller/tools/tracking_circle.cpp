// tracking_circle: the tracking runs of [T 2.6.1] without contact, written to HDF5 for the figure
// of docs/validation.md ("Actuator tracking, 50 Hz circle of 0.4 mm") [T Figs. 2.13-2.20].
//
// The cascade controller (elements/cascade.h) tracks a prescribed ring target, a circle of
// 0.4 mm at 50 Hz (TR1) [T Table 2.2], on the linkage stand-in of tests/controller/bearing_plant.h
// (asymmetric_bearing_model(): actuator 61 carries the ring) or, with --plant rig, on the rig's
// five-body linkage with its magnetic actuators (TrackingPlant::kRigLinkage; forces in
// links/active_bearing/actuator60, 61), with
//   fl.h5               feedback linearisation [T Table 2.4], no disturbance [T Fig. 2.17]
//   pid.h5              the PID of [T Table 2.3], no disturbance [T Fig. 2.13]
//   fl_disturbed.h5     FL, a 50 N force rotating with the target on the ring (TR2)
//                       [T Figs. 2.18-2.20]
//   pid_disturbed.h5    the PID with it [T Figs. 2.14-2.16]
// The runs are those of the Catch2 test "tracking of a 50 Hz circle of 0.4 mm" in
// tests/controller/test_cascade.cpp, through the same code (tests/controller/tracking.h), so the
// `[tracking]` lines printed here are the test's. Each file has a row per controller sample
// (T_c = 2e-4 s, engine/output.h, docs/hdf5-layout.md); the columns the figure reads:
//   controllers/cascade  r_a,d y, r_a,d z (ring target), x60_d, x61_d (actuator targets),
//                        e60, e61 (= x_d - x at the sample), i60, i61
//   observers/sensors    ring y, ring z (ring centre J q), x60, x61 (actuator coordinates)
//   links/actuators      F60, F61 (actuator forces k_i,lin i [N])
//   links/ring load      F_y, F_z (the disturbance, in the *_disturbed files)
// Statistics (TR3) over the last --window seconds; the `[tracking-exact]` lines give them to
// full precision (m, m, m, m, N, N, samples) for the checks of scripts/validation_plots and
// tests/scripts/test_tracking.py.
//
//   build/controller/tracking_circle [-o DIR] [--t-end T] [--window W] [--disturbance F]
//                                    [--plant stand-in|rig]
//                                                       (defaults: out/tracking, 0.3, 0.2, 50)
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/controller/tracking.h"

namespace {

using rubsim::control::ActuatorLaw;
namespace rt = rubsim::test;

struct Case {
  std::string file;  ///< under the output folder
  ActuatorLaw law;
  bool disturbed;
};

const std::vector<Case> kCases = {{"fl.h5", ActuatorLaw::kFeedbackLinearisation, false},
                                  {"pid.h5", ActuatorLaw::kPid, false},
                                  {"fl_disturbed.h5", ActuatorLaw::kFeedbackLinearisation, true},
                                  {"pid_disturbed.h5", ActuatorLaw::kPid, true}};

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// The case's name as the test prints it ("FL, no disturbance", "PID, 50 N rotating disturbance";
/// on the rig's linkage prefixed "rig: ").
std::string case_name(const Case& c, double F_dist, bool rig) {
  return std::string(rig ? "rig: " : "") + (c.law == ActuatorLaw::kPid ? "PID" : "FL") + ", " +
         (c.disturbed ? number(F_dist) + " N rotating disturbance" : "no disturbance");
}

/// The root attribute `rubsim model`: what was run, as YAML (there is no scenario file).
std::string description(const Case& c, const rt::TrackingRun& run) {
  const bool rig = run.plant == rt::TrackingPlant::kRigLinkage;
  std::ostringstream s;
  s << "# rubsim tracking run [T 2.6.1] (controller/tools/tracking_circle, no scenario file):\n"
    << (rig ? "# the cascade controller on the rig's five-body linkage (elements/active_bearing.h)\n"
            : "# the cascade controller on the linkage stand-in of tests/controller/bearing_plant.h\n")
    << "tracking:\n"
    << "  case: \"" << case_name(c, run.F_dist, rig) << "\"\n"
    << "  law: "
    << (c.law == ActuatorLaw::kPid ? "PID [T Table 2.3]" : "feedback linearisation [T Table 2.4]")
    << "\n"
    << "  target: circle of radius 0.4 mm at 50 Hz [T Table 2.2]\n"
    << "  disturbance [N]: " << run.F_dist << "  # rotating with the target, on the ring centre\n"
    << "  dt [s]: " << run.dt << "\n"
    << "  t_end [s]: " << run.t_end << "\n"
    << "  statistics window [s]: " << run.window << "\n";
  return s.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "tracking_circle: the tracking runs of [T 2.6.1] (FL and PID, without and with a "
      "rotating disturbance) to HDF5"};
  std::string dir = "out/tracking";
  double t_end = 0.3, window = 0.2, F_dist = rt::kContactSizeDisturbance;
  std::string plant = "stand-in";
  app.add_option("-o,--output-dir", dir, "folder of the four result files (created)")
      ->capture_default_str();
  app.add_option("--t-end", t_end, "end time of each run [s]")->capture_default_str();
  app.add_option("--window", window, "statistics over the last WINDOW seconds [s]")
      ->capture_default_str();
  app.add_option("--disturbance", F_dist, "amplitude of the rotating disturbance [N]")
      ->capture_default_str();
  app.add_option("--plant", plant,
                 "stand-in: the 2-DOF linkage stand-in with ideal actuators (dt 5e-5 s); rig: the "
                 "rig's five-body linkage with its magnetic actuators (dt 2e-5 s)")
      ->check(CLI::IsMember({"stand-in", "rig"}))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  const bool rig = plant == "rig";
  try {
    // The file's row at t = 0 precedes the controller's first sample: the window leaves it out.
    const double T_c = rt::BearingPlantOptions{}.T_c;
    if (!(t_end > 0.0 && window > 0.0 && window <= t_end - T_c))
      throw std::invalid_argument("--window must be in (0, --t-end - T_c] = (0, " +
                                  number(t_end - T_c) + "] s (the first sample is at t = 0), got " +
                                  number(window) + " s with --t-end " + number(t_end) + " s");
    if (!(F_dist > 0.0))
      throw std::invalid_argument("--disturbance must be > 0 N, got " + number(F_dist) + " N");
    std::filesystem::create_directories(dir);
    std::printf(
        "tracking_circle: the 50 Hz circle of 0.4 mm [T 2.6.1], t_end %g s, statistics over the "
        "last %g s (t >= %g s)\n",
        t_end, window, t_end - window);
    std::vector<std::string> exact;
    for (const Case& c : kCases) {
      rt::TrackingRun run;
      run.law = c.law;
      if (rig) {
        run.plant = rt::TrackingPlant::kRigLinkage;
        run.dt = 2e-5;  // as the Catch2 test's rig runs
      }
      run.F_dist = c.disturbed ? F_dist : 0.0;
      run.t_end = t_end;
      run.window = window;
      run.output_path = (std::filesystem::path(dir) / c.file).string();
      run.description = description(c, run);
      const rt::TrackingStats r = rt::track(run);
      std::printf("%s\n", rt::tracking_line(case_name(c, run.F_dist, rig), r).c_str());
      char line[400];
      std::snprintf(line, sizeof line,
                    "[tracking-exact] %s %.17g %.17g %.17g %.17g %.17g %.17g %ld", c.file.c_str(),
                    r.rms(0), r.rms(1), r.peak(0), r.peak(1), r.F_peak(0), r.F_peak(1), r.samples);
      exact.push_back(line);
    }
    std::printf(
        "# file, rms e60 [m], rms e61 [m], peak e60 [m], peak e61 [m], peak F60 [N], "
        "peak F61 [N], samples\n");
    for (const std::string& line : exact) std::printf("%s\n", line.c_str());
    std::printf("tracking_circle: wrote %s/{fl,pid,fl_disturbed,pid_disturbed}.h5\n", dir.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tracking_circle: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
