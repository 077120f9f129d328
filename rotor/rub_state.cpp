#include "rotor/rub_state.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace rubsim::rotor {

namespace {

constexpr double kTwoPi = 6.283185307179586476925287;
constexpr double kPi = 3.141592653589793238462643;

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("rub-state classification: " + what);
}

std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

void check_size(const char* name, size_t size, size_t n) {
  if (size != n)
    fail(std::string(name) + " has " + std::to_string(size) + " samples, t has " +
         std::to_string(n));
}

void check_finite(const char* name, const std::vector<double>& v) {
  for (size_t k = 0; k < v.size(); ++k)
    if (!std::isfinite(v[k])) fail(std::string(name) + "[" + std::to_string(k) + "] is not finite");
}

// Wraps an angle difference to (-pi, pi].
double wrap(double a) {
  a = std::remainder(a, kTwoPi);
  return a <= -kPi ? a + kTwoPi : a;
}

}  // namespace

std::vector<double> phase_angle(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size())
    fail("y has " + std::to_string(y.size()) + " samples, x has " + std::to_string(x.size()));
  std::vector<double> psi(x.size());
  for (size_t k = 0; k < x.size(); ++k) psi[k] = std::atan2(y[k], x[k]);  // (RS1)
  return psi;
}

std::vector<double> unwrapped_phase_angle(const std::vector<double>& x,
                                          const std::vector<double>& y) {
  std::vector<double> psi = phase_angle(x, y);
  for (size_t k = 1; k < psi.size(); ++k) psi[k] = psi[k - 1] + wrap(psi[k] - psi[k - 1]);  // (RS1)
  return psi;
}

int severity(RubState state) {
  switch (state) {
    case RubState::kNoContact: return 0;
    case RubState::kFullAnnularRub: return 1;
    case RubState::kUnclassified: return 2;
    case RubState::kPartialRub: return 3;
    case RubState::kBackwardWhirl: return 4;
  }
  return 0;
}

WhirlDirection whirl_direction(double whirl_ratio, const RubStateOptions& o) {
  if (std::abs(whirl_ratio) < o.stationary_ratio) return WhirlDirection::kNone;
  return whirl_ratio > 0.0 ? WhirlDirection::kForward : WhirlDirection::kBackward;
}

RubState classify_revolution(double contact_fraction, int impacts, double whirl_ratio,
                             const RubStateOptions& o) {
  if (contact_fraction <= o.no_contact_fraction && impacts == 0)
    return RubState::kNoContact;  // (RS5)
  if (contact_fraction >= o.backward_fraction && whirl_ratio <= -o.backward_ratio)
    return RubState::kBackwardWhirl;  // (RS6)
  if (contact_fraction >= o.permanent_fraction &&
      std::abs(whirl_ratio - 1.0) <= o.synchronous_tolerance)
    return RubState::kFullAnnularRub;                                         // (RS7)
  if (contact_fraction < o.permanent_fraction) return RubState::kPartialRub;  // (RS8)
  return RubState::kUnclassified;                                             // (RS9)
}

RubClassifier::RubClassifier(double delta0, const RubStateOptions& options,
                             const RubInputs& inputs)
    : o_(options), in_(inputs), delta0_(delta0) {
  if (!(delta0 > 0.0) || !std::isfinite(delta0))
    fail("clearance delta0 must be > 0 m, got " + num(delta0) + " m");
  if (o_.min_samples_per_revolution < 2)
    fail("options: min_samples_per_revolution must be >= 2, got " +
         std::to_string(o_.min_samples_per_revolution));
}

