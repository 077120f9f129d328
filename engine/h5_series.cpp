// HDF5 time-history writer in the h5plotserie layout; see h5_series.h for the layout (H1)-(H4).
#include "engine/h5_series.h"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "base/version.h"

namespace rubsim {
namespace {

/// Hash slots of each dataset's raw-data chunk cache (HDF5's default; the cache holds 0 bytes).
constexpr std::size_t kChunkCacheSlots = 521;
/// Largest size of the file's metadata cache [bytes] (HDF5's default is 32 MiB; it starts at
/// 2 MiB and grows only when its hit rate drops).
constexpr std::size_t kMdcMax = std::size_t{4} << 20;

// ---- HDF5 handles and errors --------------------------------------------------------------------

/// Owns one HDF5 identifier and closes it with the matching H5*close function.
class Hid {
 public:
  using Closer = herr_t (*)(hid_t);
  Hid() = default;
  Hid(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Hid() { close(); }
  Hid(Hid&& other) noexcept : id_(other.id_), closer_(other.closer_) {
    other.id_ = H5I_INVALID_HID;
  }
  Hid& operator=(Hid&& other) noexcept {
    if (this != &other) {
      close();
      id_ = other.id_;
      closer_ = other.closer_;
      other.id_ = H5I_INVALID_HID;
    }
    return *this;
  }
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Closes the handle; returns the close function's status (0 if nothing was open).
  herr_t close() {
    herr_t status = 0;
    if (id_ >= 0 && closer_ != nullptr) status = closer_(id_);
    id_ = H5I_INVALID_HID;
    return status;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

/// Switches off HDF5's printing of its error stack; our exceptions carry the message instead.
void silence_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t innermost_error(unsigned /*n*/, const H5E_error2_t* error, void* client) {
  auto* text = static_cast<std::string*>(client);
  *text = std::string(error->func_name != nullptr ? error->func_name : "?") + ": " +
          (error->desc != nullptr ? error->desc : "");
  return 0;
}

/// The innermost (most specific) entry of HDF5's current error stack, which is then cleared.
std::string hdf5_detail() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, innermost_error, &text);
  H5Eclear2(H5E_DEFAULT);
  return text.empty() ? std::string() : " (HDF5: " + text + ")";
}

[[noreturn]] void fail(const std::string& message) {
  throw std::runtime_error(message + hdf5_detail());
}

/// Variable-length UTF-8 string type (H3).
Hid vlen_utf8_type() {
  Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
  if (!type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0)
    fail("cannot create the variable-length UTF-8 string type");
  return type;
}

// ---- paths -------------------------------------------------------------------------------------

/// Splits "objects/ball" (a leading '/' is allowed) into its names; "" and "/" give no names
/// (the root) when allow_root. Throws on empty names ("a//b", "a/"), "." and "..".
std::vector<std::string> split_path(const std::string& path, bool allow_root,
                                    const std::string& where) {
  std::vector<std::string> names;
  std::size_t begin = (!path.empty() && path[0] == '/') ? 1 : 0;
  if (begin == path.size()) {
    if (allow_root) return names;
    throw std::runtime_error(where + ": group path '" + path + "' is empty (the root holds no " +
                             "series; use e.g. \"objects/ball\")");
  }
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find('/', begin), path.size());
    const std::string name = path.substr(begin, end - begin);
    if (name.empty() || name == "." || name == "..")
      throw std::runtime_error(where + ": group path '" + path +
                               "' is malformed (empty, '.' or '..' name)");
    names.push_back(name);
    begin = end + 1;
  }
  return names;
}

/// "/objects/ball" from {"objects", "ball"} (first `count` names); "/" for none.
std::string absolute_path(const std::vector<std::string>& names, std::size_t count) {
  std::string path;
  for (std::size_t i = 0; i < count; ++i) path += "/" + names[i];
  return path.empty() ? "/" : path;
}

// ---- attributes --------------------------------------------------------------------------------

/// Creates (replacing an existing one) the attribute `name` on `object` and writes `data`.
void write_attribute(hid_t object, const std::string& name, hid_t file_type, hid_t memory_type,
                     hid_t space, const void* data, const std::string& where) {
  const htri_t exists = H5Aexists(object, name.c_str());
  if (exists < 0) fail(where + ": cannot query attribute '" + name + "'");
  if (exists > 0 && H5Adelete(object, name.c_str()) < 0)
    fail(where + ": cannot replace attribute '" + name + "'");
  Hid attribute(H5Acreate2(object, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
  if (!attribute.valid()) fail(where + ": cannot create attribute '" + name + "'");
  if (H5Awrite(attribute.get(), memory_type, data) < 0)
    fail(where + ": cannot write attribute '" + name + "'");
  if (attribute.close() < 0) fail(where + ": cannot close attribute '" + name + "'");
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value,
                            const std::string& where) {
  const Hid type = vlen_utf8_type();
  const Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  const char* text = value.c_str();
  write_attribute(object, name, type.get(), type.get(), space.get(), &text, where);
}

void write_string_array_attribute(hid_t object, const std::string& name,
                                  const std::vector<std::string>& values,
                                  const std::string& where) {
  const Hid type = vlen_utf8_type();
  const hsize_t size = values.size();
  const Hid space(size == 0 ? H5Screate(H5S_NULL) : H5Screate_simple(1, &size, nullptr), H5Sclose);
  std::vector<const char*> texts;
  texts.reserve(values.size());
  for (const std::string& value : values) texts.push_back(value.c_str());
  write_attribute(object, name, type.get(), type.get(), space.get(), texts.data(), where);
}

[[noreturn]] void throw_moved_from() {
  throw std::runtime_error("H5Writer: used after it was moved from");
}

}  // namespace

// ---- writer state ------------------------------------------------------------------------------

struct H5Writer::Impl {
  /// One `data` dataset with its fixed-capacity row buffer.
  struct Series {
    std::string group_path;      ///< as given to add_series, for messages
    std::string dataset_path;    ///< absolute, "/objects/ball/data"
    Hid dataset;                 ///< open for the writer's lifetime
    int ncols = 0;               ///< columns, time included
    int capacity = 0;            ///< rows the buffer holds
    int buffered = 0;            ///< rows in the buffer, not yet in the dataset
    hsize_t file_rows = 0;       ///< rows written to the dataset
    std::vector<double> buffer;  ///< capacity x ncols, row-major
  };

  std::string path;
  Hid file;          // declared before the datasets: closed after them
  Hid group_create;  // group creation property list (link creation order)
  std::vector<Series> series;
  bool frozen = false;  // start_swmr() was called: no new objects or attributes
  bool swmr = false;    // SWMR write mode is active
  std::string swmr_error;

  std::string where() const { return "H5Writer '" + path + "'"; }
  std::string where(const Series& s) const { return where() + ": series '" + s.group_path + "'"; }

  void require_open(const char* call) const {
    if (!file.valid()) throw std::runtime_error(where() + ": " + call + " on a closed file");
  }
  void require_not_frozen(const char* call, const std::string& object) const {
    if (frozen)
      throw std::runtime_error(where() + ": " + call + " for '" + object +
                               "' after start_swmr() (HDF5 SWMR allows no new objects or " +
                               "attributes; add everything before start_swmr)");
  }

  /// Opens the group at names[0..count), creating missing groups with a default Description.
  Hid open_groups(const std::vector<std::string>& names, std::size_t count,
                  const std::string& given) {
    Hid current(H5Oopen(file.get(), "/", H5P_DEFAULT), H5Oclose);
    if (!current.valid()) fail(where() + ": cannot open the root group");
    for (std::size_t i = 0; i < count; ++i) {
      const std::string prefix = absolute_path(names, i + 1);
      const htri_t exists = H5Lexists(current.get(), names[i].c_str(), H5P_DEFAULT);
      if (exists < 0) fail(where() + ": cannot look up '" + prefix + "' of path '" + given + "'");
      Hid next;
      if (exists > 0) {
        next = Hid(H5Oopen(current.get(), names[i].c_str(), H5P_DEFAULT), H5Oclose);
        if (!next.valid()) fail(where() + ": cannot open '" + prefix + "' of path '" + given + "'");
        if (H5Iget_type(next.get()) != H5I_GROUP)
          throw std::runtime_error(where() + ": '" + prefix + "' of path '" + given +
                                   "' exists and is not a group");
      } else {
        next = Hid(H5Gcreate2(current.get(), names[i].c_str(), H5P_DEFAULT, group_create.get(),
                              H5P_DEFAULT),
                   H5Oclose);
        if (!next.valid()) fail(where() + ": cannot create group '" + prefix + "'");
        write_string_attribute(next.get(), "Description", "group " + prefix,
                               where() + ": group '" + prefix + "'");
      }
      current = std::move(next);
    }
    return current;
  }

  /// Opens the object (group or dataset) `object_path` for an attribute; a missing last name
  /// is created as a group.
  Hid open_object(const std::string& object_path) {
    const std::vector<std::string> names = split_path(object_path, true, where());
    if (names.empty()) return open_groups(names, 0, object_path);
    Hid parent = open_groups(names, names.size() - 1, object_path);
    const htri_t exists = H5Lexists(parent.get(), names.back().c_str(), H5P_DEFAULT);
    if (exists < 0) fail(where() + ": cannot look up '" + object_path + "'");
    if (exists == 0) return open_groups(names, names.size(), object_path);
    Hid object(H5Oopen(parent.get(), names.back().c_str(), H5P_DEFAULT), H5Oclose);
    if (!object.valid()) fail(where() + ": cannot open '" + object_path + "'");
    return object;
  }

  [[noreturn]] void throw_bad_series(int id) const {
    if (!file.valid()) throw std::runtime_error(where() + ": append on a closed file");
    throw std::runtime_error(where() + ": unknown series id " + std::to_string(id) + " (" +
                             std::to_string(series.size()) + " series added)");
  }

  [[noreturn]] void throw_row_length(const Series& s, int given, bool time_apart) const {
    throw std::runtime_error(
        where(s) + ": row has " + std::to_string(given) +
        (time_apart ? " values besides time, expected " + std::to_string(s.ncols - 1)
                    : " values, expected " + std::to_string(s.ncols) + " (time first)"));
  }

  /// Writes the buffered rows of `s` to its dataset: (H2) extend, select, write.
  void write_buffer(Series& s) {
    if (s.buffered == 0) return;
    const hsize_t count[2] = {static_cast<hsize_t>(s.buffered), static_cast<hsize_t>(s.ncols)};
    const hsize_t start[2] = {s.file_rows, 0};
    const hsize_t extent[2] = {s.file_rows + count[0], count[1]};
    if (H5Dset_extent(s.dataset.get(), extent) < 0)
      fail(where(s) + ": cannot extend 'data' to " + std::to_string(extent[0]) + " rows");
    const Hid file_space(H5Dget_space(s.dataset.get()), H5Sclose);
    const Hid memory_space(H5Screate_simple(2, count, nullptr), H5Sclose);
    if (!file_space.valid() || !memory_space.valid() ||
        H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) < 0 ||
        H5Dwrite(s.dataset.get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                 H5P_DEFAULT, s.buffer.data()) < 0)
      fail(where(s) + ": cannot write rows " + std::to_string(start[0]) + ".." +
           std::to_string(extent[0] - 1) + " of 'data'");
    s.file_rows = extent[0];
    s.buffered = 0;
  }
};

// ---- H5Writer ----------------------------------------------------------------------------------

H5Writer::H5Writer(const std::string& path) : impl_(std::make_unique<Impl>()) {
  silence_hdf5();
  Impl& w = *impl_;
  w.path = path;
  // Latest format (superblock v3) is what SWMR needs; creation order keeps the model's order.
  const Hid access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  const Hid create(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  w.group_create = Hid(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  const unsigned order = H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED;
  // Memory bounded independently of the rows written (issue 7):
  // - no raw-data chunk cache: the row buffers are the cache, a full buffer is written straight
  //   to the file. It is set on the file, not per dataset, because H5Fstart_swmr_write reopens
  //   every dataset with the default access list, which takes the file's setting: a dataset's
  //   own H5Pset_chunk_cache is lost there, and HDF5's default cache (1 MiB per dataset) kept
  //   every chunk written until it was full, about 1 MiB per series;
  // - the metadata cache (object headers, the chunk index blocks) may not grow past kMdcMax.
  H5AC_cache_config_t mdc;
  mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  if (!access.valid() || !create.valid() || !w.group_create.valid() ||
      H5Pset_libver_bounds(access.get(), H5F_LIBVER_LATEST, H5F_LIBVER_LATEST) < 0 ||
      H5Pset_cache(access.get(), 0, kChunkCacheSlots, 0, 1.0) < 0 ||
      H5Pget_mdc_config(access.get(), &mdc) < 0 ||
      H5Pset_link_creation_order(create.get(), order) < 0 ||
      H5Pset_link_creation_order(w.group_create.get(), order) < 0 ||
      H5Pset_obj_track_times(create.get(), false) < 0 ||  // (H5) the root group, no timestamps
      H5Pset_obj_track_times(w.group_create.get(), false) < 0)
    fail(w.where() + ": cannot set up the file property lists");
  mdc.max_size = std::min(mdc.max_size, kMdcMax);
  mdc.initial_size = std::min(mdc.initial_size, mdc.max_size);
  mdc.min_size = std::min(mdc.min_size, mdc.initial_size);
  if (H5Pset_mdc_config(access.get(), &mdc) < 0)
    fail(w.where() + ": cannot set up the metadata cache");
  w.file = Hid(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, create.get(), access.get()), H5Fclose);
  if (!w.file.valid()) fail(w.where() + ": cannot create the file");
  const Hid root = w.open_groups({}, 0, "/");
  write_string_attribute(root.get(), "Description",
                         "rubsim time-history output (h5plotserie layout, docs/hdf5-layout.md)",
                         w.where() + ": root group");
  // Provenance of every file rubsim writes: its version (CMakeLists.txt project()) and the commit
  // it was built from, the only attributes that differ between builds of one source tree.
  write_string_attribute(root.get(), "rubsim version", kVersion, w.where() + ": root group");
  write_string_attribute(root.get(), "rubsim commit", kGitCommit, w.where() + ": root group");
}

H5Writer::~H5Writer() {
  if (!impl_) return;
  try {
    close();
  } catch (...) {  // NOLINT(bugprone-empty-catch): a destructor must not throw
  }
}

H5Writer::H5Writer(H5Writer&& other) noexcept = default;

H5Writer& H5Writer::operator=(H5Writer&& other) noexcept {
  if (this != &other) {
    if (impl_) {
      try {
        close();
      } catch (...) {  // NOLINT(bugprone-empty-catch): the old file is given up
      }
    }
    impl_ = std::move(other.impl_);
  }
  return *this;
}

void H5Writer::create_group(const std::string& group_path, const std::string& description) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("create_group");
  w.require_not_frozen("create_group", group_path);
  const std::vector<std::string> names = split_path(group_path, true, w.where());
  const Hid group = w.open_groups(names, names.size(), group_path);
  write_string_attribute(group.get(), "Description", description,
                         w.where() + ": group '" + group_path + "'");
}

int H5Writer::add_series(const std::string& group_path, const std::string& description,
                         const std::vector<std::string>& column_labels, int buffer_rows) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("add_series");
  w.require_not_frozen("add_series", group_path);
  const std::string where = w.where() + ": series '" + group_path + "'";
  const std::vector<std::string> names = split_path(group_path, false, where);
  if (column_labels.empty() || column_labels[0] != "time")
    throw std::runtime_error(
        where + ": the first column label must be \"time\", got " +
        (column_labels.empty() ? std::string("no labels") : "\"" + column_labels[0] + "\""));
  if (buffer_rows < 1)
    throw std::runtime_error(where + ": buffer_rows must be >= 1, got " +
                             std::to_string(buffer_rows));
  if (column_labels.size() > (1u << 20))
    throw std::runtime_error(where + ": " + std::to_string(column_labels.size()) +
                             " columns is more than the 2^20 supported");
  const int ncols = static_cast<int>(column_labels.size());

