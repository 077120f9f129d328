// Low-level HDF5 time-history writer in the h5plotserie layout (design section 8).
//
// Layout written (docs/hdf5-layout.md):
//
//   (H1)  /<group>/<group>/...          groups at any depth, each with a string attribute
//                                       `Description`; links tracked in creation order
//   (H2)  /<group>/data                 2-D double dataset, dims [rows, ncols],
//                                       maxdims [unlimited, ncols], chunked; column 0 is time
//   (H3)  data@"Column Label"           1-D array of ncols variable-length UTF-8 strings,
//                                       first "time", then "<quantity> [<unit>]"
//   (H4)  data@Description              the same text as the group's Description
//   (H5)  no object timestamps (H5Pset_obj_track_times false on every group and dataset): the
//         same rows and attributes give the same file bytes
//   (H6)  /<group>/<name>                1-D column datasets written whole (write_column: a
//                                       table such as the sweep summary, one element per row)
//
// The file uses the latest file format so that it can be opened in SWMR mode (single writer,
// multiple readers): a reader opened with H5F_ACC_RDONLY | H5F_ACC_SWMR_READ (h5py:
// `h5py.File(path, "r", swmr=True)`) sees every row up to the writer's last flush(), during the
// run and after the writer was killed.
//
// Call order:  H5Writer(path) -> add_series / create_group / set_attribute ... -> start_swmr()
//              -> append ... flush ... append ... -> close() (or the destructor).
// HDF5 SWMR forbids new objects and attributes once SWMR writing started, so the structure is
// frozen by start_swmr(); afterwards only append() and flush() are allowed.
//
// append() copies one row into a fixed-capacity row buffer owned by the writer (sized when the
// series is added); it never allocates. A full buffer is written to the dataset
// (H5Dset_extent + hyperslab H5Dwrite); flush() writes every buffer and calls H5Fflush.
//
// Memory does not grow with the rows written: the writer holds the row buffers and HDF5's
// metadata cache (capped at 4 MiB). The datasets have no chunk cache (the row buffer is the
// cache); it is set on the file because H5Fstart_swmr_write reopens every dataset with the
// file's defaults, which loses a per-dataset H5Pset_chunk_cache.
//
// Knows nothing of Model or Data. Every error throws std::runtime_error naming the file, the
// group and the quantity; HDF5's own error-stack printing is switched off.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rubsim {

/// Writer of one HDF5 output file. Movable, not copyable; closes the file in its destructor
/// (writing the rows still buffered). Not thread-safe: one writer per thread.
class H5Writer {
 public:
  /// Creates (truncates) the HDF5 file `path` with the latest file format and creation-order
  /// tracking; writes the root group's `Description`.
  /// Throws std::runtime_error naming `path` if the file cannot be created.
  explicit H5Writer(const std::string& path);
  ~H5Writer();
  H5Writer(H5Writer&& other) noexcept;
  H5Writer& operator=(H5Writer&& other) noexcept;
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  /// Creates the group `group_path` ("objects/ball", "links/contact1"; intermediate groups are
  /// created on demand with a default Description) or, if it exists, replaces its Description.
  /// "" or "/" is the root group. Throws on a malformed path ("a//b", "a/"), a path through a
  /// dataset, or after start_swmr().
  void create_group(const std::string& group_path, const std::string& description);

  /// Adds the series `group_path/data` with ncols = column_labels.size() columns
  /// (column_labels[0] must be "time"; the others "<quantity> [<unit>]"), sets the group's
  /// and the dataset's Description, and reserves a row buffer of `buffer_rows` rows
  /// (buffer_rows * ncols doubles; the chunk size follows it, capped at 1 MiB per chunk).
  /// Returns the series id for append(). Throws if the group already holds a series, on an
  /// empty or malformed path, empty labels, a first label other than "time",
  /// buffer_rows < 1, or after start_swmr().
  int add_series(const std::string& group_path, const std::string& description,
                 const std::vector<std::string>& column_labels, int buffer_rows = 256);

  /// Scalar attributes on the group or dataset `object_path` (created as a group if missing;
  /// "" is the root). An existing attribute of the same name is replaced.
  /// Strings are stored as variable-length UTF-8 (e.g. the scenario YAML as `rubsim model`
  /// at the root), doubles as IEEE 64-bit, integers as signed 64-bit.
  /// Throw on a malformed path or after start_swmr().
  void set_attribute(const std::string& object_path, const std::string& name,
                     const std::string& value);
  void set_attribute(const std::string& object_path, const std::string& name, const char* value);
  void set_attribute(const std::string& object_path, const std::string& name, double value);
  void set_attribute(const std::string& object_path, const std::string& name, std::int64_t value);
  void set_attribute(const std::string& object_path, const std::string& name, int value);