void RubClassifier::push(double t, double x, double y, double spin, bool contact, double la_N) {
  const std::size_t k = n_;
  auto finite = [k](const char* name, double v) {
    if (!std::isfinite(v)) fail(std::string(name) + "[" + std::to_string(k) + "] is not finite");
  };
  finite("t", t);
  finite("x", x);
  finite("y", y);
  finite(in_.spin_speed ? "Omega" : "gamma", spin);
  if (in_.forces) finite("la_N", la_N);
  if (k > 0 && !(t > t_))
    fail("t must increase strictly, t[" + std::to_string(k) + "] = " + num(t) + " s after " +
         num(t_) + " s");
  if (in_.forces && la_N < 0.0)
    fail("normal force la_N[" + std::to_string(k) + "] must be >= 0 N, got " + num(la_N) + " N");
  // (RS2) spin angle
  double gamma = spin;
  if (in_.spin_speed) gamma = k == 0 ? 0.0 : gamma_ + 0.5 * (Omega_ + spin) * (t - t_);
  if (k == 0) {
    gamma0_ = gamma;
  } else {
    // The direction of the spin: that of its first change (the history's, if monotonic).
    if (!direction_known_ && gamma != gamma0_) {
      direction_ = gamma >= gamma0_ ? 1.0 : -1.0;
      direction_known_ = true;
    }
    if (direction_ * (gamma - gamma_) < 0.0)
      fail("spin angle must be monotonic, gamma[" + std::to_string(k) + "] = " + num(gamma) +
           " rad turns back from " + num(gamma_) + " rad");
  }
  const bool closed = in_.contact_flags ? contact : la_N > o_.contact_force_threshold;
  const double f = in_.forces ? la_N : 0.0;
  // (RS1) phase angle of the rotor centre, unwrapped
  const double wrapped = std::atan2(y, x);
  const double psi = k == 0 ? wrapped : psi_ + wrap(wrapped - psi_);
  // (RS3) revolution of sample k
  const long j = static_cast<long>(
      std::floor((direction_ * (gamma - gamma0_) + o_.revolution_tolerance) / kTwoPi));
  if (k > 0) {
    // (RS4) sample k - 1 stands for [t_{k-1}, t_k) of the open revolution
    const double dt = t - t_;
    const double radius = std::hypot(x_, y_);
    impulse_ += f_ * dt;
    radius_time_ += radius * dt;
    open_.peak_force = std::max(open_.peak_force, f_);
    open_.max_radius = std::max(open_.max_radius, radius);
    if (closed_) {
      contact_time_ += dt;
      contact_impulse_ += f_ * dt;
      if (k - 1 > 0 && !closed_before_) ++open_.impacts;
    }
  }
  if (k == 0 || j != j_) {
    if (k > 0) {
      // sample k closes revolution j_, samples [a_, k)
      if (static_cast<int>(k - a_) < o_.min_samples_per_revolution)
        fail("revolution " + std::to_string(j_) + " has " + std::to_string(k - a_) +
             " samples, fewer than min_samples_per_revolution = " +
             std::to_string(o_.min_samples_per_revolution) + " (sample the spin more finely)");
      RevolutionStats r = open_;
      r.index = static_cast<int>(j_);
      r.first_sample = static_cast<int>(a_);
      r.end_sample = static_cast<int>(k);
      r.t_begin = t_a_;
      r.t_end = t;
      const double T = r.t_end - r.t_begin;
      r.contact_fraction = contact_time_ / T;
      r.mean_force = impulse_ / T;
      r.mean_contact_force = contact_time_ > 0.0 ? contact_impulse_ / contact_time_ : 0.0;
      r.mean_radius = radius_time_ / T;
      r.max_radius_ratio = r.max_radius / delta0_;
      r.whirl_angle = psi - psi_a_;
      r.spin_angle = gamma - gamma_a_;
      r.whirl_ratio = r.whirl_angle / r.spin_angle;
      r.whirl = whirl_direction(r.whirl_ratio, o_);
      // (RS5)-(RS9)
      r.state = classify_revolution(r.contact_fraction, r.impacts, r.whirl_ratio, o_);
      revolutions_.push_back(r);
    }
    // sample k opens revolution j
    j_ = j;
    a_ = k;
    t_a_ = t;
    psi_a_ = psi;
    gamma_a_ = gamma;
    open_ = RevolutionStats{};
    contact_time_ = impulse_ = contact_impulse_ = radius_time_ = 0.0;
  }
  closed_before_ = closed_;
  closed_ = closed;
  t_ = t;
  x_ = x;
  y_ = y;
  f_ = f;
  Omega_ = spin;
  psi_ = psi;
  psi_wrapped_ = wrapped;
  gamma_ = gamma;
  ++n_;
}

