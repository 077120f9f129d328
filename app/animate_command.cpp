// `rubsim animate`: the geometry of a result file's rows as an XDMF time series
// (app/animate_command.h, (A1)-(A5)).
#include "app/animate_command.h"

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "app/rotor_scenario.h"
#include "app/scenario.h"
#include "contacts/geometry.h"
#include "elements/actuator.h"
#include "elements/regularised.h"
#include "engine/control.h"
#include "engine/data.h"
#include "engine/element.h"
#include "engine/h5_series.h"
#include "engine/model.h"
#include "rotor/beam_element.h"

namespace rubsim {

namespace {

using Vec3 = Eigen::Vector3d;
namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;

/// Text for an XML attribute or element: & < > " escaped.
std::string xml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

/// Index of the column whose label is `symbol` or starts with `symbol` and a space or a bracket
/// (as scripts/plot.py's Series.find); -1 if none.
int find_column(const std::vector<std::string>& labels, const std::string& symbol) {
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == symbol) return static_cast<int>(i);
  for (size_t i = 0; i < labels.size(); ++i)
    if (labels[i].rfind(symbol + " ", 0) == 0 || labels[i].rfind(symbol + "[", 0) == 0)
      return static_cast<int>(i);
  return -1;
}

/// A dataset of an HDF5 file as the XDMF text sees it: the file (relative to the XDMF file), the
/// dataset path and its shape.
struct H5Table {
  std::string file, dataset;
  long rows = 0, cols = 0;
};

/// A HyperSlab DataItem: `count` values of row `row` from column `col` of the table.
std::string slab(const H5Table& t, long row, long col, long count, const std::string& dims) {
  std::ostringstream s;
  s << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << dims << "\">"
    << "<DataItem Dimensions=\"3 2\" NumberType=\"Int\" Format=\"XML\">" << row << " " << col
    << " 1 1 1 " << count << "</DataItem>"
    << "<DataItem Dimensions=\"" << t.rows << " " << t.cols
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << xml(t.file) << ":" << xml(t.dataset)
    << "</DataItem></DataItem>";
  return s.str();
}

/// Polyline connectivity of `lines` closed or open lines of `points` points each, as an inline
/// DataItem (ParaView's XDMF 3 reader resolves no Reference="XML", so each grid has its own).
std::string polyline_indices(int lines, int points, bool closed) {
  std::ostringstream s;
  s << "<DataItem Dimensions=\"" << lines * (points + (closed ? 1 : 0))
    << "\" NumberType=\"Int\" Format=\"XML\">";
  for (int l = 0; l < lines; ++l) {
    for (int p = 0; p < points; ++p) s << (l * points + p) << ' ';
    if (closed) s << (l * points);
    s << (l + 1 < lines || !closed ? " " : "");
  }
  s << "</DataItem>";
  return s.str();
}

/// A circle of radius r about c in the world x-y plane, kCirclePoints points appended to `out`.
void append_circle(const Vec3& c, double r, std::vector<double>& out) {
  for (int k = 0; k < kCirclePoints; ++k) {
    const double a = 2.0 * kPi * k / kCirclePoints;
    out.insert(out.end(), {c.x() + r * std::cos(a), c.y() + r * std::sin(a), c.z()});
  }
}

/// A rotor as drawn: its nodes (A2) and disks (A4).
struct RotorDraw {
  const ScenarioRotor* rotor = nullptr;
  std::vector<std::pair<int, double>> disks;  ///< node, radius [m]
  int nodes_series = -1, deflection_series = -1, disks_series = -1;
};

/// A contact as drawn (A4, A5), with its columns in the result.
struct ContactDraw {
  int index = -1;  ///< into Model::contacts
  std::string group;  ///< links/<name> in the result
  H5Table result;     ///< its data in the result file
  int c_la_N = -1, c_la_T1 = -1, c_la_T2 = -1, c_g_N = -1, c_active = -1;
  int point_series = -1, circles_series = -1;
};

/// A Hunt-Crossley contact (a force element) as drawn (A4, A5'), with its columns in the result.
struct HuntCrossleyDraw {
  const HuntCrossleyContact* element = nullptr;
  std::string group;  ///< links/<name> in the result
  H5Table result;
  int c_g_N = -1, c_delta_dot = -1, c_F_N = -1, c_F_T = -1, c_closed = -1;
  int point_series = -1, circles_series = -1;
};

/// A sensor on a frame as drawn (A6): the frame and the measured world axis.
struct SensorDraw {
  int index = -1;  ///< into Model::sensors
  int frame = -1;
  Vec3 axis = Vec3::UnitZ();
  std::string grid;  ///< its grid's name in the XDMF
};

/// An actuator as drawn (A7): the segment stator frame - armature frame, its columns in the result.
struct ActuatorDraw {
  const Actuator* element = nullptr;
  std::string group, grid;
  H5Table result;
};

/// Reads `group` of the result, turning a missing group into AnimateError.
Eigen::MatrixXd series_of(const std::string& path, const std::string& group,
                          std::vector<std::string>* labels = nullptr) {
  try {
    if (labels) *labels = read_column_labels(path, group);
    return read_series(path, group);
  } catch (const std::runtime_error& e) {
    throw AnimateError("'" + path + "': " + group + ": cannot read the rows the animation needs (" +
                       e.what() + ")");
  }
}

}  // namespace

std::string companion_path(const std::string& xdmf) {
  fs::path p(xdmf);
  p.replace_extension(".anim.h5");
  return p.string();
}