  const Hid group = w.open_groups(names, names.size(), group_path);
  const htri_t exists = H5Lexists(group.get(), "data", H5P_DEFAULT);
  if (exists < 0) fail(where + ": cannot look up 'data'");
  if (exists > 0) throw std::runtime_error(where + ": the group already holds a 'data' series");
  write_string_attribute(group.get(), "Description", description, where);

  // (H2): [0, ncols] growing to [unlimited, ncols]; chunks follow the buffer, <= 1 MiB each.
  const std::size_t row_bytes = sizeof(double) * static_cast<std::size_t>(ncols);
  const hsize_t chunk_rows = static_cast<hsize_t>(
      std::max<std::size_t>(1, std::min<std::size_t>(buffer_rows, (1u << 20) / row_bytes)));
  const hsize_t dims[2] = {0, static_cast<hsize_t>(ncols)};
  const hsize_t max_dims[2] = {H5S_UNLIMITED, static_cast<hsize_t>(ncols)};
  const hsize_t chunk[2] = {chunk_rows, static_cast<hsize_t>(ncols)};
  const Hid space(H5Screate_simple(2, dims, max_dims), H5Sclose);
  const Hid create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!space.valid() || !create.valid() || H5Pset_chunk(create.get(), 2, chunk) < 0 ||
      H5Pset_obj_track_times(create.get(), false) < 0)  // (H5) no timestamps
    fail(where + ": cannot set up the dataset property lists");

  Impl::Series s;
  s.group_path = group_path;
  s.dataset_path = absolute_path(names, names.size()) + "/data";
  s.dataset = Hid(H5Dcreate2(group.get(), "data", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                             create.get(), H5P_DEFAULT),  // chunk cache: the file's (none)
                  H5Dclose);
  if (!s.dataset.valid()) fail(where + ": cannot create dataset 'data'");
  write_string_array_attribute(s.dataset.get(), "Column Label", column_labels, where);  // (H3)
  write_string_attribute(s.dataset.get(), "Description", description, where);           // (H4)
  s.ncols = ncols;
  s.capacity = buffer_rows;
  s.buffer.assign(static_cast<std::size_t>(buffer_rows) * static_cast<std::size_t>(ncols), 0.0);
  w.series.push_back(std::move(s));
  return static_cast<int>(w.series.size()) - 1;
}