RubSummary RubClassifier::summary() const { return summarize(revolutions_); }

RubClassification RubClassifier::result() const {
  RubClassification out;
  out.revolutions = revolutions_;
  out.summary = summarize(revolutions_);
  return out;
}

RubClassification classify_rub(const RubHistory& h, const RubStateOptions& o) {
  // Validation: sizes, finiteness, monotonic time and spin.
  const size_t n = h.t.size();
  if (n < 2) fail("need at least 2 samples, got " + std::to_string(n));
  check_size("x", h.x.size(), n);
  check_size("y", h.y.size(), n);
  if (!h.contact.empty()) check_size("contact", h.contact.size(), n);
  if (!h.la_N.empty()) check_size("la_N", h.la_N.size(), n);
  if (h.contact.empty() && h.la_N.empty())
    fail("neither contact flags nor normal forces la_N given");
  if (h.gamma.empty()) {
    if (h.Omega.empty()) fail("neither the spin angle gamma nor the spin speed Omega given");
    check_size("Omega", h.Omega.size(), n);
    check_finite("Omega", h.Omega);
  } else {
    check_size("gamma", h.gamma.size(), n);
    check_finite("gamma", h.gamma);
  }
  check_finite("t", h.t);
  check_finite("x", h.x);
  check_finite("y", h.y);
  check_finite("la_N", h.la_N);
  for (size_t k = 1; k < n; ++k)
    if (!(h.t[k] > h.t[k - 1]))
      fail("t must increase strictly, t[" + std::to_string(k) + "] = " + num(h.t[k]) + " s after " +
           num(h.t[k - 1]) + " s");
  for (size_t k = 0; k < h.la_N.size(); ++k)
    if (h.la_N[k] < 0.0)
      fail("normal force la_N[" + std::to_string(k) + "] must be >= 0 N, got " + num(h.la_N[k]) +
           " N");
  if (!(h.delta0 > 0.0) || !std::isfinite(h.delta0))
    fail("clearance delta0 must be > 0 m, got " + num(h.delta0) + " m");
  if (o.min_samples_per_revolution < 2)
    fail("options: min_samples_per_revolution must be >= 2, got " +
         std::to_string(o.min_samples_per_revolution));

  // (RS2) the spin angle must keep the direction of the whole history
  if (h.gamma.empty()) {
    auto step = [&](size_t k) {
      return 0.5 * (h.Omega[k - 1] + h.Omega[k]) * (h.t[k] - h.t[k - 1]);
    };
    double total = 0.0;
    for (size_t k = 1; k < n; ++k) total += step(k);
    const double direction = total >= 0.0 ? 1.0 : -1.0;
    double gamma = 0.0;
    for (size_t k = 1; k < n; ++k) {
      const double previous = gamma;
      gamma += step(k);
      if (direction * (gamma - previous) < 0.0)
        fail("spin angle must be monotonic, gamma[" + std::to_string(k) + "] = " + num(gamma) +
             " rad turns back from " + num(previous) + " rad");
    }
  } else {
    const double direction = h.gamma[n - 1] >= h.gamma[0] ? 1.0 : -1.0;
    for (size_t k = 1; k < n; ++k)
      if (direction * (h.gamma[k] - h.gamma[k - 1]) < 0.0)
        fail("spin angle must be monotonic, gamma[" + std::to_string(k) + "] = " +
             num(h.gamma[k]) + " rad turns back from " + num(h.gamma[k - 1]) + " rad");
  }

  // (RS1)-(RS10) the online classifier, fed sample by sample
  RubInputs inputs;
  inputs.spin_speed = h.gamma.empty();
  inputs.contact_flags = !h.contact.empty();
  inputs.forces = !h.la_N.empty();
  RubClassifier classifier(h.delta0, o, inputs);
  RubClassification out;
  out.phase.reserve(n);
  out.phase_unwrapped.reserve(n);
  out.gamma.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    classifier.push(h.t[k], h.x[k], h.y[k], inputs.spin_speed ? h.Omega[k] : h.gamma[k],
                    inputs.contact_flags && h.contact[k] != 0, inputs.forces ? h.la_N[k] : 0.0);
    out.phase.push_back(classifier.phase());
    out.phase_unwrapped.push_back(classifier.phase_unwrapped());
    out.gamma.push_back(classifier.gamma());
  }
  out.revolutions = classifier.revolutions();
  out.summary = summarize(out.revolutions);
  return out;
}