AnimateSummary write_animation(const std::string& result, const std::string& xdmf,
                               const AnimateOptions& options) {
  std::error_code ec;
  if (!fs::is_regular_file(result, ec))
    throw AnimateError("'" + result + "': no such result file");
  if (options.every < 1)
    throw AnimateError("--every must be >= 1, got " + std::to_string(options.every));
  if (!(options.t_from < options.t_to))
    throw AnimateError("--t-range A,B needs A < B, got " + num(options.t_from) + "," +
                       num(options.t_to));
  // The model the file was run with (A1).
  std::string text;
  try {
    text = read_string_attribute(result, "", "rubsim model");
  } catch (const std::runtime_error&) {
    throw AnimateError("'" + result + "': no stored scenario (root attribute 'rubsim model'): "
                       "rubsim animate needs a file written by `rubsim run`");
  }
  std::vector<ScenarioRotor> rotors;
  Model model;
  try {
    model = parse_scenario(text, result + " (rubsim model)", rotors);
  } catch (const std::exception& e) {
    throw AnimateError("'" + result + "': the stored scenario (root attribute 'rubsim model') "
                       "does not build: " + e.what());
  }
  if (model.bodies.empty()) throw AnimateError("'" + result + "': the model has no bodies to draw");

  // The bodies' rows: q and u of every body at every output row.
  std::vector<Eigen::MatrixXd> body_rows;
  for (const Body& b : model.bodies) {
    const std::string group = "objects/" + b.name;
    body_rows.push_back(series_of(result, group));
    const Eigen::MatrixXd& d = body_rows.back();
    if (d.cols() != 1 + b.nq + b.nu)
      throw AnimateError("'" + result + "': " + group + "/data has " + std::to_string(d.cols()) +
                         " columns; body '" + b.name + "' of the stored scenario needs 1 + " +
                         std::to_string(b.nq) + " + " + std::to_string(b.nu) + " (time, q, u)");
    if (d.rows() != body_rows.front().rows())
      throw AnimateError("'" + result + "': " + group + "/data has " + std::to_string(d.rows()) +
                         " rows, objects/" + model.bodies.front().name + "/data " +
                         std::to_string(body_rows.front().rows()));
  }
  const Eigen::VectorXd t_all = body_rows.front().col(0);
  std::vector<long> rows;
  for (long k = 0; k < t_all.size(); ++k)
    if (t_all(k) >= options.t_from && t_all(k) <= options.t_to) rows.push_back(k);
  {
    std::vector<long> kept;
    for (size_t i = 0; i < rows.size(); i += static_cast<size_t>(options.every)) kept.push_back(rows[i]);
    rows.swap(kept);
  }
  if (rows.empty()) {
    const std::string span = t_all.size() == 0 ? "no rows"
                                               : "t = " + num(t_all(0)) + " .. " +
                                                     num(t_all(t_all.size() - 1)) + " s";
    throw AnimateError("'" + result + "': no output row with " + num(options.t_from) +
                       " <= t <= " + num(options.t_to) + " s (the file holds " + span + ")");
  }

  // (A3) the scale and the reference positions.
  bool has_linear = false;
  for (const Body& b : model.bodies) has_linear |= b.kind == BodyKind::kLinear;
  const double S = options.scale > 0.0 ? options.scale : (has_linear ? kRotorScale : 1.0);
  Data data = make_data(model);
  evaluate_frames(model, data);
  std::vector<Vec3> r_ref;
  for (const FrameState& f : data.frames) r_ref.push_back(f.r);
  auto drawn = [&](int frame) {
    return Vec3(r_ref[frame] + S * (data.frames[frame].r - r_ref[frame]));
  };

  // What is drawn.
  std::vector<bool> rotor_body(model.bodies.size(), false);
  std::vector<RotorDraw> rotor_draw;
  for (const ScenarioRotor& r : rotors) {
    rotor_body[static_cast<size_t>(r.body)] = true;
    RotorDraw d;
    d.rotor = &r;
    for (const rotor::Disk& disk : r.rotor.definition.disks)
      if (disk.m > 0.0 && disk.J_p > 0.0) d.disks.push_back({disk.node, std::sqrt(2.0 * disk.J_p / disk.m)});
    rotor_draw.push_back(d);
  }
  std::vector<int> body_frame(model.bodies.size(), -1);  // first frame of each body
  for (size_t f = 0; f < model.frames.size(); ++f) {
    const int b = model.frames[f].body;
    if (b >= 0 && body_frame[static_cast<size_t>(b)] < 0) body_frame[static_cast<size_t>(b)] = static_cast<int>(f);
  }
  std::vector<int> bodies;  // drawn rigid or linear bodies (not rotors): their first frame
  std::vector<double> body_radius;
  for (size_t b = 0; b < model.bodies.size(); ++b) {
    if (rotor_body[b] || body_frame[b] < 0) continue;
    double radius = 0.0;  // the largest sphere of a sphere contact on the body
    for (const Contact& c : model.contacts) {
      if (c.kind == ContactKind::kCircleInCircle) continue;
      if (model.frames[static_cast<size_t>(c.frame1)].body == static_cast<int>(b)) radius = std::max(radius, c.radius1);
      if (c.kind == ContactKind::kSphereSphere &&
          model.frames[static_cast<size_t>(c.frame2)].body == static_cast<int>(b))
        radius = std::max(radius, c.radius2);
    }
    for (const auto& e : model.force_elements) {  // the same for a Hunt-Crossley contact
      const auto* hc = dynamic_cast<const HuntCrossleyContact*>(e.get());
      if (!hc || hc->parameters().kind == ContactKind::kCircleInCircle) continue;
      const HuntCrossleyParameters& p = hc->parameters();
      if (model.frames[static_cast<size_t>(p.frame1)].body == static_cast<int>(b)) radius = std::max(radius, p.radius1);
      if (p.kind == ContactKind::kSphereSphere &&
          model.frames[static_cast<size_t>(p.frame2)].body == static_cast<int>(b))
        radius = std::max(radius, p.radius2);
    }
    bodies.push_back(body_frame[b]);
    body_radius.push_back(radius);
  }
  std::vector<std::pair<int, int>> links;  // segments between frames
  for (size_t f = 0; f < model.frames.size(); ++f) {
    const int b = model.frames[f].body;
    if (b < 0 || rotor_body[static_cast<size_t>(b)]) continue;
    if (body_frame[static_cast<size_t>(b)] != static_cast<int>(f) &&
        (model.frames[f].r - model.frames[static_cast<size_t>(body_frame[static_cast<size_t>(b)])].r).norm() > 0.0)
      links.push_back({body_frame[static_cast<size_t>(b)], static_cast<int>(f)});
  }
  for (const Joint& j : model.joints) links.push_back({j.frame1, j.frame2});
  for (const SpringDamper& s : model.springs) links.push_back({s.frame1, s.frame2});

  const fs::path xdmf_dir = fs::absolute(fs::path(xdmf)).parent_path();
  auto relative_to_xdmf = [&](const std::string& p) {
    const fs::path rel = fs::relative(fs::absolute(p), xdmf_dir, ec);
    return ec || rel.empty() ? fs::absolute(p).string() : rel.string();
  };
  const std::string result_ref = relative_to_xdmf(result);
  const std::string companion = companion_path(xdmf);
  const std::string companion_ref = relative_to_xdmf(companion);

  std::vector<ContactDraw> contact_draw;
  for (size_t c = 0; c < model.contacts.size(); ++c) {
    ContactDraw d;
    d.index = static_cast<int>(c);
    d.group = "links/" + model.contacts[c].name;
    std::vector<std::string> labels;
    const Eigen::MatrixXd rows_c = series_of(result, d.group, &labels);
    if (rows_c.rows() != t_all.size())
      throw AnimateError("'" + result + "': " + d.group + "/data has " +
                         std::to_string(rows_c.rows()) + " rows, the bodies " +
                         std::to_string(t_all.size()));
    d.result = {result_ref, "/" + d.group + "/data", static_cast<long>(rows_c.rows()),
                static_cast<long>(rows_c.cols())};
    d.c_la_N = find_column(labels, "la_N");
    d.c_la_T1 = find_column(labels, "la_T1");
    d.c_la_T2 = find_column(labels, "la_T2");
    d.c_g_N = find_column(labels, "g_N");
    d.c_active = find_column(labels, "active");
    if (d.c_la_N < 0 || d.c_g_N < 0)
      throw AnimateError("'" + result + "': " + d.group + "/data has no la_N or g_N column");
    contact_draw.push_back(d);
  }
  // The contacts' force columns, read once.
  std::vector<Eigen::MatrixXd> contact_rows;
  for (const ContactDraw& d : contact_draw) contact_rows.push_back(series_of(result, d.group));

  // The grids' names so far, so that a sensor or actuator named like one gets a suffix.
  std::vector<std::string> grid_names{"bodies", "links"};
  for (const RotorDraw& r : rotor_draw) grid_names.insert(grid_names.end(), {r.rotor->name, r.rotor->name + " disks"});
  for (const Contact& c : model.contacts) grid_names.insert(grid_names.end(), {c.name + " contact", c.name + " circles"});
  auto grid_name = [&](const std::string& name, const std::string& suffix) {
    std::string g = name;
    while (std::find(grid_names.begin(), grid_names.end(), g) != grid_names.end()) g += " " + suffix;
    grid_names.push_back(g);
    return g;
  };
  // Checks a force element's or the sensors' series against the bodies' rows and finds columns.
  auto element_table = [&](const std::string& group, std::vector<std::string>& labels) {
    const Eigen::MatrixXd d = series_of(result, group, &labels);
    if (d.rows() != t_all.size())
      throw AnimateError("'" + result + "': " + group + "/data has " + std::to_string(d.rows()) +
                         " rows, the bodies " + std::to_string(t_all.size()));
    return H5Table{result_ref, "/" + group + "/data", static_cast<long>(d.rows()),
                   static_cast<long>(d.cols())};
  };
  auto column = [&](const std::string& group, const std::vector<std::string>& labels,
                    const std::string& symbol) {
    const int c = find_column(labels, symbol);
    if (c < 0)
      throw AnimateError("'" + result + "': " + group + "/data has no " + symbol + " column");
    return c;
  };
  // (A5') the Hunt-Crossley contacts and (A7) the actuators among the force elements.
  std::vector<HuntCrossleyDraw> hc_draw;
  std::vector<ActuatorDraw> actuator_draw;
  for (const auto& e : model.force_elements) {
    if (const auto* hc = dynamic_cast<const HuntCrossleyContact*>(e.get())) {
      HuntCrossleyDraw d;
      d.element = hc;
      d.group = "links/" + hc->name();
      std::vector<std::string> labels;
      d.result = element_table(d.group, labels);
      d.c_g_N = column(d.group, labels, "g_N");
      d.c_delta_dot = column(d.group, labels, "delta'");
      d.c_F_N = column(d.group, labels, "F_N");
      d.c_F_T = column(d.group, labels, "|F_T|");
      d.c_closed = column(d.group, labels, "closed");
      grid_names.insert(grid_names.end(), {hc->name() + " contact", hc->name() + " circles"});
      hc_draw.push_back(d);
    } else if (const auto* a = dynamic_cast<const Actuator*>(e.get())) {
      ActuatorDraw d;
      d.element = a;
      d.group = "links/" + a->name();
      actuator_draw.push_back(d);
    }
  }
  for (ActuatorDraw& d : actuator_draw) {
    std::vector<std::string> labels;
    d.result = element_table(d.group, labels);
    d.grid = grid_name(d.element->name(), "actuator");
  }
  // (A6) the sensors on a frame, and the length of their axis segment.
  std::vector<SensorDraw> sensor_draw;
  for (size_t i = 0; i < model.sensors.size(); ++i) {
    const Sensor& sen = model.sensors[i];
    if (sen.kind != SensorKind::kPosition && sen.kind != SensorKind::kVelocity &&
        sen.kind != SensorKind::kAngle && sen.kind != SensorKind::kAngularVelocity)
      continue;
    if (sen.frame < 0 || sen.frame >= static_cast<int>(model.frames.size()) ||
        (sen.kind != SensorKind::kAngle && (sen.axis < 0 || sen.axis > 2)))
      throw AnimateError("'" + result + "': sensor '" + sen.name + "' of the stored scenario has no "
                         "frame or axis to draw (frame " + std::to_string(sen.frame) + ", axis " +
                         std::to_string(sen.axis) + ")");
    SensorDraw d;
    d.index = static_cast<int>(i);
    d.frame = sen.frame;
    d.axis = sen.kind == SensorKind::kAngle ? Vec3::UnitZ() : Vec3::Unit(sen.axis);
    d.grid = grid_name(sen.name, "sensor");
    sensor_draw.push_back(d);
  }
  H5Table sensor_table;
  if (!sensor_draw.empty()) {
    std::vector<std::string> labels;
    sensor_table = element_table("observers/sensors", labels);
    if (labels.size() != 1 + model.sensors.size())
      throw AnimateError("'" + result + "': observers/sensors/data has " +
                         std::to_string(labels.size()) + " columns; the stored scenario's " +
                         std::to_string(model.sensors.size()) + " sensors need 1 + " +
                         std::to_string(model.sensors.size()) + " (time, one per sensor)");
  }
  double sensor_length = 0.0;  // (A6) kSensorLength times the size of the model in q0
  {
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (const Vec3& r : r_ref) {
      lo = lo.cwiseMin(r);
      hi = hi.cwiseMax(r);
    }
    for (const RotorDraw& r : rotor_draw)
      for (double z : r.rotor->rotor.z) {
        lo = lo.cwiseMin(Vec3(0.0, 0.0, z));
        hi = hi.cwiseMax(Vec3(0.0, 0.0, z));
      }
    const double size = r_ref.empty() && rotor_draw.empty() ? 0.0 : (hi - lo).norm();
    sensor_length = size > 0.0 && std::isfinite(size) ? kSensorLength * size : kSensorLengthMin;
  }

  // The companion file: one series per element (docs/hdf5-layout.md).
  const int F = static_cast<int>(rows.size());
  H5Writer out(companion);
  out.set_attribute("", "Description",
                    "rubsim animate: geometry of the result file's rows as drawn (docs/animation.md)");
  out.set_attribute("", "result", result);
  out.set_attribute("", "scale [-]", S);
  if (!sensor_draw.empty()) out.set_attribute("", "sensor segment [m]", sensor_length);
  auto xyz_labels = [](const std::string& what, int n) {
    std::vector<std::string> l{"time"};
    for (int i = 0; i < n; ++i)
      for (const char* a : {"x", "y", "z"}) l.push_back(what + std::to_string(i) + " " + a + " [m]");
    return l;
  };
  for (RotorDraw& r : rotor_draw) {
    const std::string g = "rotors/" + r.rotor->name;
    const int n = r.rotor->rotor.n_nodes;
    r.nodes_series = out.add_series(g + "/nodes", "shaft nodes as drawn: (S u_x, S u_y, z) (A2, A3)",
                                    xyz_labels("node", n));
    std::vector<std::string> l{"time"};
    for (int i = 0; i < n; ++i) l.push_back("|u| node" + std::to_string(i) + " [m]");
    r.deflection_series = out.add_series(g + "/deflection", "deflection of each node (not scaled)", l);
    if (!r.disks.empty())
      r.disks_series = out.add_series(g + "/disks", "disk circles as drawn (A4)",
                                      xyz_labels("point", kCirclePoints * static_cast<int>(r.disks.size())));
  }
  for (ContactDraw& d : contact_draw) {
    const Contact& c = model.contacts[static_cast<size_t>(d.index)];
    const std::string g = "contacts/" + c.name;
    d.point_series = out.add_series(g + "/point", "contact point as drawn and force on contour 1 (A5)",
                                    {"time", "x [m]", "y [m]", "z [m]", "F_x [N]", "F_y [N]", "F_z [N]"});
    if (c.kind == ContactKind::kCircleInCircle)
      d.circles_series = out.add_series(g + "/circles", "disk and ring circles as drawn (A4)",
                                        xyz_labels("point", 2 * kCirclePoints));
  }
  for (HuntCrossleyDraw& d : hc_draw) {
    const std::string g = "contacts/" + d.element->name();
    d.point_series = out.add_series(g + "/point", "Hunt-Crossley contact point as drawn and force "
                                    "F_N n + F_T on contour 1 (A5')",
                                    {"time", "x [m]", "y [m]", "z [m]", "F_x [N]", "F_y [N]", "F_z [N]"});
    if (d.element->parameters().kind == ContactKind::kCircleInCircle)
      d.circles_series = out.add_series(g + "/circles", "disk and ring circles as drawn (A4)",
                                        xyz_labels("point", 2 * kCirclePoints));
  }
  const int ns = static_cast<int>(sensor_draw.size()), na = static_cast<int>(actuator_draw.size());
  const int sensors_series =
      ns > 0 ? out.add_series("sensors/segments", "each sensor's frame as drawn and the end of its "
                              "measured axis, sensor segment [m] along it (A6)",
                              xyz_labels("point", 2 * ns))
             : -1;
  const int actuators_series =
      na > 0 ? out.add_series("actuators/segments", "stator frame and armature frame of each "
                              "actuator as drawn (A7)", xyz_labels("point", 2 * na))
             : -1;
  const int nb = static_cast<int>(bodies.size());
  int body_series[4] = {-1, -1, -1, -1};
  if (nb > 0) {
    body_series[0] = out.add_series("bodies/position", "first frame of each body as drawn (A3)",
                                    xyz_labels("body", nb));
    const char* axis[3] = {"bodies/e1", "bodies/e2", "bodies/e3"};
    for (int a = 0; a < 3; ++a)
      body_series[1 + a] = out.add_series(axis[a], "axis of that frame (world, unit)",
                                          xyz_labels("body", nb));
  }
  const int nl = static_cast<int>(links.size());
  const int links_series =
      nl > 0 ? out.add_series("links/segments", "joints, springs and frames on bodies (A3)",
                              xyz_labels("point", 2 * nl))
             : -1;
  out.start_swmr();

  // (A4) the contact geometry at the drawn frames (contacts/geometry.h (K1), (K2), (K4)).
  auto drawn_geometry = [&](ContactKind kind, int frame1, int frame2, double radius1,
                            double radius2, const Vec3& normal) {
    const FrameState& F2 = data.frames[static_cast<size_t>(frame2)];
    const Vec3 p1 = drawn(frame1), p2 = drawn(frame2);
    switch (kind) {
      case ContactKind::kSpherePlane: return sphere_plane(p1, radius1, p2, F2.R * normal);
      case ContactKind::kCircleInCircle:
        return circle_in_circle(p1, radius1, p2, radius1 + S * (radius2 - radius1), F2.R.col(2),
                                F2.R.col(0));
      case ContactKind::kSphereSphere: break;
    }
    return sphere_sphere(p1, radius1, p2, radius2, F2.R.col(1));
  };

  std::vector<double> buf;
  for (long k : rows) {
    // (A1) the row's state, its frames.
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const Body& body = model.bodies[b];
      const Eigen::MatrixXd& d = body_rows[b];
      data.q.segment(body.q_offset, body.nq) = d.row(k).segment(1, body.nq).transpose();
      data.u.segment(body.u_offset, body.nu) = d.row(k).segment(1 + body.nq, body.nu).transpose();
    }
    data.t = data.t_eval = t_all(k);
    evaluate_frames(model, data);
    const double t = data.t;
    for (const RotorDraw& r : rotor_draw) {
      // (A2) u = T x, drawn (S u_x, S u_y, z).
      const Body& body = model.bodies[static_cast<size_t>(r.rotor->body)];
      const Eigen::VectorXd u = r.rotor->linear.T * data.q.segment(body.q_offset, body.nq);
      const int n = r.rotor->rotor.n_nodes;
      std::vector<Vec3> node(static_cast<size_t>(n));
      buf.clear();
      for (int i = 0; i < n; ++i) {
        const double ux = u(rotor::dof_index(i, rotor::NodeDof::kUx));
        const double uy = u(rotor::dof_index(i, rotor::NodeDof::kUy));
        node[static_cast<size_t>(i)] = Vec3(S * ux, S * uy, r.rotor->rotor.z[static_cast<size_t>(i)]);
        buf.insert(buf.end(), {S * ux, S * uy, r.rotor->rotor.z[static_cast<size_t>(i)]});
      }
      out.append(r.nodes_series, t, buf.data(), static_cast<int>(buf.size()));
      buf.clear();
      for (int i = 0; i < n; ++i)
        buf.push_back(std::hypot(u(rotor::dof_index(i, rotor::NodeDof::kUx)),
                                 u(rotor::dof_index(i, rotor::NodeDof::kUy))));
      out.append(r.deflection_series, t, buf.data(), static_cast<int>(buf.size()));
      if (r.disks_series >= 0) {
        buf.clear();
        for (const auto& [nd, radius] : r.disks) append_circle(node[static_cast<size_t>(nd)], radius, buf);
        out.append(r.disks_series, t, buf.data(), static_cast<int>(buf.size()));
      }
    }
    for (size_t i = 0; i < contact_draw.size(); ++i) {
      // (A4), (A5) with the engine's geometry kernels at the drawn frames.
      const ContactDraw& d = contact_draw[i];
      const Contact& c = model.contacts[static_cast<size_t>(d.index)];
      const FrameState& F2 = data.frames[static_cast<size_t>(c.frame2)];
      const Vec3 p1 = drawn(c.frame1), p2 = drawn(c.frame2);
      const Vec3 axis = F2.R.col(2);
      const double R_ring = c.radius1 + S * (c.radius2 - c.radius1);
      ContactGeometry geo = drawn_geometry(c.kind, c.frame1, c.frame2, c.radius1, c.radius2, c.normal);
      if (c.friction == FrictionKind::kPlanar ||
          (c.friction == FrictionKind::kSpatial && c.kind == ContactKind::kCircleInCircle))
        planar_tangents(axis, geo);
      else if (c.friction == FrictionKind::kSpatial)
        spatial_tangents(geo);
      const Eigen::MatrixXd& cr = contact_rows[i];
      Vec3 force = cr(k, d.c_la_N) * geo.n;
      if (d.c_la_T1 >= 0) force += cr(k, d.c_la_T1) * geo.t1;
      if (d.c_la_T2 >= 0) force += cr(k, d.c_la_T2) * geo.t2;
      const double row[6] = {geo.p2.x(), geo.p2.y(), geo.p2.z(), force.x(), force.y(), force.z()};
      out.append(d.point_series, t, row, 6);
      if (d.circles_series >= 0) {
        buf.clear();
        append_circle(p1, c.radius1, buf);
        append_circle(p2, R_ring, buf);
        out.append(d.circles_series, t, buf.data(), static_cast<int>(buf.size()));
      }
    }
    for (const HuntCrossleyDraw& d : hc_draw) {
      // (A5') the point at the drawn frames, the force F_N n + F_T of the element's own state
      // (elements/regularised.h (H1)-(H4)) at the row: the values of links/<name>.
      const HuntCrossleyParameters& p = d.element->parameters();
      HuntCrossleyState st;
      try {
        st = d.element->state(model, data);
      } catch (const std::exception& e) {
        throw AnimateError("'" + result + "': Hunt-Crossley contact '" + p.name + "' at t = " +
                           num(t) + " s: " + e.what());
      }
      const ContactGeometry geo = drawn_geometry(p.kind, p.frame1, p.frame2, p.radius1, p.radius2, p.normal);
      const Vec3 force = st.F_N * st.n + st.F_T;
      const double row[6] = {geo.p2.x(), geo.p2.y(), geo.p2.z(), force.x(), force.y(), force.z()};
      out.append(d.point_series, t, row, 6);
      if (d.circles_series >= 0) {
        buf.clear();
        append_circle(drawn(p.frame1), p.radius1, buf);
        append_circle(drawn(p.frame2), p.radius1 + S * (p.radius2 - p.radius1), buf);
        out.append(d.circles_series, t, buf.data(), static_cast<int>(buf.size()));
      }
    }
    if (ns > 0) {
      buf.clear();
      for (const SensorDraw& d : sensor_draw) {
        const Vec3 p = drawn(d.frame), q = p + sensor_length * d.axis;
        buf.insert(buf.end(), {p.x(), p.y(), p.z(), q.x(), q.y(), q.z()});
      }
      out.append(sensors_series, t, buf.data(), ns * 6);
    }
    if (na > 0) {
      buf.clear();
      for (const ActuatorDraw& d : actuator_draw)
        for (int f : {d.element->stator_frame(), d.element->armature_frame()}) {
          const Vec3 p = drawn(f);
          buf.insert(buf.end(), {p.x(), p.y(), p.z()});
        }
      out.append(actuators_series, t, buf.data(), na * 6);
    }
    if (nb > 0) {
      buf.clear();
      for (int f : bodies) {
        const Vec3 p = drawn(f);
        buf.insert(buf.end(), {p.x(), p.y(), p.z()});
      }
      out.append(body_series[0], t, buf.data(), nb * 3);
      for (int a = 0; a < 3; ++a) {
        buf.clear();
        for (int f : bodies) {
          const Vec3 e = data.frames[static_cast<size_t>(f)].R.col(a);
          buf.insert(buf.end(), {e.x(), e.y(), e.z()});
        }
        out.append(body_series[1 + a], t, buf.data(), nb * 3);
      }
    }
    if (nl > 0) {
      buf.clear();
      for (const auto& [f1, f2] : links)
        for (int f : {f1, f2}) {
          const Vec3 p = drawn(f);
          buf.insert(buf.end(), {p.x(), p.y(), p.z()});
        }
      out.append(links_series, t, buf.data(), nl * 6);
    }
  }
  out.close();

  // The XDMF description: the topologies once, then one spatial collection per row.
  auto table = [&](const std::string& group, long cols) {
    return H5Table{companion_ref, "/" + group + "/data", F, cols};
  };
  std::ostringstream x;
  x << "<?xml version=\"1.0\" ?>\n"
    << "<!-- rubsim animate: geometry in " << xml(companion_ref)
    << ", the contacts' stored values in the result itself (docs/animation.md).\n"
    << "     Displacements are magnified by scale = " << num(S)
    << " (p_ref + scale (p - p_ref)); ring circles have radius R_disk + scale * clearance. -->\n"
    << "<Xdmf Version=\"3.0\">\n<Domain>\n"
    << "<Information Name=\"scale\" Value=\"" << num(S) << "\"/>\n"
    << "<Information Name=\"result\" Value=\"" << xml(result_ref) << "\"/>\n";
  if (ns > 0) x << "<Information Name=\"sensor segment [m]\" Value=\"" << num(sensor_length) << "\"/>\n";
  // The topologies, the same at every row.
  std::vector<std::string> shaft_topology, disks_topology;
  for (const RotorDraw& r : rotor_draw) {
    shaft_topology.push_back(polyline_indices(1, r.rotor->rotor.n_nodes, false));
    disks_topology.push_back(polyline_indices(static_cast<int>(r.disks.size()), kCirclePoints, true));
  }
  const std::string circles_topology = polyline_indices(2, kCirclePoints, true);
  const std::string bodies_topology = polyline_indices(1, nb, false);
  const std::string links_topology = polyline_indices(nl, 2, false);
  const std::string segment_topology = polyline_indices(1, 2, false);
  // A value of the result at row k as a one-cell attribute.
  auto cell_value = [&](const std::string& name, const H5Table& t, long k, int col) {
    return "<Attribute Name=\"" + xml(name) + "\" Center=\"Cell\" AttributeType=\"Scalar\">" +
           slab(t, k, col, 1, "1") + "</Attribute>";
  };
  std::ostringstream radius_item;
  radius_item << "<DataItem Dimensions=\"" << nb << "\" NumberType=\"Float\" Precision=\"8\" "
              << "Format=\"XML\">";
  for (size_t b = 0; b < body_radius.size(); ++b) radius_item << (b ? " " : "") << num(body_radius[b]);
  radius_item << "</DataItem>";
  x << "<Grid Name=\"animation\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (int j = 0; j < F; ++j) {
    const long k = rows[static_cast<size_t>(j)];
    x << "<Grid Name=\"row " << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "<Time Value=\"" << num(t_all(k)) << "\"/>\n";
    for (size_t i = 0; i < rotor_draw.size(); ++i) {
      const RotorDraw& r = rotor_draw[i];
      const std::string& name = r.rotor->name;
      const int n = r.rotor->rotor.n_nodes;
      x << "<Grid Name=\"" << xml(name) << "\"><Topology TopologyType=\"Polyline\" NumberOfElements=\"1\" "
        << "NodesPerElement=\"" << n << "\">" << shaft_topology[i] << "</Topology>"
        << "<Geometry GeometryType=\"XYZ\">"
        << slab(table("rotors/" + name + "/nodes", 1 + 3 * n), j, 1, 3 * n, std::to_string(n) + " 3")
        << "</Geometry><Attribute Name=\"deflection [m]\" Center=\"Node\" AttributeType=\"Scalar\">"
        << slab(table("rotors/" + name + "/deflection", 1 + n), j, 1, n, std::to_string(n))
        << "</Attribute></Grid>\n";
      if (!r.disks.empty()) {
        const int nd = static_cast<int>(r.disks.size()), np = nd * kCirclePoints;
        x << "<Grid Name=\"" << xml(name) << " disks\"><Topology TopologyType=\"Polyline\" "
          << "NumberOfElements=\"" << nd << "\" NodesPerElement=\"" << kCirclePoints + 1 << "\">"
          << disks_topology[i] << "</Topology><Geometry GeometryType=\"XYZ\">"
          << slab(table("rotors/" + name + "/disks", 1 + 3 * np), j, 1, 3 * np,
                  std::to_string(np) + " 3")
          << "</Geometry></Grid>\n";
      }
    }
    // A contact's circles (when drawn) and the opening of its point grid with the force vector;
    // the caller adds its scalar attributes and closes the grid.
    auto open_contact_grids = [&](const std::string& name, bool circles) {
      const std::string g = "contacts/" + name;
      if (circles)
        x << "<Grid Name=\"" << xml(name) << " circles\"><Topology TopologyType=\"Polyline\" "
          << "NumberOfElements=\"2\" NodesPerElement=\"" << kCirclePoints + 1 << "\">"
          << circles_topology << "</Topology><Geometry GeometryType=\"XYZ\">"
          << slab(table(g + "/circles", 1 + 6 * kCirclePoints), j, 1, 6 * kCirclePoints,
                  std::to_string(2 * kCirclePoints) + " 3")
          << "</Geometry></Grid>\n";
      x << "<Grid Name=\"" << xml(name) << " contact\"><Topology TopologyType=\"Polyvertex\" "
        << "NumberOfElements=\"1\" NodesPerElement=\"1\"/><Geometry GeometryType=\"XYZ\">"
        << slab(table(g + "/point", 7), j, 1, 3, "1 3") << "</Geometry>"
        << "<Attribute Name=\"force [N]\" Center=\"Node\" AttributeType=\"Vector\">"
        << slab(table(g + "/point", 7), j, 4, 3, "1 3") << "</Attribute>";
    };
    for (const ContactDraw& d : contact_draw) {
      open_contact_grids(model.contacts[static_cast<size_t>(d.index)].name, d.circles_series >= 0);
      x << "<Attribute Name=\"la_N [N]\" Center=\"Node\" AttributeType=\"Scalar\">"
        << slab(d.result, k, d.c_la_N, 1, "1") << "</Attribute>"
        << "<Attribute Name=\"g_N [m]\" Center=\"Node\" AttributeType=\"Scalar\">"
        << slab(d.result, k, d.c_g_N, 1, "1") << "</Attribute>";
      if (d.c_active >= 0)
        x << "<Attribute Name=\"active [-]\" Center=\"Node\" AttributeType=\"Scalar\">"
          << slab(d.result, k, d.c_active, 1, "1") << "</Attribute>";
      x << "</Grid>\n";
    }
    for (const HuntCrossleyDraw& d : hc_draw) {
      open_contact_grids(d.element->name(), d.circles_series >= 0);
      const std::pair<const char*, int> values[5] = {{"F_N [N]", d.c_F_N},
                                                     {"|F_T| [N]", d.c_F_T},
                                                     {"g_N [m]", d.c_g_N},
                                                     {"delta' [m/s]", d.c_delta_dot},
                                                     {"closed [-]", d.c_closed}};
      for (const auto& [label, col] : values)
        x << "<Attribute Name=\"" << xml(label) << "\" Center=\"Node\" AttributeType=\"Scalar\">"
          << slab(d.result, k, col, 1, "1") << "</Attribute>";
      x << "</Grid>\n";
    }
    for (int i = 0; i < ns; ++i) {
      const SensorDraw& d = sensor_draw[static_cast<size_t>(i)];
      x << "<Grid Name=\"" << xml(d.grid) << "\"><Topology TopologyType=\"Polyline\" "
        << "NumberOfElements=\"1\" NodesPerElement=\"2\">" << segment_topology << "</Topology>"
        << "<Geometry GeometryType=\"XYZ\">"
        << slab(table("sensors/segments", 1 + 6 * ns), j, 1 + 6 * i, 6, "2 3") << "</Geometry>"
        << cell_value("measured", sensor_table, k, 1 + d.index) << "</Grid>\n";
    }
    for (int i = 0; i < na; ++i) {
      const ActuatorDraw& d = actuator_draw[static_cast<size_t>(i)];
      x << "<Grid Name=\"" << xml(d.grid) << "\"><Topology TopologyType=\"Polyline\" "
        << "NumberOfElements=\"1\" NodesPerElement=\"2\">" << segment_topology << "</Topology>"
        << "<Geometry GeometryType=\"XYZ\">"
        << slab(table("actuators/segments", 1 + 6 * na), j, 1 + 6 * i, 6, "2 3") << "</Geometry>"
        << cell_value("i [A]", d.result, k, 1 + Actuator::kCurrent)
        << cell_value("x [m]", d.result, k, 1 + Actuator::kDisplacement)
        << cell_value("F [N]", d.result, k, 1 + Actuator::kForce) << "</Grid>\n";
    }
    if (nb > 0) {
      x << "<Grid Name=\"bodies\"><Topology TopologyType=\"Polyvertex\" NumberOfElements=\"1\" "
        << "NodesPerElement=\"" << nb << "\">" << bodies_topology << "</Topology>"
        << "<Geometry GeometryType=\"XYZ\">"
        << slab(table("bodies/position", 1 + 3 * nb), j, 1, 3 * nb, std::to_string(nb) + " 3")
        << "</Geometry>";
      const char* axis[3] = {"e1", "e2", "e3"};
      for (const char* a : axis)
        x << "<Attribute Name=\"" << a << "\" Center=\"Node\" AttributeType=\"Vector\">"
          << slab(table(std::string("bodies/") + a, 1 + 3 * nb), j, 1, 3 * nb,
                  std::to_string(nb) + " 3")
          << "</Attribute>";
      x << "<Attribute Name=\"radius [m]\" Center=\"Node\" AttributeType=\"Scalar\">"
        << radius_item.str() << "</Attribute></Grid>\n";
    }
    if (nl > 0)
      x << "<Grid Name=\"links\"><Topology TopologyType=\"Polyline\" NumberOfElements=\"" << nl
        << "\" NodesPerElement=\"2\">" << links_topology << "</Topology>"
        << "<Geometry GeometryType=\"XYZ\">"
        << slab(table("links/segments", 1 + 6 * nl), j, 1, 6 * nl, std::to_string(2 * nl) + " 3")
        << "</Geometry></Grid>\n";
    x << "</Grid>\n";
  }
  x << "</Grid>\n</Domain>\n</Xdmf>\n";
  std::ofstream file(xdmf, std::ios::binary | std::ios::trunc);
  if (!file) throw AnimateError("cannot write the output file '" + xdmf + "'");
  file << x.str();
  file.close();
  if (!file) throw AnimateError("cannot write the output file '" + xdmf + "'");

  AnimateSummary s;
  s.xdmf = xdmf;
  s.companion = companion;
  s.frames = F;
  s.scale = S;
  s.rotors = static_cast<int>(rotor_draw.size());
  s.bodies = nb;
  s.contacts = static_cast<int>(contact_draw.size() + hc_draw.size());
  s.sensors = ns;
  s.actuators = na;
  s.links = nl;
  return s;
}

