// Thin RAII wrapper over the HDF5 C API: just what the state file needs (groups, 1-D and
// 2-D datasets of double / uint32 / uint16 / int32, scalar and string attributes).
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace hydem::h5 {

class File {
 public:
  static File create(const std::string& path);  // truncates
  static File open_read(const std::string& path);
  File(File&& o) noexcept : id_(o.id_), path_(std::move(o.path_)) { o.id_ = -1; }
  File(const File&) = delete;
  ~File();
  void close();

  void group(const std::string& name);
  bool exists(const std::string& name) const;

  // Datasets: rows x cols (cols = 0 for 1-D).
  void write(const std::string& name, const std::vector<double>& v, std::size_t cols = 0);
  void write(const std::string& name, const std::vector<std::uint32_t>& v, std::size_t cols = 0);
  void write(const std::string& name, const std::vector<std::uint16_t>& v, std::size_t cols = 0);
  void write(const std::string& name, const std::vector<std::int32_t>& v, std::size_t cols = 0);
  void write(const std::string& name, const std::vector<std::uint8_t>& v, std::size_t cols = 0);

  // Reads and checks the shape: rows must equal `rows` unless rows == npos.
  static constexpr std::size_t any = static_cast<std::size_t>(-1);
  std::vector<double> read_f64(const std::string& name, std::size_t rows, std::size_t cols = 0) const;
  std::vector<std::uint32_t> read_u32(const std::string& name, std::size_t rows, std::size_t cols = 0) const;
  std::vector<std::uint16_t> read_u16(const std::string& name, std::size_t rows, std::size_t cols = 0) const;
  std::vector<std::int32_t> read_i32(const std::string& name, std::size_t rows, std::size_t cols = 0) const;
  std::vector<std::uint8_t> read_u8(const std::string& name, std::size_t rows, std::size_t cols = 0) const;
  std::size_t rows(const std::string& name) const;

  // Attributes on an object ("/" for the file).
  void attr(const std::string& obj, const std::string& name, const std::string& value);
  void attr(const std::string& obj, const std::string& name, double value);
  void attr(const std::string& obj, const std::string& name, std::int64_t value);
  bool has_attr(const std::string& obj, const std::string& name) const;
  std::vector<std::string> attr_names(const std::string& obj) const;
  std::string attr_string(const std::string& obj, const std::string& name) const;
  double attr_f64(const std::string& obj, const std::string& name) const;
  std::int64_t attr_i64(const std::string& obj, const std::string& name) const;

  const std::string& path() const { return path_; }

 private:
  File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
  template <class T>
  void write_any(const std::string& name, const std::vector<T>& v, std::size_t cols, hid_t type);
  template <class T>
  std::vector<T> read_any(const std::string& name, std::size_t rows, std::size_t cols, hid_t type) const;
  hid_t id_ = -1;
  std::string path_;
};

}  // namespace hydem::h5
