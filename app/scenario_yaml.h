// Shared pieces of the scenario reader (app/scenario.cpp, app/rotor_scenario.cpp): the file
// position and error formatting (Source) and the checked YAML map (MapReader) whose errors follow
// the one-line conventions of docs/scenario-format.md ("<file>:<line>:<col>: <where>: <key>
// [<unit>]: <what>", unknown keys listing the allowed ones). Internal to app/.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "app/measurement.h"
#include "app/scenario.h"
#include "base/format.h"
#include "engine/time_function.h"

namespace rubsim::scenario_yaml {

using Vec3 = Eigen::Vector3d;
using Strings = std::vector<std::string>;
using std::size_t;

/// At most this many names are listed in an "unknown frame/body" message.
inline constexpr size_t kMaxListedNames = 24;

using rubsim::num;

inline std::string join(const Strings& items, size_t max_items = kMaxListedNames) {
  std::string out;
  for (size_t i = 0; i < items.size() && i < max_items; ++i) out += (i ? ", " : "") + items[i];
  if (items.size() > max_items) out += ", ... (" + std::to_string(items.size()) + " in all)";
  return out;
}

/// Levenshtein distance, for "did you mean" hints on misspelt keys and choices.
inline size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1] ? 1 : 0)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// " (did you mean 'x'?)" for the closest candidate within two edits, else "".
inline std::string suggestion(const std::string& given, const Strings& candidates) {
  size_t best = 3;
  std::string hint;
  for (const std::string& c : candidates) {
    const size_t d = edit_distance(given, c);
    if (d < best) {
      best = d;
      hint = c;
    }
  }
  return hint.empty() ? "" : " (did you mean '" + hint + "'?)";
}

/// What a node holds, for "expected ..., got ..." messages.
inline std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Undefined:
      return "nothing";
  }
  return "?";
}

inline std::string with_unit(const std::string& key, const std::string& unit) {
  return unit.empty() ? key : key + " [" + unit + "]";
}

/// The file being read: formats positions and throws ScenarioError.
class Source {
 public:
  explicit Source(std::string name) : name_(std::move(name)) {}
  /// "file:line:column" (1-based) or "file" where yaml-cpp has no position.
  std::string at(const YAML::Mark& mark) const {
    if (mark.is_null() || mark.line < 0) return name_;
    return name_ + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  }
  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& what) const {
    throw ScenarioError(at(mark) + ": " + what);
  }
  const std::string& name() const { return name_; }

 private:
  std::string name_;
};