RubSummary summarize(const std::vector<RevolutionStats>& revolutions) {
  RubSummary s;
  s.revolutions = static_cast<int>(revolutions.size());
  if (revolutions.empty()) return s;
  double time = 0.0, contact_time = 0.0, impulse = 0.0;
  s.min_whirl_ratio = s.max_whirl_ratio = revolutions.front().whirl_ratio;
  for (const RevolutionStats& r : revolutions) {
    ++s.histogram[static_cast<size_t>(r.state)];
    const double T = r.t_end - r.t_begin;
    time += T;
    contact_time += r.contact_fraction * T;
    impulse += r.mean_force * T;
    s.impacts += r.impacts;
    s.peak_force = std::max(s.peak_force, r.peak_force);
    s.max_radius = std::max(s.max_radius, r.max_radius);
    s.min_whirl_ratio = std::min(s.min_whirl_ratio, r.whirl_ratio);
    s.max_whirl_ratio = std::max(s.max_whirl_ratio, r.whirl_ratio);
  }
  s.contact_fraction = contact_time / time;
  s.mean_force = impulse / time;
  // (RS10) dominant state: most revolutions, ties to the more severe state
  int best = -1;
  for (int i = 0; i < kRubStateCount; ++i) {
    const RubState state = static_cast<RubState>(i);
    const int count = s.histogram[static_cast<size_t>(i)];
    if (count == 0) continue;
    if (best < 0 || count > s.histogram[static_cast<size_t>(best)] ||
        (count == s.histogram[static_cast<size_t>(best)] &&
         severity(state) > severity(static_cast<RubState>(best))))
      best = i;
  }
  s.dominant = static_cast<RubState>(best);
  s.final_state = revolutions.back().state;
  return s;
}

const char* to_string(RubState state) {
  switch (state) {
    case RubState::kNoContact: return "no contact";
    case RubState::kPartialRub: return "partial rub";
    case RubState::kFullAnnularRub: return "synchronous full annular rub";
    case RubState::kBackwardWhirl: return "backward whirl";
    case RubState::kUnclassified: return "unclassified";
  }
  return "?";
}

const char* to_string(WhirlDirection direction) {
  switch (direction) {
    case WhirlDirection::kNone: return "none";
    case WhirlDirection::kForward: return "forward";
    case WhirlDirection::kBackward: return "backward";
  }
  return "?";
}

std::string format_rub_summary(const RubSummary& s) {
  std::ostringstream o;
  o << "rub state: " << s.revolutions << " revolutions";
  if (s.revolutions == 0) {
    o << " (none complete)\n";
    return o.str();
  }
  o << ", dominant " << to_string(s.dominant) << ", final " << to_string(s.final_state) << "\n";
  o << "  revolutions per state:";
  for (int i = 0; i < kRubStateCount; ++i)
    o << (i ? ", " : " ") << to_string(static_cast<RubState>(i)) << " "
      << s.histogram[static_cast<size_t>(i)];
  o << "\n  contact fraction " << s.contact_fraction << ", impacts " << s.impacts
    << ", whirl/spin ratio " << s.min_whirl_ratio << " .. " << s.max_whirl_ratio << "\n";
  o << "  contact force peak " << s.peak_force << " N, mean " << s.mean_force
    << " N; max orbit radius " << s.max_radius << " m\n";
  return o.str();
}

}  // namespace rubsim::rotor
