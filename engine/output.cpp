#include "engine/output.h"

#include <algorithm>
#include <limits>
#include <string>

#include "base/format.h"
#include "engine/stages.h"

namespace rubsim {

namespace {

std::vector<std::string> body_labels(const Body& b) {
  std::vector<std::string> l{"time"};
  switch (b.kind) {
    case BodyKind::kPlanar:
      l.insert(l.end(), {"x [m]", "y [m]", "phi [rad]", "vx [m/s]", "vy [m/s]", "omega [rad/s]"});
      break;
    case BodyKind::kSpatial:
      l.insert(l.end(), {"x [m]", "y [m]", "z [m]", "p_w [-]", "p_x [-]", "p_y [-]", "p_z [-]",
                         "vx [m/s]", "vy [m/s]", "vz [m/s]", "omega_x (body) [rad/s]",
                         "omega_y (body) [rad/s]", "omega_z (body) [rad/s]"});
      break;
    case BodyKind::kLinear:
      for (int i = 0; i < b.nq; ++i)
        l.push_back(b.q_labels.empty() ? "q[" + std::to_string(i) + "] [-]"
                                       : b.q_labels[static_cast<size_t>(i)]);
      for (int i = 0; i < b.nu; ++i)
        l.push_back(b.u_labels.empty() ? "u[" + std::to_string(i) + "] [-]"
                                       : b.u_labels[static_cast<size_t>(i)]);
      break;
  }
  return l;
}

/// "name [unit]", or the name as it is when it ends in its own "[unit]".
std::string with_unit(const std::string& name, const std::string& unit) {
  if (!name.empty() && name.back() == ']') return name;
  return name + " [" + (unit.empty() ? std::string("-") : unit) + "]";
}

/// The unit in a label "<quantity> [<unit>]"; "-" without one.
std::string unit_of(const std::string& label) {
  const size_t open = label.rfind('[');
  if (label.empty() || label.back() != ']' || open == std::string::npos) return "-";
  return label.substr(open + 1, label.size() - open - 2);
}

/// Unit of a sensor's measured value (Sensor::unit, else from its kind).
std::string sensor_unit(const Model& model, const Sensor& sensor) {
  if (!sensor.unit.empty()) return sensor.unit;
  switch (sensor.kind) {
    case SensorKind::kPosition: return "m";
    case SensorKind::kVelocity: return "m/s";
    case SensorKind::kAngle: return "rad";
    case SensorKind::kAngularVelocity: return "rad/s";
    case SensorKind::kContactForce: return "N";
    case SensorKind::kSignal: {
      const Signal& sig = model.signals[static_cast<size_t>(sensor.signal)];
      return sig.name.back() == ']' ? unit_of(sig.name) : sig.unit;
    }
    case SensorKind::kElementOutput: {
      const auto labels = model.force_elements[static_cast<size_t>(sensor.element)]->output_labels();
      return static_cast<size_t>(sensor.column) < labels.size()
                 ? unit_of(labels[static_cast<size_t>(sensor.column)])
                 : "-";
    }
    case SensorKind::kCustom: return "-";
  }
  return "-";
}

double row_velocity(const ConstraintRow& row, const Eigen::VectorXd& u) {
  double gd = row.w;
  for (int k = 0; k < row.ndof; ++k) gd += row.W[k] * u(row.dof[k]);
  return gd;
}

/// (O3) an observer's rows into its series of the writer.
class SeriesRows final : public ObserverRows {
 public:
  SeriesRows(H5Writer& writer, const std::vector<int>& ids) : writer_(writer), ids_(ids) {}
  void append(int series, const double* row, int n) override {
    writer_.append(ids_[static_cast<size_t>(series)], row, n);
  }

