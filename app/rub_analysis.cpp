#include "app/rub_analysis.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "app/scenario.h"
#include "engine/data.h"
#include "engine/element.h"
#include "engine/h5_series.h"

namespace rubsim {

namespace {

using rotor::RubHistory;
using rotor::RubState;

const char* const kForceLabel = "la_N (average force over the output interval) [N]";
const char* const kForceLabelBefore = "la_N (average force La_N/dt) [N]";  // files before (S11a)
const char* const kActiveLabel = "active [-]";

std::string frame_list(const Model& model) {
  std::string out;
  for (size_t i = 0; i < model.frames.size() && i < 24; ++i)
    out += (i ? ", " : "") + model.frames[i].name;
  if (model.frames.size() > 24) out += ", ...";
  return out;
}

/// The body whose angle is the spin (RA3): spin_body, else the body of disk_frame.
int spin_body_index(const RubSpec& spec, const Model& model) {
  if (!spec.spin_body.empty()) return model.find_body(spec.spin_body);
  const int f = model.find_frame(spec.disk_frame);
  return f < 0 ? -1 : model.frames[static_cast<size_t>(f)].body;
}

int column(const std::vector<std::string>& labels, const std::string& label,
           const std::string& path, const std::string& group) {
  const auto it = std::find(labels.begin(), labels.end(), label);
  if (it == labels.end())
    throw std::runtime_error("'" + path + "': " + group + ": no column '" + label + "'");
  return static_cast<int>(it - labels.begin());
}

}  // namespace

void check_rub_spec(const RubSpec& spec, const Model& model) {
  auto check_frame = [&](const char* key, const std::string& name) {
    if (model.find_frame(name) < 0)
      throw std::invalid_argument(std::string("rub: ") + key + ": unknown frame '" + name +
                                  "'; frames: " + frame_list(model));
  };
  check_frame("disk_frame", spec.disk_frame);
  check_frame("ring_frame", spec.ring_frame);
  bool found = false;
  std::string contacts;
  for (const Contact& c : model.contacts) {
    found = found || c.name == spec.contact;
    contacts += (contacts.empty() ? "" : ", ") + c.name;
  }
  if (!found)
    throw std::invalid_argument("rub: contact: unknown contact '" + spec.contact +
                                "'; contacts: " + (contacts.empty() ? "none" : contacts));
  if (!(spec.clearance > 0.0) || !std::isfinite(spec.clearance))
    throw std::invalid_argument("rub: clearance [m]: must be > 0, got " +
                                std::to_string(spec.clearance));
  if (spec.spin == RubSpec::Spin::kConstant) return;
  const int b = spin_body_index(spec, model);
  if (b < 0)
    throw std::invalid_argument(
        spec.spin_body.empty()
            ? "rub: spin: frame '" + spec.disk_frame +
                  "' is on ground; give the spin body (spin: {body: NAME}) or a speed [rad/s]"
            : "rub: spin: unknown body '" + spec.spin_body + "'");
  const Body& body = model.bodies[static_cast<size_t>(b)];
  if (body.kind == BodyKind::kSpatial || (body.kind == BodyKind::kLinear && !body.spins))
    throw std::invalid_argument("rub: spin: body '" + body.name +
                                "' is neither planar nor a spinning rotor; give the spin speed "
                                "[rad/s] (spin: NUMBER)");
}

RubHistory rub_history_from_h5(const std::string& path, const Model& model, const RubSpec& spec) {
  check_rub_spec(spec, model);
  const int f_disk = model.find_frame(spec.disk_frame), f_ring = model.find_frame(spec.ring_frame);
  const int spin_body = spec.spin == RubSpec::Spin::kBody ? spin_body_index(spec, model) : -1;
  // (RA1) the bodies whose q the two frames (and the spin) need.
  std::vector<int> bodies;
  for (int b : {model.frames[static_cast<size_t>(f_disk)].body,
                model.frames[static_cast<size_t>(f_ring)].body, spin_body})
    if (b >= 0 && std::find(bodies.begin(), bodies.end(), b) == bodies.end()) bodies.push_back(b);
  std::vector<Eigen::MatrixXd> series;
  for (int b : bodies)
    series.push_back(read_series(path, "objects/" + model.bodies[static_cast<size_t>(b)].name));
  const std::string contact_group = "links/" + spec.contact;
  const Eigen::MatrixXd links = read_series(path, contact_group);
  const std::vector<std::string> labels = read_column_labels(path, contact_group);
  const bool before = std::find(labels.begin(), labels.end(), kForceLabelBefore) != labels.end();
  const int c_force = column(labels, before ? kForceLabelBefore : kForceLabel, path, contact_group);
  const int c_active = column(labels, kActiveLabel, path, contact_group);
  const Eigen::Index rows = links.rows();
  for (size_t i = 0; i < bodies.size(); ++i) {
    const Body& b = model.bodies[static_cast<size_t>(bodies[i])];
    const std::string group = "objects/" + b.name;
    if (series[i].rows() != rows)
      throw std::runtime_error("'" + path + "': " + group + " has " +
                               std::to_string(series[i].rows()) + " rows, " + contact_group +
                               " has " + std::to_string(rows));
    if (series[i].cols() != 1 + b.nq + b.nu)
      throw std::runtime_error("'" + path + "': " + group + " has " +
                               std::to_string(series[i].cols()) + " columns, body '" + b.name +
                               "' of the model needs " + std::to_string(1 + b.nq + b.nu));
  }
  Data data = make_data(model);
  RubHistory h;
  h.delta0 = spec.clearance;
  for (Eigen::Index k = 0; k < rows; ++k) {
    const double t = links(k, 0);
    if (t < spec.t_from) continue;
    for (size_t i = 0; i < bodies.size(); ++i) {
      const Body& b = model.bodies[static_cast<size_t>(bodies[i])];
      if (series[i](k, 0) != t)
        throw std::runtime_error("'" + path + "': objects/" + b.name + " row " + std::to_string(k) +
                                 " is at t = " + std::to_string(series[i](k, 0)) + " s, " +
                                 contact_group + " at " + std::to_string(t) + " s");
      data.q.segment(b.q_offset, b.nq) = series[i].row(k).segment(1, b.nq).transpose();
      data.u.segment(b.u_offset, b.nu) = series[i].row(k).segment(1 + b.nq, b.nu).transpose();
    }
    data.t = data.t_eval = t;
    evaluate_frames(model, data);
    const Eigen::Vector3d r = data.frames[static_cast<size_t>(f_disk)].r -
                              data.frames[static_cast<size_t>(f_ring)].r;  // (RA1)
    h.t.push_back(t);
    h.x.push_back(r.x());
    h.y.push_back(r.y());
    h.la_N.push_back(std::max(0.0, links(k, c_force)));  // (RA2)
    h.contact.push_back(links(k, c_active) > 0.5 ? 1 : 0);
    if (spec.spin == RubSpec::Spin::kConstant) {  // (RA3)
      h.gamma.push_back(spec.spin_speed * t);
    } else {
      const Body& b = model.bodies[static_cast<size_t>(spin_body)];
      h.gamma.push_back(b.kind == BodyKind::kPlanar ? data.q(b.q_offset + 2) : b.spin.integral(t));
    }
  }
  if (h.t.empty())
    throw std::runtime_error("'" + path + "': " + contact_group + ": no row at or after t = " +
                             std::to_string(spec.t_from) + " s (rub: from)");
  return h;
}

RubHistory rub_history_from_h5(const std::string& path, const RubSpec& spec) {
  const std::string text = read_string_attribute(path, "", "rubsim model");
  const Model model = parse_scenario(text, path + " (rubsim model)");
  return rub_history_from_h5(path, model, spec);
}

RubFigures rub_figures(const RubHistory& h, const rotor::RubStateOptions& options) {
  RubFigures f;
  const rotor::RubClassification c = rotor::classify_rub(h, options);
  f.summary = c.summary;
  const size_t n = h.t.size();
  double integral = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const double la = h.la_N.empty() ? 0.0 : h.la_N[k];
    f.peak_force = std::max(f.peak_force, la);
    if (k + 1 < n) integral += la * (h.t[k + 1] - h.t[k]);
    f.peak_deflection = std::max(f.peak_deflection, std::hypot(h.x[k], h.y[k]));
  }
  if (n > 1) f.mean_force = integral / (h.t[n - 1] - h.t[0]);
  if (!c.revolutions.empty()) f.whirl_ratio = c.revolutions.back().whirl_ratio;
  return f;
}

