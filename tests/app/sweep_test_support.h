// Shared pieces of the sweep tests (tests/app/test_sweep*.cpp, test_runup.cpp): running the
// rubsim executable, comparing HDF5 files dataset by dataset, the small Jeffcott scenario.
#pragma once

#include <hdf5.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/files.h"

namespace rubsim::sweep_test {

namespace fs = std::filesystem;

using test::slurp;

inline void write_file(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// A fresh, empty folder under the test's output folder.
inline std::string fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(RUBSIM_TEST_OUTPUT_DIR) / "sweep_test_output" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

/// Runs `command` (a shell command line); returns the exit status, stdout and stderr.
inline int shell(const std::string& command, std::string* out = nullptr, std::string* err = nullptr,
                 const std::string& dir = RUBSIM_TEST_OUTPUT_DIR) {
  // Per process: CTest runs the test cases of one executable in parallel processes.
  const std::string tag = std::to_string(::getpid());
  const std::string o = dir + "/shell_stdout_" + tag + ".txt",
                    e = dir + "/shell_stderr_" + tag + ".txt";
  const int status = std::system((command + " > \"" + o + "\" 2> \"" + e + "\"").c_str());
  if (out) *out = slurp(o);
  if (err) *err = slurp(e);
  std::error_code ec;
  fs::remove(o, ec);
  fs::remove(e, ec);
  REQUIRE(WIFEXITED(status));
  return WEXITSTATUS(status);
}

inline std::string rubsim_exe() { return std::string("\"") + RUBSIM_EXE + "\""; }
inline std::string quoted(const std::string& s) { return "\"" + s + "\""; }

/// x with 17 significant digits: reads back as the same double.
inline std::string exact(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

/// The Jeffcott rotor of examples/studies/jeffcott_ring.yaml, short (t_end), with the speed and
/// the friction written out as a single run would have them (values with 17 digits).
inline std::string jeffcott(double Omega, double mu, double t_end) {
  return "# Jeffcott rotor in a rigid ring (test copy of examples/studies/jeffcott_ring.yaml)\n"
         "options:\n"
         "  dt: 5.0e-5\n"
         "  t_end: " +
         exact(t_end) +
         "\n"
         "  output_interval: 5.0e-4\n"
         "bodies:\n"
         "  - name: disk\n"
         "    type: planar\n"
         "    mass: 1.0\n"
         "    inertia: 1.0e6\n"
         "    position: [1.0e-3, 0.0]\n"
         "    velocity: [0.0, " +
         exact(1.0e-3 * Omega) + ", " + exact(Omega) +
         "]   # whirl, spin\n"
         "frames:\n"
         "  - {name: ring, body: ground}\n"
         "  - {name: anchor-x+, body: ground, position: [1.0, 0.0]}\n"
         "  - {name: anchor-x-, body: ground, position: [-1.0, 0.0]}\n"
         "  - {name: anchor-y+, body: ground, position: [0.0, 1.0]}\n"
         "  - {name: anchor-y-, body: ground, position: [0.0, -1.0]}\n"
         "springs:\n"
         "  - {name: shaft-x+, frame1: anchor-x+, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}\n"
         "  - {name: shaft-x-, frame1: anchor-x-, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}\n"
         "  - {name: shaft-y+, frame1: anchor-y+, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}\n"
         "  - {name: shaft-y-, frame1: anchor-y-, frame2: disk, k: 5.0e3, d: 5.0, l0: 1.0}\n"
         "loads:\n"
         "  - name: unbalance\n"
         "    frame: disk\n"
         "    force: [" +
         exact(5.0e-4 * std::pow(Omega, 2.0)) +
         ", 0.0, 0.0]\n"
         "    rotating: {speed: " +
         exact(Omega) +
         ", phase: 0.0}\n"
         "contacts:\n"
         "  - name: rub\n"
         "    type: circle-in-circle\n"
         "    frame1: disk\n"
         "    frame2: ring\n"
         "    radius1: 0.010\n"
         "    radius2: 0.011\n"
         "    friction: planar\n"
         "    mu: " +
         exact(mu) +
         "\n"
         "    e: 0.0\n";
}

/// The 2 x 3 sweep of the tests over `base` (a jeffcott() text): Omega in {100, 150} rad/s
/// (spin, whirl velocity, unbalance speed and force m e Omega^2), mu in {0.1, 0.2, 0.4}.
inline const std::vector<double>& omegas() {
  static const std::vector<double> v{100.0, 150.0};
  return v;
}
inline const std::vector<double>& mus() {
  static const std::vector<double> v{0.1, 0.2, 0.4};
  return v;
}
inline std::string sweep_2x3(const std::string& base, double t_end) {
  return "# test sweep: 2 x 3 = 6 cases\n"
         "base: " +
         base +
         "\n"
         "parameters:\n"
         "  - name: Omega\n"
         "    unit: rad/s\n"
         "    values: [100, 150]\n"
         "    set:\n"
         "      - bodies[disk].velocity[2]\n"
         "      - {path: \"bodies[disk].velocity[1]\", scale: 1.0e-3}\n"
         "      - loads[unbalance].rotating.speed\n"
         "      - {path: \"loads[unbalance].force[0]\", scale: 5.0e-4, power: 2}\n"
         "  - name: mu\n"
         "    values: [0.1, 0.2, 0.4]\n"
         "    path: contacts[rub].mu\n"
         "  - name: t_end\n"
         "    unit: s\n"
         "    values: [" +
         exact(t_end) +
         "]\n"
         "    path: options.t_end\n"
         "rub: {disk_frame: disk, ring_frame: ring, contact: rub, clearance: 1.0e-3}\n";
}

/// Case c of sweep_2x3 (grid, the last parameter fastest): Omega index c / 3, mu index c % 3.
inline double case_Omega(int c) { return omegas()[static_cast<std::size_t>(c / 3)]; }
inline double case_mu(int c) { return mus()[static_cast<std::size_t>(c % 3)]; }

/// Every dataset of an HDF5 file: path -> (shape, raw bytes in the file's type).
struct RawDataset {
  std::vector<hsize_t> dims;
  std::size_t element_size = 0;
  std::vector<unsigned char> bytes;
};

inline herr_t collect_link(hid_t, const char* name, const H5L_info_t*, void* out) {
  static_cast<std::vector<std::string>*>(out)->push_back(name);
  return 0;
}

inline std::vector<std::pair<std::string, RawDataset>> datasets(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<std::pair<std::string, RawDataset>> out;
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(file >= 0);
  std::vector<std::string> links;
  H5Lvisit(file, H5_INDEX_NAME, H5_ITER_INC, collect_link, &links);
  std::sort(links.begin(), links.end());
  for (const std::string& name : links) {
    const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
    if (d < 0) continue;  // a group
    RawDataset r;
    const hid_t space = H5Dget_space(d), type = H5Dget_type(d);
    r.dims.resize(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
    H5Sget_simple_extent_dims(space, r.dims.data(), nullptr);
    r.element_size = H5Tget_size(type);
    const std::size_t n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
    r.bytes.assign(n * r.element_size, 0);
    if (n > 0) REQUIRE(H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.bytes.data()) >= 0);
    H5Tclose(type);
    H5Sclose(space);
    H5Dclose(d);
    out.push_back({name, std::move(r)});
  }
  H5Fclose(file);
  return out;
}

/// Checks that two result files hold the same datasets, bit for bit.
inline void require_same_datasets(const std::string& a, const std::string& b) {
  INFO("comparing " << a << " with " << b);
  const auto da = datasets(a), db = datasets(b);
  REQUIRE(da.size() == db.size());
  REQUIRE(!da.empty());
  for (std::size_t i = 0; i < da.size(); ++i) {
    INFO("dataset " << da[i].first);
    REQUIRE(da[i].first == db[i].first);
    CHECK(da[i].second.dims == db[i].second.dims);
    CHECK(da[i].second.element_size == db[i].second.element_size);
    CHECK(da[i].second.bytes == db[i].second.bytes);
  }
}

/// The six single runs of sweep_2x3, in `dir`: single_<c>.h5 from jeffcott(Omega_c, mu_c).
inline void single_runs(const std::string& dir, double t_end) {
  for (int c = 0; c < 6; ++c) {
    const std::string scenario = dir + "/single_" + std::to_string(c) + ".yaml";
    write_file(scenario, jeffcott(case_Omega(c), case_mu(c), t_end));
    REQUIRE(shell(rubsim_exe() + " run " + quoted(scenario) + " -o " +
                  quoted(dir + "/single_" + std::to_string(c) + ".h5") + " --quiet") == 0);
  }
}

/// Inode and modification time of a file: unchanged when the file was not rewritten.
struct FileStamp {
  ino_t inode = 0;
  long long mtime_ns = 0;
  bool operator==(const FileStamp& o) const { return inode == o.inode && mtime_ns == o.mtime_ns; }
};
inline FileStamp stamp(const std::string& path) {
  struct stat s {};
  REQUIRE(::stat(path.c_str(), &s) == 0);
  return {s.st_ino, static_cast<long long>(s.st_mtim.tv_sec) * 1000000000LL + s.st_mtim.tv_nsec};
}

/// Number of finished-case records (cases/*.done) in a sweep output folder.
inline int records(const std::string& out) {
  int n = 0;
  if (!fs::exists(out + "/cases")) return 0;
  for (const auto& e : fs::directory_iterator(out + "/cases"))
    if (e.path().extension() == ".done") ++n;
  return n;
}

/// The `case` column of summary.csv, in file order.
inline std::vector<int> summary_cases(const std::string& out) {
  std::istringstream csv(slurp(out + "/summary.csv"));
  std::string line;
  std::getline(csv, line);  // header
  std::vector<int> cases;
  while (std::getline(csv, line))
    if (!line.empty()) cases.push_back(std::stoi(line.substr(0, line.find(','))));
  return cases;
}

}  // namespace rubsim::sweep_test