 private:
  H5Writer& writer_;
  const std::vector<int>& ids_;
};

}  // namespace

Output::Output(const Model& model, const std::string& path)
    : writer_(path), last_row_time_(std::numeric_limits<double>::quiet_NaN()) {
  const Options& o = model.options;
  writer_.set_attribute("", "rubsim model", model.description);
  writer_.set_attribute("", "integrator", to_string(o.integrator));
  writer_.set_attribute("", "dt [s]", o.dt);
  writer_.set_attribute("", "theta", o.theta);
  writer_.set_attribute("", "explicit forces at", to_string(o.explicit_forces_at));
  writer_.set_attribute("", "t_end [s]", o.t_end);
  writer_.set_attribute("", "output interval [s]", o.output_interval);
  writer_.create_group("objects", "bodies: positions q and velocities u");
  writer_.create_group("links", "contacts and joints: gaps, relative velocities, impulses, forces");
  writer_.create_group("observers", "derived quantities");
  size_t width = 0;
  for (const Body& b : model.bodies) {
    const auto labels = body_labels(b);
    width = std::max(width, labels.size());
    body_series_.push_back(writer_.add_series("objects/" + b.name,
                                              std::string(to_string(b.kind)) + " body", labels));
  }
  const char* t_names[2] = {"T1", "T2"};
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const Contact& k = model.contacts[c];
    const int nt = model.contact_rows[c] - 1;
    std::vector<std::string> l{"time", "g_N [m]", "gd_N [m/s]"};
    for (int i = 0; i < nt; ++i) l.push_back(std::string("gd_") + t_names[i] + " [m/s]");
    l.push_back("La_N (impulse) [N s]");
    for (int i = 0; i < nt; ++i) l.push_back(std::string("La_") + t_names[i] + " (impulse) [N s]");
    l.push_back("la_N (average force over the output interval) [N]");
    for (int i = 0; i < nt; ++i)
      l.push_back(std::string("la_") + t_names[i] + " (average force over the output interval) [N]");
    l.push_back("active [-]");
    width = std::max(width, l.size());
    contact_series_.push_back(writer_.add_series(
        "links/" + k.name,
        std::string(to_string(k.kind)) + " contact, mu = " + num(k.mu) + ", e = " + num(k.e), l));
    writer_.set_attribute("links/" + k.name, "mu [-]", k.mu);
    writer_.set_attribute("links/" + k.name, "e [-]", k.e);
  }
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const Joint& k = model.joints[j];
    const int n = model.joint_rows[j];
    std::vector<std::string> l{"time"};
    for (int i = 0; i < n; ++i) l.push_back("g_B[" + std::to_string(i) + "] [m or rad]");
    for (int i = 0; i < n; ++i) l.push_back("La_B[" + std::to_string(i) + "] (impulse) [N s or N m s]");
    for (int i = 0; i < n; ++i)
      l.push_back("la_B[" + std::to_string(i) + "] (average force over the output interval) [N or N m]");
    width = std::max(width, l.size());
    joint_series_.push_back(writer_.add_series("links/" + k.name,
                                               std::string(to_string(k.kind)) + " joint", l));
  }
  for (const auto& element : model.force_elements) {
    std::vector<std::string> l = element->output_labels();
    if (l.empty()) {
      element_series_.push_back(-1);
      continue;
    }
    l.insert(l.begin(), "time");
    width = std::max(width, l.size());
    element_series_.push_back(writer_.add_series("links/" + element->name(), "force element", l));
  }
  if (!model.signals.empty()) {
    std::vector<std::string> l{"time"};
    for (const Signal& sig : model.signals) l.push_back(with_unit(sig.name, sig.unit));
    width = std::max(width, l.size());
    signal_series_ = writer_.add_series("observers/signals",
                                        "signals held by the sampled controllers (zero-order hold)", l);
  }
  if (!model.sensors.empty()) {
    std::vector<std::string> l{"time"};
    for (const Sensor& sen : model.sensors) l.push_back(with_unit(sen.name, sensor_unit(model, sen)));
    width = std::max(width, l.size());
    sensor_series_ = writer_.add_series(
        "observers/sensors", "the last value each sensor gave a controller (latency, noise, quantum)", l);
  }
  if (!model.controllers.empty())
    writer_.create_group("controllers", "sampled controllers: their own state (values at the last sample)");
  for (const ControllerSlot& slot : model.controllers) {
    std::vector<std::string> l = slot.controller->output_labels();
    if (l.empty()) {
      controller_series_.push_back(-1);
      continue;
    }
    l.insert(l.begin(), "time");
    width = std::max(width, l.size());
    controller_series_.push_back(writer_.add_series(
        "controllers/" + slot.controller->name(),
        "sampled controller, T_c = " + num(slot.period) + " s", l));
    writer_.set_attribute("controllers/" + slot.controller->name(), "T_c [s]", slot.period);
  }
  energy_series_ = writer_.add_series("observers/energy", "mechanical energy",
                                      {"time", "kinetic [J]", "potential [J]", "total [J]"});
  solver_series_ = writer_.add_series(
      "solver", "contact solver statistics: the last step before each row, and the worst since the previous row",
      {"time", "iterations [-]", "residual [-]", "change of La [N s]",
       "status [0 converged, 1 max iterations, 2 diverged]", "active contacts [-]",
       "max penetration [m]", "max joint violation [m or rad]", "correction iterations [-]",
       "retried [-]", "steps since last row [-]", "max iterations since last row [-]",
       "max residual since last row [-]", "non-converged steps since last row [-]",
       "max penetration since last row [m]"});
  for (const auto& observer : model.observers) {
    std::vector<int> ids;
    for (const ObserverSeries& series : observer->series(model)) {
      std::vector<std::string> l = series.labels;
      l.insert(l.begin(), "time");
      const int id = writer_.add_series(series.group, series.description, l);
      for (const auto& [name, value] : series.numbers) writer_.set_attribute(series.group, name, value);
      for (const auto& [name, values] : series.string_tables)
        writer_.set_string_array_attribute(series.group, name, values);
      ids.push_back(id);
    }
    observer_series_.push_back(std::move(ids));
  }
  row_.assign(std::max<size_t>(width, 16), 0.0);
  writer_.start_swmr();
}

