// The uncontrolled rub scenarios of [T] (rotor/model/rub_scenarios.h), run and classified revolution by
// revolution (rotor/rub_state.h): the auxiliary-bearing ring on its stiff, damped mount, the
// excitation at t_load. Prints, per case, the state of each revolution after t_load and a summary
// line: final and dominant state, peak and mean contact force after t_load, max rotor deflection
// at the auxiliary bearing (|disk centre|, ground) and of the ring, max penetration, wall time.
//
//   example_rub_scenarios [case|all] [t_load] [t_end] [option...]
//     case: rig12_500rpm_uncontrolled, rig12_600rpm_hammer_uncontrolled,
//           rig12_11Hz_pulse_uncontrolled, rig40_2233rpm_uncontrolled (default all); t_load
//           default 1.0 s, t_end t_load + 0.6 s;
//     options: "fixed" (the rigid ground ring instead of the mounted one), "springs" (the mount
//     as explicit spring-dampers), "edges" (edge-plane contacts [T 5.4]), "spatial" (axial
//     friction too), "hc" (Hunt-Crossley contact, dt = 1e-5 s), "c_c=C" [N/m^1.5], "alpha=A"
//     [s/m], "dt=DT" [s], "mu=MU", "ring_mass=M" [kg], "ring_k=K" [N/m], "ring_zeta=Z" [-] (the
//     mount's damping ratio; default the scenarios' 0.7).
//   example_rub_scenarios all 1.0 1.6        the full-length runs of docs/rig-parameters.md
//
//   example_rub_scenarios compare [repeats]
//     set-valued against regularised (Hunt-Crossley) on the hammer case at 600 rpm (backward
//     whirl), spatial friction for both, side by side: regime, whirl ratio, forces, deflection,
//     and the median wall time per simulated second over `repeats` runs (default 3);
//     docs/benchmarks.md "Rub: set-valued vs regularised".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "engine/data.h"
#include "engine/simulate.h"
#include "rotor/model/rub_scenarios.h"
#include "rotor/rub_state.h"

using namespace rubsim;
namespace rr = rubsim::rotor;