void H5Writer::write_column(const std::string& dataset_path, const std::vector<double>& values) {
  impl_write_column(dataset_path, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, values.size(), values.data());
}

void H5Writer::write_column(const std::string& dataset_path,
                            const std::vector<std::int64_t>& values) {
  impl_write_column(dataset_path, H5T_STD_I64LE, H5T_NATIVE_INT64, values.size(), values.data());
}

void H5Writer::write_column(const std::string& dataset_path,
                            const std::vector<std::string>& values) {
  std::vector<const char*> texts;
  texts.reserve(values.size());
  for (const std::string& value : values) texts.push_back(value.c_str());
  const Hid type = vlen_utf8_type();
  impl_write_column(dataset_path, type.get(), type.get(), values.size(), texts.data());
}

void H5Writer::impl_write_column(const std::string& dataset_path, hid_t file_type,
                                 hid_t memory_type, std::size_t count, const void* data) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("write_column");
  w.require_not_frozen("write_column", dataset_path);
  const std::string where = w.where() + ": column '" + dataset_path + "'";
  const std::vector<std::string> names = split_path(dataset_path, false, where);
  const Hid parent = w.open_groups(names, names.size() - 1, dataset_path);
  const hsize_t size = count;
  const Hid space(H5Screate_simple(1, &size, nullptr), H5Sclose);
  const Hid create(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (!space.valid() || !create.valid() || H5Pset_obj_track_times(create.get(), false) < 0)
    fail(where + ": cannot set up the dataset property lists");
  const Hid dataset(H5Dcreate2(parent.get(), names.back().c_str(), file_type, space.get(),
                               H5P_DEFAULT, create.get(), H5P_DEFAULT),
                    H5Dclose);
  if (!dataset.valid()) fail(where + ": cannot create the dataset (does it exist already?)");
  if (count > 0 && H5Dwrite(dataset.get(), memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(where + ": cannot write " + std::to_string(count) + " values");
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             const std::string& value) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("set_attribute");
  w.require_not_frozen("set_attribute", object_path + "@" + name);
  const Hid object = w.open_object(object_path);
  write_string_attribute(object.get(), name, value, w.where() + ": '" + object_path + "'");
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             const char* value) {
  set_attribute(object_path, name, std::string(value != nullptr ? value : ""));
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             double value) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("set_attribute");
  w.require_not_frozen("set_attribute", object_path + "@" + name);
  const Hid object = w.open_object(object_path);
  const Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attribute(object.get(), name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, space.get(), &value,
                  w.where() + ": '" + object_path + "'");
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name,
                             std::int64_t value) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("set_attribute");
  w.require_not_frozen("set_attribute", object_path + "@" + name);
  const Hid object = w.open_object(object_path);
  const Hid space(H5Screate(H5S_SCALAR), H5Sclose);
  write_attribute(object.get(), name, H5T_STD_I64LE, H5T_NATIVE_INT64, space.get(), &value,
                  w.where() + ": '" + object_path + "'");
}

