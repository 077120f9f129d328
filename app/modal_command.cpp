#include "app/modal_command.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "engine/h5_series.h"
#include "rotor/beam_element.h"

namespace rubsim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerRpm = kPi / 30.0;
/// Standing modes below this [rad/s] are rigid-body modes (free torsion, free-free shafts; their
/// computed omega is round-off, ~1e-3 rad/s).
constexpr double kRigidOmega = 0.1;

double hz(double omega) { return omega / (2.0 * kPi); }

const char* kind_name(rotor::ModeKind k) {
  switch (k) {
    case rotor::ModeKind::kBendingX:
      return "bending x";
    case rotor::ModeKind::kBendingY:
      return "bending y";
    case rotor::ModeKind::kTorsion:
      return "torsion";
  }
  return "?";
}

double whirl_code(rotor::Whirl w) {
  return w == rotor::Whirl::kForward ? 1.0 : w == rotor::Whirl::kBackward ? -1.0 : 0.0;
}

const char* whirl_letter(rotor::Whirl w) {
  return w == rotor::Whirl::kForward ? "F" : w == rotor::Whirl::kBackward ? "B" : "-";
}

rotor::NodeDof shape_dof(rotor::ModeKind k) {
  return k == rotor::ModeKind::kBendingX   ? rotor::NodeDof::kUx
         : k == rotor::ModeKind::kBendingY ? rotor::NodeDof::kUy
                                           : rotor::NodeDof::kPhi;
}

std::string fmt(double x, int precision = 6) {
  std::ostringstream s;
  s << std::setprecision(precision) << x;
  return s.str();
}

}  // namespace

std::vector<double> parse_speed_range(const std::string& text) {
  const std::string what = "--speeds '" + text + "': expected A:B:N (speeds [rpm], N points)";
  double a = 0.0, b = 0.0;
  long n = 0;
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  in >> a >> c1 >> b >> c2 >> n;
  if (!in || c1 != ':' || c2 != ':' || !(in >> std::ws).eof())
    throw std::invalid_argument(what);
  if (!std::isfinite(a) || !std::isfinite(b) || a < 0.0 || b < a)
    throw std::invalid_argument(what + "; needs 0 <= A <= B");
  if (n < 1 || n > 100000 || (n == 1 && a != b) || (n > 1 && a == b))
    throw std::invalid_argument(what + "; needs N >= 2 (N = 1 only with A = B)");
  std::vector<double> speeds;
  for (long i = 0; i < n; ++i)
    speeds.push_back(n == 1 ? a : a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1));
  return speeds;
}

ModalResult analyse_modal(const RotorScenario& scenario, const ModalSettings& settings) {
  if (settings.modes < 1) throw std::invalid_argument("--modes must be >= 1");
  const rotor::Rotor& r = scenario.rotor;
  ModalResult out;
  const std::vector<rotor::Mode> all = rotor::standing_modes(r);
  for (rotor::ModeKind k :
       {rotor::ModeKind::kBendingX, rotor::ModeKind::kBendingY, rotor::ModeKind::kTorsion}) {
    int taken = 0;
    for (const rotor::Mode& m : all)
      if (m.kind == k && taken < settings.modes) {
        out.standing.push_back(m);
        ++taken;
      }
  }
  std::vector<double> speeds_rpm = settings.speeds_rpm;
  if (speeds_rpm.empty()) {
    // 0 .. 1.5 x the `modes`-th elastic standing frequency, in 61 points, rounded to 100 rpm.
    std::vector<double> elastic;
    for (const rotor::Mode& m : all)
      if (m.omega > kRigidOmega) elastic.push_back(m.omega);
    std::sort(elastic.begin(), elastic.end());
    const double ref =
        elastic.empty() ? 100.0 * kRadPerRpm
                        : elastic[std::min<std::size_t>(elastic.size(),
                                                        static_cast<std::size_t>(settings.modes)) -
                                  1];
    const double top = std::ceil(1.5 * ref / kRadPerRpm / 100.0) * 100.0;
    for (int i = 0; i <= 60; ++i) speeds_rpm.push_back(top * i / 60.0);
  }
  std::vector<double> speeds;
  for (double n : speeds_rpm) speeds.push_back(n * kRadPerRpm);
  rotor::CampbellOptions options;
  options.n_modes = settings.modes;
  out.campbell = rotor::campbell(r, speeds, options);
  out.critical = rotor::critical_speeds(out.campbell, 1.0);
  out.notes = out.campbell.notes;
  out.warnings = out.campbell.warnings;
  for (std::size_t j = 0; j < out.campbell.tracks.size(); ++j) {
    const rotor::CampbellTrack& t = out.campbell.tracks[j];
    out.track_labels.push_back(std::to_string(j + 1) +
                               (t.torsional ? std::string("T") : std::string(whirl_letter(t.label))));
  }
  return out;
}