void add_animate_command(CLI::App& app, AnimateArgs& args) {
  CLI::App* a = app.add_subcommand(
      "animate",
      "XDMF time series of a result file for ParaView: shaft, disks, ring, bodies, links, "
      "actuators, sensors, contact force (docs/animation.md)");
  a->add_option("RESULT", args.result, "result file of `rubsim run` (HDF5)")->required();
  a->add_option("-o,--output", args.output,
                "XDMF file (default: RESULT with .xdmf); the geometry goes beside it as "
                "OUT.anim.h5");
  a->add_option("--scale", args.scale,
                "magnification of displacements from the initial state (default 100 for a model "
                "with a rotor or a mounted ring, else 1)");
  a->add_option("--t-range", args.t_range, "A,B: only rows with A <= t <= B [s]");
  a->add_option("--every", args.every, "every N-th row (default 1)");
  a->add_flag("-q,--quiet", args.quiet, "no summary line");
}

bool animate_command_given(const CLI::App& app) { return app.got_subcommand("animate"); }

int animate_command(const AnimateArgs& args) {
  AnimateOptions o;
  if (args.scale && !(*args.scale > 0.0 && std::isfinite(*args.scale)))
    throw AnimateError("--scale must be > 0, got " + num(*args.scale));
  o.scale = args.scale.value_or(0.0);
  o.every = args.every;
  if (!args.t_range.empty()) {
    const size_t comma = args.t_range.find(',');
    double a = 0.0, b = 0.0;
    bool ok = comma != std::string::npos;
    if (ok) {
      try {
        size_t used_a = 0, used_b = 0;
        const std::string sa = args.t_range.substr(0, comma), sb = args.t_range.substr(comma + 1);
        a = std::stod(sa, &used_a);
        b = std::stod(sb, &used_b);
        ok = used_a == sa.size() && used_b == sb.size() && std::isfinite(a) && std::isfinite(b);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || !(a < b))
      throw AnimateError("--t-range takes A,B in seconds with A < B (got '" + args.t_range + "')");
    o.t_from = a;
    o.t_to = b;
  }
  std::string output = args.output;
  if (output.empty()) output = fs::path(args.result).replace_extension(".xdmf").string();
  const AnimateSummary s = write_animation(args.result, output, o);
  if (!args.quiet)
    std::cout << "rubsim animate: wrote " << s.xdmf << " and " << s.companion << ": " << s.frames
              << " frames, scale " << num(s.scale) << ", " << s.rotors << " rotor(s), " << s.bodies
              << " bod" << (s.bodies == 1 ? "y" : "ies") << ", " << s.contacts << " contact(s), "
              << s.links << " link segment(s), " << s.sensors << " sensor(s), " << s.actuators
              << " actuator(s)\n";
  return 0;
}

}  // namespace rubsim