void H5Writer::set_attribute(const std::string& object_path, const std::string& name, int value) {
  set_attribute(object_path, name, static_cast<std::int64_t>(value));
}

void H5Writer::set_string_array_attribute(const std::string& object_path, const std::string& name,
                                          const std::vector<std::string>& values) {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("set_string_array_attribute");
  w.require_not_frozen("set_string_array_attribute", object_path + "@" + name);
  const Hid object = w.open_object(object_path);
  write_string_array_attribute(object.get(), name, values, w.where() + ": '" + object_path + "'");
}

bool H5Writer::start_swmr() {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("start_swmr");
  if (w.frozen) return w.swmr;
  w.frozen = true;
  if (H5Fstart_swmr_write(w.file.get()) >= 0) {
    w.swmr = true;
    return true;
  }
  w.swmr_error = "H5Fstart_swmr_write failed" + hdf5_detail();
  // A failed start may have closed the datasets it meant to reopen: reopen those by path.
  for (Impl::Series& s : w.series) {
    if (H5Iis_valid(s.dataset.get()) > 0) continue;
    s.dataset = Hid(H5Dopen2(w.file.get(), s.dataset_path.c_str(), H5P_DEFAULT), H5Dclose);
    if (!s.dataset.valid())
      fail(w.where(s) + ": cannot reopen 'data' after SWMR failed to start (" + w.swmr_error + ")");
  }
  return false;
}