// ---- run-up / run-down ---------------------------------------------------------------------

SpeedCurve speed_curve(const RubHistory& history, const RunUpOptions& options) {
  SpeedCurve curve;
  const rotor::RubClassification c = rotor::classify_rub(history, options.rub);
  for (const rotor::RevolutionStats& r : c.revolutions)
    curve.revolutions.push_back({r.spin_angle / (r.t_end - r.t_begin), r});  // (RU1)
  // (RU2) settled states: a state counts once it holds for two revolutions in a row.
  const auto& revs = curve.revolutions;
  std::vector<RubState> settled(revs.size());
  for (size_t j = 0; j < revs.size(); ++j) {
    const RubState s = revs[j].stats.state;
    const bool holds = (j + 1 < revs.size() && revs[j + 1].stats.state == s) ||
                       (j > 0 && revs[j - 1].stats.state == s);
    settled[j] = holds || j == 0 ? s : settled[j - 1];
  }
  for (size_t j = 1; j < revs.size(); ++j) {
    if (settled[j] == settled[j - 1]) continue;
    const rotor::RevolutionStats &a = revs[j - 1].stats, &b = revs[j].stats;
    curve.jumps.push_back({revs[j - 1].Omega, revs[j].Omega, b.t_begin, settled[j - 1], settled[j],
                           a.mean_radius, b.mean_radius, a.mean_force, b.mean_force});
  }
  return curve;
}

