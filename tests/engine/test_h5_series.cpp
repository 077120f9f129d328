// Tests of the HDF5 time-history writer (engine/h5_series.h): the h5plotserie layout (H1)-(H4),
// no object timestamps (H5), table columns (H6),
// buffering across many fills, a SWMR reader in another process during the run, the rows left
// by a killed writer, no allocation in append(), heap use independent of the rows written, and
// error messages that name the group.
//
// Eigen's run-time no-malloc check guards the Eigen append overload (its eigen_assert throws
// here, so the check also works with NDEBUG); a counting replacement of the global operator new
// (below) guards the whole append/flush loop.
#include <stdexcept>
#ifndef EIGEN_RUNTIME_NO_MALLOC  // also set project-wide by RUBSIM_NO_MALLOC_CHECK
#define EIGEN_RUNTIME_NO_MALLOC
#endif
#ifndef eigen_assert
#define RUBSIM_EIGEN_ASSERT_THROWS 1
#define eigen_assert(x)                                              \
  do {                                                               \
    if (!(x)) throw std::logic_error("Eigen assertion failed: " #x); \
  } while (false)
#else
#define RUBSIM_EIGEN_ASSERT_THROWS 0
#endif

#include <hdf5.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "engine/h5_series.h"
#include "tests/support/heap.h"

// ---- counting global operator new (every allocation of this test program) ---------------------
// AddressSanitizer brings its own operator new and reports a mismatch against a replacement, so
// under ASan (RUBSIM_SANITIZE) only Eigen's no-malloc check runs.

#if defined(__SANITIZE_ADDRESS__)
#define RUBSIM_COUNTING_NEW 0
#else
#define RUBSIM_COUNTING_NEW 1
#endif

namespace {
std::atomic<long long> g_new_calls{0};
}  // namespace

#if RUBSIM_COUNTING_NEW
namespace {

void* counted_malloc(std::size_t size) {
  ++g_new_calls;
  if (void* p = std::malloc(size != 0 ? size : 1)) return p;
  throw std::bad_alloc();
}

void* counted_aligned(std::size_t size, std::align_val_t align) {
  ++g_new_calls;
  const std::size_t a = static_cast<std::size_t>(align);
  const std::size_t rounded = ((size != 0 ? size : 1) + a - 1) / a * a;
  if (void* p = std::aligned_alloc(a, rounded)) return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) { return counted_malloc(size); }
void* operator new[](std::size_t size) { return counted_malloc(size); }
void* operator new(std::size_t size, std::align_val_t align) {
  return counted_aligned(size, align);
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return counted_aligned(size, align);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#endif

namespace rubsim {
namespace {

using Catch::Matchers::Contains;

/// A file name in the temporary directory, unique per process, removed at scope exit.
struct TempFile {
  explicit TempFile(const std::string& name)
      : path((std::filesystem::temp_directory_path() /
              ("rubsim_test_h5_" + name + "_" + std::to_string(getpid()) + ".h5"))
                 .string()) {
    std::filesystem::remove(path);
  }
  ~TempFile() {
    std::error_code ignored;
    std::filesystem::remove(path, ignored);
  }
  std::string path;
};

/// Row i of a 4-column test series: [t, x, y, z] with exactly representable t.
void test_row(int i, double* row) {
  row[0] = i * 0.0009765625;  // 2^-10 s
  row[1] = std::sin(0.1 * i);
  row[2] = -3.5 * i;
  row[3] = 1e-9 * i * i;
}

void require_rows(const Eigen::MatrixXd& data, int begin, int end) {
  REQUIRE(data.cols() == 4);
  REQUIRE(data.rows() >= end);
  double row[4];
  for (int i = begin; i < end; ++i) {
    test_row(i, row);
    for (int c = 0; c < 4; ++c) REQUIRE(data(i, c) == row[c]);  // bit-exact round trip
  }
}

const std::vector<std::string> kBallLabels = {"time", "x [m]", "y [m]", "z [m]"};

// ---- pipes between a forked writer and the test process ---------------------------------------

struct Pipe {
  Pipe() { REQUIRE(pipe(fd) == 0); }
  ~Pipe() {
    if (fd[0] >= 0) ::close(fd[0]);
    if (fd[1] >= 0) ::close(fd[1]);
  }
  int fd[2] = {-1, -1};
};

bool send_byte(int fd, char c) { return write(fd, &c, 1) == 1; }
char receive_byte(int fd) {
  char c = 0;
  return read(fd, &c, 1) == 1 ? c : '\0';
}

/// Waits for `child`; returns its exit code, or 128 + signal if it was killed.
int wait_child(pid_t child) {
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

// ---- layout and round trip ---------------------------------------------------------------------

TEST_CASE("H5Writer round trip: values, column labels, descriptions, attributes", "[h5]") {
  TempFile file("roundtrip");
  const std::string yaml = "model:\n  bodies:\n    - name: ball\n      mass: 1.5  # kg\n";
  const std::string big(200000, 'y');  // longer than the 64 KiB object-header limit
  {
    H5Writer writer(file.path);
    writer.create_group("solver", "Solver statistics per step");
    writer.create_group("objects", "Bodies");
    const int ball = writer.add_series("objects/ball", "RigidBody ball", kBallLabels);
    const int contact = writer.add_series(
        "links/contact1", "Contact ball-ground",
        {"time", "g_N [m]", "La_N (impulse) [N s]", "la_N (average force over the output interval) [N]"});
    writer.set_attribute("", "rubsim model", yaml);
    writer.set_attribute("/", "rubsim big", big);
    writer.set_attribute("", "dt [s]", 1e-4);
    writer.set_attribute("solver", "max iterations", 250);
    writer.set_attribute("objects/ball/data", "note", "on the dataset");
    writer.set_attribute("", "dt [s]", 2e-4);  // replaces
    writer.set_string_array_attribute(
        "observers/rub", "states",
        {"no contact", "partial rub", "full annular rub", "backward whirl"});
    REQUIRE(writer.start_swmr());
    REQUIRE(writer.swmr_active());
    double row[4];
    for (int i = 0; i < 10; ++i) {
      test_row(i, row);
      writer.append(ball, row, 4);
      writer.append(contact, row[0], row + 1, 3);
    }
    REQUIRE(writer.rows(ball) == 10);
    REQUIRE(writer.columns(contact) == 4);
    writer.close();
    REQUIRE_FALSE(writer.is_open());
  }

  require_rows(read_series(file.path, "objects/ball"), 0, 10);
  const Eigen::MatrixXd contact = read_series(file.path, "/links/contact1");
  REQUIRE(contact.rows() == 10);
  require_rows(contact, 0, 10);
  REQUIRE(read_column_labels(file.path, "objects/ball") == kBallLabels);
  REQUIRE(read_column_labels(file.path, "links/contact1")[2] == "La_N (impulse) [N s]");
  REQUIRE(read_string_attribute(file.path, "objects/ball", "Description") == "RigidBody ball");
  REQUIRE(read_string_attribute(file.path, "objects/ball/data", "Description") == "RigidBody ball");
  REQUIRE(read_string_attribute(file.path, "objects", "Description") == "Bodies");
  REQUIRE(read_string_attribute(file.path, "links", "Description") == "group /links");
  REQUIRE_FALSE(read_string_attribute(file.path, "", "Description").empty());
  REQUIRE(read_string_attribute(file.path, "", "rubsim model") == yaml);
  REQUIRE(read_string_attribute(file.path, "", "rubsim big") == big);
  REQUIRE(read_string_attribute(file.path, "objects/ball/data", "note") == "on the dataset");
  REQUIRE(read_double_attribute(file.path, "", "dt [s]") == 2e-4);
  REQUIRE(read_int_attribute(file.path, "solver", "max iterations") == 250);
  REQUIRE(read_double_attribute(file.path, "solver", "max iterations") == 250.0);
  REQUIRE(read_string_array_attribute(file.path, "observers/rub", "states").size() == 4);
  REQUIRE(read_string_array_attribute(file.path, "observers/rub", "states")[3] == "backward whirl");
}

TEST_CASE("H5Writer file follows the h5plotserie / SWMR layout", "[h5]") {
  TempFile file("layout");
  {
    H5Writer writer(file.path);
    writer.create_group("solver", "first");
    writer.create_group("objects", "second");
    writer.add_series("objects/ball", "ball", kBallLabels, 32);
    writer.start_swmr();
  }
  const hid_t f = H5Fopen(file.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  // Latest format: superblock version 3, the one SWMR needs.
  H5F_info2_t info;
  REQUIRE(H5Fget_info2(f, &info) >= 0);
  REQUIRE(info.super.version == 3);
  // Links in creation order (solver before objects), tracked and indexed.
  char name[64];
  REQUIRE(H5Lget_name_by_idx(f, "/", H5_INDEX_CRT_ORDER, H5_ITER_INC, 0, name, sizeof name,
                             H5P_DEFAULT) > 0);
  REQUIRE(std::string(name) == "solver");
  const hid_t group = H5Gopen2(f, "/objects", H5P_DEFAULT);
  const hid_t gcpl = H5Gget_create_plist(group);
  unsigned order = 0;
  REQUIRE(H5Pget_link_creation_order(gcpl, &order) >= 0);
  REQUIRE(order == (H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED));
  // data: chunked 2-D double, maxdims [unlimited, ncols].
  const hid_t dataset = H5Dopen2(f, "/objects/ball/data", H5P_DEFAULT);
  const hid_t space = H5Dget_space(dataset);
  hsize_t dims[2], max_dims[2];
  REQUIRE(H5Sget_simple_extent_ndims(space) == 2);
  H5Sget_simple_extent_dims(space, dims, max_dims);
  REQUIRE(dims[0] == 0);
  REQUIRE(dims[1] == 4);
  REQUIRE(max_dims[0] == H5S_UNLIMITED);
  REQUIRE(max_dims[1] == 4);
  const hid_t dcpl = H5Dget_create_plist(dataset);
  REQUIRE(H5Pget_layout(dcpl) == H5D_CHUNKED);
  const hid_t type = H5Dget_type(dataset);
  REQUIRE(H5Tget_class(type) == H5T_FLOAT);
  REQUIRE(H5Tget_size(type) == 8);
  // Column Label: 1-D array of variable-length UTF-8 strings.
  const hid_t labels = H5Aopen(dataset, "Column Label", H5P_DEFAULT);
  const hid_t label_type = H5Aget_type(labels);
  const hid_t label_space = H5Aget_space(labels);
  REQUIRE(H5Tis_variable_str(label_type) > 0);
  REQUIRE(H5Tget_cset(label_type) == H5T_CSET_UTF8);
  REQUIRE(H5Sget_simple_extent_ndims(label_space) == 1);
  REQUIRE(H5Sget_simple_extent_npoints(label_space) == 4);
  for (hid_t id : {label_space, label_type, labels, type, dcpl, space, dataset, gcpl, group}) {
    H5Idec_ref(id);
  }
  H5Fclose(f);
}

TEST_CASE("H5Writer stores no object timestamps (H5) and writes table columns (H6)", "[h5]") {
  TempFile file("columns");
  {
    H5Writer writer(file.path);
    writer.add_series("objects/ball", "ball", kBallLabels, 32);
    writer.write_column("summary/peak_force", std::vector<double>{1.5, -2.0, 3.25});
    writer.write_column("summary/case", std::vector<std::int64_t>{0, 1, 2});
    writer.write_column("summary/state", std::vector<std::string>{"ok", "failed", ""});
    writer.set_attribute("summary/peak_force", "unit", "N");
    CHECK_THROWS_WITH(writer.write_column("summary/case", std::vector<std::int64_t>{3}),
                      Catch::Contains("column 'summary/case'") &&
                          Catch::Contains("exist"));
    writer.start_swmr();
  }
  const hid_t f = H5Fopen(file.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(f >= 0);
  // Every object's access, modification, change and birth times are 0: not tracked.
  for (const char* object : {"/", "/objects", "/objects/ball", "/objects/ball/data", "/summary",
                             "/summary/peak_force", "/summary/state"}) {
    INFO(object);
    H5O_info_t info;
    REQUIRE(H5Oget_info_by_name2(f, object, &info, H5O_INFO_TIME, H5P_DEFAULT) >= 0);
    CHECK(info.atime == 0);
    CHECK(info.mtime == 0);
    CHECK(info.ctime == 0);
    CHECK(info.btime == 0);
  }
  double values[3] = {0, 0, 0};
  const hid_t d = H5Dopen2(f, "/summary/peak_force", H5P_DEFAULT);
  REQUIRE(H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) >= 0);
  CHECK(values[0] == 1.5);
  CHECK(values[1] == -2.0);
  CHECK(values[2] == 3.25);
  const hid_t type = H5Dget_type(d);
  CHECK(H5Tget_class(type) == H5T_FLOAT);
  H5Tclose(type);
  H5Dclose(d);
  const hid_t c = H5Dopen2(f, "/summary/case", H5P_DEFAULT);
  const hid_t ctype = H5Dget_type(c);
  CHECK(H5Tget_class(ctype) == H5T_INTEGER);
  H5Tclose(ctype);
  H5Dclose(c);
  H5Fclose(f);
  CHECK(read_string_attribute(file.path, "summary/peak_force", "unit") == "N");
}

TEST_CASE("H5Writer keeps every row across many buffer fills and flushes", "[h5]") {
  TempFile file("many");
  constexpr int kRows = 1000;
  {
    H5Writer writer(file.path);
    const int a = writer.add_series("objects/a", "a", kBallLabels, 7);
    const int b = writer.add_series("objects/b", "b", kBallLabels, 1);
    const int c = writer.add_series("objects/nested/deep/c", "c", kBallLabels, 4096);
    writer.start_swmr();
    double row[4];
    for (int i = 0; i < kRows; ++i) {
      test_row(i, row);
      writer.append(a, row, 4);
      writer.append(b, row, 4);
      writer.append(c, row[0], Eigen::Map<const Eigen::VectorXd>(row + 1, 3));
      if (i % 97 == 13) writer.flush();
    }
    REQUIRE(writer.rows(a) == kRows);
    // c's buffer (4096 rows) never filled: its rows reach the file by the destructor.
  }
  for (const char* group : {"objects/a", "objects/b", "objects/nested/deep/c"}) {
    const Eigen::MatrixXd data = read_series(file.path, group);
    REQUIRE(data.rows() == kRows);
    require_rows(data, 0, kRows);
  }
  REQUIRE(read_string_attribute(file.path, "objects/nested", "Description") ==
          "group /objects/nested");
}

// ---- reading while writing, and after a crash --------------------------------------------------

TEST_CASE("H5Writer: a SWMR reader in another process sees every flushed row", "[h5][swmr]") {
  TempFile file("swmr");
  Pipe to_test, to_writer;
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {  // the writer
    int code = 0;
    try {
      H5Writer writer(file.path);
      const int ball = writer.add_series("objects/ball", "ball", kBallLabels, 64);
      const bool swmr = writer.start_swmr();
      double row[4];
      for (int i = 0; i < 100; ++i) {
        test_row(i, row);
        writer.append(ball, row, 4);
      }
      writer.flush();
      if (!send_byte(to_test.fd[1], swmr ? 'S' : 'N') || receive_byte(to_writer.fd[0]) != 'g')
        _exit(3);
      for (int i = 100; i < 250; ++i) {
        test_row(i, row);
        writer.append(ball, row, 4);
      }
      writer.flush();
      if (!send_byte(to_test.fd[1], 'f') || receive_byte(to_writer.fd[0]) != 'g') _exit(4);
      writer.close();
    } catch (...) {
      code = 2;
    }
    _exit(code);
  }

  REQUIRE(receive_byte(to_test.fd[0]) == 'S');  // SWMR write mode is on
  Eigen::MatrixXd data = read_series(file.path, "objects/ball");
  REQUIRE(data.rows() == 100);
  require_rows(data, 0, 100);
  REQUIRE(read_column_labels(file.path, "objects/ball") == kBallLabels);
  // A reader that stays open and refreshes, as h5plotserie and h5py (swmr=True) do.
  const hid_t f = H5Fopen(file.path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT);
  REQUIRE(f >= 0);
  const hid_t dataset = H5Dopen2(f, "/objects/ball/data", H5P_DEFAULT);
  REQUIRE(dataset >= 0);

  REQUIRE(send_byte(to_writer.fd[1], 'g'));
  REQUIRE(receive_byte(to_test.fd[0]) == 'f');
  REQUIRE(H5Drefresh(dataset) >= 0);
  const hid_t space = H5Dget_space(dataset);
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space, dims, nullptr);
  REQUIRE(dims[0] == 250);
  H5Sclose(space);
  H5Dclose(dataset);
  H5Fclose(f);
  data = read_series(file.path, "objects/ball");
  REQUIRE(data.rows() == 250);
  require_rows(data, 0, 250);

  REQUIRE(send_byte(to_writer.fd[1], 'g'));
  REQUIRE(wait_child(child) == 0);
  // After a clean close a plain (non-SWMR) reader opens the file too.
  const hid_t plain = H5Fopen(file.path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  REQUIRE(plain >= 0);
  H5Fclose(plain);
}

TEST_CASE("H5Writer: a killed writer leaves every row up to its last flush", "[h5][swmr]") {
  TempFile file("killed");
  enum class End { kExit, kKill };
  End end = End::kExit;
  int extra_rows = 20;  // < buffer: stay in the writer's buffer, never reach the file
  SECTION("_exit after unflushed rows") { end = End::kExit; }
  SECTION("SIGKILL after unflushed rows") { end = End::kKill; }
  SECTION("SIGKILL after unflushed buffer fills") {
    end = End::kKill;
    extra_rows = 300;  // written to the dataset, not flushed: may or may not be in the file
  }

  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      H5Writer writer(file.path);
      const int ball = writer.add_series("objects/ball", "ball", kBallLabels, 64);
      if (!writer.start_swmr()) _exit(5);
      double row[4];
      for (int i = 0; i < 100 + extra_rows; ++i) {
        test_row(i, row);
        writer.append(ball, row, 4);
        if (i == 99) writer.flush();
      }
      if (end == End::kKill) kill(getpid(), SIGKILL);
      _exit(0);
    } catch (...) {
      _exit(2);
    }
  }
  const int code = wait_child(child);
  REQUIRE(code == (end == End::kKill ? 128 + SIGKILL : 0));

  const Eigen::MatrixXd data = read_series(file.path, "objects/ball");
  if (extra_rows < 64) {
    REQUIRE(data.rows() == 100);
  } else {
    REQUIRE(data.rows() >= 100);
    REQUIRE(data.rows() <= 100 + extra_rows);
  }
  require_rows(data, 0, 100);
  REQUIRE(read_column_labels(file.path, "objects/ball") == kBallLabels);
  REQUIRE(read_string_attribute(file.path, "objects/ball", "Description") == "ball");
}

// ---- no allocation in the step loop ------------------------------------------------------------

TEST_CASE("H5Writer::append and flush do not allocate", "[h5][alloc]") {
  TempFile file("alloc");
  const long long at_setup = g_new_calls.load();
  H5Writer writer(file.path);
  const int a = writer.add_series("objects/a", "a", kBallLabels, 16);
  const int b = writer.add_series("links/b", "b", kBallLabels, 5);
  writer.start_swmr();
  if (RUBSIM_COUNTING_NEW) REQUIRE(g_new_calls.load() > at_setup);  // the counter is live
  Eigen::VectorXd q = Eigen::VectorXd::Zero(10);  // a state vector; its segment is appended
  double row[4];

  const long long before = g_new_calls.load();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int i = 0; i < 2000; ++i) {  // 125 fills of a, 400 of b, 20 flushes
    test_row(i, row);
    q.segment(3, 3) << row[1], row[2], row[3];
    writer.append(a, row, 4);
    writer.append(b, row[0], q.segment(3, 3));
    if (i % 100 == 99) writer.flush();
  }
  const long long during = g_new_calls.load() - before;
  if (RUBSIM_EIGEN_ASSERT_THROWS) {
    REQUIRE_THROWS_AS(Eigen::VectorXd(5), std::logic_error);  // Eigen's check is live
  }
  Eigen::internal::set_is_malloc_allowed(true);
  if (RUBSIM_COUNTING_NEW) {
    REQUIRE(during == 0);
  } else {
    WARN("operator new not counted under AddressSanitizer");
  }

  writer.close();
  require_rows(read_series(file.path, "objects/a"), 0, 2000);
  require_rows(read_series(file.path, "links/b"), 0, 2000);
}

// ---- memory independent of the rows written (issue 7; the heap counter: tests/support/heap.h) ---

TEST_CASE("H5Writer heap use does not grow with the rows written (SWMR)", "[h5][memory]") {
  // Many small series, as in a rig's output: 24 series of 8 columns, 32-row buffers (chunks of
  // 2 KiB), a flush every 100 rows. From 1000 to 11000 rows the writer writes 24 * 10000 * 64 B
  // = 15.4 MB; a cache that kept what it wrote (HDF5's default 1 MiB chunk cache per dataset
  // did, once H5Fstart_swmr_write had reopened the datasets) grows by all of it. What may grow
  // is the chunk index (one address per chunk, 7500 chunks here, in the metadata cache capped
  // at 4 MiB); measured 0.3 MB. Bound: 2 MB, 8 times below the regression.
  constexpr int kSeries = 24, kColumns = 8, kBufferRows = 32, kFlushRows = 100;
  constexpr int kWarmRows = 1000, kRows = 11000;
  constexpr double kGrowthBound = 2.0e6;  // [B]
  TempFile file("memory");
  H5Writer writer(file.path);
  std::vector<std::string> labels{"time"};
  for (int c = 1; c < kColumns; ++c) labels.push_back("x" + std::to_string(c) + " [m]");
  for (int k = 0; k < kSeries; ++k)
    writer.add_series("objects/body" + std::to_string(k), "body", labels, kBufferRows);
  const bool swmr = writer.start_swmr();
  INFO("SWMR active: " << swmr << " " << writer.swmr_error());
  std::vector<double> row(kColumns, 0.0);
  auto write_rows = [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      row[0] = i * 0.0009765625;
      for (int c = 1; c < kColumns; ++c) row[static_cast<std::size_t>(c)] = std::sin(0.01 * i * c);
      for (int k = 0; k < kSeries; ++k) writer.append(k, row.data(), kColumns);
      if (i % kFlushRows == kFlushRows - 1) writer.flush();
    }
  };

  write_rows(0, kWarmRows);
  const double at_warm = test::heap_in_use();
  write_rows(kWarmRows, kRows);
  const double at_end = test::heap_in_use();
  const double written = static_cast<double>(kSeries) * (kRows - kWarmRows) * kColumns * 8.0;
  INFO("heap in use: " << at_warm << " B at " << kWarmRows << " rows, " << at_end << " B at "
                       << kRows << " rows; " << written << " B written in between");
  if (RUBSIM_HEAP_COUNTED) {
    REQUIRE(at_warm > 0.0);  // the count is live
    REQUIRE(at_end - at_warm < kGrowthBound);
  } else {
    WARN("heap not counted (no glibc mallinfo2, or AddressSanitizer)");
  }

  writer.close();
  const Eigen::MatrixXd data = read_series(file.path, "objects/body" + std::to_string(kSeries - 1));
  REQUIRE(data.rows() == kRows);
  REQUIRE(data(kRows - 1, 0) == (kRows - 1) * 0.0009765625);
}

// ---- ownership ---------------------------------------------------------------------------------

TEST_CASE("H5Writer moves, and its destructor writes the buffered rows", "[h5]") {
  TempFile file("move");
  TempFile other("move_other");
  {
    H5Writer first(file.path);
    const int ball = first.add_series("objects/ball", "ball", kBallLabels, 100);
    H5Writer second(std::move(first));
    // The moved-from writer is empty and says so (NOLINTs: the use after move is the point).
    // NOLINTNEXTLINE(bugprone-use-after-move,clang-analyzer-cplusplus.Move)
    REQUIRE_FALSE(first.is_open());
    // NOLINTNEXTLINE(bugprone-use-after-move,clang-analyzer-cplusplus.Move)
    REQUIRE_THROWS_WITH(first.flush(), Contains("moved"));
    double row[4];
    for (int i = 0; i < 10; ++i) {
      test_row(i, row);
      second.append(ball, row, 4);
    }
    H5Writer third(other.path);
    third = std::move(second);  // closes other.path, takes over file.path
    for (int i = 10; i < 15; ++i) {
      test_row(i, row);
      third.append(ball, row, 4);
    }
  }
  const Eigen::MatrixXd data = read_series(file.path, "objects/ball");
  REQUIRE(data.rows() == 15);
  require_rows(data, 0, 15);
}

TEST_CASE("H5Writer goes on without SWMR when HDF5 refuses to start it", "[h5][swmr]") {
  TempFile file("noswmr");
  H5Writer writer(file.path);
  const int ball = writer.add_series("objects/ball", "ball", kBallLabels, 8);
  // An attribute held open (here through a second open of the file in this process) makes
  // H5Fstart_swmr_write refuse: HDF5 1.10 starts SWMR only with datasets and groups open.
  const hid_t again = H5Fopen(file.path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  REQUIRE(again >= 0);
  const hid_t attribute = H5Aopen_by_name(again, "/", "Description", H5P_DEFAULT, H5P_DEFAULT);
  REQUIRE(attribute >= 0);
  const bool swmr = writer.start_swmr();
  H5Aclose(attribute);
  H5Fclose(again);
  REQUIRE_FALSE(swmr);
  REQUIRE_FALSE(writer.swmr_active());
  REQUIRE_FALSE(writer.swmr_error().empty());
  REQUIRE_THROWS_WITH(writer.set_attribute("", "late", 1.0), Contains("start_swmr"));
  double row[4];
  for (int i = 0; i < 30; ++i) {
    test_row(i, row);
    writer.append(ball, row, 4);
  }
  writer.flush();
  writer.close();
  require_rows(read_series(file.path, "objects/ball"), 0, 30);
}

// ---- errors ------------------------------------------------------------------------------------

TEST_CASE("H5Writer rejects bad inputs with messages naming the file, group and quantity",
          "[h5][errors]") {
  TempFile file("errors");
  REQUIRE_THROWS_WITH(H5Writer("/nonexistent_rubsim_dir/out.h5"),
                      Contains("/nonexistent_rubsim_dir/out.h5") && Contains("cannot create"));

  H5Writer writer(file.path);
  const int ball = writer.add_series("objects/ball", "ball", kBallLabels);
  REQUIRE_THROWS_WITH(writer.add_series("objects//ball", "x", kBallLabels),
                      Contains("objects//ball") && Contains(file.path));
  REQUIRE_THROWS_WITH(writer.add_series("objects/ball/", "x", kBallLabels),
                      Contains("objects/ball/"));
  REQUIRE_THROWS_WITH(writer.add_series("", "x", kBallLabels), Contains("empty"));
  REQUIRE_THROWS_WITH(writer.add_series("objects/ball", "again", kBallLabels),
                      Contains("objects/ball") && Contains("already"));
  REQUIRE_THROWS_WITH(writer.add_series("objects/ball/data/x", "x", kBallLabels),
                      Contains("/objects/ball/data") && Contains("not a group"));
  REQUIRE_THROWS_WITH(writer.add_series("objects/box", "box", {"t", "x [m]"}),
                      Contains("objects/box") && Contains("\"time\""));
  REQUIRE_THROWS_WITH(writer.add_series("objects/box", "box", {}), Contains("objects/box"));
  REQUIRE_THROWS_WITH(writer.add_series("objects/box", "box", kBallLabels, 0),
                      Contains("objects/box") && Contains("buffer_rows"));

  const double row[4] = {0.0, 1.0, 2.0, 3.0};
  REQUIRE_THROWS_WITH(writer.append(ball, row, 3),
                      Contains("objects/ball") && Contains("row has 3 values, expected 4"));
  REQUIRE_THROWS_WITH(writer.append(ball, 0.0, Eigen::VectorXd::Zero(5)),
                      Contains("objects/ball") && Contains("5 values besides time, expected 3"));
  REQUIRE_THROWS_WITH(writer.append(7, row, 4), Contains("unknown series id 7"));
  REQUIRE_THROWS_WITH(writer.append(-1, row, 4), Contains("unknown series id -1"));

  writer.start_swmr();
  REQUIRE_THROWS_WITH(writer.add_series("objects/late", "late", kBallLabels),
                      Contains("objects/late") && Contains("start_swmr"));
  REQUIRE_THROWS_WITH(writer.set_attribute("objects/ball", "mass [kg]", 1.0),
                      Contains("objects/ball") && Contains("mass [kg]"));
  writer.append(ball, row, 4);
  writer.close();
  writer.close();  // idempotent
  REQUIRE_THROWS_WITH(writer.append(ball, row, 4), Contains("closed"));
  REQUIRE(read_series(file.path, "objects/ball").rows() == 1);

  REQUIRE_THROWS_WITH(read_series(file.path, "objects/nothing"),
                      Contains(file.path) && Contains("objects/nothing"));
  REQUIRE_THROWS_WITH(read_string_attribute(file.path, "objects/ball", "missing"),
                      Contains("objects/ball") && Contains("missing"));
  REQUIRE_THROWS_WITH(read_int_attribute(file.path, "objects/ball", "Description"),
                      Contains("not an integer"));
  REQUIRE_THROWS_WITH(read_series("/nonexistent_rubsim_dir/in.h5", "objects/ball"),
                      Contains("/nonexistent_rubsim_dir/in.h5"));
}

}  // namespace rubsim