/// One YAML map of the scenario (a section or an element), with its keys checked once against the
/// allowed ones (unknown and repeated keys are errors) and typed accessors whose errors name the
/// position, the element, the key and its unit.
class MapReader {
 public:
  MapReader(const Source& source, const YAML::Node& node, std::string where)
      : source_(&source), node_(node), where_(std::move(where)) {
    if (!node.IsMap())
      source.fail(node.Mark(), where_ + ": expected a map of keys, got " + describe(node));
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar())
        source.fail(it->first.Mark(),
                    where_ + ": keys must be plain words, got " + describe(it->first));
      entries_.push_back({it->first.Scalar(), it->first.Mark(), it->second});
    }
    if (const Entry* name = find("name"); name && name->value.IsScalar())
      where_ += " '" + name->value.Scalar() + "'";
    for (size_t i = 0; i < entries_.size(); ++i)
      for (size_t j = 0; j < i; ++j)
        if (entries_[i].key == entries_[j].key)
          source.fail(entries_[i].key_mark, where_ + ": key '" + entries_[i].key +
                                                "' given twice (first at " +
                                                source.at(entries_[j].key_mark) + ")");
  }

  /// Rejects every key not in `allowed`; `what` names the kind of map for the message.
  void allow(const Strings& allowed, const std::string& what = "") const {
    for (const Entry& e : entries_)
      if (std::find(allowed.begin(), allowed.end(), e.key) == allowed.end())
        source_->fail(e.key_mark, where_ + ": unknown key '" + e.key + "'" +
                                      (what.empty() ? "" : " for " + what) +
                                      suggestion(e.key, allowed) +
                                      "; allowed keys: " + join(allowed, 100));
  }

  const std::string& where() const { return where_; }
  const Source& source() const { return *source_; }
  YAML::Mark mark() const { return node_.Mark(); }
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// Position of the key (of the map, if absent).
  YAML::Mark key_mark(const std::string& key) const {
    const Entry* e = find(key);
    return e ? e->key_mark : node_.Mark();
  }
  /// The value of `key`; fails naming the key and its unit if absent.
  const YAML::Node& required(const std::string& key, const std::string& unit = "") const {
    const Entry* e = find(key);
    if (!e)
      source_->fail(node_.Mark(), where_ + ": missing required key '" + with_unit(key, unit) + "'");
    return e->value;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& unit,
                         const std::string& what) const {
    const Entry* e = find(key);
    source_->fail(e ? e->value.Mark() : node_.Mark(),
                  where_ + ": " + with_unit(key, unit) + ": " + what);
  }
  [[noreturn]] void fail_at(const YAML::Node& node, const std::string& key, const std::string& unit,
                            const std::string& what) const {
    source_->fail(node.Mark(), where_ + ": " + with_unit(key, unit) + ": " + what);
  }
  [[noreturn]] void fail_here(const std::string& what) const {
    source_->fail(node_.Mark(), where_ + ": " + what);
  }

  double number(const std::string& key, const std::string& unit) const {
    return to_number(required(key, unit), key, unit);
  }
  double number(const std::string& key, const std::string& unit, double fallback) const {
    const Entry* e = find(key);
    return e ? to_number(e->value, key, unit) : fallback;
  }
  int integer(const std::string& key, int fallback) const {
    const Entry* e = find(key);
    if (!e) return fallback;
    int value = 0;
    if (!e->value.IsScalar() || !YAML::convert<int>::decode(e->value, value))
      fail(key, "", "expected an integer, got " + describe(e->value));
    return value;
  }
  bool boolean(const std::string& key, bool fallback) const {
    const Entry* e = find(key);
    if (!e) return fallback;
    bool value = false;
    if (!e->value.IsScalar() || !YAML::convert<bool>::decode(e->value, value))
      fail(key, "", "expected true or false, got " + describe(e->value));
    return value;
  }
  std::string text(const std::string& key) const {
    const YAML::Node& v = required(key);
    if (!v.IsScalar() || v.Scalar().empty()) fail(key, "", "expected a name, got " + describe(v));
    return v.Scalar();
  }
  /// One of `choices`; `fallback` empty: required.
  std::string choice(const std::string& key, const Strings& choices,
                     const std::string& fallback = "") const {
    if (!has(key) && !fallback.empty()) return fallback;
    const YAML::Node& v = required(key);
    const std::string given = v.IsScalar() ? v.Scalar() : "";
    if (std::find(choices.begin(), choices.end(), given) == choices.end() || given.empty())
      fail(key, "",
           "expected one of " + join(choices, 100) + ", got " + describe(v) +
               (given.empty() ? "" : suggestion(given, choices)));
    return given;
  }
  /// A list of numbers of one of the given lengths.
  std::vector<double> numbers(const std::string& key, const std::string& unit,
                              const std::vector<size_t>& lengths) const {
    return to_numbers(required(key, unit), key, unit, lengths);
  }
  Vec3 vector3(const std::string& key, const std::string& unit, const Vec3& fallback) const {
    if (!has(key)) return fallback;
    const std::vector<double> v = numbers(key, unit, {3});
    return Vec3(v[0], v[1], v[2]);
  }
  /// A nested map (fails if `key` holds something else), named `where` + ": " + key in messages,
  /// or `name` if given.
  MapReader sub(const std::string& key, const std::string& name = "") const {
    return MapReader(*source_, required(key), name.empty() ? where_ + ": " + key : name);
  }

  double to_number(const YAML::Node& node, const std::string& key, const std::string& unit) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
      fail_at(node, key, unit, "expected a number, got " + describe(node));
    if (!std::isfinite(value)) fail_at(node, key, unit, "must be finite, got " + node.Scalar());
    return value;
  }
  std::vector<double> to_numbers(const YAML::Node& node, const std::string& key,
                                 const std::string& unit,
                                 const std::vector<size_t>& lengths) const {
    std::string expected;
    for (size_t i = 0; i < lengths.size(); ++i)
      expected += (i ? " or " : "") + std::to_string(lengths[i]);
    if (!node.IsSequence())
      fail_at(node, key, unit,
              "expected a list of " + (lengths.empty() ? "" : expected + " ") + "numbers, got " +
                  describe(node));
    std::vector<double> out;
    for (const YAML::Node& item : node) out.push_back(to_number(item, key, unit));
    if (!lengths.empty() && std::find(lengths.begin(), lengths.end(), out.size()) == lengths.end())
      fail_at(node, key, unit,
              "expected " + expected + " numbers, got " + std::to_string(out.size()));
    return out;
  }

 private:
  struct Entry {
    std::string key;
    YAML::Mark key_mark;
    YAML::Node value;
  };
  const Entry* find(const std::string& key) const {
    for (const Entry& e : entries_)
      if (e.key == key) return &e;
    return nullptr;
  }

  const Source* source_;
  YAML::Node node_;
  std::string where_;
  std::vector<Entry> entries_;
};


/// A time function given as the map under `key` of `owner` (the `shape` of a load, the `speed`
/// of a rotor), with the keys of docs/scenario-format.md ("loads"); validated. `extra_keys` are
/// allowed besides (read by the caller).
/// A `table` may be read from a file (docs/measurement-format.md): its values are converted to
/// the SI unit of `dimension` (kAny: whatever the column's unit measures).
TimeFunction read_time_function(const MapReader& owner, const std::string& key,
                                const Strings& extra_keys = {},
                                Dimension dimension = Dimension::kAny);

}  // namespace rubsim::scenario_yaml

namespace rubsim {
struct RotorScenario;
namespace scenario_yaml {
/// The map `rotor` of the scenario's top-level map (app/rotor_scenario.cpp).
RotorScenario read_rotor_section(const MapReader& top);
/// Top-level sections of a scenario, for MapReader::allow.
inline const Strings& scenario_sections() {
  static const Strings sections{"options", "bodies",   "frames", "springs",     "loads",
                                "joints",  "contacts", "rotor",  "rub_scenario"};
  return sections;
}
/// Parses the scenario text; syntax errors and an empty file fail with the place. `needs` names
/// what an empty scenario lacks (e.g. "at least a `bodies` section").
inline YAML::Node load_scenario(const Source& source, const std::string& text,
                                const std::string& needs) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    source.fail(e.mark, "YAML syntax error: " + e.msg);
  } catch (const YAML::Exception& e) {
    source.fail(e.mark, "cannot parse the scenario: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    source.fail(YAML::Mark::null_mark(), "empty scenario: it needs " + needs);
  return root;
}
}  // namespace scenario_yaml
}  // namespace rubsim
