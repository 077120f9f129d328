// fclib HDF5 reader and writer, equations (F1)-(F4) of fclib_io.h, with the HDF5 C API.
#include "contacts/fclib_io.h"

#include <hdf5.h>

#include <Eigen/SparseLU>
#include <fstream>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace rubsim {

namespace {

/// Owns one HDF5 identifier and closes it with its close function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, -1)), close_(other.close_) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle& operator=(Handle&&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("fclib file " + path + ": " + what);
}

/// True if every component of the absolute link path `name` exists (H5Lexists needs the parents).
bool exists(hid_t file, const std::string& name) {
  std::size_t pos = 1;
  while (true) {
    const std::size_t next = name.find('/', pos);
    const std::string part = name.substr(0, next);
    if (H5Lexists(file, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (next == std::string::npos) return true;
    pos = next + 1;
  }
}

Handle open_file(const std::string& path) {
  if (!std::ifstream(path).good()) fail(path, "cannot be opened");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail(path, "is not an HDF5 file");
  return file;
}

/// Number of elements of dataset `name`.
hsize_t dataset_size(hid_t file, const std::string& path, const std::string& name) {
  if (!exists(file, name)) fail(path, "dataset " + name + " is missing");
  Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle space(H5Dget_space(dataset.get()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n < 0) fail(path, "dataset " + name + " has no size");
  return static_cast<hsize_t>(n);
}

/// Reads all of dataset `name`, converted to the memory type of T (int or double).
template <typename T>
std::vector<T> read_array(hid_t file, const std::string& path, const std::string& name) {
  std::vector<T> values(dataset_size(file, path, name));
  if (values.empty()) return values;
  Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  const hid_t type = std::is_same<T, int>::value ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE;
  if (H5Dread(dataset.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    fail(path, "dataset " + name + " cannot be read");
  }
  return values;
}

int read_int(hid_t file, const std::string& path, const std::string& name) {
  const std::vector<int> values = read_array<int>(file, path, name);
  if (values.empty()) fail(path, "dataset " + name + " is empty");
  return values[0];
}

Eigen::VectorXd read_vector(hid_t file, const std::string& path, const std::string& name) {
  const std::vector<double> values = read_array<double>(file, path, name);
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

std::string read_string(hid_t file, const std::string& name) {
  if (!exists(file, name)) return {};
  Handle dataset(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  Handle type(H5Dget_type(dataset.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) return {};
  std::string text(H5Tget_size(type.get()), '\0');
  Handle memtype(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(memtype.get(), text.size());
  if (H5Dread(dataset.get(), memtype.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &text[0]) < 0) return {};
  return text.substr(0, text.find('\0'));
}

/// Reads the matrix group `group` ({m, n, nz, nzmax, p, i, x}) with the storage rules of the
/// header.
Eigen::SparseMatrix<double> read_matrix(hid_t file, const std::string& path,
                                        const std::string& group) {
  const int m = read_int(file, path, group + "/m");
  const int n = read_int(file, path, group + "/n");
  const int nz = read_int(file, path, group + "/nz");
  if (m < 0 || n < 0)
    fail(path, group + ": negative size " + std::to_string(m) + " x " + std::to_string(n));
  const std::vector<int> p = read_array<int>(file, path, group + "/p");
  const std::vector<int> idx = read_array<int>(file, path, group + "/i");
  const std::vector<double> x = read_array<double>(file, path, group + "/x");
  std::vector<Eigen::Triplet<double>> triplets;
  auto add = [&](long long row, long long col, double value) {
    if (row < 0 || row >= m || col < 0 || col >= n) {
      fail(path, group + ": entry (" + std::to_string(row) + ", " + std::to_string(col) +
                     ") outside " + std::to_string(m) + " x " + std::to_string(n));
    }
    triplets.emplace_back(static_cast<int>(row), static_cast<int>(col), value);
  };
  if (nz == -1 || nz == -2) {
    const int outer = nz == -1 ? n : m;
    if (static_cast<int>(p.size()) < outer + 1) {
      fail(path, group + "/p: needs " + std::to_string(outer + 1) + " pointers, has " +
                     std::to_string(p.size()));
    }
    const long long count = p[outer];
    if (p[0] != 0 || count < 0 || count > static_cast<long long>(idx.size()) ||
        count > static_cast<long long>(x.size())) {
      fail(path, group + ": pointers p[0] = " + std::to_string(p[0]) + ", p[" +
                     std::to_string(outer) + "] = " + std::to_string(count) +
                     " do not fit i and x of " + std::to_string(idx.size()) + " entries");
    }
    triplets.reserve(static_cast<std::size_t>(count));
    for (int k = 0; k < outer; ++k) {
      if (p[k + 1] < p[k]) fail(path, group + "/p: pointers decrease at " + std::to_string(k));
      for (int e = p[k]; e < p[k + 1]; ++e) {
        if (nz == -1) {
          add(idx[e], k, x[e]);
        } else {
          add(k, idx[e], x[e]);
        }
      }
    }
  } else if (nz >= 0) {
    if (static_cast<std::size_t>(nz) > p.size() || static_cast<std::size_t>(nz) > idx.size() ||
        static_cast<std::size_t>(nz) > x.size()) {
      fail(path, group + ": nz = " + std::to_string(nz) + " triplets, but p, i, x hold " +
                     std::to_string(p.size()) + ", " + std::to_string(idx.size()) + ", " +
                     std::to_string(x.size()));
    }
    triplets.reserve(static_cast<std::size_t>(nz));
    for (int e = 0; e < nz; ++e) add(idx[e], p[e], x[e]);  // p: column, i: row
  } else {
    fail(path, group + "/nz: unknown storage code " + std::to_string(nz));
  }
  Eigen::SparseMatrix<double> A(m, n);
  A.setFromTriplets(triplets.begin(), triplets.end());
  return A;
}

// ---- writing ---------------------------------------------------------------------------------

Handle create_group(hid_t parent, const std::string& path, const char* name) {
  Handle group(H5Gcreate2(parent, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!group.valid()) fail(path, std::string("cannot create group ") + name);
  return group;
}

template <typename T>
void write_array(hid_t parent, const std::string& path, const char* name, const T* data,
                 std::size_t count) {
  const bool is_int = std::is_same<T, int>::value;
  const hsize_t dims[1] = {static_cast<hsize_t>(count)};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  Handle dataset(H5Dcreate2(parent, name, is_int ? H5T_STD_I32LE : H5T_IEEE_F64LE, space.get(),
                            H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 H5Dclose);
  if (!dataset.valid()) fail(path, std::string("cannot create dataset ") + name);
  if (count > 0 && H5Dwrite(dataset.get(), is_int ? H5T_NATIVE_INT : H5T_NATIVE_DOUBLE, H5S_ALL,
                            H5S_ALL, H5P_DEFAULT, data) < 0) {
    fail(path, std::string("cannot write dataset ") + name);
  }
}

void write_int(hid_t parent, const std::string& path, const char* name, int value) {
  write_array(parent, path, name, &value, 1);
}

void write_string(hid_t parent, const std::string& path, const char* name,
                  const std::string& text) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), text.size() + 1);
  H5Tset_strpad(type.get(), H5T_STR_NULLTERM);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle dataset(
      H5Dcreate2(parent, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (!dataset.valid() ||
      H5Dwrite(dataset.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, text.c_str()) < 0) {
    fail(path, std::string("cannot write string ") + name);
  }
}

}  // namespace

FclibForm fclib_form(const std::string& path) {
  const Handle file = open_file(path);
  if (exists(file.get(), "/fclib_local")) return FclibForm::kLocal;
  if (exists(file.get(), "/fclib_global")) return FclibForm::kGlobal;
  fail(path, "holds neither /fclib_local nor /fclib_global");
}

FclibLocal read_fclib_local(const std::string& path) {
  const Handle file = open_file(path);
  const hid_t f = file.get();
  if (!exists(f, "/fclib_local")) fail(path, "has no group /fclib_local");
  FclibLocal local;
  local.W = read_matrix(f, path, "/fclib_local/W");
  local.q = read_vector(f, path, "/fclib_local/vectors/q");
  local.mu = read_vector(f, path, "/fclib_local/vectors/mu");
  local.spacedim = read_int(f, path, "/fclib_local/spacedim");
  local.title = read_string(f, "/fclib_local/info/title");
  if (exists(f, "/rubsim/blocks")) {
    const std::vector<int> kind = read_array<int>(f, path, "/rubsim/blocks/kind");
    const std::vector<int> offset = read_array<int>(f, path, "/rubsim/blocks/offset");
    const std::vector<int> size = read_array<int>(f, path, "/rubsim/blocks/size");
    const std::vector<int> active = read_array<int>(f, path, "/rubsim/blocks/active");
    const std::size_t count = kind.size();
    if (offset.size() != count || size.size() != count || active.size() != count ||
        static_cast<std::size_t>(local.mu.size()) != count) {
      fail(path, "/rubsim/blocks: kind, offset, size, active and mu differ in length");
    }
    for (std::size_t a = 0; a < count; ++a) {
      if (kind[a] < 0 || kind[a] > static_cast<int>(BlockKind::kFriction3D)) {
        fail(path, "/rubsim/blocks/kind: unknown kind " + std::to_string(kind[a]) + " of block " +
                       std::to_string(a));
      }
      ContactBlock block;
      block.kind = static_cast<BlockKind>(kind[a]);
      block.offset = offset[a];
      block.size = size[a];
      block.mu = local.mu[static_cast<Eigen::Index>(a)];
      block.active = active[a] != 0;
      local.blocks.push_back(block);
    }
  }
  return local;
}

FclibGlobal read_fclib_global(const std::string& path) {
  const Handle file = open_file(path);
  const hid_t f = file.get();
  if (!exists(f, "/fclib_global")) fail(path, "has no group /fclib_global");
  FclibGlobal global;
  global.M = read_matrix(f, path, "/fclib_global/M");
  global.H = read_matrix(f, path, "/fclib_global/H");
  global.f = read_vector(f, path, "/fclib_global/vectors/f");
  global.w = read_vector(f, path, "/fclib_global/vectors/w");
  global.mu = read_vector(f, path, "/fclib_global/vectors/mu");
  global.spacedim = read_int(f, path, "/fclib_global/spacedim");
  if (global.M.rows() != global.M.cols() || global.H.rows() != global.M.rows() ||
      global.f.size() != global.M.rows() || global.w.size() != global.H.cols()) {
    fail(path, "sizes do not fit: M " + std::to_string(global.M.rows()) + " x " +
                   std::to_string(global.M.cols()) + ", H " + std::to_string(global.H.rows()) +
                   " x " + std::to_string(global.H.cols()) + ", f " +
                   std::to_string(global.f.size()) + ", w " + std::to_string(global.w.size()));
  }
  return global;
}

// (F3)
FclibLocal condense(const FclibGlobal& global) {
  if (global.M.rows() != global.M.cols() || global.H.rows() != global.M.rows() ||
      global.f.size() != global.M.rows() || global.w.size() != global.H.cols()) {
    throw std::runtime_error("condense: sizes of M, H, f, w do not fit");
  }
  Eigen::SparseMatrix<double> M = global.M;
  M.makeCompressed();
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> lu;
  lu.compute(M);
  if (lu.info() != Eigen::Success) {
    throw std::runtime_error("condense: the LU factorisation of M (" + std::to_string(M.rows()) +
                             " x " + std::to_string(M.cols()) +
                             ") failed: " + lu.lastErrorMessage());
  }
  const Eigen::SparseMatrix<double> Minv_H = lu.solve(global.H);
  const Eigen::VectorXd Minv_f = lu.solve(global.f);
  FclibLocal local;
  local.W = (global.H.transpose() * Minv_H).pruned();
  local.q = global.H.transpose() * Minv_f + global.w;
  local.mu = global.mu;
  local.spacedim = global.spacedim;
  return local;
}

// (F4)
ContactProblem to_contact_problem(const FclibLocal& local) {
  const Eigen::Index n = local.q.size();
  if (local.W.rows() != n || local.W.cols() != n) {
    throw std::invalid_argument("fclib problem: W is " + std::to_string(local.W.rows()) + " x " +
                                std::to_string(local.W.cols()) + " but q has " + std::to_string(n) +
                                " rows");
  }
  ContactProblem problem;
  problem.G = local.W;
  problem.G.makeCompressed();
  problem.b = local.q;
  if (!local.blocks.empty()) {
    problem.blocks = local.blocks;
  } else {
    if (local.spacedim != 2 && local.spacedim != 3) {
      throw std::invalid_argument("fclib problem: spacedim must be 2 or 3, got " +
                                  std::to_string(local.spacedim));
    }
    const Eigen::Index contacts = n / local.spacedim;
    if (contacts * local.spacedim != n || local.mu.size() != contacts) {
      throw std::invalid_argument("fclib problem: " + std::to_string(n) + " rows and " +
                                  std::to_string(local.mu.size()) +
                                  " friction coefficients do not make contacts of " +
                                  std::to_string(local.spacedim) + " rows");
    }
    problem.blocks.resize(static_cast<std::size_t>(contacts));
    for (Eigen::Index a = 0; a < contacts; ++a) {
      ContactBlock& block = problem.blocks[static_cast<std::size_t>(a)];
      block.kind = local.spacedim == 3 ? BlockKind::kFriction3D : BlockKind::kFriction2D;
      block.offset = static_cast<int>(a * local.spacedim);
      block.size = local.spacedim;
      block.mu = local.mu[a];
    }
  }
  validate_layout(problem);
  return problem;
}

ContactProblem read_fclib_problem(const std::string& path) {
  if (fclib_form(path) == FclibForm::kLocal) return to_contact_problem(read_fclib_local(path));
  return to_contact_problem(condense(read_fclib_global(path)));
}

void write_fclib_local(const std::string& path, const ContactProblem& problem,
                       const std::string& title) {
  validate_layout(problem);
  bool all_3d = !problem.blocks.empty();
  bool all_2d = !problem.blocks.empty();
  for (const ContactBlock& block : problem.blocks) {
    all_3d = all_3d && block.kind == BlockKind::kFriction3D;
    all_2d = all_2d && block.kind == BlockKind::kFriction2D;
  }
  const int spacedim = all_3d ? 3 : (all_2d ? 2 : 0);

  Eigen::SparseMatrix<double> W = problem.G;  // compressed columns (nz = -1)
  W.makeCompressed();
  const int n = static_cast<int>(W.cols());
  const int nnz = static_cast<int>(W.nonZeros());
  const std::vector<int> p(W.outerIndexPtr(), W.outerIndexPtr() + n + 1);
  const std::vector<int> i(W.innerIndexPtr(), W.innerIndexPtr() + nnz);
  const std::vector<double> x(W.valuePtr(), W.valuePtr() + nnz);

  const std::size_t count = problem.blocks.size();
  std::vector<double> mu(count);
  std::vector<int> kind(count), offset(count), size(count), active(count);
  for (std::size_t a = 0; a < count; ++a) {
    const ContactBlock& block = problem.blocks[a];
    mu[a] = block.mu;
    kind[a] = static_cast<int>(block.kind);
    offset[a] = block.offset;
    size[a] = block.size;
    active[a] = block.active ? 1 : 0;
  }

  Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) fail(path, "cannot be created");
  {
    const Handle local = create_group(file.get(), path, "fclib_local");
    {
      const Handle Wg = create_group(local.get(), path, "W");
      write_int(Wg.get(), path, "m", static_cast<int>(W.rows()));
      write_int(Wg.get(), path, "n", n);
      write_int(Wg.get(), path, "nz", -1);
      write_int(Wg.get(), path, "nzmax", nnz);
      write_array(Wg.get(), path, "p", p.data(), p.size());
      write_array(Wg.get(), path, "i", i.data(), i.size());
      write_array(Wg.get(), path, "x", x.data(), x.size());
    }
    {
      const Handle vectors = create_group(local.get(), path, "vectors");
      write_array(vectors.get(), path, "q", problem.b.data(), static_cast<std::size_t>(n));
      write_array(vectors.get(), path, "mu", mu.data(), mu.size());
    }
    {
      const Handle info = create_group(local.get(), path, "info");
      write_string(info.get(), path, "title", title);
      write_string(info.get(), path, "description",
                   "ContactProblem written by rubsim: u = W r + q, W = G, q = b");
      write_string(info.get(), path, "math_info", "");
    }
    write_int(local.get(), path, "spacedim", spacedim);
  }
  {
    const Handle rubsim = create_group(file.get(), path, "rubsim");
    const Handle blocks = create_group(rubsim.get(), path, "blocks");
    write_array(blocks.get(), path, "kind", kind.data(), count);
    write_array(blocks.get(), path, "offset", offset.data(), count);
    write_array(blocks.get(), path, "size", size.data(), count);
    write_array(blocks.get(), path, "active", active.data(), count);
  }
}

}  // namespace rubsim
