#include "io/hdf5_file.hpp"

#include "core/error.hpp"

namespace hydem::h5 {
namespace {

struct Silence {
  // HDF5 prints its own error stack by default; we report our own message instead.
  Silence() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }
};
const Silence silence;

struct Handle {
  hid_t id;
  herr_t (*closer)(hid_t);
  ~Handle() {
    if (id >= 0) closer(id);
  }
};

// Object headers carry modification times unless told otherwise; turning them off makes
// the same state give the same bytes.
hid_t untimed(hid_t cls) {
  const hid_t pl = H5Pcreate(cls);
  H5Pset_obj_track_times(pl, 0);
  return pl;
}

}  // namespace

File File::create(const std::string& path) {
  const hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (id < 0) throw io_error(path, "cannot create HDF5 file (directory missing or not writable?)");
  return File(id, path);
}

File File::open_read(const std::string& path) {
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error(ExitCode::bad_input, path + ": not an HDF5 file (missing, truncated or foreign)");
  const hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw Error(ExitCode::bad_input, path + ": cannot open HDF5 file (truncated or damaged?)");
  return File(id, path);
}

File::~File() { close(); }

void File::close() {
  if (id_ >= 0) {
    const herr_t st = H5Fclose(id_);
    id_ = -1;
    if (st < 0) throw io_error(path_, "error while closing HDF5 file (disk full?)");
  }
}

void File::group(const std::string& name) {
  Handle gcpl{untimed(H5P_GROUP_CREATE), H5Pclose};
  Handle g{H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, gcpl.id, H5P_DEFAULT), H5Gclose};
  if (g.id < 0) throw io_error(path_, "cannot create group " + name);
}

