#include "app/sweep.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "app/rotor_scenario.h"
#include "app/scenario.h"
#include "app/scenario_yaml.h"
#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/model_builder.h"
#include "engine/simulate.h"

namespace rubsim {

namespace fs = std::filesystem;
using namespace scenario_yaml;  // Source, MapReader, describe, join, suggestion

namespace {

/// At most this many cases per sweep (a typo in a range count should not fill a disk).
constexpr long kMaxCases = 1000000;
constexpr const char* kRecordHeader = "rubsim sweep case record 1";
constexpr const char* kManifestHeader = "rubsim sweep manifest 1";

/// The shortest text that reads back as the same double ("0.1", "1e-05", "120").
std::string shortest(double x) {
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, r.ptr);
}

/// FNV-1a, 64 bit: fingerprints of case texts (not cryptographic; detects a changed sweep).
std::uint64_t fnv1a(const std::string& text, std::uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hex(std::uint64_t x) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(x));
  return buffer;
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

/// Writes `text` to `path` atomically: `path`.tmp, flushed to disk, then renamed over `path`.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write '" + tmp + "'");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  std::fclose(f);
  if (!ok) throw std::runtime_error("cannot write '" + tmp + "' (disk full?)");
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool plain_word(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

// ---- key paths into the base scenario ------------------------------------------------------

/// One step of a key path: a map key, a list index or a list element's `name`.
struct PathStep {
  enum Kind { kKey, kIndex, kName } kind = kKey;
  std::string text;
  std::size_t index = 0;
};

/// Parses "a.b[0].c[name]"; empty on a syntax error.
std::vector<PathStep> parse_path(const std::string& path) {
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    std::size_t j = i;
    while (j < path.size() && path[j] != '.' && path[j] != '[' && path[j] != ']') ++j;
    if (j == i) return {};
    steps.push_back({PathStep::kKey, path.substr(i, j - i), 0});
    i = j;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string::npos || close == i + 1) return {};
      const std::string sel = path.substr(i + 1, close - i - 1);
      if (std::all_of(sel.begin(), sel.end(),
                      [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
        steps.push_back({PathStep::kIndex, sel, std::stoul(sel)});
      else
        steps.push_back({PathStep::kName, sel, 0});
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.' || i + 1 == path.size()) return {};
      ++i;
    }
  }
  return steps;
}

/// Finds the scalar at `path` in the base scenario; `fail` is called with the reason.
template <class Fail>
YAML::Node resolve(const YAML::Node& root, const std::string& path, const Source& base, Fail fail) {
  const std::vector<PathStep> steps = parse_path(path);
  if (steps.empty())
    fail("'" + path +
         "' is not a key path (keys joined by '.', list items as [index] or [name], "
         "e.g. contacts[rub].mu, bodies[0].u0[2])");
  YAML::Node node = root;
  std::string where = "the scenario";
  for (const PathStep& s : steps) {
    const std::string at = " (" + base.at(node.Mark()) + ")";
    if (s.kind == PathStep::kKey) {
      if (!node.IsMap())
        fail(where + " is " + describe(node) + ", not a map with key '" + s.text + "'" + at);
      Strings keys;
      YAML::Node next;
      bool found = false;
      for (auto it = node.begin(); it != node.end(); ++it) {
        keys.push_back(it->first.Scalar());
        if (it->first.Scalar() == s.text) {
          next.reset(it->second);
          found = true;
        }
      }
      if (!found)
        fail(where + " has no key '" + s.text + "'" + suggestion(s.text, keys) + at +
             "; keys: " + join(keys) +
             " (a sweep replaces values of the base scenario: add the key there first)");
      node.reset(next);  // rebinds (operator= would assign into the tree)
      where = where == "the scenario" ? s.text : where + "." + s.text;
      continue;
    }
    if (!node.IsSequence()) fail(where + " is " + describe(node) + ", not a list" + at);
    if (s.kind == PathStep::kIndex) {
      if (s.index >= node.size())
        fail(where + " has " + std::to_string(node.size()) + " items, no [" + s.text + "]" + at);
      node.reset(node[s.index]);
    } else {
      Strings names;
      YAML::Node next;
      bool found = false;
      for (const YAML::Node& item : node) {
        if (!item.IsMap() || !item["name"] || !item["name"].IsScalar()) continue;
        names.push_back(item["name"].Scalar());
        if (item["name"].Scalar() == s.text && !found) {
          next.reset(item);
          found = true;
        }
      }
      if (!found)
        fail(where + " has no item named '" + s.text + "'" + suggestion(s.text, names) + at +
             "; names: " + (names.empty() ? "none" : join(names)));
      node.reset(next);
    }
    where += "[" + s.text + "]";
  }
  if (!node.IsScalar())
    fail(where + " is " + describe(node) + " (" + base.at(node.Mark()) +
         "); a path must end at a single value, e.g. " + path + "[0]");
  return node;
}

const std::vector<std::pair<SweepQuantity, bool>>& quantity_table() {
  // (quantity, needs the rub analysis)
  static const std::vector<std::pair<SweepQuantity, bool>> table{
      {SweepQuantity::kDominantState, true},
      {SweepQuantity::kFinalState, true},
      {SweepQuantity::kRevolutions, true},
      {SweepQuantity::kContactFraction, true},
      {SweepQuantity::kImpacts, true},
      {SweepQuantity::kPeakForce, true},
      {SweepQuantity::kMeanForce, true},
      {SweepQuantity::kPeakDeflection, true},
      {SweepQuantity::kWhirlRatio, true},
      {SweepQuantity::kSteps, false},
      {SweepQuantity::kNonconvergedSteps, false},
      {SweepQuantity::kMaxPenetration, false}};
  return table;
}

/// Column names a parameter may not take.
const Strings& reserved_columns() {
  static const Strings names = [] {
    Strings n{"case", "status", "message", "wall_time"};
    for (const auto& [q, rub] : quantity_table()) {
      (void)rub;
      n.push_back(to_string(q));
    }
    return n;
  }();
  return names;
}

std::vector<double> read_values(const MapReader& p, const std::string& unit) {
  const bool has_values = p.has("values"), has_range = p.has("range");
  if (has_values == has_range)
    p.fail_here(has_values ? "give `values` or `range`, not both"
                           : "missing `values: [...]` or `range: {start, stop, count}`");
  if (has_values) {
    const std::vector<double> v = p.numbers("values", unit, {});
    if (v.empty()) p.fail("values", unit, "expected at least one value");
    return v;
  }
  const MapReader r = p.sub("range");
  r.allow({"start", "stop", "count", "spacing"}, "a range");
  const double start = r.number("start", unit), stop = r.number("stop", unit);
  const int count = r.integer("count", 0);
  if (count < 1) r.fail("count", "", "must be >= 1, got " + std::to_string(count));
  const std::string spacing = r.choice("spacing", {"linear", "log"}, "linear");
  if (spacing == "log" && !(start > 0.0 && stop > 0.0))
    r.fail("spacing", "", "log spacing needs start > 0 and stop > 0");
  std::vector<double> v;
  for (int i = 0; i < count; ++i) {
    const double s = count == 1 ? 0.0 : static_cast<double>(i) / (count - 1);  // (W3)
    v.push_back(spacing == "log" ? start * std::pow(stop / start, s) : start + (stop - start) * s);
  }
  v.back() = count == 1 ? start : stop;
  return v;
}

RubSpec read_rub(const MapReader& rub) {
  rub.allow({"disk_frame", "ring_frame", "contact", "clearance", "spin", "from"},
            "the rub analysis");
  RubSpec s;
  s.disk_frame = rub.text("disk_frame");
  s.ring_frame = rub.text("ring_frame");
  s.contact = rub.text("contact");
  s.clearance = rub.number("clearance", "m");
  if (!(s.clearance > 0.0)) rub.fail("clearance", "m", "must be > 0, got " + num(s.clearance));
  if (rub.has("from")) s.t_from = rub.number("from", "s");
  if (rub.has("spin")) {
    const YAML::Node& v = rub.required("spin");
    if (v.IsScalar()) {
      s.spin = RubSpec::Spin::kConstant;
      s.spin_speed = rub.to_number(v, "spin", "rad/s");
    } else {
      const MapReader spin = rub.sub("spin");
      spin.allow({"body"}, "the spin (a speed [rad/s] or {body: NAME})");
      s.spin_body = spin.text("body");
    }
  }
  return s;
}

/// The rub analysis as canonical text (part of each case's fingerprint).
std::string canonical(const std::optional<RubSpec>& rub) {
  if (!rub) return "rub: none";
  std::ostringstream s;
  s << "rub: " << rub->disk_frame << " | " << rub->ring_frame << " | " << rub->contact << " | "
    << shortest(rub->clearance) << " | "
    << (rub->spin == RubSpec::Spin::kConstant ? "speed " + shortest(rub->spin_speed)
                                              : "body " + rub->spin_body)
    << " | " << shortest(rub->t_from);
  return s.str();
}

/// The base scenario's text with the case's values put in (W4).
std::string apply_values(const SweepSpec& spec, const std::vector<double>& values) {
  struct Edit {
    std::size_t offset, length;
    std::string text;
  };
  std::vector<Edit> edits;
  for (std::size_t p = 0; p < spec.parameters.size(); ++p)
    for (const SweepTarget& t : spec.parameters[p].targets) {
      const double v = t.power == 1.0 ? values[p] : std::pow(values[p], t.power);
      edits.push_back({t.text_offset, t.text_length, shortest(t.scale == 1.0 ? v : t.scale * v)});
    }
  std::sort(edits.begin(), edits.end(),
            [](const Edit& a, const Edit& b) { return a.offset > b.offset; });
  std::string text = spec.base_text;
  for (const Edit& e : edits) text.replace(e.offset, e.length, e.text);
  return text;
}

std::string label_of(const SweepSpec& spec, const std::vector<double>& values) {
  std::string label;
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    const SweepParameter& par = spec.parameters[p];
    label += (p ? ", " : "") + par.name + " = " + shortest(values[p]) +
             (par.unit == "-" ? "" : " " + par.unit);
  }
  return label;
}

}  // namespace

