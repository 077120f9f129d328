// The uncontrolled rub scenarios of [T] (rotor/rub_scenarios.h), run and classified revolution by
// revolution (rotor/rub_state.h): the auxiliary-bearing ring on its stiff, damped mount, the
// excitation at t_load. Prints, per case, the state of each revolution after t_load and a summary
// line: final and dominant state, peak and mean contact force after t_load, max rotor deflection
// at the auxiliary bearing (|disk centre|, ground) and of the ring, max penetration, wall time.
//
//   example_rub_scenarios [case|all] [t_load] [t_end] [fixed]
//     case: rig12_500rpm_sync_load, rig12_600rpm_hammer, rig12_11Hz_pulse,
//           rig40_2233rpm_sync_load (default all); t_load default 1.0 s, t_end t_load + 1.0 s;
//     "fixed": the rigid ground ring instead of the mounted one.
//   example_rub_scenarios all 1.0 2.0        the full-length runs of rotor/README.md
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/rub_scenarios.h"
#include "rotor/rub_state.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

void run_case(rr::RubScenarioKind kind, const rr::RubScenarioOptions& so) {
  const rr::RubScenario sc = rr::make_rub_scenario(kind, so);
  const Model& model = sc.rig.model;
  Data data = make_data(model);
  rr::RubHistory history;
  auto record = rr::rub_recorder(sc.recipe, history);
  double max_deflection = 0.0, max_ring = 0.0;
  RunOptions run;
  run.observer = [&](const Model& m, const Data& d) {
    record(m, d);
    if (d.t < sc.t_load) return;
    const Eigen::Vector3d r = d.frames[static_cast<size_t>(sc.recipe.disk_frame)].r;
    max_deflection = std::max(max_deflection, std::hypot(r.x(), r.y()));
    const Eigen::Vector3d g = d.frames[static_cast<size_t>(sc.recipe.ring_frame)].r;
    max_ring = std::max(max_ring, std::hypot(g.x(), g.y()));
  };
  const RunSummary summary = simulate(model, data, run);
  const rr::RubHistory after = rr::history_from(history, sc.t_load);
  const rr::RubClassification rub = rr::classify_rub(after);
  std::printf("== %s: %s\n", sc.name.c_str(), sc.description.c_str());
  std::printf("  rev  t[s]    f_c   imp  r_w      peak[N]  mean[N]  rmax/d0  state\n");
  for (const rr::RevolutionStats& s : rub.revolutions)
    std::printf("  %3d  %.3f  %.3f  %3d  %7.2f  %7.1f  %7.1f  %6.2f   %s\n", s.index, s.t_begin,
                s.contact_fraction, s.impacts, s.whirl_ratio, s.peak_force, s.mean_force,
                s.max_radius_ratio, rr::to_string(s.state));
  std::printf("%s", rr::format_rub_summary(rub.summary).c_str());
  std::printf(
      "  RESULT %s final=%s dominant=%s peak=%.0f N mean=%.0f N max_deflection=%.3f mm "
      "ring=%.3f mm max_penetration=%.2e m wall=%.1f s\n",
      sc.name.c_str(), rr::to_string(rub.summary.final_state),
      rr::to_string(rub.summary.dominant), rub.summary.peak_force, rub.summary.mean_force,
      max_deflection * 1e3, max_ring * 1e3, summary.max_penetration, summary.wall_time);
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  rr::RubScenarioOptions so;
  so.t_load = argc > 2 ? std::atof(argv[2]) : 1.0;
  so.t_end = argc > 3 ? std::atof(argv[3]) : so.t_load + 1.0;
  if (argc > 4 && std::strcmp(argv[4], "fixed") == 0) so.ring_support = rr::RingSupport::kFixed;
  const rr::RubScenarioKind kinds[] = {rr::RubScenarioKind::kRig12SynchronousLoad500rpm,
                                       rr::RubScenarioKind::kRig12HammerImpact600rpm,
                                       rr::RubScenarioKind::kRig12RadialPulse11Hz,
                                       rr::RubScenarioKind::kRig40SynchronousLoad2233rpm};
  try {
    bool any = false;
    for (rr::RubScenarioKind k : kinds)
      if (which == "all" || which == rr::to_string(k)) {
        run_case(k, so);
        any = true;
      }
    if (!any) {
      std::fprintf(stderr, "example_rub_scenarios: unknown case '%s'\n", which.c_str());
      return 2;
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "example_rub_scenarios: %s\n", e.what());
    return 1;
  }
}