bool File::exists(const std::string& name) const {
  // Check each path component so that a missing parent is not an error.
  std::size_t pos = 0;
  while ((pos = name.find('/', pos + 1)) != std::string::npos)
    if (H5Lexists(id_, name.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  return H5Lexists(id_, name.c_str(), H5P_DEFAULT) > 0;
}

template <class T>
void File::write_any(const std::string& name, const std::vector<T>& v, std::size_t cols, hid_t type) {
  const std::size_t rows = cols ? v.size() / cols : v.size();
  hsize_t dims[2] = {rows, cols};
  Handle space{H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose};
  Handle dcpl{untimed(H5P_DATASET_CREATE), H5Pclose};
  Handle ds{H5Dcreate2(id_, name.c_str(), type, space.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw io_error(path_, "cannot create dataset " + name);
  if (!v.empty() && H5Dwrite(ds.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw io_error(path_, "cannot write dataset " + name + " (disk full?)");
}

void File::write(const std::string& n, const std::vector<double>& v, std::size_t c) { write_any(n, v, c, H5T_NATIVE_DOUBLE); }
void File::write(const std::string& n, const std::vector<std::uint32_t>& v, std::size_t c) { write_any(n, v, c, H5T_NATIVE_UINT32); }
void File::write(const std::string& n, const std::vector<std::uint16_t>& v, std::size_t c) { write_any(n, v, c, H5T_NATIVE_UINT16); }
void File::write(const std::string& n, const std::vector<std::int32_t>& v, std::size_t c) { write_any(n, v, c, H5T_NATIVE_INT32); }
void File::write(const std::string& n, const std::vector<std::uint8_t>& v, std::size_t c) { write_any(n, v, c, H5T_NATIVE_UINT8); }

std::size_t File::rows(const std::string& name) const {
  Handle ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw Error(ExitCode::bad_input, path_ + ": missing dataset " + name);
  Handle space{H5Dget_space(ds.id), H5Sclose};
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.id, dims, nullptr);
  return dims[0];
}

template <class T>
std::vector<T> File::read_any(const std::string& name, std::size_t rows, std::size_t cols, hid_t type) const {
  Handle ds{H5Dopen2(id_, name.c_str(), H5P_DEFAULT), H5Dclose};
  if (ds.id < 0) throw Error(ExitCode::bad_input, path_ + ": missing dataset " + name);
  Handle space{H5Dget_space(ds.id), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  hsize_t dims[2] = {0, 0};
  if (rank != (cols ? 2 : 1) || H5Sget_simple_extent_dims(space.id, dims, nullptr) < 0)
    throw Error(ExitCode::bad_input, path_ + ": dataset " + name + " has the wrong rank");
  if ((rows != any && dims[0] != rows) || (cols && dims[1] != cols))
    throw Error(ExitCode::bad_input, path_ + ": dataset " + name + " has shape " + std::to_string(dims[0]) + "x" +
                                         std::to_string(dims[1]) + ", expected " +
                                         (rows == any ? std::string("N") : std::to_string(rows)) + "x" + std::to_string(cols));
  std::vector<T> v(dims[0] * (cols ? cols : 1));
  if (!v.empty() && H5Dread(ds.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw Error(ExitCode::bad_input, path_ + ": cannot read dataset " + name + " (truncated file?)");
  return v;
}

std::vector<double> File::read_f64(const std::string& n, std::size_t r, std::size_t c) const { return read_any<double>(n, r, c, H5T_NATIVE_DOUBLE); }
std::vector<std::uint32_t> File::read_u32(const std::string& n, std::size_t r, std::size_t c) const { return read_any<std::uint32_t>(n, r, c, H5T_NATIVE_UINT32); }
std::vector<std::uint16_t> File::read_u16(const std::string& n, std::size_t r, std::size_t c) const { return read_any<std::uint16_t>(n, r, c, H5T_NATIVE_UINT16); }
std::vector<std::int32_t> File::read_i32(const std::string& n, std::size_t r, std::size_t c) const { return read_any<std::int32_t>(n, r, c, H5T_NATIVE_INT32); }
std::vector<std::uint8_t> File::read_u8(const std::string& n, std::size_t r, std::size_t c) const { return read_any<std::uint8_t>(n, r, c, H5T_NATIVE_UINT8); }

void File::attr(const std::string& obj, const std::string& name, const std::string& value) {
  Handle type{H5Tcopy(H5T_C_S1), H5Tclose};
  H5Tset_size(type.id, value.size() ? value.size() : 1);
  H5Tset_strpad(type.id, H5T_STR_NULLPAD);
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle a{H5Acreate_by_name(id_, obj.c_str(), name.c_str(), type.id, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  const std::string data = value.empty() ? std::string(1, '\0') : value;
  if (a.id < 0 || H5Awrite(a.id, type.id, data.data()) < 0) throw io_error(path_, "cannot write attribute " + obj + ":" + name);
}

void File::attr(const std::string& obj, const std::string& name, double value) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle a{H5Acreate_by_name(id_, obj.c_str(), name.c_str(), H5T_NATIVE_DOUBLE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Awrite(a.id, H5T_NATIVE_DOUBLE, &value) < 0) throw io_error(path_, "cannot write attribute " + obj + ":" + name);
}

void File::attr(const std::string& obj, const std::string& name, std::int64_t value) {
  Handle space{H5Screate(H5S_SCALAR), H5Sclose};
  Handle a{H5Acreate_by_name(id_, obj.c_str(), name.c_str(), H5T_NATIVE_INT64, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0 || H5Awrite(a.id, H5T_NATIVE_INT64, &value) < 0) throw io_error(path_, "cannot write attribute " + obj + ":" + name);
}

std::vector<std::string> File::attr_names(const std::string& obj) const {
  std::vector<std::string> names;
  H5O_info_t info;
  if (H5Oget_info_by_name2(id_, obj.c_str(), &info, H5O_INFO_NUM_ATTRS, H5P_DEFAULT) < 0) return names;
  for (hsize_t k = 0; k < info.num_attrs; ++k) {
    char buf[256];
    const ssize_t n = H5Aget_name_by_idx(id_, obj.c_str(), H5_INDEX_NAME, H5_ITER_INC, k, buf, sizeof buf, H5P_DEFAULT);
    if (n > 0) names.emplace_back(buf, static_cast<std::size_t>(std::min<ssize_t>(n, 255)));
  }
  return names;
}

bool File::has_attr(const std::string& obj, const std::string& name) const {
  return H5Aexists_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

std::string File::attr_string(const std::string& obj, const std::string& name) const {
  Handle a{H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  if (a.id < 0) throw Error(ExitCode::bad_input, path_ + ": missing attribute " + obj + ":" + name);
  Handle type{H5Aget_type(a.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING)
    throw Error(ExitCode::bad_input, path_ + ": attribute " + obj + ":" + name + " is not a string");
  if (H5Tis_variable_str(type.id) > 0) {  // as h5py writes them
    Handle space{H5Aget_space(a.id), H5Sclose};
    if (H5Sget_simple_extent_npoints(space.id) != 1)
      throw Error(ExitCode::bad_input, path_ + ": attribute " + obj + ":" + name + " is not a single string");
    Handle mem{H5Tcopy(H5T_C_S1), H5Tclose};
    H5Tset_size(mem.id, H5T_VARIABLE);
    char* buf = nullptr;
    if (H5Aread(a.id, mem.id, &buf) < 0 || !buf) throw Error(ExitCode::bad_input, path_ + ": cannot read attribute " + name);
    std::string s(buf);
    H5free_memory(buf);
    return s;
  }
  std::string s(H5Tget_size(type.id), '\0');
  if (H5Aread(a.id, type.id, s.data()) < 0) throw Error(ExitCode::bad_input, path_ + ": cannot read attribute " + name);
  while (!s.empty() && s.back() == '\0') s.pop_back();
  return s;
}

double File::attr_f64(const std::string& obj, const std::string& name) const {
  Handle a{H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  double v = 0;
  if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_DOUBLE, &v) < 0)
    throw Error(ExitCode::bad_input, path_ + ": missing attribute " + obj + ":" + name);
  return v;
}

std::int64_t File::attr_i64(const std::string& obj, const std::string& name) const {
  Handle a{H5Aopen_by_name(id_, obj.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose};
  std::int64_t v = 0;
  if (a.id < 0 || H5Aread(a.id, H5T_NATIVE_INT64, &v) < 0)
    throw Error(ExitCode::bad_input, path_ + ": missing attribute " + obj + ":" + name);
  return v;
}

}  // namespace hydem::h5