const char* to_string(SweepQuantity q) {
  switch (q) {
    case SweepQuantity::kDominantState:
      return "dominant_state";
    case SweepQuantity::kFinalState:
      return "final_state";
    case SweepQuantity::kRevolutions:
      return "revolutions";
    case SweepQuantity::kContactFraction:
      return "contact_fraction";
    case SweepQuantity::kImpacts:
      return "impacts";
    case SweepQuantity::kPeakForce:
      return "peak_force";
    case SweepQuantity::kMeanForce:
      return "mean_force";
    case SweepQuantity::kPeakDeflection:
      return "peak_deflection";
    case SweepQuantity::kWhirlRatio:
      return "whirl_ratio";
    case SweepQuantity::kSteps:
      return "steps";
    case SweepQuantity::kNonconvergedSteps:
      return "nonconverged_steps";
    case SweepQuantity::kMaxPenetration:
      return "max_penetration";
  }
  return "?";
}

const char* to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::kOk:
      return "ok";
    case CaseStatus::kFailed:
      return "failed";
    case CaseStatus::kBadInput:
      return "bad-input";
    case CaseStatus::kAnalysisFailed:
      return "analysis-failed";
    case CaseStatus::kInterrupted:
      return "interrupted";
  }
  return "?";
}

SweepSpec read_sweep(const std::string& path, const std::string& output_override) {
  std::string text;
  try {
    text = read_text(path);
  } catch (const std::runtime_error&) {
    throw ScenarioError("cannot open sweep file '" + path +
                        "': " + (fs::exists(path) ? "not readable" : "no such file"));
  }
  return parse_sweep(text, path, output_override);
}

