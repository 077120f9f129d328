#include "app/measurement.h"

#include <hdf5.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/scenario_yaml.h"

namespace rubsim {

namespace {

using scenario_yaml::MapReader;
using scenario_yaml::Source;
using scenario_yaml::Strings;

constexpr double kPi = 3.141592653589793238462643;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Unit {
  const char* name;
  double factor;  // to SI
};

/// Units per dimension (docs/measurement-format.md "Units"); the first is the SI unit.
const std::vector<Unit>& units(Dimension d) {
  static const std::vector<Unit> time{{"s", 1.0}, {"ms", 1e-3}, {"us", 1e-6}, {"min", 60.0}};
  static const std::vector<Unit> length{{"m", 1.0}, {"mm", 1e-3}, {"um", 1e-6}, {"µm", 1e-6}};
  static const std::vector<Unit> force{{"N", 1.0}, {"kN", 1e3}, {"mN", 1e-3}};
  static const std::vector<Unit> speed{
      {"rad/s", 1.0}, {"rpm", 2.0 * kPi / 60.0}, {"Hz", 2.0 * kPi}};
  static const std::vector<Unit> angle{{"rad", 1.0}, {"deg", kPi / 180.0}, {"rev", 2.0 * kPi}};
  static const std::vector<Unit> current{{"A", 1.0}, {"mA", 1e-3}};
  static const std::vector<Unit> none{{"-", 1.0}, {"%", 1e-2}};
  switch (d) {
    case Dimension::kTime: return time;
    case Dimension::kLength: return length;
    case Dimension::kForce: return force;
    case Dimension::kSpeed: return speed;
    case Dimension::kAngle: return angle;
    case Dimension::kCurrent: return current;
    case Dimension::kNone:
    case Dimension::kAny: return none;
  }
  return none;
}

const char* dimension_name(Dimension d) {
  switch (d) {
    case Dimension::kTime: return "a time";
    case Dimension::kLength: return "a length";
    case Dimension::kForce: return "a force";
    case Dimension::kSpeed: return "an angular speed";
    case Dimension::kAngle: return "an angle";
    case Dimension::kCurrent: return "a current";
    case Dimension::kNone: return "a dimensionless value";
    case Dimension::kAny: return "a quantity";
  }
  return "?";
}

std::string unit_list(Dimension d) {
  std::string out;
  for (const Unit& u : units(d)) out += (out.empty() ? "" : ", ") + std::string(u.name);
  return out;
}

std::string resolve(const std::string& file, const std::string& base_dir) {
  const std::filesystem::path p(file);
  if (p.is_absolute() || base_dir.empty()) return file;
  return (std::filesystem::path(base_dir) / p).lexically_normal().string();
}

bool ends_with(const std::string& s, const std::string& tail) {
  if (s.size() < tail.size()) return false;
  std::string end = s.substr(s.size() - tail.size());
  std::transform(end.begin(), end.end(), end.begin(), [](unsigned char c) { return std::tolower(c); });
  return end == tail;
}

/// A column spec: a header text / dataset path, a column number, or a map of the keys below.
ColumnSpec read_column_spec(const MapReader& owner, const std::string& key, Dimension dimension,
                            const std::string& quantity) {
  ColumnSpec c;
  c.quantity = quantity;
  c.dimension = dimension;
  const YAML::Node& v = owner.required(key);
  auto take = [&](const YAML::Node& node, const MapReader& m, const std::string& k) {
    if (!node.IsScalar() || node.Scalar().empty())
      m.fail_at(node, k, "", "expected a column name, a column number or a dataset path, got " +
                                 scenario_yaml::describe(node));
    int index = -1;
    if (YAML::convert<int>::decode(node, index)) {
      if (index < 0) m.fail_at(node, k, "", "a column number counts from 0, got " + node.Scalar());
      c.index = index;
    } else {
      c.column = node.Scalar();
    }
  };
  if (v.IsMap()) {
    const MapReader m = owner.sub(key);
    m.allow({"column", "index", "unit", "scale", "offset", "at"}, "a column");
    take(m.required("column"), m, "column");
    if (m.has("index")) {
      if (c.index >= 0) m.fail("index", "", "give `index` with a dataset path, not a column number");
      c.index = m.integer("index", -1);
      if (c.index < 0) m.fail("index", "", "counts from 0, got " + std::to_string(c.index));
    }
    c.scale = m.number("scale", "-", 1.0);
    c.offset = m.number("offset", "", 0.0);
    if (m.has("at")) c.at = m.text("at");
    if (m.has("unit")) {
      const YAML::Node& u = m.required("unit");
      c.unit = u.IsScalar() ? u.Scalar() : "";
      try {
        (void)unit_factor(dimension, c.unit);
      } catch (const MeasurementError& e) {
        m.fail("unit", "", e.what());
      }
    }
  } else {
    take(v, owner, key);
  }
  return c;
}

void read_format_keys(const MapReader& m, ColumnMap& map, const std::string& base_dir) {
  map.file = resolve(m.text("file"), base_dir);
  const std::string format = m.choice("format", {"auto", "csv", "hdf5"}, "auto");
  map.format = format == "csv"    ? ColumnMap::Format::kCsv
               : format == "hdf5" ? ColumnMap::Format::kHdf5
                                  : ColumnMap::Format::kAuto;
  if (m.has("delimiter")) {
    const YAML::Node& d = m.required("delimiter");
    const std::string s = d.IsScalar() ? d.Scalar() : "";
    if (s == "auto" || s == "," || s == ";" || s == "\t" || s == " ")
      map.delimiter = s;
    else if (s == "tab" || s == "\\t")
      map.delimiter = "\t";
    else if (s == "space" || s == "whitespace")
      map.delimiter = " ";
    else
      m.fail("delimiter", "",
             "expected auto, ',', ';', tab or space, got " + scenario_yaml::describe(d));
  }
  if (m.has("decimal")) map.decimal = m.choice("decimal", {"auto", ".", ","});
  if (m.has("comment")) {
    const YAML::Node& c = m.required("comment");
    map.comment.clear();
    if (c.IsScalar() && !c.Scalar().empty()) {
      map.comment.push_back(c.Scalar());
    } else if (c.IsSequence()) {
      for (const YAML::Node& item : c) {
        if (!item.IsScalar() || item.Scalar().empty())
          m.fail_at(item, "comment", "", "expected a prefix text, got " + scenario_yaml::describe(item));
        map.comment.push_back(item.Scalar());
      }
    } else {
      m.fail("comment", "", "expected a prefix (e.g. '#') or a list of them, got " +
                                scenario_yaml::describe(c));
    }
  }
  if (m.has("rate")) {
    if (m.has("time")) m.fail("rate", "Hz", "give either `time` (a column) or `rate`, not both");
    map.rate = m.number("rate", "Hz");
    if (!(map.rate > 0.0)) m.fail("rate", "Hz", "must be > 0 Hz, got " + num(map.rate) + " Hz");
    map.start = m.number("start", "s", 0.0);
  } else {
    if (m.has("start")) m.fail("start", "s", "belongs to `rate` (no time column)");
    map.time = read_column_spec(m, "time", Dimension::kTime, "time");
  }
  map.time_offset = m.number("time_offset", "s", 0.0);
  const std::string nan = m.choice("nan", {"refuse", "skip"}, "refuse");
  map.nan = nan == "skip" ? ColumnMap::NanPolicy::kSkip : ColumnMap::NanPolicy::kRefuse;
}

// ---- CSV -----------------------------------------------------------------------------------

struct Line {
  std::size_t number;  // 1-based line in the file
  std::string text;
};

std::vector<std::string> split(const std::string& s, char delimiter) {
  std::vector<std::string> out;
  if (delimiter == ' ') {
    std::istringstream in(s);
    std::string field;
    while (in >> field) out.push_back(field);
    return out;
  }
  std::string field;
  bool quoted = false;
  for (char ch : s) {
    if (ch == '"') {
      quoted = !quoted;
    } else if (ch == delimiter && !quoted) {
      out.push_back(field);
      field.clear();
    } else {
      field += ch;
    }
  }
  out.push_back(field);
  for (std::string& f : out) {  // trim blanks
    const auto a = f.find_first_not_of(" \t");
    const auto b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
  }
  return out;
}

/// A field as a number: true and the value, NaN for a missing value (empty, nan, NA, NaN, -);
/// false for text that is no number.
bool parse_field(std::string field, char decimal, double& value) {
  if (field.empty() || field == "nan" || field == "NaN" || field == "NAN" || field == "NA" ||
      field == "-" || field == "N/A") {
    value = kNaN;
    return true;
  }
  if (decimal == ',') std::replace(field.begin(), field.end(), ',', '.');
  const char* first = field.data();
  const char* last = field.data() + field.size();
  if (*first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last) return false;
  if (!std::isfinite(value)) value = kNaN;  // inf: not a measured value
  return true;
}

bool all_numbers(const std::vector<std::string>& fields, char decimal) {
  double v = 0.0;
  for (const std::string& f : fields)
    if (!parse_field(f, decimal, v)) return false;
  return true;
}

/// auto delimiter: a tab or ';' in the first data line; else ',' unless the comma is the decimal
/// mark (given, or the header has no ',' and blanks split header and data alike); else blanks.
char detect_delimiter(const std::string& header, const std::string& data, const std::string& decimal) {
  for (char c : {'\t', ';'})
    if (data.find(c) != std::string::npos) return c;
  if (data.find(',') != std::string::npos && decimal != ",") {
    const bool comma_decimal = header.find(',') == std::string::npos &&
                               split(header, ' ').size() == split(data, ' ').size() &&
                               split(data, ' ').size() > 1;
    if (!comma_decimal) return ',';
  }
  return ' ';
}

struct Table {
  std::vector<std::string> header;  // empty: no header line
  std::vector<Line> rows;           // data lines
  char delimiter = ',', decimal = '.';
};

Table read_csv_lines(const ColumnMap& map) {
  std::ifstream in(map.file, std::ios::binary);
  if (!in) throw MeasurementError(map.file + ": cannot open the measured record (no such file?)");
  Table tab;
  std::string text;
  std::vector<Line> lines;
  std::size_t number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (number == 1 && text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 BOM
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto a = text.find_first_not_of(" \t");
    if (a == std::string::npos) continue;
    bool comment = false;
    for (const std::string& c : map.comment) comment = comment || text.compare(a, c.size(), c) == 0;
    if (!comment) lines.push_back({number, text});
  }
  if (lines.empty()) throw MeasurementError(map.file + ": no data lines (only comments or blanks)");
  // Delimiter and decimal: given, or from the first two lines (header, first data line).
  const std::string& l0 = lines[0].text;
  const std::string& l1 = lines.size() > 1 ? lines[1].text : lines[0].text;
  tab.delimiter = map.delimiter == "auto" ? detect_delimiter(l0, l1, map.decimal) : map.delimiter[0];
  if (map.decimal != "auto") {
    tab.decimal = map.decimal[0];
  } else {
    tab.decimal = '.';
    if (tab.delimiter != ',') {
      // ',' when the data lines (the first 1000 after the first) have commas and no points
      bool comma = false, point = false;
      for (std::size_t i = 1; i < lines.size() && i <= 1000; ++i)
        for (const std::string& s : split(lines[i].text, tab.delimiter)) {
          comma = comma || s.find(',') != std::string::npos;
          point = point || s.find('.') != std::string::npos;
        }
      if (comma && !point) tab.decimal = ',';
    }
  }
  if (tab.delimiter == ',' && tab.decimal == ',')
    throw MeasurementError(map.file + ": delimiter and decimal mark are both ','; give "
                                      "`delimiter` or `decimal` in the map");
  std::size_t first = 0;
  const std::vector<std::string> f0 = split(l0, tab.delimiter);
  if (!all_numbers(f0, tab.decimal)) {
    tab.header = f0;
    first = 1;
  }
  tab.rows.assign(lines.begin() + static_cast<std::ptrdiff_t>(first), lines.end());
  return tab;
}

std::size_t csv_column(const Table& tab, const ColumnSpec& c, const ColumnMap& map) {
  const std::string what = c.quantity == "time" ? "time" : "quantity '" + c.quantity + "'";
  if (!c.column.empty()) {
    if (tab.header.empty())
      throw MeasurementError(map.file + ": " + what + ": no header line to find column '" +
                             c.column + "' in (give the column number from 0)");
    const auto it = std::find(tab.header.begin(), tab.header.end(), c.column);
    if (it == tab.header.end()) {
      std::string names;
      for (const std::string& h : tab.header) names += (names.empty() ? "'" : ", '") + h + "'";
      throw MeasurementError(map.file + ": " + what + ": no column '" + c.column +
                             "' in the header (line 1 of the data); columns: " + names +
                             scenario_yaml::suggestion(c.column, tab.header));
    }
    return static_cast<std::size_t>(it - tab.header.begin());
  }
  const std::size_t width = tab.header.empty() ? split(tab.rows.front().text, tab.delimiter).size()
                                               : tab.header.size();
  if (static_cast<std::size_t>(c.index) >= width)
    throw MeasurementError(map.file + ": " + what + ": column " + std::to_string(c.index) +
                           " does not exist (the file has " + std::to_string(width) +
                           " columns, numbered from 0)");
  return static_cast<std::size_t>(c.index);
}

/// Raw values (file units) of the time and the quantities per data row, and where each row is.
struct Raw {
  std::vector<std::vector<double>> values;  // [column][row]; column 0: time (empty with rate)
  std::vector<std::string> where;           // "line 17", "index 4"
  std::size_t rows = 0;
};

std::vector<const ColumnSpec*> specs_of(const ColumnMap& map) {
  std::vector<const ColumnSpec*> out;
  if (map.rate <= 0.0) out.push_back(&map.time);
  for (const ColumnSpec& c : map.columns) out.push_back(&c);
  return out;
}

Raw read_csv(const ColumnMap& map, MeasuredRecord& rec) {
  const Table tab = read_csv_lines(map);
  rec.delimiter = tab.delimiter;
  rec.decimal = tab.decimal;
  const std::vector<const ColumnSpec*> specs = specs_of(map);
  if (tab.rows.empty()) throw MeasurementError(map.file + ": a header but no data lines");
  std::vector<std::size_t> cols;
  for (const ColumnSpec* c : specs) cols.push_back(csv_column(tab, *c, map));
  const std::size_t width =
      tab.header.empty() ? split(tab.rows.front().text, tab.delimiter).size() : tab.header.size();
  Raw raw;
  raw.values.resize(specs.size());
  for (const Line& line : tab.rows) {
    const std::vector<std::string> f = split(line.text, tab.delimiter);
    if (f.size() != width)
      throw MeasurementError(map.file + ": line " + std::to_string(line.number) + ": " +
                             std::to_string(f.size()) + " fields, the " +
                             (tab.header.empty() ? "first line has " : "header has ") +
                             std::to_string(width) + " (delimiter '" +
                             std::string(tab.delimiter == '\t' ? "tab" : std::string(1, tab.delimiter)) +
                             "')");
    for (std::size_t i = 0; i < specs.size(); ++i) {
      double v = 0.0;
      if (!parse_field(f[cols[i]], tab.decimal, v))
        throw MeasurementError(map.file + ": line " + std::to_string(line.number) + ", column " +
                               specs[i]->describe() + ": '" + f[cols[i]] +
                               "' is not a number (decimal mark '" + std::string(1, tab.decimal) +
                               "')");
      raw.values[i].push_back(v);
    }
    raw.where.push_back("line " + std::to_string(line.number));
  }
  raw.rows = tab.rows.size();
  return raw;
}

// ---- HDF5 (MATLAB v7.3 files are HDF5 with a 512-byte user block) ---------------------------

struct H5Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  ~H5Handle() {
    if (id >= 0) close(id);
  }
};

std::vector<double> read_dataset(hid_t file, const ColumnMap& map, const ColumnSpec& c) {
  const std::string what = c.quantity == "time" ? "time" : "quantity '" + c.quantity + "'";
  if (c.column.empty())
    throw MeasurementError(map.file + ": " + what + ": an HDF5 column is a dataset path "
                                                    "(e.g. /rec/x), got column number " +
                           std::to_string(c.index));
  // H5Lexists needs every intermediate link to exist: walk the path
  htri_t exists = 1;
  {
    std::string partial, part;
    std::istringstream parts(c.column);
    while (exists > 0 && std::getline(parts, part, '/')) {
      if (part.empty()) continue;
      partial += "/" + part;
      exists = H5Lexists(file, partial.c_str(), H5P_DEFAULT);
    }
  }
  if (exists <= 0) throw MeasurementError(map.file + ": " + what + ": no dataset '" + c.column + "'");
  H5Handle d{H5Dopen2(file, c.column.c_str(), H5P_DEFAULT), H5Dclose};
  if (d.id < 0)
    throw MeasurementError(map.file + ": " + what + ": '" + c.column + "' is not a dataset");
  H5Handle type{H5Dget_type(d.id), H5Tclose};
  const H5T_class_t cls = H5Tget_class(type.id);
  if (cls != H5T_FLOAT && cls != H5T_INTEGER)
    throw MeasurementError(map.file + ": " + what + ": dataset '" + c.column +
                           "' holds no numbers (HDF5 class " + std::to_string(cls) + ")");
  H5Handle space{H5Dget_space(d.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  if (rank < 1 || rank > 2)
    throw MeasurementError(map.file + ": " + what + ": dataset '" + c.column + "' has rank " +
                           std::to_string(rank) + "; a column is 1-D, n x 1, 1 x n or (with "
                                                  "`index`) 2-D");
  hsize_t dims[2] = {1, 1};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  std::vector<double> all(static_cast<std::size_t>(dims[0] * (rank == 2 ? dims[1] : 1)));
  if (!all.empty() &&
      H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, all.data()) < 0)
    throw MeasurementError(map.file + ": " + what + ": cannot read dataset '" + c.column + "'");
  if (rank == 1 || dims[0] == 1 || dims[1] == 1) {
    if (c.index > 0)
      throw MeasurementError(map.file + ": " + what + ": dataset '" + c.column +
                             "' holds one column; `index` " + std::to_string(c.index) +
                             " does not exist");
    return all;
  }
  // 2-D: the samples run along the longer axis, `index` picks across it.
  const std::size_t a = static_cast<std::size_t>(dims[0]), b = static_cast<std::size_t>(dims[1]);
  const bool rows_are_samples = a >= b;
  const std::size_t across = rows_are_samples ? b : a, along = rows_are_samples ? a : b;
  if (c.index < 0)
    throw MeasurementError(map.file + ": " + what + ": dataset '" + c.column + "' is " +
                           std::to_string(a) + " x " + std::to_string(b) +
                           "; give `index` (0 .. " + std::to_string(across - 1) +
                           ") to pick a column");
  if (static_cast<std::size_t>(c.index) >= across)
    throw MeasurementError(map.file + ": " + what + ": `index` " + std::to_string(c.index) +
                           " outside dataset '" + c.column + "' (" + std::to_string(across) +
                           " columns of " + std::to_string(along) + " samples)");
  std::vector<double> out(along);
  for (std::size_t k = 0; k < along; ++k)
    out[k] = rows_are_samples ? all[k * b + static_cast<std::size_t>(c.index)]
                              : all[static_cast<std::size_t>(c.index) * b + k];
  return out;
}

Raw read_hdf5(const ColumnMap& map) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  H5Handle file{H5Fopen(map.file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose};
  if (file.id < 0) {
    std::error_code ec;
    throw MeasurementError(map.file + (std::filesystem::exists(map.file, ec)
                                           ? ": cannot open as HDF5 (a MATLAB file must be saved "
                                             "with -v7.3; older MAT files are not HDF5)"
                                           : ": cannot open the measured record (no such file?)"));
  }
  Raw raw;
  const std::vector<const ColumnSpec*> specs = specs_of(map);
  for (const ColumnSpec* c : specs) raw.values.push_back(read_dataset(file.id, map, *c));
  raw.rows = raw.values.front().size();
  for (std::size_t i = 1; i < specs.size(); ++i)
    if (raw.values[i].size() != raw.rows)
      throw MeasurementError(map.file + ": quantity '" + specs[i]->quantity + "': dataset " +
                             specs[i]->describe() + " has " + std::to_string(raw.values[i].size()) +
                             " samples, " + specs[0]->describe() + " has " +
                             std::to_string(raw.rows));
  for (std::size_t k = 0; k < raw.rows; ++k) raw.where.push_back("index " + std::to_string(k));
  return raw;
}

bool looks_like_hdf5(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return H5Fis_hdf5(path.c_str()) > 0;
}

}  // namespace

Dimension quantity_dimension(const std::string& quantity) {
  const std::string kind = quantity.substr(0, quantity.find('_'));
  if (kind == "x" || kind == "y") return Dimension::kLength;
  if (kind == "force") return Dimension::kForce;
  if (kind == "speed") return Dimension::kSpeed;
  if (kind == "angle") return Dimension::kAngle;
  if (kind == "current") return Dimension::kCurrent;
  if (kind == "value" || kind == "contact") return Dimension::kNone;
  throw MeasurementError("unknown quantity '" + quantity +
                         "'; a quantity is KIND or KIND_NAME with KIND one of x, y (orbit "
                         "[length]), force, speed, angle, current, contact (a flag, 1: closed), value "
                         "(dimensionless)");
}

const char* si_unit(Dimension d) { return d == Dimension::kAny ? "SI" : units(d).front().name; }

double unit_factor(Dimension d, const std::string& unit) {
  if (unit.empty()) return 1.0;
  if (d == Dimension::kAny) {
    std::string all;
    for (Dimension e : {Dimension::kLength, Dimension::kForce, Dimension::kSpeed,
                        Dimension::kAngle, Dimension::kCurrent, Dimension::kNone}) {
      for (const Unit& u : units(e))
        if (unit == u.name) return u.factor;
      all += (all.empty() ? "" : ", ") + unit_list(e);
    }
    throw MeasurementError("unknown unit '" + unit + "'; units: " + all);
  }
  for (const Unit& u : units(d))
    if (unit == u.name) return u.factor;
  throw MeasurementError("unit '" + unit + "' does not fit " + dimension_name(d) + "; units: " +
                         unit_list(d));
}

std::string ColumnSpec::describe() const {
  if (!column.empty())
    return "'" + column + "'" + (index >= 0 ? " index " + std::to_string(index) : "");
  return "column " + std::to_string(index);
}

const ColumnSpec* ColumnMap::find(const std::string& quantity) const {
  for (const ColumnSpec& c : columns)
    if (c.quantity == quantity) return &c;
  return nullptr;
}

const MeasuredColumn* MeasuredRecord::find(const std::string& quantity) const {
  for (const MeasuredColumn& c : columns)
    if (c.spec.quantity == quantity) return &c;
  return nullptr;
}

const char* to_string(ColumnMap::Format format) {
  switch (format) {
    case ColumnMap::Format::kAuto: return "auto";
    case ColumnMap::Format::kCsv: return "csv";
    case ColumnMap::Format::kHdf5: return "hdf5";
  }
  return "?";
}

ColumnMap read_column_map(const MapReader& m, const std::string& base_dir, bool quantity_keys,
                          Dimension dimension, const std::string& quantity) {
  ColumnMap map;
  map.source = m.source().name();
  read_format_keys(m, map, base_dir);
  if (quantity_keys) {
    const MapReader cols = m.sub("columns");
    const YAML::Node& node = m.required("columns");
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string q = it->first.Scalar();
      Dimension d = Dimension::kNone;
      try {
        d = quantity_dimension(q);
      } catch (const MeasurementError& e) {
        m.source().fail(it->first.Mark(), cols.where() + ": " + e.what());
      }
      map.columns.push_back(read_column_spec(cols, q, d, q));
    }
    if (map.columns.empty()) m.fail("columns", "", "maps no quantity");
  } else {
    map.columns.push_back(read_column_spec(m, "column", dimension, quantity));
  }
  return map;
}