void print_modal(std::ostream& out, const RotorScenario& scenario, const ModalResult& result) {
  const rotor::Rotor& r = scenario.rotor;
  out << "rotor '" << scenario.name << "'"
      << (scenario.rig.empty() ? std::string() : " (rig " + scenario.rig + ")") << ": "
      << r.n_nodes << " nodes, " << r.elements.size() << " elements, " << r.n_dofs
      << " DOFs, shaft length " << fmt(r.z.back()) << " m\n\n";
  out << "standing modes (non-rotating, undamped):\n";
  out << "    #  kind          f [Hz]   omega [rad/s]\n";
  for (std::size_t i = 0; i < result.standing.size(); ++i) {
    const rotor::Mode& m = result.standing[i];
    char line[128];
    std::snprintf(line, sizeof line, "  %3zu  %-9s %11.4f %15.4f%s\n", i + 1, kind_name(m.kind),
                  hz(m.omega), m.omega, m.omega < kRigidOmega ? "  (rigid body)" : "");
    out << line;
  }
  const rotor::CampbellDiagram& c = result.campbell;
  out << "\nCampbell diagram (" << c.speeds.size() << " speeds; per mode: damped frequency [Hz], "
      << "damping ratio [-]; F forward, B backward whirl, T torsion, - none):\n";
  out << "  speed [rpm]";
  for (const std::string& label : result.track_labels) {
    char h[64];
    std::snprintf(h, sizeof h, " | %9s f    zeta", label.c_str());
    out << h;
  }
  out << "\n";
  for (std::size_t s = 0; s < c.speeds.size(); ++s) {
    char line[64];
    std::snprintf(line, sizeof line, "  %11.1f", c.speeds[s] / kRadPerRpm);
    out << line;
    for (const rotor::CampbellTrack& t : c.tracks) {
      std::snprintf(line, sizeof line, " | %11.4f %7.4f", hz(t.omega[s]), t.zeta[s]);
      out << line;
    }
    out << "\n";
  }
  out << "\nsynchronous (1x) critical speeds in the range:\n";
  if (result.critical.empty()) out << "  none\n";
  for (const rotor::CriticalSpeed& k : result.critical) {
    char line[128];
    std::snprintf(line, sizeof line, "  mode %-4s %11.1f rpm  (%.4f Hz, %.4f rad/s)\n",
                  result.track_labels[static_cast<std::size_t>(k.track)].c_str(),
                  k.Omega / kRadPerRpm, hz(k.Omega), k.Omega);
    out << line;
  }
  if (c.omega_ref > 0.0) {
    char line[160];
    std::snprintf(line, sizeof line,
                  "\n(shift-invert about the lowest elastic standing frequency %.4f Hz; %zu speeds "
                  "added to follow the tracks)\n",
                  hz(c.omega_ref), c.refined.size());
    out << line;
  }
  for (const std::string& n : result.notes) out << "note: " << n << "\n";
  for (const std::string& w : result.warnings) out << "warning: " << w << "\n";
}

std::string campbell_csv_path(const std::string& h5_path) {
  return std::filesystem::path(h5_path).replace_extension(".csv").string();
}

std::string standing_csv_path(const std::string& h5_path) {
  std::filesystem::path p(h5_path);
  return (p.parent_path() / (p.stem().string() + "_standing.csv")).string();
}

std::string default_modal_output_path(const std::string& scenario_path) {
  return std::filesystem::path(scenario_path).stem().string() + "_modal.h5";
}