bool H5Writer::swmr_active() const { return impl_ && impl_->swmr; }

const std::string& H5Writer::swmr_error() const {
  if (!impl_) throw_moved_from();
  return impl_->swmr_error;
}

// The hot path: a bounds check, one copy into the preallocated buffer, no allocation.
void H5Writer::append(int series, const double* row, int n) {
  Impl* w = impl_.get();
  if (w == nullptr) throw_moved_from();
  if (!w->file.valid() || series < 0 || series >= static_cast<int>(w->series.size()))
    w->throw_bad_series(series);
  Impl::Series& s = w->series[static_cast<std::size_t>(series)];
  if (n != s.ncols) w->throw_row_length(s, n, false);
  if (s.buffered == s.capacity) w->write_buffer(s);  // an earlier write failed: retry first
  std::memcpy(&s.buffer[static_cast<std::size_t>(s.buffered) * static_cast<std::size_t>(s.ncols)],
              row, sizeof(double) * static_cast<std::size_t>(n));
  if (++s.buffered == s.capacity) w->write_buffer(s);
}

void H5Writer::append(int series, double t, const double* values, int n) {
  Impl* w = impl_.get();
  if (w == nullptr) throw_moved_from();
  if (!w->file.valid() || series < 0 || series >= static_cast<int>(w->series.size()))
    w->throw_bad_series(series);
  Impl::Series& s = w->series[static_cast<std::size_t>(series)];
  if (n != s.ncols - 1) w->throw_row_length(s, n, true);
  if (s.buffered == s.capacity) w->write_buffer(s);
  double* row = &s.buffer[static_cast<std::size_t>(s.buffered) * static_cast<std::size_t>(s.ncols)];
  row[0] = t;
  if (n > 0) std::memcpy(row + 1, values, sizeof(double) * static_cast<std::size_t>(n));
  if (++s.buffered == s.capacity) w->write_buffer(s);
}