bool is_sweep_text(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    return root.IsMap() && root["base"] && root["parameters"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

SweepSpec parse_sweep(const std::string& text, const std::string& source,
                      const std::string& output_override) {
  SweepSpec spec;
  spec.path = source;
  spec.text = text;
  const Source src(source);
  const YAML::Node root = load_scenario(src, text, "`base`, `parameters` and `output`");
  const MapReader top(src, root, "sweep");
  top.allow({"base", "output", "combine", "parameters", "rub", "summary"}, "a sweep file");
  const fs::path dir = fs::path(source).parent_path();
  const std::string base = top.text("base");
  spec.base_path = fs::path(base).is_absolute() ? base : (dir / base).lexically_normal().string();
  try {
    spec.base_text = read_scenario_text(spec.base_path);
  } catch (const ScenarioError& e) {
    top.fail("base", "", e.what());
  }
  // Output folder: the command line's, else the file's (relative to the sweep file), else
  // <sweep name>_sweep in the current folder.
  if (!output_override.empty()) {
    spec.output = output_override;
  } else if (top.has("output")) {
    const std::string out = top.text("output");
    spec.output = fs::path(out).is_absolute() ? out : (dir / out).lexically_normal().string();
  } else {
    std::string stem = fs::path(source).stem().string();  // "x.sweep.yaml" -> "x"
    if (stem.size() > 6 && stem.compare(stem.size() - 6, 6, ".sweep") == 0)
      stem.resize(stem.size() - 6);
    spec.output = stem + "_sweep";
  }
  spec.combine = top.choice("combine", {"grid", "zip"}, "grid") == "zip"
                     ? SweepSpec::Combine::kZip
                     : SweepSpec::Combine::kGrid;
  // The base scenario's YAML, for the key paths.
  const Source base_src(spec.base_path);
  const YAML::Node base_root =
      load_scenario(base_src, spec.base_text, "at least a `bodies` section");
  // Parameters.
  const YAML::Node& list = top.required("parameters");
  if (!list.IsSequence() || list.size() == 0)
    top.fail("parameters", "",
             "expected a list of parameters (items starting with '- '), got " + describe(list));
  std::set<std::size_t> used_offsets;
  std::size_t i = 0;
  for (const YAML::Node& item : list) {
    const MapReader p(src, item, "parameters[" + std::to_string(i++) + "]");
    p.allow({"name", "unit", "values", "range", "path", "set"}, "a parameter");
    SweepParameter par;
    par.name = p.text("name");
    if (!plain_word(par.name))
      p.fail("name", "", "must be a plain word (letters, digits, _), it names a summary column");
    const Strings& reserved = reserved_columns();
    if (std::find(reserved.begin(), reserved.end(), par.name) != reserved.end())
      p.fail("name", "", "'" + par.name + "' names a summary column already");
    for (const SweepParameter& other : spec.parameters)
      if (other.name == par.name)
        p.fail("name", "", "a parameter named '" + par.name + "' exists already");
    par.unit = p.has("unit") ? p.text("unit") : "-";
    par.values = read_values(p, par.unit);
    // Targets: `path: P` or `set: [P, {path: P, scale: s, power: k}, ...]`.
    if (p.has("path") == p.has("set"))
      p.fail_here(p.has("path") ? "give `path` or `set`, not both"
                                : "missing `path: KEY.PATH` or `set: [KEY.PATH, ...]` (where the "
                                  "value goes in the base scenario)");
    std::vector<std::pair<YAML::Node, std::string>> targets;  // (node giving the target, where)
    if (p.has("path")) {
      targets.push_back({p.required("path"), p.where() + ": path"});
    } else {
      const YAML::Node& set = p.required("set");
      if (!set.IsSequence() || set.size() == 0)
        p.fail("set", "", "expected a list of key paths, got " + describe(set));
      std::size_t k = 0;
      for (const YAML::Node& t : set)
        targets.push_back({t, p.where() + ": set[" + std::to_string(k++) + "]"});
    }
    for (const auto& [node, where] : targets) {
      SweepTarget t;
      YAML::Mark mark = node.Mark();
      if (node.IsScalar()) {
        t.path = node.Scalar();
      } else {
        const MapReader m(src, node, where);
        m.allow({"path", "scale", "power"}, "a parameter target");
        t.path = m.text("path");
        t.scale = m.number("scale", "", 1.0);
        t.power = m.number("power", "", 1.0);
        mark = m.required("path").Mark();
      }
      auto fail = [&](const std::string& what) {
        src.fail(mark, where + " '" + t.path + "': " + what);
      };
      const YAML::Node scalar = resolve(base_root, t.path, base_src, fail);
      const std::size_t offset = static_cast<std::size_t>(scalar.Mark().pos);
      const std::string& value = scalar.Scalar();
      if (value.empty() || spec.base_text.compare(offset, value.size(), value) != 0)
        fail("the value at " + base_src.at(scalar.Mark()) +
             " is not a plain scalar (quoted or spread over lines); write it as a plain number");
      if (!used_offsets.insert(offset).second)
        fail("the value at " + base_src.at(scalar.Mark()) + " is set by another target already");
      t.text_offset = offset;
      t.text_length = value.size();
      par.targets.push_back(t);
    }
    spec.parameters.push_back(par);
  }
  // Combination (W1), (W2).
  long n_cases = 1;
  for (const SweepParameter& par : spec.parameters) {
    if (spec.combine == SweepSpec::Combine::kZip) {
      if (par.values.size() != spec.parameters[0].values.size())
        top.fail("combine", "",
                 "zip needs the same number of values for every parameter: '" +
                     spec.parameters[0].name + "' has " +
                     std::to_string(spec.parameters[0].values.size()) + ", '" + par.name +
                     "' has " + std::to_string(par.values.size()));
      n_cases = static_cast<long>(par.values.size());
    } else {
      n_cases *= static_cast<long>(par.values.size());
      if (n_cases > kMaxCases)
        top.fail("parameters", "", "more than " + std::to_string(kMaxCases) + " cases");
    }
  }
  // Rub analysis and summary quantities.
  if (top.has("rub")) spec.rub = read_rub(top.sub("rub"));
  if (top.has("summary")) {
    const YAML::Node& s = top.required("summary");
    if (!s.IsSequence())
      top.fail("summary", "", "expected a list of quantities, got " + describe(s));
    Strings names;
    for (const auto& [q, rub] : quantity_table()) {
      (void)rub;
      names.push_back(to_string(q));
    }
    for (const YAML::Node& item : s) {
      const std::string given = item.IsScalar() ? item.Scalar() : "";
      const auto it = std::find(names.begin(), names.end(), given);
      if (it == names.end())
        src.fail(item.Mark(), "sweep: summary: unknown quantity " + describe(item) +
                                  suggestion(given, names) + "; quantities: " + join(names, 100));
      const auto& entry = quantity_table()[static_cast<std::size_t>(it - names.begin())];
      if (entry.second && !spec.rub)
        src.fail(item.Mark(), "sweep: summary: " + given +
                                  " needs the rub analysis: add a `rub` section (disk_frame, "
                                  "ring_frame, contact, clearance)");
      if (std::find(spec.quantities.begin(), spec.quantities.end(), entry.first) !=
          spec.quantities.end())
        src.fail(item.Mark(), "sweep: summary: " + given + " listed twice");
      spec.quantities.push_back(entry.first);
    }
  } else {
    for (const auto& [q, rub] : quantity_table())
      if (!rub || spec.rub) spec.quantities.push_back(q);
  }
  // The first case must build, and the rub analysis must fit its model.
  std::vector<double> v0;
  for (const SweepParameter& par : spec.parameters) v0.push_back(par.values[0]);
  Model model;
  try {
    model = parse_scenario(apply_values(spec, v0), spec.base_path);
  } catch (const std::exception& e) {
    throw ScenarioError(std::string(e.what()) + " [sweep case 0: " + label_of(spec, v0) + ", " +
                        source + "]");
  }
  if (model.output_every <= 0)
    throw ScenarioError(spec.base_path +
                        ": options: output_interval [s]: is 0, but every sweep "
                        "case needs its output file [" +
                        source + "]");
  if (spec.rub) {
    try {
      check_rub_spec(*spec.rub, model);
    } catch (const std::invalid_argument& e) {
      // "rub: <key>: ..." -> the position of that key.
      const MapReader rub = top.sub("rub");
      const std::string what = e.what();
      const std::size_t a = what.find(": "), b = what.find(':', a + 2);
      const std::string key =
          a == std::string::npos || b == std::string::npos ? "" : what.substr(a + 2, b - a - 2);
      src.fail(rub.has(key) ? rub.required(key).Mark() : rub.mark(),
               "sweep: " + what + " (in the base scenario " + spec.base_path + ")");
    }
  }
  return spec;
}

RubSpec parse_rub_spec(const std::string& text, const std::string& source) {
  const Source src(source);
  const YAML::Node root = load_scenario(src, text, "disk_frame, ring_frame, contact, clearance");
  return read_rub(MapReader(src, root, "rub"));
}

std::vector<SweepCase> sweep_cases(const SweepSpec& spec) {
  std::size_t n = 1;
  for (const SweepParameter& p : spec.parameters)
    n = spec.combine == SweepSpec::Combine::kZip ? p.values.size() : n * p.values.size();
  const std::uint64_t rub_hash = fnv1a(canonical(spec.rub));
  std::vector<SweepCase> cases(n);
  for (std::size_t c = 0; c < n; ++c) {
    SweepCase& k = cases[c];
    k.index = static_cast<int>(c);
    std::size_t rest = c;
    k.values.resize(spec.parameters.size());
    for (std::size_t p = spec.parameters.size(); p-- > 0;) {  // (W1): the last one fastest
      const std::vector<double>& v = spec.parameters[p].values;
      if (spec.combine == SweepSpec::Combine::kZip) {
        k.values[p] = v[c];  // (W2)
      } else {
        k.values[p] = v[rest % v.size()];
        rest /= v.size();
      }
    }
    k.scenario = apply_values(spec, k.values);
    k.fingerprint = fnv1a(k.scenario, rub_hash);
    k.label = label_of(spec, k.values);
  }
  return cases;
}

std::string case_name(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "case_%04d", index);
  return buffer;
}

namespace {
fs::path cases_dir(const SweepSpec& spec) { return fs::path(spec.output) / "cases"; }
}  // namespace

std::string case_output_path(const SweepSpec& spec, int index) {
  return (cases_dir(spec) / (case_name(index) + ".h5")).string();
}
std::string case_record_path(const SweepSpec& spec, int index) {
  return (cases_dir(spec) / (case_name(index) + ".done")).string();
}
std::string case_scenario_path(const SweepSpec& spec, int index) {
  return (cases_dir(spec) / (case_name(index) + ".yaml")).string();
}

void prepare_output(const SweepSpec& spec, const std::vector<SweepCase>& cases) {
  std::error_code ec;
  fs::create_directories(cases_dir(spec), ec);
  if (ec)
    throw ScenarioError("cannot create the sweep output folder '" + cases_dir(spec).string() +
                        "': " + ec.message());
  std::ostringstream m;
  m << kManifestHeader << "\nbase: " << spec.base_path << "\n"
    << canonical(spec.rub) << "\ncases: " << cases.size() << "\n";
  for (const SweepCase& c : cases)
    m << case_name(c.index) << " " << hex(c.fingerprint) << " " << c.label << "\n";
  const std::string manifest = m.str();
  const std::string path = (fs::path(spec.output) / "sweep.manifest").string();
  if (fs::exists(path)) {
    const std::string old = read_text(path);
    if (old != manifest) {
      // Name the first difference.
      std::istringstream a(old), b(manifest);
      std::string la, lb;
      int line = 0;
      while (true) {
        const bool ga = static_cast<bool>(std::getline(a, la)),
                   gb = static_cast<bool>(std::getline(b, lb));
        ++line;
        if (!ga || !gb || la != lb) break;
      }
      throw ScenarioError("sweep output folder '" + spec.output +
                          "' holds another sweep: its sweep.manifest line " + std::to_string(line) +
                          " is '" + la + "', this sweep has '" + lb +
                          "' (the base scenario, the parameters or the rub analysis changed); "
                          "use another output folder (-o) or remove it");
    }
    return;
  }
  write_atomically(path, manifest);
}

std::vector<std::optional<CaseResult>> read_records(const SweepSpec& spec,
                                                    const std::vector<SweepCase>& cases) {
  std::vector<std::optional<CaseResult>> out(cases.size());
  for (const SweepCase& c : cases) {
    const std::string path = case_record_path(spec, c.index);
    if (!fs::exists(path)) continue;
    CaseResult r;
    try {
      r = decode_result(spec, read_text(path), path);
    } catch (const std::runtime_error& e) {
      throw ScenarioError(std::string(e.what()) + "; remove the record to run the case again");
    }
    if (r.index != c.index || r.fingerprint != c.fingerprint)
      throw ScenarioError("sweep record '" + path + "' belongs to another case (" +
                          case_name(r.index) + ", fingerprint " + hex(r.fingerprint) +
                          "); remove it to run the case again");
    out[static_cast<std::size_t>(c.index)] = r;
  }
  return out;
}

Model case_model(const SweepSpec& spec, const SweepCase& c) {
  Model model = parse_scenario(c.scenario, spec.base_path);
  if (model.output_every <= 0)
    throw ScenarioError("options: output_interval [s]: is 0; a sweep case needs its output");
  return model;
}

CaseResult run_case(const SweepSpec& spec, const SweepCase& c,
                    const volatile std::sig_atomic_t* stop) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  CaseResult r;
  r.index = c.index;
  r.values = c.values;
  r.fingerprint = c.fingerprint;
  const std::string output = case_output_path(spec, c.index), part = output + ".part";
  auto finish = [&](CaseStatus status, const std::string& message) {
    r.status = status;
    r.message = one_line(message);
    r.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  };
  std::optional<Model> model;
  try {
    std::error_code ec;
    fs::create_directories(cases_dir(spec), ec);
    write_atomically(case_scenario_path(spec, c.index), c.scenario);
    model.emplace(case_model(spec, c));
  } catch (const std::exception& e) {
    return finish(CaseStatus::kBadInput, e.what());
  }
  try {
    Data data = make_data(*model);
    RunOptions run;
    run.output_path = part;  // with the rub state of rotor-ring models, as `rubsim run`
    run.stop = stop;
    const RunSummary s = simulate(*model, data, run);
    if (s.interrupted) {
      std::error_code ec;
      fs::remove(part, ec);
      return finish(CaseStatus::kInterrupted, "interrupted at t = " + shortest(s.t_end) + " s");
    }
    r.steps = s.steps;
    r.nonconverged_steps = s.nonconverged_steps;
    r.max_penetration = s.max_penetration;
  } catch (const std::exception& e) {
    std::error_code ec;
    if (fs::exists(part)) fs::rename(part, output, ec);  // keep the rows up to the failure
    return finish(CaseStatus::kFailed, std::string("the run failed: ") + e.what());
  }
  CaseStatus status = CaseStatus::kOk;
  std::string message;
  if (spec.rub) {
    try {
      r.rub = rub_figures(rub_history_from_h5(part, *model, *spec.rub));
      r.has_rub = true;
    } catch (const std::exception& e) {
      status = CaseStatus::kAnalysisFailed;
      message = std::string("rub analysis: ") + e.what();
    }
  }
  std::error_code ec;
  fs::rename(part, output, ec);
  if (ec) return finish(CaseStatus::kFailed, "cannot rename '" + part + "': " + ec.message());
  return finish(status, message);
}

