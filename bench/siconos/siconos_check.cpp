// Prints the agreement figures of the peer cross-check (docs/validation.md, "Peer cross-check:
// Siconos"): each model of peer_cases.h run by rubsim and by Siconos at the same settings, the
// compared quantity for both, the analytic value where there is one, and the difference.
// Run: build/bench/siconos/siconos_check          (tests/siconos checks the same figures)
#include <cmath>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "bench/siconos/compare.h"
#include "bench/siconos/peer_cases.h"

using namespace rubsim::peer;
namespace rr = rubsim::rotor;

namespace {

std::string steps(const std::vector<long>& v) {
  std::string s;
  for (long k : v) s += (s.empty() ? "" : " ") + std::to_string(k);
  return s;
}

void solver_line(const Trajectory& a, const Trajectory& b) {
  const double n = static_cast<double>(a.t.size() - 1);
  std::printf(
      "  solver: rubsim %.3g sweeps per step, %ld unconverged steps; Siconos %.3g "
      "iterations per step, %ld unconverged steps\n",
      static_cast<double>(a.solver_iterations) / n, a.unconverged_steps,
      static_cast<double>(b.solver_iterations) / n, b.unconverged_steps);
}

void impacts(const char* name, const BallCase& c) {
  const Trajectory a = rubsim_ball(c), b = siconos_ball(c);
  const std::vector<long> ia = impact_steps(a), ib = impact_steps(b);
  long worst = 0;
  for (std::size_t k = 0; k < std::min(ia.size(), ib.size()); ++k)
    worst = std::max(worst, std::labs(ia[k] - ib[k]));
  std::printf(
      "%s (e = %.2f, dt = %g s, %g s)\n  impact steps rubsim : %s\n  impact steps Siconos: %s\n"
      "  impacts %zu / %zu, largest step difference %ld; max |y_rubsim - y_Siconos| = %.3g m\n",
      name, c.e, c.settings.dt, c.settings.t_end, steps(ia).c_str(), steps(ib).c_str(), ia.size(),
      ib.size(), worst, max_difference(a.y, b.y));
  solver_line(a, b);
}

void block(const char* name, const BlockCase& c, double analytic_stop) {
  const Trajectory a = rubsim_block(c), b = siconos_block(c);
  const long sa = stop_step(a, 1e-6), sb = stop_step(b, 1e-6);
  std::printf("%s (alpha = %.3f, mu = %.2f, v0 = %.2f m/s, dt = %g s)\n", name, c.alpha, c.mu, c.v0,
              c.settings.dt);
  if (analytic_stop > 0.0)
    std::printf("  stop step rubsim %ld, Siconos %ld, analytic t/dt = %.2f\n", sa, sb,
                analytic_stop / c.settings.dt);
  const double ca = std::cos(c.alpha), sn = std::sin(c.alpha);
  const std::size_t n = a.x.size() - 1;
  auto along = [&](const Trajectory& t) { return (t.x[n] - t.x[0]) * ca - (t.y[n] - t.y[0]) * sn; };
  const double acc = 9.81 * (sn - c.mu * ca), T = a.t[n];
  std::printf("  distance down the slope at t = %g s: rubsim %.9f m, Siconos %.9f m", T, along(a),
              along(b));
  if (analytic_stop < 0.0) std::printf(", analytic %.9f m", c.v0 * T + 0.5 * acc * T * T);
  std::printf("\n  max |x_rubsim - x_Siconos| = %.3g m, max |v_rubsim - v_Siconos| = %.3g m/s\n",
              max_difference(a.x, b.x), max_difference(a.vx, b.vx));
  solver_line(a, b);
}

void jeffcott(const char* name, const JeffcottCase& c, double analytic, double t_from) {
  const Trajectory a = rubsim_jeffcott(c), b = siconos_jeffcott(c);
  const double Na = mean_force(a, t_from), Nb = mean_force(b, t_from);
  const rr::RubClassification ca = classify(a, c), cb = classify(b, c);
  std::printf("%s (Omega = %g rad/s, dt = %g s, %g s; mean la_N over t > %.3f s)\n", name, c.Omega,
              c.settings.dt, c.settings.t_end, t_from);
  std::printf(
      "  la_N rubsim %.6f N, Siconos %.6f N, analytic %.6f N: rubsim/Siconos - 1 = %+.2e,"
      " rubsim/analytic - 1 = %+.2e, Siconos/analytic - 1 = %+.2e\n",
      Na, Nb, analytic, Na / Nb - 1.0, Na / analytic - 1.0, Nb / analytic - 1.0);
  std::printf(
      "  regime rubsim %s (%d revolutions, whirl ratio %.4f..%.4f), Siconos %s (%d, "
      "%.4f..%.4f)\n",
      rr::to_string(ca.summary.dominant), ca.summary.revolutions, ca.summary.min_whirl_ratio,
      ca.summary.max_whirl_ratio, rr::to_string(cb.summary.dominant), cb.summary.revolutions,
      cb.summary.min_whirl_ratio, cb.summary.max_whirl_ratio);
  std::printf("  max penetration rubsim %.3g m, Siconos %.3g m; max |x_r - x_S| = %.3g m\n",
              a.max_penetration, b.max_penetration, max_difference(a.x, b.x));
  solver_line(a, b);
}

void shaft(const ShaftCase& c, double t_from) {
  const Trajectory a = rubsim_shaft(c), b = siconos_shaft(c);
  const double Na = mean_force(a, t_from), Nb = mean_force(b, t_from);
  const bool lemke = c.settings.siconos_solver == Settings::SiconosSolver::kLemke;
  std::printf(
      "FE shaft, %d elements, disk at node %d, Siconos %s (Omega = %.4g rad/s, dt = %g s, "
      "%g s; mean la_N over t > %.3f s)\n",
      c.n_elements, c.n_elements / 2, lemke ? "Lemke" : "NSGS", c.Omega, c.settings.dt,
      c.settings.t_end, t_from);
  std::printf("  la_N rubsim %.6f N, Siconos %.6f N: rubsim/Siconos - 1 = %+.2e\n", Na, Nb,
              Na / Nb - 1.0);
  std::printf(
      "  max |u_x rubsim - u_x Siconos| = %.3g m, max penetration rubsim %.3g m, Siconos "
      "%.3g m\n",
      max_difference(a.x, b.x), a.max_penetration, b.max_penetration);
  solver_line(a, b);
}

}  // namespace

