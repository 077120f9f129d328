#include "bench/siconos/compare.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rubsim::peer {

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::vector<long> impact_steps(const Trajectory& tr, double threshold) {
  std::vector<long> out;
  for (std::size_t k = 1; k < tr.La_N.size(); ++k)
    if (tr.La_N[k] > threshold && tr.La_N[k - 1] <= threshold) out.push_back(static_cast<long>(k));
  return out;
}

long stop_step(const Trajectory& tr, double v_tol) {
  long stop = -1;
  for (std::size_t k = tr.vx.size(); k-- > 0;) {
    if (std::hypot(tr.vx[k], tr.vy[k]) >= v_tol) break;
    stop = static_cast<long>(k);
  }
  return stop;
}

double mean_force(const Trajectory& tr, double t_from) {
  double sum = 0.0;
  long n = 0;
  for (std::size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] > t_from) {
      sum += tr.La_N[k] / tr.dt;
      ++n;
    }
  if (n == 0) throw std::invalid_argument("mean_force: no sample after t_from");
  return sum / static_cast<double>(n);
}

double max_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

rotor::RubClassification classify(const Trajectory& tr, const JeffcottCase& s) {
  rotor::RubHistory h;
  h.t = tr.t;
  h.x = tr.x;
  h.y = tr.y;
  h.delta0 = s.delta;
  h.gamma.resize(tr.t.size());
  h.la_N.resize(tr.t.size());
  h.contact.resize(tr.t.size());
  for (std::size_t k = 0; k < tr.t.size(); ++k) {
    h.gamma[k] = s.Omega * tr.t[k];
    h.la_N[k] = std::max(tr.La_N[k], 0.0) / tr.dt;
    h.contact[k] = tr.La_N[k] > 0.0 ? 1 : 0;
  }
  return rotor::classify_rub(h);
}

}  // namespace rubsim::peer