void write_modal(const std::string& h5_path, const RotorScenario& scenario,
                 const ModalResult& result, const std::string& model_text) {
  const rotor::Rotor& r = scenario.rotor;
  const rotor::CampbellDiagram& c = result.campbell;
  H5Writer w(h5_path);
  w.set_attribute("", "rubsim model", model_text);
  w.create_group("modal", "linear analysis of the scenario's rotor (rubsim modal)");
  w.set_attribute("modal", "rotor", scenario.name);
  w.set_attribute("modal", "rig", scenario.rig);
  w.set_attribute("modal", "n_nodes", r.n_nodes);
  w.set_attribute("modal", "n_dofs", r.n_dofs);

  // Standing modes.
  const int n_modes = static_cast<int>(result.standing.size());
  const int standing = w.add_series(
      "modal/standing",
      "standing modes of the non-rotating undamped rotor; column 'time' holds the mode number",
      {"time", "kind [0 bending x, 1 bending y, 2 torsion]", "frequency [Hz]", "omega [rad/s]"},
      std::max(1, n_modes));
  w.set_attribute("modal/standing", "abscissa", "mode number [-]");
  for (int i = 0; i < n_modes; ++i) {
    const rotor::Mode& m = result.standing[static_cast<std::size_t>(i)];
    const double row[4] = {static_cast<double>(i + 1), static_cast<double>(static_cast<int>(m.kind)),
                           hz(m.omega), m.omega};
    w.append(standing, row, 4);
  }

  // Mode shapes over z.
  std::vector<std::string> shape_labels{"time"};
  for (int i = 0; i < n_modes; ++i) {
    const rotor::Mode& m = result.standing[static_cast<std::size_t>(i)];
    shape_labels.push_back("mode " + std::to_string(i + 1) + " " + kind_name(m.kind) + " " +
                           fmt(hz(m.omega), 5) + " Hz [-]");
  }
  const int shapes = w.add_series(
      "modal/shapes",
      "standing mode shapes: dominant displacement (u_x, u_y or phi) per node, max |.| = 1; "
      "column 'time' holds the node position z [m]",
      shape_labels, std::max(1, r.n_nodes));
  w.set_attribute("modal/shapes", "abscissa", "z [m]");
  std::vector<double> scale(static_cast<std::size_t>(n_modes), 1.0);
  for (int i = 0; i < n_modes; ++i) {
    const rotor::Mode& m = result.standing[static_cast<std::size_t>(i)];
    double big = 0.0;
    for (int n = 0; n < r.n_nodes; ++n)
      big = std::max(big, std::abs(m.shape(rotor::dof_index(n, shape_dof(m.kind)))));
    scale[static_cast<std::size_t>(i)] = big > 0.0 ? 1.0 / big : 0.0;
  }
  std::vector<double> row;
  for (int n = 0; n < r.n_nodes; ++n) {
    row.assign(1, r.z[static_cast<std::size_t>(n)]);
    for (int i = 0; i < n_modes; ++i) {
      const rotor::Mode& m = result.standing[static_cast<std::size_t>(i)];
      row.push_back(scale[static_cast<std::size_t>(i)] *
                    m.shape(rotor::dof_index(n, shape_dof(m.kind))));
    }
    w.append(shapes, row.data(), static_cast<int>(row.size()));
  }

  // Campbell table.
  std::vector<std::string> labels{"time", "speed [rpm]"};
  for (const std::string& t : result.track_labels) {
    labels.push_back("mode " + t + " frequency [Hz]");
    labels.push_back("mode " + t + " damping ratio [-]");
    labels.push_back("mode " + t + " whirl [+1 F, -1 B, 0 none]");
  }
  const int campbell = w.add_series(
      "modal/campbell",
      "Campbell diagram: damped frequencies of the tracked modes over the spin speed; "
      "column 'time' holds the spin speed Omega [rad/s]",
      labels, std::max<int>(1, static_cast<int>(c.speeds.size())));
  w.set_attribute("modal/campbell", "abscissa", "spin speed Omega [rad/s]");
  w.set_string_array_attribute("modal/campbell", "Track Label", result.track_labels);
  for (std::size_t s = 0; s < c.speeds.size(); ++s) {
    row.assign({c.speeds[s], c.speeds[s] / kRadPerRpm});
    for (const rotor::CampbellTrack& t : c.tracks) {
      row.push_back(hz(t.omega[s]));
      row.push_back(t.zeta[s]);
      row.push_back(whirl_code(t.whirl[s]));
    }
    w.append(campbell, row.data(), static_cast<int>(row.size()));
  }

  // Critical speeds.
  const int critical = w.add_series(
      "modal/critical",
      "synchronous (1x) critical speeds in the speed range; column 'time' holds the index",
      {"time", "speed [rpm]", "Omega [rad/s]", "track [-]", "whirl [+1 F, -1 B, 0 none]"},
      std::max<int>(1, static_cast<int>(result.critical.size())));
  w.set_attribute("modal/critical", "abscissa", "index [-]");
  for (std::size_t i = 0; i < result.critical.size(); ++i) {
    const rotor::CriticalSpeed& k = result.critical[i];
    const double crow[5] = {static_cast<double>(i), k.Omega / kRadPerRpm, k.Omega,
                            static_cast<double>(k.track + 1), whirl_code(k.whirl)};
    w.append(critical, crow, 5);
  }
  w.close();

  // CSV tables next to the HDF5 file.
  std::ofstream csv(campbell_csv_path(h5_path));
  if (!csv) throw std::runtime_error("cannot write '" + campbell_csv_path(h5_path) + "'");
  csv << std::setprecision(10) << "speed [rpm],Omega [rad/s]";
  for (const std::string& t : result.track_labels)
    csv << ",mode " << t << " frequency [Hz],mode " << t << " damping ratio [-],mode " << t
        << " whirl";
  csv << "\n";
  for (std::size_t s = 0; s < c.speeds.size(); ++s) {
    csv << c.speeds[s] / kRadPerRpm << "," << c.speeds[s];
    for (const rotor::CampbellTrack& t : c.tracks)
      csv << "," << hz(t.omega[s]) << "," << t.zeta[s] << "," << whirl_letter(t.whirl[s]);
    csv << "\n";
  }
  std::ofstream csv2(standing_csv_path(h5_path));
  if (!csv2) throw std::runtime_error("cannot write '" + standing_csv_path(h5_path) + "'");
  csv2 << std::setprecision(10) << "mode,kind,frequency [Hz],omega [rad/s]\n";
  for (int i = 0; i < n_modes; ++i) {
    const rotor::Mode& m = result.standing[static_cast<std::size_t>(i)];
    csv2 << i + 1 << "," << kind_name(m.kind) << "," << hz(m.omega) << "," << m.omega << "\n";
  }
  if (!csv || !csv2) throw std::runtime_error("writing the CSV tables next to '" + h5_path + "' failed");
}

}  // namespace rubsim