// ---- records -------------------------------------------------------------------------------

std::string encode_result(const SweepSpec& spec, const CaseResult& r) {
  std::ostringstream o;
  o << kRecordHeader << "\n"
    << "case: " << r.index << "\n"
    << "fingerprint: " << hex(r.fingerprint) << "\n"
    << "status: " << to_string(r.status) << "\n"
    << "message: " << one_line(r.message) << "\n";
  for (std::size_t p = 0; p < spec.parameters.size(); ++p)
    o << "value " << spec.parameters[p].name << ": " << shortest(r.values[p]) << "\n";
  o << "wall_time: " << shortest(r.wall_time) << "\n"
    << "steps: " << r.steps << "\n"
    << "nonconverged_steps: " << r.nonconverged_steps << "\n"
    << "max_penetration: " << shortest(r.max_penetration) << "\n"
    << "rub: " << (r.has_rub ? 1 : 0) << "\n";
  if (r.has_rub) {
    const rotor::RubSummary& s = r.rub.summary;
    o << "revolutions: " << s.revolutions << "\nhistogram:";
    for (int n : s.histogram) o << " " << n;
    o << "\ndominant_state: " << static_cast<int>(s.dominant)
      << "\nfinal_state: " << static_cast<int>(s.final_state)
      << "\ncontact_fraction: " << shortest(s.contact_fraction) << "\nimpacts: " << s.impacts
      << "\nsummary_peak_force: " << shortest(s.peak_force)
      << "\nsummary_mean_force: " << shortest(s.mean_force)
      << "\nmax_radius: " << shortest(s.max_radius)
      << "\nmin_whirl_ratio: " << shortest(s.min_whirl_ratio)
      << "\nmax_whirl_ratio: " << shortest(s.max_whirl_ratio)
      << "\npeak_force: " << shortest(r.rub.peak_force)
      << "\nmean_force: " << shortest(r.rub.mean_force)
      << "\npeak_deflection: " << shortest(r.rub.peak_deflection)
      << "\nwhirl_ratio: " << shortest(r.rub.whirl_ratio) << "\n";
  }
  o << "end\n";
  return o.str();
}