ColumnMap read_column_map(const std::string& path) {
  const bool inline_map = !path.empty() && path[0] == '{';
  std::string text = path;
  if (!inline_map) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw MeasurementError(path + ": cannot open the column map (no such file?)");
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const Source source(inline_map ? "--map" : path);
  try {
    const YAML::Node root = scenario_yaml::load_scenario(source, text, "a `file` and `columns`");
    const MapReader m(source, root, "column map");
    m.allow({"file", "format", "delimiter", "decimal", "comment", "time", "rate", "start",
             "time_offset", "nan", "columns", "description"},
            "a column map (docs/measurement-format.md)");
    const std::string base =
        inline_map ? "" : std::filesystem::path(path).parent_path().string();
    return read_column_map(m, base, true);
  } catch (const ScenarioError& e) {
    throw MeasurementError(e.what());
  }
}

MeasuredRecord read_measured(const ColumnMap& map) {
  MeasuredRecord rec;
  rec.file = map.file;
  rec.format = map.format;
  if (rec.format == ColumnMap::Format::kAuto) {
    if (ends_with(map.file, ".h5") || ends_with(map.file, ".hdf5") || ends_with(map.file, ".mat") ||
        ends_with(map.file, ".hdf"))
      rec.format = ColumnMap::Format::kHdf5;
    else if (ends_with(map.file, ".csv") || ends_with(map.file, ".txt") ||
             ends_with(map.file, ".dat") || ends_with(map.file, ".tsv"))
      rec.format = ColumnMap::Format::kCsv;
    else
      rec.format = looks_like_hdf5(map.file) ? ColumnMap::Format::kHdf5 : ColumnMap::Format::kCsv;
  }
  Raw raw = rec.format == ColumnMap::Format::kHdf5 ? read_hdf5(map) : read_csv(map, rec);
  rec.rows = raw.rows;
  const std::vector<const ColumnSpec*> specs = specs_of(map);
  std::vector<double> factor;
  for (const ColumnSpec* c : specs) factor.push_back(unit_factor(c->dimension, c->unit));
  const bool rate = map.rate > 0.0;
  rec.columns.resize(map.columns.size());
  for (std::size_t i = 0; i < map.columns.size(); ++i) rec.columns[i].spec = map.columns[i];
  std::string previous_where;
  for (std::size_t k = 0; k < raw.rows; ++k) {
    // a missing value in any mapped column: refuse or skip the row
    std::size_t missing = specs.size();
    for (std::size_t i = 0; i < specs.size() && missing == specs.size(); ++i)
      if (std::isnan(raw.values[i][k])) missing = i;
    if (missing < specs.size()) {
      if (map.nan == ColumnMap::NanPolicy::kRefuse)
        throw MeasurementError(map.file + ": " + raw.where[k] + ", column " +
                               specs[missing]->describe() +
                               ": no value (empty, nan or NA); `nan: skip` in the map drops such "
                               "rows");
      if (rec.skipped++ == 0) rec.first_skipped = raw.where[k];
      continue;
    }
    const double t = rate ? map.start + static_cast<double>(k) / map.rate + map.time_offset
                          : factor[0] * (map.time.scale * raw.values[0][k] + map.time.offset) +
                                map.time_offset;  // (M1)
    if (!rec.t.empty() && !(t > rec.t.back()))
      throw MeasurementError(
          map.file + ": " + raw.where[k] + ", column " + map.time.describe() + ": time " +
          num(t) + " s " + (t == rec.t.back() ? "repeats" : "is before") + " the time of " +
          previous_where + " (" + num(rec.t.back()) + " s); times must increase strictly");
    rec.t.push_back(t);
    previous_where = raw.where[k];
    const std::size_t first = rate ? 0 : 1;
    for (std::size_t i = 0; i < map.columns.size(); ++i) {
      const ColumnSpec& c = map.columns[i];
      rec.columns[i].v.push_back(factor[first + i] * (c.scale * raw.values[first + i][k] + c.offset));  // (M2)
    }
  }
  if (rec.t.size() < 2)
    throw MeasurementError(map.file + ": " + std::to_string(rec.t.size()) + " row" +
                           (rec.t.size() == 1 ? "" : "s") + " with values (" +
                           std::to_string(rec.skipped) + " skipped); a record needs at least 2");
  return rec;
}

}  // namespace rubsim