RunUpAnalysis analyse_run_up(const RubHistory& up, const RubHistory& down,
                             const RunUpOptions& options) {
  RunUpAnalysis a;
  a.up = speed_curve(up, options);
  a.down = speed_curve(down, options);
  auto range = [](const SpeedCurve& c) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const RevolutionAtSpeed& r : c.revolutions) {
      lo = std::min(lo, r.Omega);
      hi = std::max(hi, r.Omega);
    }
    return std::pair<double, double>(lo, hi);
  };
  const auto [lo_up, hi_up] = range(a.up);
  const auto [lo_down, hi_down] = range(a.down);
  const double lo = std::max(lo_up, lo_down), hi = std::min(hi_up, hi_down);
  if (!(hi > lo))
    throw std::invalid_argument("run-up analysis: the run-up (" + std::to_string(lo_up) + " .. " +
                                std::to_string(hi_up) + " rad/s) and the run-down (" +
                                std::to_string(lo_down) + " .. " + std::to_string(hi_down) +
                                " rad/s) cover no common speed range");
  const double width = options.bin_width > 0.0 ? options.bin_width : (hi - lo) / 40.0;
  const int bins = std::max(1, static_cast<int>(std::ceil((hi - lo) / width - 1e-9)));
  // (RU3) majority state per bin; ties to the more severe state.
  auto bin_states = [&](const SpeedCurve& c, std::vector<int>& counts) {
    std::vector<std::array<int, rotor::kRubStateCount>> hist(static_cast<size_t>(bins));
    for (auto& row : hist) row.fill(0);
    for (const RevolutionAtSpeed& r : c.revolutions) {
      if (r.Omega < lo || r.Omega > hi) continue;
      const int i = std::min(bins - 1, static_cast<int>((r.Omega - lo) / width));
      ++hist[static_cast<size_t>(i)][static_cast<size_t>(r.stats.state)];
    }
    std::vector<RubState> states(static_cast<size_t>(bins), RubState::kUnclassified);
    counts.assign(static_cast<size_t>(bins), 0);
    for (int i = 0; i < bins; ++i) {
      int best = -1;
      for (int s = 0; s < rotor::kRubStateCount; ++s) {
        const int n = hist[static_cast<size_t>(i)][static_cast<size_t>(s)];
        counts[static_cast<size_t>(i)] += n;
        if (n == 0) continue;
        const int nb = best < 0 ? -1 : hist[static_cast<size_t>(i)][static_cast<size_t>(best)];
        if (n > nb || (n == nb && rotor::severity(static_cast<RubState>(s)) >
                                      rotor::severity(static_cast<RubState>(best))))
          best = s;
      }
      if (best >= 0) states[static_cast<size_t>(i)] = static_cast<RubState>(best);
    }
    return states;
  };
  std::vector<int> n_up, n_down;
  a.bin_up = bin_states(a.up, n_up);
  a.bin_down = bin_states(a.down, n_down);
  for (int i = 0; i < bins; ++i) a.bin_Omega.push_back(lo + (i + 0.5) * width);
  // (RU4) neighbouring disagreeing bins with the same pair of states form one band.
  for (int i = 0; i < bins; ++i) {
    const size_t k = static_cast<size_t>(i);
    if (n_up[k] == 0 || n_down[k] == 0 || a.bin_up[k] == a.bin_down[k]) continue;
    const double b_lo = lo + i * width, b_hi = std::min(hi, lo + (i + 1) * width);
    if (!a.bands.empty() && a.bands.back().up == a.bin_up[k] &&
        a.bands.back().down == a.bin_down[k] &&
        std::abs(a.bands.back().Omega_high - b_lo) < 1e-9 * width) {
      a.bands.back().Omega_high = b_hi;
      continue;
    }
    a.bands.push_back({b_lo, b_hi, a.bin_up[k], a.bin_down[k]});
  }
  return a;
}