  /// (H6) a 1-D dataset `dataset_path` ("summary/peak_force"; the groups are created as for
  /// add_series) holding `values` as float64, int64 or variable-length UTF-8 strings; attributes
  /// go on it with set_attribute(dataset_path, ...). Throws if it exists, on a malformed path,
  /// or after start_swmr().
  void write_column(const std::string& dataset_path, const std::vector<double>& values);
  void write_column(const std::string& dataset_path, const std::vector<std::int64_t>& values);
  void write_column(const std::string& dataset_path, const std::vector<std::string>& values);

  /// String table: a 1-D array attribute of variable-length UTF-8 strings (e.g. the labels of
  /// the rub-state codes, value i names code i). Same rules as set_attribute().
  void set_string_array_attribute(const std::string& object_path, const std::string& name,
                                  const std::vector<std::string>& values);

  /// Switches the file to SWMR write mode (call once, after every series and attribute was
  /// added). Returns true if SWMR is active; false if HDF5 refused (swmr_error() says why):
  /// the writer then goes on without SWMR, flush() still leaves a consistent file, but a
  /// reader of a killed run must first clear the file's status flags (`h5clear -s`).
  /// Either way the structure is frozen afterwards.
  bool start_swmr();
  bool swmr_active() const;
  /// Why start_swmr() failed; empty if it did not fail or was not called.
  const std::string& swmr_error() const;

  /// Appends one row: `row` holds `n` = ncols values, row[0] the time [s]. Never allocates;
  /// writes the series' buffer to the dataset when it becomes full.
  /// Throws (naming the group) on an unknown series id, n != ncols, or a closed writer.
  void append(int series, const double* row, int n);
  /// Appends the row [t, values[0..n-1]]; n must be ncols - 1. Never allocates.
  void append(int series, double t, const double* values, int n);
  /// Appends the row [t, values]; values.size() must be ncols - 1. Never allocates for a
  /// contiguous argument (a VectorXd, a segment or a Map of one).
  void append(int series, double t, const Eigen::Ref<const Eigen::VectorXd>& values);

  /// Writes every row buffer to its dataset and flushes the file to disk (H5Fflush), so that
  /// a process killed afterwards leaves every row appended so far readable.
  void flush();

  /// flush(), then closes the datasets and the file. Idempotent. Throws if a write failed
  /// (the handles are closed anyway).
  void close();
  bool is_open() const;

  /// Number of columns of `series` (time included).
  int columns(int series) const;
  /// Rows appended to `series` so far (written and still buffered).
  std::int64_t rows(int series) const;
  /// Number of series added.
  int series_count() const;
  /// The file's path as given to the constructor.
  const std::string& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void impl_write_column(const std::string& dataset_path, std::int64_t file_type,
                         std::int64_t memory_type, std::size_t count, const void* data);
};

/// Whether the HDF5 library was built thread-safe (writers in several threads need it).
bool h5_library_thread_safe();

// ---- reading back (tests, `rubsim compare` / `summary`) ----------------------------------------
// These open the file read-only with SWMR read access when possible (so they work while a
// writer is running, and on the file of a killed SWMR writer), else plain read-only; the file
// is closed before they return. All throw std::runtime_error naming the file, object and
// attribute.

/// The dataset `group_path/data` as a rows x ncols matrix (column 0 is time [s]).
Eigen::MatrixXd read_series(const std::string& path, const std::string& group_path);

/// The `Column Label` attribute of `group_path/data`.
std::vector<std::string> read_column_labels(const std::string& path, const std::string& group_path);

/// A scalar string attribute (variable- or fixed-length) of the group or dataset
/// `object_path` ("" or "/" is the root).
std::string read_string_attribute(const std::string& path, const std::string& object_path,
                                  const std::string& name);

/// A 1-D string-array attribute (e.g. `Column Label`, a string table).
std::vector<std::string> read_string_array_attribute(const std::string& path,
                                                     const std::string& object_path,
                                                     const std::string& name);

/// A scalar numeric attribute, converted to double / to int64.
double read_double_attribute(const std::string& path, const std::string& object_path,
                             const std::string& name);
std::int64_t read_int_attribute(const std::string& path, const std::string& object_path,
                                const std::string& name);

}  // namespace rubsim
