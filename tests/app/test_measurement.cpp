// The measured-record reader (app/measurement.h, docs/measurement-format.md): every format and
// option (CSV delimiters, decimal marks, comments, header or column numbers; HDF5 1-D, n x 1 and
// 2-D datasets, a MATLAB v7.3 file with its 512-byte user block and transposed matrices; units,
// scale, offset, time offset, rate), every bad input with its message (file, column, line or
// index), and a scenario whose speed and load are tables read from a CSV reproducing the run
// with the same tables inline, bit for bit.
#include <hdf5.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/measurement.h"
#include "app/scenario.h"
#include "engine/data.h"
#include "engine/h5_series.h"
#include "engine/simulate.h"

using namespace rubsim;
using Catch::Matchers::Contains;

namespace {

const std::string kDir = std::string(RUBSIM_TEST_OUTPUT_DIR) + "/measurement";

std::string write(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kDir);
  const std::string path = kDir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The record of a data file (named `name`, content `data`) through the map text `map` (whose
/// `file:` is the data file).
MeasuredRecord read(const std::string& name, const std::string& data, const std::string& map) {
  write(name, data);
  return read_measured(read_column_map(write(name + ".yaml", "file: " + name + "\n" + map)));
}

/// The message of what reading throws ("" if nothing is thrown).
std::string error_of(const std::string& name, const std::string& data, const std::string& map) {
  try {
    read(name, data, map);
  } catch (const MeasurementError& e) {
    return e.what();
  }
  return "";
}

const double kPi = 3.141592653589793238462643;

/// An HDF5 dataset of doubles (rank 1 or 2) in an open file.
void dataset(hid_t file, const std::string& path, const std::vector<hsize_t>& dims,
             const std::vector<double>& v) {
  hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  hid_t d = H5Dcreate2(file, path.c_str(), H5T_IEEE_F64LE, space, lcpl, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Pclose(lcpl);
}

}  // namespace

TEST_CASE("measured CSV: header, units, scale, offset, time offset to SI (M1, M2)", "[measured]") {
  const MeasuredRecord r = read("basic.csv",
                                "# probe record, rig A\n"
                                "t [ms],x [um],y [um],F [kN],n [rpm]\n"
                                "0,10,-20,0.5,600\n"
                                "0.2,12.5,-18,0.25,630\n"
                                "0.4,15,-16,0,660\n",
                                "time: {column: 't [ms]', unit: ms}\n"
                                "time_offset: -0.5\n"
                                "columns:\n"
                                "  x: {column: 'x [um]', unit: um, offset: -10}\n"
                                "  y: {column: 'y [um]', unit: um, scale: 2}\n"
                                "  force: {column: 'F [kN]', unit: kN}\n"
                                "  speed: {column: 'n [rpm]', unit: rpm, at: keyphasor}\n");
  REQUIRE(r.t.size() == 3);
  CHECK(r.delimiter == ',');
  CHECK(r.decimal == '.');
  CHECK(r.t[0] == -0.5);
  CHECK(r.t[1] == Approx(-0.5 + 0.2e-3).epsilon(1e-15));
  CHECK(r.find("x")->v[1] == Approx(2.5e-6).epsilon(1e-12));         // (12.5 - 10) um
  CHECK(r.find("y")->v[0] == Approx(-40e-6).epsilon(1e-12));         // 2 x -20 um
  CHECK(r.find("force")->v[0] == 500.0);
  CHECK(r.find("speed")->v[2] == Approx(660.0 * 2.0 * kPi / 60.0).epsilon(1e-15));
  CHECK(r.find("speed")->spec.at == "keyphasor");
  CHECK(r.find("current") == nullptr);
}

TEST_CASE("measured CSV: delimiters and decimal marks detected or given", "[measured]") {
  const std::string map = "time: 0\ncolumns:\n  x: {column: 1, unit: mm}\n";
  SECTION("semicolon and decimal comma (detected)") {
    const MeasuredRecord r = read("semi.csv", "t;x\n0,5;1,25\n1,5;2,5\n", "time: t\ncolumns: {x: {column: x, unit: mm}}\n");
    CHECK(r.delimiter == ';');
    CHECK(r.decimal == ',');
    CHECK(r.t[1] == 1.5);
    CHECK(r.find("x")->v[0] == Approx(1.25e-3).epsilon(1e-15));
  }
  SECTION("tab (detected), CRLF line ends, BOM, % comments") {
    const MeasuredRecord r =
        read("tab.txt", "\xEF\xBB\xBFtime\tx\r\n% MATLAB-style comment\r\n0\t1\r\n1\t2\r\n",
             "time: time\ncolumns: {x: {column: x, unit: mm}}\n");
    CHECK(r.delimiter == '\t');
    CHECK(r.find("x")->v[1] == Approx(2e-3).epsilon(1e-15));
  }
  SECTION("blanks with a decimal comma (detected), no header: column numbers") {
    const MeasuredRecord r = read("blank.dat", "0,0  1,5\n0,5  2,5\n", map + "decimal: ','\n");
    CHECK(r.delimiter == ' ');
    CHECK(r.decimal == ',');
    CHECK(r.t[1] == 0.5);
    CHECK(r.find("x")->v[0] == Approx(1.5e-3).epsilon(1e-15));
  }
  SECTION("given delimiter, decimal mark and comment prefix") {
    const MeasuredRecord r = read("given.log", "// exported\n0;1.5\n1;2.5\n",
                                  map + "delimiter: ';'\ndecimal: '.'\ncomment: '//'\nformat: csv\n");
    CHECK(r.format == ColumnMap::Format::kCsv);
    CHECK(r.find("x")->v[1] == Approx(2.5e-3).epsilon(1e-15));
  }
}

TEST_CASE("measured CSV: the given delimiter must fit the file", "[measured]") {
  const std::string e = error_of("pipe.csv", "// exported\n0|1\n1|2\n",
                                 "time: 0\ncolumns: {x: 1}\ndelimiter: ','\ncomment: '//'\n");
  CHECK_THAT(e, Contains("pipe.csv") && Contains("quantity 'x'") && Contains("column 1") &&
                    Contains("does not exist"));
}

TEST_CASE("measured CSV: missing values refused or skipped with a count", "[measured]") {
  const std::string data = "t,x\n0,1\n1,\n2,nan\n3,4\n";
  const std::string map = "time: t\ncolumns: {x: x}\n";
  const std::string e = error_of("nan.csv", data, map);
  CHECK_THAT(e, Contains("nan.csv: line 3, column 'x': no value") && Contains("nan: skip"));
  const MeasuredRecord r = read("nan_skip.csv", data, map + "nan: skip\n");
  CHECK(r.rows == 4);
  CHECK(r.skipped == 2);
  CHECK(r.first_skipped == "line 3");
  CHECK(r.t == std::vector<double>{0.0, 3.0});
}

TEST_CASE("measured CSV: bad input names file, column and line", "[measured]") {
  const std::string map = "time: t\ncolumns: {x: {column: x, unit: mm}}\n";
  CHECK_THAT(error_of("col.csv", "t,x [mm]\n0,1\n1,2\n",
                      "time: t\ncolumns: {x: {column: 'x [um]', unit: um}}\n"),
             Contains("col.csv: quantity 'x': no column 'x [um]' in the header") &&
                 Contains("columns: 't', 'x [mm]'") && Contains("did you mean 'x [mm]'"));
  CHECK_THAT(error_of("back.csv", "t,x\n0,1\n2,2\n1,3\n", map),
             Contains("back.csv: line 4, column 't': time 1 s is before the time of line 3 (2 s)"));
  CHECK_THAT(error_of("dup.csv", "t,x\n0,1\n1,2\n1,3\n", map),
             Contains("dup.csv: line 4, column 't': time 1 s repeats the time of line 3"));
  CHECK_THAT(error_of("text.csv", "t,x\n0,1\n1,abc\n", map),
             Contains("text.csv: line 3, column 'x': 'abc' is not a number"));
  CHECK_THAT(error_of("short.csv", "t,x\n0,1\n1\n", map),
             Contains("short.csv: line 3: 1 fields, the header has 2"));
  CHECK_THAT(error_of("one.csv", "t,x\n0,1\n", map), Contains("one.csv: 1 row with values"));
  CHECK_THAT(error_of("empty.csv", "# nothing\n", map), Contains("empty.csv: no data lines"));
  CHECK_THAT(error_of("nohead.csv", "0,1\n1,2\n", map),
             Contains("nohead.csv: time: no header line to find column 't'"));
  write("missing.yaml", "file: not_there.csv\n" + map);
  CHECK_THROWS_WITH(read_measured(read_column_map(kDir + "/missing.yaml")),
                    Contains("not_there.csv: cannot open the measured record"));
}

TEST_CASE("column map: bad maps name the map file, line and key", "[measured]") {
  auto map_error = [](const std::string& text) {
    try {
      read_column_map(write("bad_map.yaml", text));
    } catch (const MeasurementError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(map_error("file: a.csv\ntime: t\ncolumns:\n  x: {column: x, unit: kN}\n"),
             Contains("bad_map.yaml:4:") && Contains("columns: x: unit: unit 'kN' does not fit a "
                                                     "length; units: m, mm, um"));
  CHECK_THAT(map_error("file: a.csv\ntime: {column: t, unit: rpm}\ncolumns: {x: x}\n"),
             Contains("bad_map.yaml:2:") && Contains("does not fit a time"));
  CHECK_THAT(map_error("file: a.csv\ntime: t\ncolumns:\n  pressure: p\n"),
             Contains("bad_map.yaml:4:") && Contains("unknown quantity 'pressure'"));
  CHECK_THAT(map_error("file: a.csv\ntime: t\nrate: 100\ncolumns: {x: x}\n"),
             Contains("give either `time` (a column) or `rate`"));
  CHECK_THAT(map_error("file: a.csv\ntime: t\ncolumns: {x: x}\nnan: drop\n"),
             Contains("nan: expected one of refuse, skip"));
  CHECK_THAT(map_error("file: a.csv\ntime: t\ncolumns: {x: x}\ndelimter: ';'\n"),
             Contains("unknown key 'delimter'") && Contains("did you mean 'delimiter'"));
  CHECK_THAT(map_error("time: t\ncolumns: {x: x}\n"), Contains("missing required key 'file'"));
  CHECK_THAT(map_error("file: a.csv\ntime: -1\ncolumns: {x: x}\n"),
             Contains("a column number counts from 0"));
}

TEST_CASE("measured: a constant sample rate instead of a time column", "[measured]") {
  const MeasuredRecord r =
      read("rate.csv", "x\n1\n2\n3\n", "rate: 4\nstart: 1\ncolumns: {x: {column: x, unit: mm}}\n");
  CHECK(r.t == std::vector<double>{1.0, 1.25, 1.5});
}

TEST_CASE("measured HDF5: datasets by path, 1-D, n x 1, 2-D with index", "[measured]") {
  std::filesystem::create_directories(kDir);
  const std::string path = kDir + "/rec.h5";
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  dataset(f, "/t", {4}, {0.0, 1.0, 2.0, 3.0});
  dataset(f, "/probe/x", {4, 1}, {1.0, 2.0, 3.0, 4.0});
  dataset(f, "/table", {4, 3}, {0, 10, 100, 1, 11, 101, 2, 12, 102, 3, 13, 103});
  dataset(f, "/short", {3}, {1.0, 2.0, 3.0});
  H5Fclose(f);
  const std::string head = "file: rec.h5\ntime: /t\n";
  const MeasuredRecord r = read_measured(read_column_map(write(
      "h5.yaml", head + "columns:\n  x: {column: /probe/x, unit: mm}\n"
                        "  force: {column: /table, index: 2, unit: kN}\n")));
  CHECK(r.format == ColumnMap::Format::kHdf5);
  CHECK(r.find("x")->v[3] == Approx(4e-3).epsilon(1e-15));
  CHECK(r.find("force")->v == std::vector<double>{1e5, 1.01e5, 1.02e5, 1.03e5});
  auto err = [&](const std::string& cols) {
    try {
      read_measured(read_column_map(write("h5_bad.yaml", head + cols)));
    } catch (const MeasurementError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  CHECK_THAT(err("columns: {x: /probe/nope}\n"),
             Contains("rec.h5: quantity 'x': no dataset '/probe/nope'"));
  CHECK_THAT(err("columns: {x: /table}\n"),
             Contains("rec.h5: quantity 'x': dataset '/table' is 4 x 3; give `index` (0 .. 2)"));
  CHECK_THAT(err("columns: {x: {column: /table, index: 3}}\n"),
             Contains("`index` 3 outside dataset '/table' (3 columns of 4 samples)"));
  CHECK_THAT(err("columns: {x: /short}\n"),
             Contains("rec.h5: quantity 'x': dataset '/short' has 3 samples, '/t' has 4"));
  CHECK_THAT(err("columns: {x: 2}\n"), Contains("an HDF5 column is a dataset path"));
  write("not_h5.mat", "MATLAB 5.0 MAT-file\n");
  CHECK_THROWS_WITH(read_measured(read_column_map(
                        write("mat5.yaml", "file: not_h5.mat\ntime: /t\ncolumns: {x: /x}\n"))),
                    Contains("not_h5.mat: cannot open as HDF5") && Contains("-v7.3"));
}

TEST_CASE("measured MATLAB v7.3 file: user block, transposed variables, a struct", "[measured]") {
  // What MATLAB's save -v7.3 writes: HDF5 after a 512-byte user block (the MAT header); a
  // MATLAB n x 1 column as an HDF5 dataset 1 x n, an n x m matrix as m x n; a struct as a group.
  std::filesystem::create_directories(kDir);
  const std::string path = kDir + "/rec.mat";
  hid_t fcpl = H5Pcreate(H5P_FILE_CREATE);
  H5Pset_userblock(fcpl, 512);
  hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  H5Pclose(fcpl);
  dataset(f, "/rec/t", {1, 5}, {0.0, 0.001, 0.002, 0.003, 0.004});
  dataset(f, "/rec/xy", {2, 5}, {1, 2, 3, 4, 5, -1, -2, -3, -4, -5});  // MATLAB 5 x 2 [x y]
  H5Fclose(f);
  {
    std::fstream out(path, std::ios::in | std::ios::out | std::ios::binary);
    const std::string header = "MATLAB 7.3 MAT-file, Platform: GLNXA64, Created on: stand-in";
    out.write(header.data(), static_cast<std::streamsize>(header.size()));
  }
  const MeasuredRecord r = read_measured(read_column_map(write(
      "mat.yaml", "file: rec.mat\ntime: /rec/t\ncolumns:\n  x: {column: /rec/xy, index: 0, unit: um}\n"
                  "  y: {column: /rec/xy, index: 1, unit: um}\n")));
  CHECK(r.format == ColumnMap::Format::kHdf5);
  CHECK(r.t.size() == 5);
  CHECK(r.find("x")->v[4] == Approx(5e-6).epsilon(1e-15));
  CHECK(r.find("y")->v[2] == Approx(-3e-6).epsilon(1e-15));
}

TEST_CASE("measured: an inline map (rubsim measured '{...}')", "[measured]") {
  write("inline.csv", "t,x\n0,1\n1,2\n");
  const MeasuredRecord r = read_measured(
      read_column_map("{file: " + kDir + "/inline.csv, time: t, columns: {x: {column: x, unit: mm}}}"));
  CHECK(r.find("x")->v[1] == Approx(2e-3).epsilon(1e-15));
}

namespace {

/// The Jeffcott run-up (examples/studies/jeffcott_runup.yaml), short, with its speed as given.
std::string jeffcott(const std::string& speed) {
  std::ifstream in(std::string(RUBSIM_SOURCE_DIR) + "/examples/studies/jeffcott_runup.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string inline_speed = "  speed: {kind: table, t: [0.0, 4.0, 8.0], f: [100.0, 500.0, 100.0]}";
  const auto at = text.find(inline_speed);
  REQUIRE(at != std::string::npos);
  return text.replace(at, inline_speed.size(), "  speed: " + speed);
}

Eigen::MatrixXd run(const std::string& text, const std::string& name, const std::string& group) {
  ScenarioOverrides o;
  o.t_end = 0.05;
  const Model model = parse_scenario(text, kDir + "/" + name + ".yaml", o);
  Data data = make_data(model);
  RunOptions run;
  run.output_path = kDir + "/" + name + ".h5";
  run.progress = false;
  simulate(model, data, run);
  return read_series(run.output_path, group);
}

}  // namespace

TEST_CASE("a speed table read from a CSV reproduces the inline table bit for bit", "[measured]") {
  // The speed record of a run-up in rpm, ms and ';' with decimal commas, a comment line: the
  // reader converts it to the same rad/s as the inline table in rpm (unit: rpm), so the runs are
  // identical to the last bit.
  write("speed.csv", "# stand-in speed record\ntime [ms];n [rpm]\n0;955\n20;1200,5\n40;1100,25\n"
                     "50;1300\n");
  const Eigen::MatrixXd inline_run =
      run(jeffcott("{unit: rpm, kind: table, t: [0.0, 0.02, 0.04, 0.05], "
                   "f: [955, 1200.5, 1100.25, 1300]}"),
          "speed_inline", "objects/jeffcott");
  const Eigen::MatrixXd file_run =
      run(jeffcott("{kind: table, file: speed.csv, time: {column: 'time [ms]', unit: ms}, "
                   "column: {column: 'n [rpm]', unit: rpm}}"),
          "speed_file", "objects/jeffcott");
  REQUIRE(inline_run.rows() == file_run.rows());
  REQUIRE(inline_run.rows() > 100);
  CHECK((inline_run.array() == file_run.array()).all());
  // the same through a column map file (`file: map.yaml`, `column: QUANTITY`)
  write("speed_map.yaml", "file: speed.csv\ntime: {column: 'time [ms]', unit: ms}\n"
                          "columns:\n  speed: {column: 'n [rpm]', unit: rpm}\n");
  const Eigen::MatrixXd map_run = run(jeffcott("{kind: table, file: speed_map.yaml, column: speed}"),
                                      "speed_map", "objects/jeffcott");
  CHECK((inline_run.array() == map_run.array()).all());
  // and the run does depend on the table (a different record gives different rows)
  write("speed2.csv", "time [ms];n [rpm]\n0;955\n20;1200,5\n40;1100,25\n50;1301\n");
  const Eigen::MatrixXd other = run(
      jeffcott("{kind: table, file: speed2.csv, time: {column: 'time [ms]', unit: ms}, "
               "column: {column: 'n [rpm]', unit: rpm}}"),
      "speed_other", "objects/jeffcott");
  CHECK_FALSE((inline_run.array() == other.array()).all());
}

TEST_CASE("a table from a file: scenario errors name the scenario, the file, column and line",
          "[measured]") {
  auto err = [](const std::string& speed) {
    try {
      run(jeffcott(speed), "speed_bad", "objects/jeffcott");
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  write("speed_bad.csv", "t,n\n0,100\n0.01,abc\n");
  CHECK_THAT(err("{kind: table, file: speed_bad.csv, time: t, column: {column: n, unit: rpm}}"),
             Contains("speed_bad.yaml:") && Contains("speed_bad.csv: line 3, column 'n': 'abc' is "
                                                     "not a number"));
  CHECK_THAT(err("{kind: table, file: speed_bad.csv, time: t, column: {column: n, unit: kN}}"),
             Contains("unit 'kN' does not fit an angular speed; units: rad/s, rpm, Hz"));
  CHECK_THAT(err("{kind: table, file: speed_bad.csv, time: t, column: n, unit: rpm}"),
             Contains("a table read from a file takes its unit from the column"));
  CHECK_THAT(err("{kind: table, file: speed_bad.csv, time: t, column: m}"),
             Contains("speed_bad.csv: quantity 'value': no column 'm'"));
  write("speed_map_x.yaml", "file: speed.csv\ntime: {column: 'time [ms]', unit: ms}\n"
                            "columns:\n  x: {column: 'n [rpm]', unit: mm}\n");
  CHECK_THAT(err("{kind: table, file: speed_map_x.yaml, column: x}"),
             Contains("quantity 'x' of 'speed_map_x.yaml' is not in units of rad/s"));
  CHECK_THAT(err("{kind: table, file: speed_map_x.yaml, column: speed}"),
             Contains("has no quantity 'speed'; quantities: x"));
}