void Output::write(const Model& model, Data& data) {
  double* r = row_.data();
  auto interval_force = [&](int row) { return average_force(model, data, row); };  // (S11a)
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    r[0] = data.t;
    std::copy_n(data.q.data() + b.q_offset, b.nq, r + 1);
    std::copy_n(data.u.data() + b.u_offset, b.nu, r + 1 + b.nq);
    writer_.append(body_series_[i], r, 1 + b.nq + b.nu);
  }
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    const int first = model.contact_row[c], n = model.contact_rows[c];
    int k = 0;
    r[k++] = data.t;
    r[k++] = data.g_end(first);
    for (int i = 0; i < n; ++i) r[k++] = row_velocity(data.rows[static_cast<size_t>(first + i)], data.u);
    for (int i = 0; i < n; ++i) r[k++] = data.La(first + i);
    for (int i = 0; i < n; ++i) r[k++] = interval_force(first + i);
    r[k++] = (data.active[c] || data.interval_stats.active[c]) ? 1.0 : 0.0;
    writer_.append(contact_series_[c], r, k);
  }
  for (size_t j = 0; j < model.joints.size(); ++j) {
    const int first = model.joint_row[j], n = model.joint_rows[j];
    int k = 0;
    r[k++] = data.t;
    for (int i = 0; i < n; ++i) r[k++] = data.g_end(first + i);
    for (int i = 0; i < n; ++i) r[k++] = data.La(first + i);
    for (int i = 0; i < n; ++i) r[k++] = interval_force(first + i);
    writer_.append(joint_series_[j], r, k);
  }
  for (size_t e = 0; e < model.force_elements.size(); ++e) {
    if (element_series_[e] < 0) continue;
    r[0] = data.t;
    model.force_elements[e]->output(model, data, r + 1);
    writer_.append(element_series_[e], r, writer_.columns(element_series_[e]));
  }
  if (signal_series_ >= 0) {
    r[0] = data.t;
    std::copy_n(data.signals.data(), data.signals.size(), r + 1);
    writer_.append(signal_series_, r, 1 + static_cast<int>(data.signals.size()));
  }
  if (sensor_series_ >= 0) {
    r[0] = data.t;
    for (size_t i = 0; i < data.sensors.size(); ++i) r[1 + i] = data.sensors[i].measured;
    writer_.append(sensor_series_, r, 1 + static_cast<int>(data.sensors.size()));
  }
  for (size_t c = 0; c < model.controllers.size(); ++c) {
    if (controller_series_[c] < 0) continue;
    r[0] = data.t;
    model.controllers[c].controller->output(*data.controllers[c].state, r + 1);
    writer_.append(controller_series_[c], r, writer_.columns(controller_series_[c]));
  }
  const double T = kinetic_energy(model, data), V = potential_energy(model, data);
  r[0] = data.t;
  r[1] = T;
  r[2] = V;
  r[3] = T + V;
  writer_.append(energy_series_, r, 4);
  const StepStats& s = data.step_stats;
  const IntervalStats& is = data.interval_stats;
  const double stats[15] = {data.t, static_cast<double>(s.solve.iterations), s.solve.residual,
                            s.solve.change, static_cast<double>(s.solve.status),
                            static_cast<double>(s.active_contacts), s.max_penetration,
                            s.max_joint_violation, static_cast<double>(s.correction.iterations),
                            s.retried ? 1.0 : 0.0, static_cast<double>(is.steps),
                            static_cast<double>(is.max_iterations), is.max_residual,
                            static_cast<double>(is.nonconverged), is.max_penetration};
  writer_.append(solver_series_, stats, 15);
  last_row_time_ = data.t;
}

void Output::observe(const Model& model, Data& data) {
  for (size_t o = 0; o < model.observers.size(); ++o) {
    if (!data.observers[o]) continue;
    SeriesRows rows(writer_, observer_series_[o]);
    model.observers[o]->observe(model, data, *data.observers[o], rows);
  }
}

}  // namespace rubsim