void H5Writer::append(int series, double t, const Eigen::Ref<const Eigen::VectorXd>& values) {
  append(series, t, values.data(), static_cast<int>(values.size()));
}

void H5Writer::flush() {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  w.require_open("flush");
  // Every series gets its chance even if one fails; the first error is reported.
  std::string first_error;
  for (Impl::Series& s : w.series) {
    try {
      w.write_buffer(s);
    } catch (const std::runtime_error& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  if (H5Fflush(w.file.get(), H5F_SCOPE_GLOBAL) < 0 && first_error.empty())
    first_error = w.where() + ": H5Fflush failed" + hdf5_detail();
  if (!first_error.empty()) throw std::runtime_error(first_error);
}

void H5Writer::close() {
  if (!impl_) throw_moved_from();
  Impl& w = *impl_;
  if (!w.file.valid()) return;
  std::string first_error;
  try {
    flush();
  } catch (const std::runtime_error& e) {
    first_error = e.what();
  }
  for (Impl::Series& s : w.series)
    if (s.dataset.close() < 0 && first_error.empty())
      first_error = w.where(s) + ": cannot close 'data'" + hdf5_detail();
  w.group_create.close();
  if (w.file.close() < 0 && first_error.empty())
    first_error = w.where() + ": cannot close the file" + hdf5_detail();
  w.swmr = false;
  if (!first_error.empty()) throw std::runtime_error(first_error);
}

bool H5Writer::is_open() const { return impl_ && impl_->file.valid(); }

int H5Writer::columns(int series) const {
  if (!impl_) throw_moved_from();
  if (series < 0 || series >= static_cast<int>(impl_->series.size()))
    impl_->throw_bad_series(series);
  return impl_->series[static_cast<std::size_t>(series)].ncols;
}

std::int64_t H5Writer::rows(int series) const {
  if (!impl_) throw_moved_from();
  if (series < 0 || series >= static_cast<int>(impl_->series.size()))
    impl_->throw_bad_series(series);
  const Impl::Series& s = impl_->series[static_cast<std::size_t>(series)];
  return static_cast<std::int64_t>(s.file_rows) + s.buffered;
}

int H5Writer::series_count() const {
  if (!impl_) throw_moved_from();
  return static_cast<int>(impl_->series.size());
}

const std::string& H5Writer::path() const {
  if (!impl_) throw_moved_from();
  return impl_->path;
}

bool h5_library_thread_safe() {
  hbool_t safe = 0;
  if (H5is_library_threadsafe(&safe) < 0) return false;
  return safe != 0;
}

// ---- reading back ------------------------------------------------------------------------------

namespace {

/// Opens `path` read-only, with SWMR read access if the file allows it.
Hid open_for_reading(const std::string& path) {
  silence_hdf5();
  Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, H5P_DEFAULT), H5Fclose);
  if (file.valid()) return file;
  H5Eclear2(H5E_DEFAULT);
  file = Hid(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail("cannot open HDF5 file '" + path + "' for reading");
  return file;
}

std::string object_name(const std::string& object_path, const std::string& where) {
  const std::vector<std::string> names = split_path(object_path, true, where);
  return absolute_path(names, names.size());
}

Hid open_attribute(hid_t file, const std::string& path, const std::string& object_path,
                   const std::string& name) {
  const std::string object = object_name(object_path, "'" + path + "'");
  Hid attribute(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose);
  if (!attribute.valid())
    fail("'" + path + "': no attribute '" + name + "' on '" + object_path + "'");
  return attribute;
}

/// All strings of a string attribute (variable- or fixed-length).
std::vector<std::string> read_strings(const std::string& path, const std::string& object_path,
                                      const std::string& name) {
  const Hid file = open_for_reading(path);
  const Hid attribute = open_attribute(file.get(), path, object_path, name);
  const std::string where = "'" + path + "': attribute '" + name + "' of '" + object_path + "'";
  const Hid type(H5Aget_type(attribute.get()), H5Tclose);
  const Hid space(H5Aget_space(attribute.get()), H5Sclose);
  if (!type.valid() || !space.valid()) fail(where + ": cannot read its type");
  if (H5Tget_class(type.get()) != H5T_STRING)
    throw std::runtime_error(where + " is not a string attribute");
  const hssize_t count = H5Sget_simple_extent_npoints(space.get());
  if (count < 0) fail(where + ": cannot read its size");
  std::vector<std::string> values;
  if (count == 0) return values;
  values.reserve(static_cast<std::size_t>(count));
  if (H5Tis_variable_str(type.get()) > 0) {
    Hid memory(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(memory.get(), H5T_VARIABLE);
    H5Tset_cset(memory.get(), H5Tget_cset(type.get()));
    std::vector<char*> texts(static_cast<std::size_t>(count), nullptr);
    if (H5Aread(attribute.get(), memory.get(), texts.data()) < 0) fail(where + ": cannot read");
    for (char* text : texts) values.emplace_back(text != nullptr ? text : "");
#if H5_VERSION_GE(1, 12, 0)
    H5Treclaim(memory.get(), space.get(), H5P_DEFAULT, texts.data());
#else
    H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, texts.data());
#endif
  } else {
    const std::size_t size = H5Tget_size(type.get());
    std::vector<char> buffer(size * static_cast<std::size_t>(count), '\0');
    if (H5Aread(attribute.get(), type.get(), buffer.data()) < 0) fail(where + ": cannot read");
    for (hssize_t i = 0; i < count; ++i) {
      const char* text = buffer.data() + static_cast<std::size_t>(i) * size;
      values.emplace_back(text,
                          static_cast<std::size_t>(std::find(text, text + size, '\0') - text));
    }
  }
  return values;
}

}  // namespace

Eigen::MatrixXd read_series(const std::string& path, const std::string& group_path) {
  const Hid file = open_for_reading(path);
  const std::string where = "'" + path + "': series '" + group_path + "'";
  const std::string name = object_name(group_path, where) + "/data";
  const Hid dataset(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!dataset.valid()) fail(where + ": no dataset '" + name + "'");
  const Hid space(H5Dget_space(dataset.get()), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 2 ||
      H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
    fail(where + ": 'data' is not a 2-D dataset");
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> values(
      static_cast<Eigen::Index>(dims[0]), static_cast<Eigen::Index>(dims[1]));
  if (values.size() > 0 &&
      H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail(where + ": cannot read " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
         " values of 'data'");
  return values;
}

std::vector<std::string> read_column_labels(const std::string& path,
                                            const std::string& group_path) {
  return read_strings(path, object_name(group_path, "'" + path + "'") + "/data", "Column Label");
}

std::string read_string_attribute(const std::string& path, const std::string& object_path,
                                  const std::string& name) {
  std::vector<std::string> values = read_strings(path, object_path, name);
  if (values.size() != 1)
    throw std::runtime_error("'" + path + "': attribute '" + name + "' of '" + object_path +
                             "' holds " + std::to_string(values.size()) + " strings, expected one");
  return values[0];
}

std::vector<std::string> read_string_array_attribute(const std::string& path,
                                                     const std::string& object_path,
                                                     const std::string& name) {
  return read_strings(path, object_path, name);
}

namespace {
/// Reads a scalar numeric attribute converted to `memory_type`.
void read_number(const std::string& path, const std::string& object_path, const std::string& name,
                 hid_t memory_type, bool integer_only, void* value) {
  const Hid file = open_for_reading(path);
  const Hid attribute = open_attribute(file.get(), path, object_path, name);
  const std::string where = "'" + path + "': attribute '" + name + "' of '" + object_path + "'";
  const Hid type(H5Aget_type(attribute.get()), H5Tclose);
  const Hid space(H5Aget_space(attribute.get()), H5Sclose);
  if (!type.valid() || !space.valid()) fail(where + ": cannot read its type");
  const H5T_class_t type_class = H5Tget_class(type.get());
  if (type_class != H5T_INTEGER && (integer_only || type_class != H5T_FLOAT))
    throw std::runtime_error(where + " is not " + (integer_only ? "an integer" : "a number"));
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw std::runtime_error(where + " is not a scalar");
  if (H5Aread(attribute.get(), memory_type, value) < 0) fail(where + ": cannot read");
}
}  // namespace

double read_double_attribute(const std::string& path, const std::string& object_path,
                             const std::string& name) {
  double value = 0.0;
  read_number(path, object_path, name, H5T_NATIVE_DOUBLE, false, &value);
  return value;
}

std::int64_t read_int_attribute(const std::string& path, const std::string& object_path,
                                const std::string& name) {
  std::int64_t value = 0;
  read_number(path, object_path, name, H5T_NATIVE_INT64, true, &value);
  return value;
}

}  // namespace rubsim