std::pair<RubHistory, RubHistory> split_at_top_speed(const RubHistory& h) {
  const size_t n = h.t.size();
  if (n < 3)
    throw std::invalid_argument("run-up split: the history has " + std::to_string(n) +
                                " samples, needs at least 3");
  size_t top = 0;
  double best = -std::numeric_limits<double>::infinity();
  for (size_t k = 1; k + 1 < n; ++k) {
    const double Omega = h.gamma.empty()
                             ? h.Omega[k]
                             : (h.gamma[k + 1] - h.gamma[k - 1]) / (h.t[k + 1] - h.t[k - 1]);
    if (Omega > best) {
      best = Omega;
      top = k;
    }
  }
  auto part = [&](size_t first, size_t last) {
    RubHistory p;
    p.delta0 = h.delta0;
    auto cut = [&](const auto& v, auto& out) {
      if (!v.empty())
        out.assign(v.begin() + static_cast<long>(first), v.begin() + static_cast<long>(last) + 1);
    };
    cut(h.t, p.t);
    cut(h.x, p.x);
    cut(h.y, p.y);
    cut(h.gamma, p.gamma);
    cut(h.Omega, p.Omega);
    cut(h.contact, p.contact);
    cut(h.la_N, p.la_N);
    return p;
  };
  return {part(0, top), part(top, n - 1)};
}

namespace {

void print_curve(std::ostringstream& out, const char* name, const SpeedCurve& c) {
  out << name << ": " << c.revolutions.size() << " revolutions\n"
      << "  rev   t [s]  Omega [rad/s]  Omega [rpm]  state               f_c [-]  r_w [-]  "
         "peak la_N [N]  mean la_N [N]  mean radius [m]\n";
  for (const RevolutionAtSpeed& r : c.revolutions) {
    const rotor::RevolutionStats& s = r.stats;
    out << "  " << std::setw(3) << s.index << " " << std::setw(7) << std::fixed
        << std::setprecision(3) << s.t_begin << " " << std::setw(14) << std::setprecision(2)
        << r.Omega << " " << std::setw(12) << std::setprecision(1) << r.Omega * 30.0 / M_PI << "  "
        << std::left << std::setw(18) << rotor::to_string(s.state) << std::right << " "
        << std::setw(8) << std::setprecision(3) << s.contact_fraction << " " << std::setw(8)
        << std::setprecision(3) << s.whirl_ratio << " " << std::setw(14) << std::setprecision(2)
        << s.peak_force << " " << std::setw(14) << s.mean_force << " " << std::setw(16)
        << std::scientific << std::setprecision(4) << s.mean_radius << "\n";
    out.unsetf(std::ios::floatfield);
  }
  out << name << " jumps: " << (c.jumps.empty() ? "none" : "") << "\n";
  for (const RubJump& j : c.jumps)
    out << "  at " << std::fixed << std::setprecision(2) << j.Omega_before << " -> "
        << j.Omega_after << " rad/s (t = " << std::setprecision(3) << j.t
        << " s): " << rotor::to_string(j.from) << " -> " << rotor::to_string(j.to)
        << ", mean radius " << std::scientific << std::setprecision(3) << j.radius_before << " -> "
        << j.radius_after << " m, mean force " << std::fixed << std::setprecision(2)
        << j.force_before << " -> " << j.force_after << " N\n";
  out.unsetf(std::ios::floatfield);
}

}  // namespace

std::string format_run_up(const RunUpAnalysis& a) {
  std::ostringstream out;
  print_curve(out, "run-up", a.up);
  print_curve(out, "run-down", a.down);
  out << "hysteresis (run-up and run-down disagree): " << (a.bands.empty() ? "none" : "") << "\n";
  for (const HysteresisBand& b : a.bands)
    out << "  " << std::fixed << std::setprecision(2) << b.Omega_low << " .. " << b.Omega_high
        << " rad/s (" << std::setprecision(1) << b.Omega_low * 30.0 / M_PI << " .. "
        << b.Omega_high * 30.0 / M_PI << " rpm): up " << rotor::to_string(b.up) << ", down "
        << rotor::to_string(b.down) << "\n";
  return out.str();
}

