#include "app/rotor_scenario.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "app/scenario_yaml.h"
#include "rotor/rigs.h"

namespace rubsim {

namespace scenario_yaml {

namespace {

constexpr double kRpm = 3.14159265358979323846 / 30.0;  ///< 1 rpm in rad/s

/// Node index of a disk or bearing: `node` (an index) or `z` [m] (a node position), exactly one.
int read_node(const MapReader& m, const std::vector<double>& z_nodes) {
  const int n_nodes = static_cast<int>(z_nodes.size());
  if (m.has("node") == m.has("z"))
    m.fail_here(std::string(m.has("node") ? "give either `node` or `z` [m], not both"
                                          : "missing required key 'node' (or 'z [m]')"));
  if (m.has("node")) {
    const int node = m.integer("node", -1);
    if (node < 0 || node >= n_nodes)
      m.fail("node", "", "node " + std::to_string(node) + " does not exist (the shaft has nodes 0.." +
                             std::to_string(n_nodes - 1) + ")");
    return node;
  }
  const double z = m.number("z", "m");
  try {
    return rotor::node_at(z_nodes, z, 1e-9 * (1.0 + std::abs(z_nodes.back())));
  } catch (const std::invalid_argument&) {
    std::ostringstream nodes;
    for (int i = 0; i < n_nodes && i < 24; ++i) nodes << (i ? ", " : "") << z_nodes[i];
    if (n_nodes > 24) nodes << ", ...";
    m.fail("z", "m", "no node at z = " + num(z) + " m (node positions: " + nodes.str() +
                         "; end a section there to make one)");
  }
}

rotor::ShaftSection read_section(const MapReader& m) {
  m.allow({"length", "outer_diameter", "inner_diameter", "E", "G", "rho", "eta", "n_elements",
           "max_element_length"},
          "a shaft section");
  rotor::ShaftSection s;
  s.length = m.number("length", "m");
  s.outer_diameter = m.number("outer_diameter", "m");
  s.inner_diameter = m.number("inner_diameter", "m", s.inner_diameter);
  s.E = m.number("E", "Pa", s.E);
  s.G = m.number("G", "Pa", s.G);
  s.rho = m.number("rho", "kg/m^3", s.rho);
  s.eta = m.number("eta", "s", s.eta);
  if (m.has("n_elements") && m.has("max_element_length"))
    m.fail("max_element_length", "m", "give either `n_elements` or `max_element_length`, not both");
  s.n_elements = m.integer("n_elements", s.n_elements);
  if (m.has("n_elements") && s.n_elements < 1)
    m.fail("n_elements", "", "must be >= 1, got " + std::to_string(s.n_elements));
  s.max_element_length = m.number("max_element_length", "m", s.max_element_length);
  if (m.has("max_element_length") && !(s.max_element_length > 0.0))
    m.fail("max_element_length", "m", "must be > 0 m, got " + num(s.max_element_length) + " m");
  return s;
}

rotor::Disk read_disk(const MapReader& m, const std::vector<double>& z_nodes) {
  m.allow({"node", "z", "mass", "J_p", "J_d", "eccentricity", "phase"}, "a disk");
  rotor::Disk d;
  d.node = read_node(m, z_nodes);
  d.m = m.number("mass", "kg");
  d.J_p = m.number("J_p", "kg m^2", 0.0);
  d.J_d = m.number("J_d", "kg m^2", 0.0);
  d.eccentricity = m.number("eccentricity", "m", 0.0);
  d.phase = m.number("phase", "rad", 0.0);
  return d;
}

rotor::Bearing read_bearing(const MapReader& m, const std::vector<double>& z_nodes) {
  m.allow({"node", "z", "k", "k_xx", "k_xy", "k_yx", "k_yy", "d", "d_xx", "d_xy", "d_yx", "d_yy",
           "k_tilt", "d_tilt", "k_phi", "d_phi"},
          "a bearing");
  rotor::Bearing b;
  b.node = read_node(m, z_nodes);
  // Isotropic `k` / `d`, or the matrix entries; not both.
  for (const char* iso : {"k", "d"}) {
    const std::string p(iso);
    for (const char* suffix : {"_xx", "_xy", "_yx", "_yy"})
      if (m.has(p) && m.has(p + suffix))
        m.fail(p + suffix, p == "k" ? "N/m" : "N s/m",
               "give either `" + p + "` (isotropic) or the entries " + p + "_xx, " + p + "_xy, " +
                   p + "_yx, " + p + "_yy, not both");
  }
  const double k = m.number("k", "N/m", 0.0), d = m.number("d", "N s/m", 0.0);
  b.k_xx = m.number("k_xx", "N/m", k);
  b.k_yy = m.number("k_yy", "N/m", k);
  b.k_xy = m.number("k_xy", "N/m", 0.0);
  b.k_yx = m.number("k_yx", "N/m", 0.0);
  b.d_xx = m.number("d_xx", "N s/m", d);
  b.d_yy = m.number("d_yy", "N s/m", d);
  b.d_xy = m.number("d_xy", "N s/m", 0.0);
  b.d_yx = m.number("d_yx", "N s/m", 0.0);
  b.k_tilt = m.number("k_tilt", "N m/rad", 0.0);
  b.d_tilt = m.number("d_tilt", "N m s/rad", 0.0);
  b.k_phi = m.number("k_phi", "N m/rad", 0.0);
  b.d_phi = m.number("d_phi", "N m s/rad", 0.0);
  return b;
}

/// `speed`: a number [rad/s] (constant), or a time function (keys of `loads: shape`) with
/// `unit: rad/s | rpm` (default rad/s) scaling its values `a` / `f`.
TimeFunction read_speed(const MapReader& rotor_map) {
  const YAML::Node& v = rotor_map.required("speed", "rad/s");
  if (v.IsScalar()) {
    TimeFunction f;
    f.a = rotor_map.to_number(v, "speed", "rad/s");
    return f;
  }
  const MapReader unit_map = rotor_map.sub("speed");
  const std::string unit = unit_map.has("unit") ? unit_map.choice("unit", {"rad/s", "rpm"}) : "rad/s";
  TimeFunction f = read_time_function(rotor_map, "speed", {"unit"});
  const double scale = unit == "rpm" ? kRpm : 1.0;
  f.a *= scale;
  for (double& x : f.table_f) x *= scale;
  return f;
}

template <class Fn>
void for_each_item(const MapReader& m, const std::string& section, Fn fn) {
  if (!m.has(section)) return;
  const YAML::Node& list = m.required(section);
  if (list.IsNull()) return;
  if (!list.IsSequence())
    m.fail(section, "", "expected a list (items starting with '- '), got " + describe(list));
  std::size_t i = 0;
  for (const YAML::Node& item : list) {
    fn(MapReader(m.source(), item, m.where() + ": " + section + "[" + std::to_string(i) + "]"),
       i);
    ++i;
  }
}

}  // namespace

RotorScenario read_rotor_section(const MapReader& top) {
  const MapReader m = top.sub("rotor", "rotor");
  RotorScenario r;
  const bool preset = m.has("rig");
  if (preset)
    m.allow({"name", "rig", "speed"}, "a rig rotor (a preset: no sections, disks or bearings)");
  else
    m.allow({"name", "rig", "sections", "disks", "bearings", "speed"}, "a rotor");
  if (m.has("name")) r.name = m.text("name");
  if (m.has("speed")) {
    r.speed = read_speed(m);
    r.has_speed = true;
  }
  std::vector<YAML::Mark> section_marks, disk_marks, bearing_marks;
  if (preset) {
    r.rig = m.choice("rig", {"12mm", "40mm"});
    try {
      r.definition = rotor::rig_definition(r.rig == "12mm" ? rotor::rig_12mm_shaft()
                                                           : rotor::rig_40mm_shaft());
    } catch (const std::invalid_argument& e) {
      m.fail("rig", "", e.what());
    }
  } else {
    if (!m.has("sections")) m.fail_here("missing required key 'sections' (or 'rig: 12mm | 40mm')");
    for_each_item(m, "sections", [&](const MapReader& s, std::size_t) {
      r.definition.sections.push_back(read_section(s));
      section_marks.push_back(s.mark());
    });
    if (r.definition.sections.empty()) m.fail("sections", "", "needs at least one section");
    std::vector<double> z_nodes;
    try {
      z_nodes = rotor::node_positions(r.definition.sections);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      std::smatch hit;
      std::size_t i = 0;
      if (std::regex_search(what, hit, std::regex("^shaft section ([0-9]+)")))
        i = std::stoul(hit[1].str());
      m.source().fail(i < section_marks.size() ? section_marks[i] : m.mark(),
                      "rotor '" + r.name + "': " + what);
    }
    for_each_item(m, "disks", [&](const MapReader& d, std::size_t) {
      r.definition.disks.push_back(read_disk(d, z_nodes));
      disk_marks.push_back(d.mark());
    });
    for_each_item(m, "bearings", [&](const MapReader& b, std::size_t) {
      r.definition.bearings.push_back(read_bearing(b, z_nodes));
      bearing_marks.push_back(b.mark());
    });
  }
  try {
    r.rotor = rotor::build_rotor(r.definition);
  } catch (const std::invalid_argument& e) {
    // build_rotor names "shaft section i", "disk i" or "bearing i": place it there.
    const std::string what = e.what();
    YAML::Mark mark = m.mark();
    std::smatch hit;
    if (std::regex_search(what, hit, std::regex("^(shaft section|disk|bearing) ([0-9]+)"))) {
      const std::size_t i = std::stoul(hit[2].str());
      const auto& marks = hit[1] == "disk"      ? disk_marks
                          : hit[1] == "bearing" ? bearing_marks
                                                : section_marks;
      if (i < marks.size()) mark = marks[i];
    }
    m.source().fail(mark, "rotor '" + r.name + "': " + what);
  }
  return r;
}

}  // namespace scenario_yaml

RotorScenario parse_rotor_scenario(const std::string& text, const std::string& source_name) {
  const scenario_yaml::Source source(source_name);
  const YAML::Node root = scenario_yaml::load_scenario(source, text, "a `rotor` section");
  const scenario_yaml::MapReader top(source, root, "scenario");
  top.allow(scenario_yaml::scenario_sections(), "a scenario (its sections)");
  if (!top.has("rotor"))
    top.fail_here("no `rotor` section: `rubsim modal` analyses the scenario's rotor "
                  "(docs/scenario-format.md, \"rotor\")");
  return scenario_yaml::read_rotor_section(top);
}

std::string read_scenario_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec))
    throw ScenarioError("cannot open scenario file '" + path + "': no such file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw ScenarioError("cannot open scenario file '" + path + "': not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError("cannot open scenario file '" + path + "': " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ScenarioError("cannot read scenario file '" + path + "'");
  return text.str();
}

RotorScenario read_rotor_scenario(const std::string& path) {
  return parse_rotor_scenario(read_scenario_text(path), path);
}

}  // namespace rubsim