CaseResult decode_result(const SweepSpec& spec, const std::string& text,
                         const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::map<std::string, std::string> kv;
  int n = 0;
  bool ended = false;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != kRecordHeader)
        throw std::runtime_error("'" + source + "':1: not a rubsim sweep case record");
      continue;
    }
    if (line == "end") {
      ended = true;
      break;
    }
    const std::size_t colon = line.find(": ");
    const std::size_t bare =
        line.size() && line.back() == ':' ? line.size() - 1 : std::string::npos;
    if (colon == std::string::npos && bare == std::string::npos)
      throw std::runtime_error("'" + source + "':" + std::to_string(n) + ": expected 'key: value'");
    if (colon == std::string::npos)
      kv[line.substr(0, bare)] = "";
    else
      kv[line.substr(0, colon)] = line.substr(colon + 2);
  }
  if (!ended) throw std::runtime_error("'" + source + "': record is incomplete (no 'end' line)");
  auto get = [&](const std::string& key) -> const std::string& {
    const auto it = kv.find(key);
    if (it == kv.end()) throw std::runtime_error("'" + source + "': no '" + key + "'");
    return it->second;
  };
  auto number = [&](const std::string& key) {
    const std::string& s = get(key);
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0')
      throw std::runtime_error("'" + source + "': " + key + ": not a number: '" + s + "'");
    return x;
  };
  auto integer = [&](const std::string& key) { return std::stol(get(key)); };
  CaseResult r;
  r.index = static_cast<int>(integer("case"));
  r.fingerprint = std::stoull(get("fingerprint"), nullptr, 16);
  const std::string& status = get("status");
  bool known = false;
  for (CaseStatus s :
       {CaseStatus::kOk, CaseStatus::kFailed, CaseStatus::kBadInput, CaseStatus::kAnalysisFailed,
        CaseStatus::kInterrupted})
    if (status == to_string(s)) {
      r.status = s;
      known = true;
    }
  if (!known) throw std::runtime_error("'" + source + "': status: unknown '" + status + "'");
  r.message = get("message");
  for (const SweepParameter& p : spec.parameters) r.values.push_back(number("value " + p.name));
  r.wall_time = number("wall_time");
  r.steps = integer("steps");
  r.nonconverged_steps = integer("nonconverged_steps");
  r.max_penetration = number("max_penetration");
  r.has_rub = integer("rub") != 0;
  if (r.has_rub) {
    rotor::RubSummary& s = r.rub.summary;
    s.revolutions = static_cast<int>(integer("revolutions"));
    std::istringstream h(get("histogram"));
    for (int& x : s.histogram)
      if (!(h >> x)) throw std::runtime_error("'" + source + "': histogram: expected 5 counts");
    auto state = [&](const std::string& key) {
      const long code = integer(key);
      if (code < 0 || code >= rotor::kRubStateCount)
        throw std::runtime_error("'" + source + "': " + key + ": no state " + std::to_string(code));
      return static_cast<rotor::RubState>(code);
    };
    s.dominant = state("dominant_state");
    s.final_state = state("final_state");
    s.contact_fraction = number("contact_fraction");
    s.impacts = static_cast<int>(integer("impacts"));
    s.peak_force = number("summary_peak_force");
    s.mean_force = number("summary_mean_force");
    s.max_radius = number("max_radius");
    s.min_whirl_ratio = number("min_whirl_ratio");
    s.max_whirl_ratio = number("max_whirl_ratio");
    r.rub.peak_force = number("peak_force");
    r.rub.mean_force = number("mean_force");
    r.rub.peak_deflection = number("peak_deflection");
    r.rub.whirl_ratio = number("whirl_ratio");
  }
  return r;
}