std::string run_up_csv(const RunUpAnalysis& a) {
  std::ostringstream out;
  out.precision(10);
  out << "run,revolution,t_begin [s],Omega [rad/s],state,contact fraction [-],impacts [-],"
         "whirl ratio [-],peak force [N],mean force [N],mean radius [m]\n";
  for (const auto& [name, curve] :
       {std::pair<const char*, const SpeedCurve*>{"up", &a.up}, {"down", &a.down}})
    for (const RevolutionAtSpeed& r : curve->revolutions) {
      const rotor::RevolutionStats& s = r.stats;
      out << name << "," << s.index << "," << s.t_begin << "," << r.Omega << ","
          << rotor::to_string(s.state) << "," << s.contact_fraction << "," << s.impacts << ","
          << s.whirl_ratio << "," << s.peak_force << "," << s.mean_force << "," << s.mean_radius
          << "\n";
    }
  return out.str();
}

RunForces run_forces(const rotor::RubHistory& h, double t_from) {
  RunForces f;
  f.t_from = t_from;
  const size_t n = h.t.size();
  size_t k0 = static_cast<size_t>(std::lower_bound(h.t.begin(), h.t.end(), t_from) - h.t.begin());
  if (k0 >= n)
    throw std::invalid_argument("twin comparison: no sample at or after t = " + std::to_string(t_from) +
                                " s (the run ends at " + (n ? std::to_string(h.t.back()) : "-") + " s)");
  double impulse = 0.0;
  const bool has_gamma = h.gamma.size() == n;
  for (size_t k = k0; k < n; ++k) {
    const double la = h.la_N.empty() ? 0.0 : std::max(0.0, h.la_N[k]);
    f.peak_force = std::max(f.peak_force, la);
    if (has_gamma && h.gamma[k] >= h.gamma[k0] + 2.0 * M_PI)
      f.peak_after_first_revolution = std::max(f.peak_after_first_revolution, la);
    if (k + 1 < n) impulse += la * (h.t[k + 1] - h.t[k]);
    ++f.samples;
  }
  const double span = h.t[n - 1] - h.t[k0];
  f.mean_force = span > 0.0 ? impulse / span : f.peak_force;
  if (k0 + 1 < n) f.row_interval = h.t[k0 + 1] - h.t[k0];
  return f;
}

rotor::RubHistory rotor_phase_from_h5(const std::string& path) {
  const std::string group = "observers/rotor_phase";
  const Eigen::MatrixXd m = read_series(path, group);
  const std::vector<std::string> labels = read_column_labels(path, group);
  const int cx = column(labels, "x [m]", path, group), cy = column(labels, "y [m]", path, group);
  const int cf = column(labels, "la_N (contact force) [N]", path, group);
  const int cg = column(labels, "gamma [rad]", path, group);
  rotor::RubHistory h;
  for (Eigen::Index k = 0; k < m.rows(); ++k) {
    h.t.push_back(m(k, 0));
    h.x.push_back(m(k, cx));
    h.y.push_back(m(k, cy));
    h.la_N.push_back(m(k, cf));
    h.gamma.push_back(m(k, cg));
  }
  return h;
}

std::string format_twin_comparison(const RunForces& c, const RunForces& u,
                                   const std::string& twin_path) {
  auto reduction = [](double controlled, double uncontrolled) {
    std::ostringstream o;
    if (uncontrolled > 0.0)
      o << std::fixed << std::setprecision(1) << -100.0 * (1.0 - controlled / uncontrolled) << " %";
    else
      o << "n/a";
    return o.str();
  };
  std::ostringstream o;
  o << "against the uncontrolled twin " << twin_path << " (both from t = " << c.t_from << " s):\n"
    << std::setprecision(4)
    << "  peak force:           " << c.peak_force << " N against " << u.peak_force << " N ("
    << reduction(c.peak_force, u.peak_force) << ")\n"
    << "  mean force:           " << c.mean_force << " N against " << u.mean_force << " N ("
    << reduction(c.mean_force, u.mean_force) << ")\n"
    << "  peak after 1st rev.:  " << c.peak_after_first_revolution << " N against "
    << u.peak_after_first_revolution << " N ("
    << reduction(c.peak_after_first_revolution, u.peak_after_first_revolution) << ")\n";
  // (S11a) a row's force is the average over its output interval: impact peaks compare only at
  // equal intervals
  const double a = c.row_interval, b = u.row_interval;
  if (a > 0.0 && b > 0.0 && std::abs(a - b) > 1e-6 * std::max(a, b))
    o << "  note: rows every " << a << " s here, every " << b
      << " s in the twin: impact peaks are averages over different intervals (docs/theory.md "
         "(S11a))\n";
  return o.str();
}

}  // namespace rubsim
