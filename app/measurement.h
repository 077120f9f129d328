// Measured records: the column map (docs/measurement-format.md) and the reader of the files it
// describes. One implementation for every command that reads measured data: `rubsim measured`
// (import, export to HDF5, rub-state classification; app/measured_command.h), the scenario's
// `table` time function read from a file (app/scenario.cpp), and through `rubsim measured`
// scripts/plot.py --overlay and scripts/compare.py.
//
// A column map names a data file (CSV with a header, or HDF5 datasets by path, MATLAB v7.3
// files included), the time column and, per quantity, the file's column, its unit and scale.
// The reader returns SI values:
//   (M1) time      t_k = u_t (s_t raw_t,k + o_t) + time_offset                [s]
//   (M2) quantity  v_k = u (s raw_k + o)                                        [SI unit]
// with u the unit's factor to SI, s the column's `scale` and o its `offset` (in the column's
// unit). Rows where a mapped column holds no number (empty, nan, NA) are refused or skipped
// (`nan: refuse | skip`); the times that remain must increase strictly.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/scenario.h"

namespace rubsim {

namespace scenario_yaml {
class MapReader;
}

/// Bad measured input: a map that cannot be read, a data file, column or row that does not fit
/// it. what() is one line naming the file and, where known, the line (CSV) or index (HDF5) and
/// the column. A ScenarioError: bad input, exit code 1 of every `rubsim` command.
class MeasurementError : public ScenarioError {
 public:
  using ScenarioError::ScenarioError;
};

/// What a quantity measures; fixes the units it accepts (docs/measurement-format.md "Units").
/// kAny (a load's shape table): any unit of the others, converted to its SI unit.
enum class Dimension { kTime, kLength, kForce, kSpeed, kAngle, kCurrent, kNone, kAny };

/// The dimension of a quantity name: its part before the first '_' (x, y: length; force: force;
/// speed: angular speed; angle: angle; current: current; contact (a contact flag, > 0.5: closed)
/// and value: dimensionless). Throws
/// MeasurementError naming the quantity (and the known kinds) for another name.
Dimension quantity_dimension(const std::string& quantity);

/// The SI unit of a dimension ("m", "N", "rad/s", "rad", "A", "-", "s"; kAny: "SI").
const char* si_unit(Dimension dimension);

/// The factor from `unit` to the SI unit of `dimension` ("" is the SI unit). Throws
/// MeasurementError ("unit 'kN' does not fit a length; units: m, mm, um") for another unit.
double unit_factor(Dimension dimension, const std::string& unit);

/// One column of the map.
struct ColumnSpec {
  std::string quantity;    ///< name under `columns` (x, y, force, speed, ...); "time" for time
  std::string column;      ///< CSV: header text (empty: by index); HDF5: dataset path
  int index = -1;          ///< CSV: column number from 0 (when no header text); HDF5: index
                           ///< across a 2-D dataset (-1: a 1-D or n x 1 dataset)
  std::string unit;        ///< as written in the map; empty: SI
  double scale = 1.0;      ///< s of (M1), (M2) [-]
  double offset = 0.0;     ///< o of (M1), (M2) [the column's unit]
  std::string at;          ///< node or sensor the column belongs to (reported, optional)
  Dimension dimension = Dimension::kNone;
  /// The column as the user named it, for messages: "'x [um]'", "column 3", "'/rec/x'".
  std::string describe() const;
};

/// A measurement format description (docs/measurement-format.md).
struct ColumnMap {
  enum class Format { kAuto, kCsv, kHdf5 };
  enum class NanPolicy { kRefuse, kSkip };
  std::string source;          ///< where the map was read from (file or "--map"), for messages
  std::string file;            ///< data file (resolved against the map file's folder)
  Format format = Format::kAuto;
  std::string delimiter = "auto";  ///< "auto", or one of ",", ";", "\t", " " (runs of blanks)
  std::string decimal = "auto";    ///< "auto", "." or ","
  std::vector<std::string> comment = {"#", "%"};  ///< prefixes of comment lines
  ColumnSpec time;             ///< the time column (unit s, ms, us, min); rate > 0: no column
  double rate = 0.0;           ///< [Hz] > 0: t_k = start + k / rate instead of a time column
  double start = 0.0;          ///< [s] time of the first sample with `rate`
  double time_offset = 0.0;    ///< [s] added to every time (M1)
  NanPolicy nan = NanPolicy::kRefuse;
  std::vector<ColumnSpec> columns;
  /// The column of a quantity; nullptr if the map has none.
  const ColumnSpec* find(const std::string& quantity) const;
};

/// The map of a YAML file (`path`), or of an inline YAML map when `path` starts with '{'. Data
/// file paths are resolved against the map file's folder (inline: the current folder). Throws
/// MeasurementError "<map>:<line>:<col>: <key>: <what>" for an unknown or missing key, a bad
/// value, an unknown quantity or a unit that does not fit it.
ColumnMap read_column_map(const std::string& path);

/// The map of a YAML map node (a scenario's `table`, or a map file's top level). `base_dir`
/// resolves a relative `file`; `quantity_keys`: true for a map file (`columns`), false for a
/// scenario table (one `column` of dimension `dimension`, quantity `quantity`). Errors fail
/// through the reader (scenario positions).
ColumnMap read_column_map(const scenario_yaml::MapReader& m, const std::string& base_dir,
                          bool quantity_keys, Dimension dimension = Dimension::kNone,
                          const std::string& quantity = "value");

/// One quantity of a read record, in SI units.
struct MeasuredColumn {
  ColumnSpec spec;
  std::vector<double> v;  ///< per kept row [SI unit of spec.dimension]
};

/// A record read through a map.
struct MeasuredRecord {
  std::string file;
  ColumnMap::Format format = ColumnMap::Format::kCsv;
  char delimiter = ',';    ///< CSV: the one used (' ': runs of blanks)
  char decimal = '.';      ///< CSV: the one used
  std::size_t rows = 0;    ///< data rows in the file (CSV lines, HDF5 samples)
  std::size_t skipped = 0; ///< rows skipped for a missing value (nan: skip)
  std::string first_skipped;  ///< where the first skipped row is ("line 17", "index 4")
  std::vector<double> t;   ///< kept rows' times [s], strictly increasing (M1)
  std::vector<MeasuredColumn> columns;  ///< in the map's order
  /// The values of a quantity; nullptr if not mapped.
  const MeasuredColumn* find(const std::string& quantity) const;
};

/// Reads the map's data file (CSV or HDF5). Throws MeasurementError naming the file, the column
/// and the line (CSV, 1-based) or index (HDF5, from 0): a missing file, dataset or column, a
/// field that is not a number, a row with too few fields, columns of different lengths, a
/// missing value under `nan: refuse`, a time that does not increase (duplicated or going back),
/// fewer than 2 rows.
MeasuredRecord read_measured(const ColumnMap& map);

/// "csv" / "hdf5" / "auto".
const char* to_string(ColumnMap::Format format);

}  // namespace rubsim