void write_record(const SweepSpec& spec, const CaseResult& result) {
  write_atomically(case_record_path(spec, result.index), encode_result(spec, result));
}

// ---- summary -------------------------------------------------------------------------------

namespace {

/// One summary column: a name, a unit, and per case either a number or a text.
struct Column {
  std::string name, unit, description;
  bool is_text = false;
  bool is_integer = false;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

std::vector<Column> summary_columns(const SweepSpec& spec, const std::vector<CaseResult>& results) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Column> cols;
  auto add_number = [&](const std::string& name, const std::string& unit, const std::string& what,
                        bool integer, auto value) {
    Column c{name, unit, what, false, integer, {}, {}};
    for (const CaseResult& r : results) c.numbers.push_back(value(r));
    cols.push_back(std::move(c));
  };
  auto add_text = [&](const std::string& name, const std::string& what, auto value) {
    Column c{name, "", what, true, false, {}, {}};
    for (const CaseResult& r : results) c.texts.push_back(value(r));
    cols.push_back(std::move(c));
  };
  add_number("case", "-", "case index", true, [](const CaseResult& r) { return r.index; });
  for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
    std::string paths;
    for (const SweepTarget& t : spec.parameters[p].targets)
      paths += (paths.empty() ? "" : ", ") + t.path;
    add_number(spec.parameters[p].name, spec.parameters[p].unit, "parameter, sets " + paths, false,
               [p](const CaseResult& r) { return r.values[p]; });
  }
  add_text("status", "ok, failed (the run), bad-input (the case's scenario), analysis-failed",
           [](const CaseResult& r) { return std::string(to_string(r.status)); });
  auto rub = [nan](auto f) {
    return [f, nan](const CaseResult& r) { return r.has_rub ? f(r) : nan; };
  };
  for (SweepQuantity q : spec.quantities) {
    switch (q) {
      case SweepQuantity::kDominantState:
      case SweepQuantity::kFinalState: {
        const bool dom = q == SweepQuantity::kDominantState;
        const std::string name = to_string(q);
        add_text(name,
                 dom ? "state of most revolutions (RS10)" : "state of the last complete revolution",
                 [dom](const CaseResult& r) {
                   return r.has_rub ? std::string(rotor::to_string(dom ? r.rub.summary.dominant
                                                                       : r.rub.summary.final_state))
                                    : std::string();
                 });
        add_number(name + "_code", "-",
                   "0 no contact, 1 partial rub, 2 synchronous full annular rub, 3 backward "
                   "whirl, 4 unclassified; -1 without analysis",
                   true, [dom](const CaseResult& r) {
                     return r.has_rub ? static_cast<double>(dom ? r.rub.summary.dominant
                                                                : r.rub.summary.final_state)
                                      : -1.0;
                   });
        break;
      }
      case SweepQuantity::kRevolutions:
        add_number("revolutions", "-", "complete revolutions classified", true,
                   rub([](const CaseResult& r) { return r.rub.summary.revolutions; }));
        break;
      case SweepQuantity::kContactFraction:
        add_number("contact_fraction", "-", "contact time fraction over the classified revolutions",
                   false, rub([](const CaseResult& r) { return r.rub.summary.contact_fraction; }));
        break;
      case SweepQuantity::kImpacts:
        add_number("impacts", "-", "open-to-closed transitions in the classified revolutions", true,
                   rub([](const CaseResult& r) { return r.rub.summary.impacts; }));
        break;
      case SweepQuantity::kPeakForce:
        add_number("peak_force", "N", "largest contact force la_N (average over the output interval)", false,
                   rub([](const CaseResult& r) { return r.rub.peak_force; }));
        break;
      case SweepQuantity::kMeanForce:
        add_number("mean_force", "N", "time mean of la_N", false,
                   rub([](const CaseResult& r) { return r.rub.mean_force; }));
        break;
      case SweepQuantity::kPeakDeflection:
        add_number("peak_deflection", "m",
                   "largest distance of the rotor centre from the ring centre", false,
                   rub([](const CaseResult& r) { return r.rub.peak_deflection; }));
        break;
      case SweepQuantity::kWhirlRatio:
        add_number("whirl_ratio", "-",
                   "whirl-to-spin ratio of the last complete revolution (> 0 forward)", false,
                   rub([](const CaseResult& r) { return r.rub.whirl_ratio; }));
        break;
      case SweepQuantity::kSteps:
        add_number("steps", "-", "time steps", true, [](const CaseResult& r) { return r.steps; });
        break;
      case SweepQuantity::kNonconvergedSteps:
        add_number("nonconverged_steps", "-", "steps the contact solver did not converge", true,
                   [](const CaseResult& r) { return r.nonconverged_steps; });
        break;
      case SweepQuantity::kMaxPenetration:
        add_number("max_penetration", "m", "largest contact penetration", false,
                   [](const CaseResult& r) { return r.max_penetration; });
        break;
    }
  }
  add_number("wall_time", "s", "wall time of the case (simulation and analysis)", false,
             [](const CaseResult& r) { return r.wall_time; });
  add_text("message", "why the case failed", [](const CaseResult& r) { return r.message; });
  return cols;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void write_summary(const SweepSpec& spec, const std::vector<SweepCase>& cases,
                   const std::vector<CaseResult>& results) {
  const std::vector<Column> cols = summary_columns(spec, results);
  // CSV: one header line "name [unit]", one line per case.
  std::ostringstream csv;
  for (std::size_t i = 0; i < cols.size(); ++i)
    csv << (i ? "," : "")
        << csv_field(cols[i].unit.empty() ? cols[i].name
                                          : cols[i].name + " [" + cols[i].unit + "]");
  csv << "\n";
  for (std::size_t k = 0; k < results.size(); ++k) {
    for (std::size_t i = 0; i < cols.size(); ++i) {
      csv << (i ? "," : "");
      if (cols[i].is_text)
        csv << csv_field(cols[i].texts[k]);
      else
        csv << shortest(cols[i].numbers[k]);
    }
    csv << "\n";
  }
  write_atomically((fs::path(spec.output) / "summary.csv").string(), csv.str());
  // HDF5: /summary/<column> 1-D datasets in case order, with `unit` and `Description`.
  const std::string path = (fs::path(spec.output) / "summary.h5").string(), tmp = path + ".tmp";
  {
    H5Writer f(tmp);  // the one HDF5 writer (engine/h5_series.h (H6) columns)
    f.set_attribute("", "Description", "rubsim sweep summary: one row per case (docs/sweeps.md)");
    f.set_attribute("", "sweep", spec.text);
    f.set_attribute("", "sweep file", spec.path);
    f.set_attribute("", "base scenario", spec.base_text);
    f.set_attribute("", "combine", spec.combine == SweepSpec::Combine::kZip ? "zip" : "grid");
    Strings params, labels;
    for (const SweepParameter& p : spec.parameters) params.push_back(p.name);
    for (const SweepCase& c : cases) labels.push_back(c.label);
    f.set_string_array_attribute("", "parameters", params);
    f.create_group("summary", "one dataset per column, element k = case k");
    Strings order;
    for (const Column& c : cols) {
      order.push_back(c.name);
      const std::string name = "summary/" + c.name;
      if (c.is_text) {
        f.write_column(name, c.texts);
      } else if (c.is_integer) {
        std::vector<std::int64_t> integers;
        for (double x : c.numbers) integers.push_back(static_cast<std::int64_t>(std::llround(x)));
        f.write_column(name, integers);
      } else {
        f.write_column(name, c.numbers);
      }
      f.set_attribute(name, "Description", c.description);
      if (!c.unit.empty()) f.set_attribute(name, "unit", c.unit);
      if (c.name == "dominant_state_code" || c.name == "final_state_code") {
        Strings names;
        for (int s = 0; s < rotor::kRubStateCount; ++s)
          names.push_back(rotor::to_string(static_cast<rotor::RubState>(s)));
        f.set_string_array_attribute(name, "State Names", names);
      }
    }
    f.set_string_array_attribute("summary", "columns", order);
    f.write_column("summary/label", labels);
    f.set_attribute("summary/label", "Description", "the case's parameter values");
    f.close();
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
}

bool hdf5_thread_safe() { return h5_library_thread_safe(); }

}  // namespace rubsim
