#include "app/measured_command.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "app/measurement.h"
#include "app/rotor_scenario.h"
#include "base/format.h"
#include "engine/h5_series.h"
#include "rotor/model/rub_observer.h"
#include "rotor/rub_state.h"

namespace rubsim {

namespace {

std::string text_of(const std::string& map) {
  if (!map.empty() && map[0] == '{') return map;
  std::ifstream in(map, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::pair<double, double> parse_range(const std::string& text) {
  std::istringstream in(text);
  double a = 0.0, b = 0.0;
  char comma = 0;
  if (!(in >> a >> comma >> b) || comma != ',' || !(in >> std::ws).eof() || !(b > a))
    throw MeasurementError("--t-range takes A,B in seconds with A < B, got '" + text + "'");
  return {a, b};
}

/// The report of what was read: one line for the file, one per quantity.
std::string describe(const MeasuredRecord& rec, const ColumnMap& map) {
  std::ostringstream o;
  const double span = rec.t.back() - rec.t.front();
  o << "measured: " << rec.file << " (" << to_string(rec.format);
  if (rec.format == ColumnMap::Format::kCsv)
    o << ", delimiter '" << (rec.delimiter == '\t' ? std::string("tab")
                             : rec.delimiter == ' ' ? std::string("blanks")
                                                    : std::string(1, rec.delimiter))
      << "', decimal '" << rec.decimal << "'";
  o << "): " << rec.rows << " rows, " << rec.t.size() << " kept";
  if (rec.skipped > 0) o << ", " << rec.skipped << " skipped (no value; first at " << rec.first_skipped << ")";
  o << "\n  time    t = " << rec.t.front() << " .. " << rec.t.back() << " s, "
    << (static_cast<double>(rec.t.size()) - 1.0) / span << " Hz mean rate";
  if (map.rate > 0.0)
    o << " (rate " << map.rate << " Hz)";
  else
    o << " <- " << map.time.describe() << (map.time.unit.empty() ? "" : " [" + map.time.unit + "]");
  if (map.time_offset != 0.0) o << ", time_offset " << map.time_offset << " s";
  o << "\n";
  for (const MeasuredColumn& c : rec.columns) {
    const auto [lo, hi] = std::minmax_element(c.v.begin(), c.v.end());
    o << "  " << std::left << std::setw(8) << c.spec.quantity << std::right << "<- "
      << c.spec.describe() << " [" << (c.spec.unit.empty() ? si_unit(c.spec.dimension) : c.spec.unit)
      << "]";
    if (c.spec.scale != 1.0) o << " x " << c.spec.scale;
    if (c.spec.offset != 0.0) o << " offset " << c.spec.offset;
    if (!c.spec.at.empty()) o << " at " << c.spec.at;
    o << ": " << *lo << " .. " << *hi << " " << si_unit(c.spec.dimension) << "\n";
  }
  return o.str();
}

/// (MR1)-(MR3) the classifier's history from the record.
rotor::RubHistory history_of(const MeasuredRecord& rec, const MeasuredArgs& args,
                             const std::pair<double, double>& range) {
  auto need = [&](const char* q) {
    const MeasuredColumn* c = rec.find(q);
    if (c == nullptr)
      throw MeasurementError(rec.file + ": --rubstate needs the quantity '" + q +
                             "' in the column map");
    return c;
  };
  const MeasuredColumn* x = need("x");
  const MeasuredColumn* y = need("y");
  const MeasuredColumn* angle = rec.find("angle");
  const MeasuredColumn* speed = rec.find("speed");
  if (angle == nullptr && speed == nullptr)
    throw MeasurementError(rec.file + ": --rubstate needs the spin: the quantity 'angle' or "
                                      "'speed' in the column map");
  const MeasuredColumn* force = rec.find("force");
  const MeasuredColumn* fx = rec.find("force_x");
  const MeasuredColumn* fy = rec.find("force_y");
  const MeasuredColumn* flag = rec.find("contact");
  const bool has_force = force != nullptr || (fx != nullptr && fy != nullptr);
  if (!has_force && flag == nullptr && !args.contact_radius)
    throw MeasurementError(rec.file + ": no force in the column map (force, or force_x and "
                              "force_y) and no contact flag (contact): give --contact-radius R [m] (contact "
                                      "where the orbit radius >= R)");
  if (!args.clearance || !(*args.clearance > 0.0) || !std::isfinite(*args.clearance))
    throw MeasurementError("--rubstate needs --clearance C [m], C > 0");
  if (!(args.contact_force >= 0.0) || !std::isfinite(args.contact_force))
    throw MeasurementError("--contact-force must be >= 0 N, got " + num(args.contact_force));
  rotor::RubHistory h;
  h.delta0 = *args.clearance;
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    if (rec.t[k] < range.first || rec.t[k] > range.second) continue;
    h.t.push_back(rec.t[k]);
    h.x.push_back(x->v[k]);
    h.y.push_back(y->v[k]);
    if (angle != nullptr)
      h.gamma.push_back(angle->v[k]);
    else
      h.Omega.push_back(speed->v[k]);
    if (has_force) {
      const double f = force != nullptr ? force->v[k] : std::hypot(fx->v[k], fy->v[k]);
      h.la_N.push_back(std::max(0.0, f));  // (MR3)
    }
    if (flag != nullptr)
      h.contact.push_back(flag->v[k] > 0.5 ? 1 : 0);
    else if (!has_force)
      h.contact.push_back(std::hypot(x->v[k], y->v[k]) >= *args.contact_radius ? 1 : 0);
  }
  if (h.t.size() < 2)
    throw MeasurementError(rec.file + ": fewer than 2 rows in --t-range " + args.t_range);
  return h;
}

std::string revolution_table(const rotor::RubClassification& c) {
  std::ostringstream o;
  o << "  rev  t_begin [s]  t_end [s]  state                          f_c [-]  impacts  r_w [-]  "
       "peak la_N [N]\n";
  for (const rotor::RevolutionStats& r : c.revolutions)
    o << "  " << std::setw(3) << r.index << "  " << std::fixed << std::setprecision(4)
      << std::setw(11) << r.t_begin << "  " << std::setw(9) << r.t_end << "  " << std::left
      << std::setw(29) << rotor::to_string(r.state) << std::right << "  " << std::setprecision(3)
      << std::setw(7) << r.contact_fraction << "  " << std::setw(7) << r.impacts << "  "
      << std::setw(7) << r.whirl_ratio << "  " << std::setprecision(1) << std::setw(13)
      << r.peak_force << "\n";
  return o.str();
}

/// The export: measured/data and, with --rubstate (history and classification given), the rub
/// state in the series a run's rub-state observer writes (rotor/model/rub_observer.h).
void write_export(const std::string& path, const MeasuredRecord& rec, const MeasuredArgs& args,
                  const rotor::RubHistory* history,
                  const rotor::RubClassification* classification) {
  H5Writer out(path);
  out.set_attribute("", "Description",
                    "rubsim measured record (docs/measurement-format.md), read from " + rec.file);
  out.set_attribute("", "measured file", rec.file);
  out.set_attribute("", "column map", text_of(args.map));
  out.set_attribute("", "rows", static_cast<std::int64_t>(rec.rows));
  out.set_attribute("", "skipped rows", static_cast<std::int64_t>(rec.skipped));
  std::vector<std::string> labels = {"time"};
  std::vector<std::string> sources;
  for (const MeasuredColumn& c : rec.columns) {
    labels.push_back(c.spec.quantity + " [" + si_unit(c.spec.dimension) + "]");
    sources.push_back(c.spec.quantity + " <- " + c.spec.describe() + " [" +
                      (c.spec.unit.empty() ? si_unit(c.spec.dimension) : c.spec.unit) + "]" +
                      (c.spec.at.empty() ? "" : " at " + c.spec.at));
  }
  const int s = out.add_series("measured", "measured record " + rec.file + " in SI units", labels,
                               1024);
  out.set_string_array_attribute("measured", "Source Columns", sources);
  std::vector<double> row(rec.columns.size());
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    for (std::size_t i = 0; i < rec.columns.size(); ++i) row[i] = rec.columns[i].v[k];
    out.append(s, rec.t[k], row.data(), static_cast<int>(row.size()));
  }
  if (history != nullptr && classification != nullptr) {
    const rotor::RubHistory& h = *history;
    const rotor::RubClassification& c = *classification;
    std::vector<int> ids;
    for (const ObserverSeries& series : rotor::rub_state_series(h.delta0)) {
      std::vector<std::string> l = series.labels;
      l.insert(l.begin(), "time");
      ids.push_back(out.add_series(series.group, series.description, l));
      for (const auto& [name, value] : series.numbers) out.set_attribute(series.group, name, value);
      for (const auto& [name, values] : series.string_tables)
        out.set_string_array_attribute(series.group, name, values);
    }
    for (const rotor::RevolutionStats& r : c.revolutions)
      out.append(ids[0], rotor::rub_state_row(r).data(), 9);
    for (std::size_t k = 0; k < h.t.size(); ++k) {
      const double phase_row[8] = {
          h.t[k], h.x[k], h.y[k], c.phase.empty() ? 0.0 : c.phase[k],
          c.phase_unwrapped.empty() ? 0.0 : c.phase_unwrapped[k], c.gamma.empty() ? 0.0 : c.gamma[k],
          h.la_N.empty() ? 0.0 : h.la_N[k],
          h.contact.empty() ? 0.0 : static_cast<double>(h.contact[k])};
      out.append(ids[1], phase_row, 8);
    }
  }
  out.close();
}

}  // namespace

void add_measured_command(CLI::App& app, MeasuredArgs& args) {
  CLI::App* m = app.add_subcommand(
      "measured", "read a measured record through its column map (docs/measurement-format.md): "
                  "report it, export it to HDF5, classify its rub state per revolution");
  m->add_option("MAP", args.map, "column map: a YAML file, or an inline YAML map '{file: ...}'")
      ->required();
  m->add_option("--file", args.file, "the data file, in place of the map's `file`");
  m->add_option("--time-shift", args.time_shift,
                "[s] added to every time, after the map's time_offset (an alignment found by "
                "rubsim compare)");
  m->add_option("-o,--output", args.output,
                "HDF5 file: measured/data in SI units (and the rub state with --rubstate)");
  m->add_flag("--rubstate", args.rubstate,
              "classify the orbit per revolution with the simulation's classifier "
              "(rotor/rub_state.h)");
  m->add_option("--clearance", args.clearance, "radial clearance [m] (--rubstate)");
  m->add_option("--contact-force", args.contact_force,
                "contact where the force exceeds this [N] (default 0; above the noise)");
  m->add_option("--contact-radius", args.contact_radius,
                "without a force column: contact where the orbit radius >= R [m]");
  m->add_option("--t-range", args.t_range, "A,B [s]: classify the rows with A <= t <= B");
  m->add_flag("-q,--quiet", args.quiet, "no report on stdout");
}

int measured_command(const MeasuredArgs& args) {
  ColumnMap map = read_column_map(args.map);
  if (!args.file.empty()) map.file = args.file;
  if (!std::isfinite(args.time_shift))
    throw MeasurementError("--time-shift must be finite, got " + num(args.time_shift));
  map.time_offset += args.time_shift;
  const MeasuredRecord rec = read_measured(map);
  if (!args.quiet) std::cout << describe(rec, map);
  std::pair<double, double> range{-INFINITY, INFINITY};
  if (!args.t_range.empty()) range = parse_range(args.t_range);
  rotor::RubHistory history;
  rotor::RubClassification classification;
  if (args.rubstate) {
    history = history_of(rec, args, range);
    try {
      rotor::RubStateOptions options;  // the simulation's thresholds (RS5-RS9)
      options.contact_force_threshold = args.contact_force;  // (MR3)
      classification = rotor::classify_rub(history, options);
    } catch (const std::invalid_argument& e) {
      throw MeasurementError(rec.file + ": " + e.what());
    }
  } else if (args.clearance || args.contact_radius || !args.t_range.empty()) {
    throw MeasurementError("--clearance, --contact-radius and --t-range belong to --rubstate");
  }
  if (!args.output.empty()) {
    {
      std::ofstream probe(args.output, std::ios::app | std::ios::binary);
      if (!probe) throw MeasurementError("cannot write the output file '" + args.output + "'");
    }
    write_export(args.output, rec, args, args.rubstate ? &history : nullptr,
                 args.rubstate ? &classification : nullptr);
  }
  if (!args.quiet) {
    if (args.rubstate)
      std::cout << format_run_rub_summary(classification, history.delta0)
                << revolution_table(classification);
    if (!args.output.empty()) std::cout << "output: " << args.output << "\n";
  }
  return 0;
}

}  // namespace rubsim