int main() {
  try {
    std::printf(
        "Peer cross-check rubsim / Siconos %s: Moreau-Jean theta = 0.5, Gauss-Seidel / "
        "NSGS at tolerance 1e-8\n\n",
        siconos_version().c_str());
    BallCase ball;
    impacts("bouncing ball", ball);
    ball.e = 0.5;
    ball.settings.t_end = 2.0;
    impacts("bouncing ball", ball);
    BlockCase slide;
    block("sliding block on a plane", slide, slide.v0 / (slide.mu * 9.81));
    BlockCase stick;
    stick.alpha = 0.4;
    stick.mu = 0.5;
    stick.v0 = 0.5;
    stick.settings.t_end = 1.0;
    block("block on an incline, tan(alpha) < mu", stick,
          stick.v0 / (9.81 * (stick.mu * std::cos(stick.alpha) - std::sin(stick.alpha))));
    BlockCase slip = stick;
    slip.mu = 0.35;
    block("block on an incline, tan(alpha) > mu", slip, -1.0);
    const JeffcottCase fw = forward_rub_case(), bw = backward_whirl_case();
    jeffcott("Jeffcott rotor, forward synchronous full annular rub", fw, synchronous_rub_force(fw),
             fw.settings.t_end - 4.0 * 2.0 * M_PI / fw.Omega);
    jeffcott("Jeffcott rotor, rolling backward whirl", bw, rolling_whirl_force(bw),
             bw.settings.t_end - 2.0 * 2.0 * M_PI / bw.Omega);
    for (int n : {20, 40})
      for (auto solver : {Settings::SiconosSolver::kLemke, Settings::SiconosSolver::kNsgs}) {
        ShaftCase sh;
        sh.n_elements = n;
        sh.settings.siconos_solver = solver;
        shaft(sh, sh.settings.t_end - 0.1);
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "siconos_check: %s\n", e.what());
    return 1;
  }
  return 0;
}