namespace {

struct Result {
  rr::RubScenario scenario;
  rr::RubClassification rub;
  RunSummary summary;
  double max_deflection = 0.0, max_ring = 0.0;  // [m]
};

Result simulate_case(const rr::RubScenarioSpec& spec) {
  Result r;
  r.scenario = rr::build_rub_scenario(spec);
  const rr::RubScenario& sc = r.scenario;
  const Model& model = sc.rig.model;
  Data data = make_data(model);
  rr::RubHistory history;
  auto record = rr::rub_recorder(sc.recipe, history);
  RunOptions run;
  run.observer = [&](const Model& m, const Data& d) {
    record(m, d);
    if (d.t < sc.t_load) return;
    const Eigen::Vector3d p = d.frames[static_cast<size_t>(sc.recipe.disk_frame)].r;
    r.max_deflection = std::max(r.max_deflection, std::hypot(p.x(), p.y()));
    const Eigen::Vector3d g = d.frames[static_cast<size_t>(sc.recipe.ring_frame)].r;
    r.max_ring = std::max(r.max_ring, std::hypot(g.x(), g.y()));
  };
  r.summary = simulate(model, data, run);
  r.rub = rr::classify_rub(rr::history_from(history, sc.t_load));
  return r;
}

void run_case(const rr::RubScenarioSpec& spec) {
  const Result r = simulate_case(spec);
  const rr::RubScenario& sc = r.scenario;
  std::printf("== %s: %s\n", sc.name.c_str(), sc.description.c_str());
  std::printf("  rev  t[s]    f_c   imp  r_w      peak[N]  mean[N]  rmax/d0  state\n");
  for (const rr::RevolutionStats& s : r.rub.revolutions)
    std::printf("  %3d  %.3f  %.3f  %3d  %7.2f  %7.1f  %7.1f  %6.2f   %s\n", s.index, s.t_begin,
                s.contact_fraction, s.impacts, s.whirl_ratio, s.peak_force, s.mean_force,
                s.max_radius_ratio, rr::to_string(s.state));
  std::printf("%s", rr::format_rub_summary(r.rub.summary).c_str());
  std::printf(
      "  RESULT %s final=%s dominant=%s peak=%.0f N mean=%.0f N max_deflection=%.3f mm "
      "ring=%.3f mm max_penetration=%.2e m wall=%.1f s\n",
      sc.name.c_str(), rr::to_string(r.rub.summary.final_state),
      rr::to_string(r.rub.summary.dominant), r.rub.summary.peak_force, r.rub.summary.mean_force,
      r.max_deflection * 1e3, r.max_ring * 1e3, r.summary.max_penetration, r.summary.wall_time);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Set-valued against Hunt-Crossley on the hammer case (docs/benchmarks.md).
void compare(int repeats) {
  struct Variant {
    const char* law;
    double c_c, dt;
  };
  // Hunt-Crossley steps: omega_c dt <= 0.1 at the whirl force (3 kN), omega_c^2 =
  // 1.5 c_c delta^(1/2) / m_disk with delta = (F / c_c)^(2/3); the results are dt-converged
  // (docs/benchmarks.md).
  const Variant variants[] = {{"set-valued", 0.0, 1e-4},      {"set-valued", 0.0, 1e-5},
                              {"hunt-crossley", 1e9, 1e-5},   {"hunt-crossley", 1e10, 1e-5},
                              {"hunt-crossley", 1e11, 5e-6},  {"hunt-crossley", 1e12, 2e-6}};
  std::printf("hammer at 600 rpm [T 4.2.5], load at 0.05 s, 0.6 s simulated, spatial friction "
              "mu = 0.5, median of %d runs\n",
              repeats);
  std::printf("| law | c_c [N/m^1.5] | dt [s] | final state | r_w | peak la_N [N] | mean la_N, "
              "last rev. [N] | deflection [mm] | ring [mm] | wall per simulated s [s] |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Variant& v : variants) {
    rr::RubScenarioOptions so;
    so.t_load = 0.05;
    so.t_end = 0.65;
    so.dt = v.dt;
    so.output_interval = 2e-4;
    if (v.c_c > 0.0) {
      so.contact_law = rr::RubContactLaw::kHuntCrossley;
      so.c_c = v.c_c;
      so.alpha = 5.0;  // impacts nearly plastic; permanent contact does not feel it
    }
    rr::RubScenarioSpec spec =
        rr::rub_scenario_spec(rr::RubScenarioKind::kRig12HammerImpact600rpm, so);
    spec.options.friction = FrictionKind::kSpatial;
    std::vector<double> cost;
    Result r;
    for (int k = 0; k < repeats; ++k) {
      r = simulate_case(spec);
      cost.push_back(r.summary.wall_time / so.t_end);  // simulated from t = 0
    }
    const rr::RevolutionStats& last = r.rub.revolutions.back();
    char c_c[16] = "-";
    if (v.c_c > 0.0) std::snprintf(c_c, sizeof c_c, "%.0e", v.c_c);
    std::printf("| %s | %s | %.0e | %s | %.2f | %.0f | %.0f | %.3f | %.3f | %.3f |\n", v.law, c_c,
                v.dt, rr::to_string(r.rub.summary.final_state), last.whirl_ratio,
                r.rub.summary.peak_force, last.mean_force, r.max_deflection * 1e3,
                r.max_ring * 1e3, median(cost));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string which = argc > 1 ? argv[1] : "all";
  try {
    if (which == "compare") {
      compare(argc > 2 ? std::max(1, std::atoi(argv[2])) : 3);
      return 0;
    }
    rr::RubScenarioOptions so;
    so.t_load = argc > 2 ? std::atof(argv[2]) : 1.0;
    so.t_end = argc > 3 ? std::atof(argv[3]) : so.t_load + 0.6;
    double mu = -1.0, ring_mass = -1.0, ring_k = -1.0, ring_zeta = -1.0;
    bool spatial = false;
    for (int i = 4; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "fixed") so.ring_support = rr::RingSupport::kFixed;
      if (a == "springs") so.ring_support = rr::RingSupport::kMountedSprings;
      if (a == "edges") so.edge_planes = true;
      if (a == "spatial") spatial = true;
      if (a == "hc") {
        so.contact_law = rr::RubContactLaw::kHuntCrossley;
        so.dt = 1e-5;
      }
      if (a.rfind("dt=", 0) == 0) so.dt = std::atof(a.c_str() + 3);
      if (a.rfind("mu=", 0) == 0) mu = std::atof(a.c_str() + 3);
      if (a.rfind("c_c=", 0) == 0) so.c_c = std::atof(a.c_str() + 4);
      if (a.rfind("alpha=", 0) == 0) so.alpha = std::atof(a.c_str() + 6);
      if (a.rfind("ring_mass=", 0) == 0) ring_mass = std::atof(a.c_str() + 10);
      if (a.rfind("ring_k=", 0) == 0) ring_k = std::atof(a.c_str() + 7);
      if (a.rfind("ring_zeta=", 0) == 0) ring_zeta = std::atof(a.c_str() + 10);
    }
    bool any = false;
    for (rr::RubScenarioKind k : rr::rub_scenario_kinds())
      if (which == "all" || which == rr::to_string(k)) {
        rr::RubScenarioSpec spec = rr::rub_scenario_spec(k, so);
        if (mu >= 0.0) spec.options.mu = mu;
        if (spatial) spec.options.friction = FrictionKind::kSpatial;
        rr::RigModelOptions& o = spec.options;
        if (ring_mass > 0.0) {
          o.ring_inertia *= ring_mass / o.ring_mass;
          o.ring_mass = ring_mass;
        }
        if (ring_k > 0.0) o.ring_k = ring_k;
        // The mount's damping follows its damping ratio zeta = d / (2 sqrt(k m)) (default 0.7).
        o.ring_d = (ring_zeta >= 0.0 ? ring_zeta : o.ring_d / (2.0 * std::sqrt(1.6e7 * 1.0))) *
                   2.0 * std::sqrt(o.ring_k * o.ring_mass);
        run_case(spec);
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
