// Tidy CSV series: a header row of column names, then one row per record, numbers
// printed with 17 significant digits so that a resumed run's rows compare exactly.
// The file grows under a temporary name and is renamed into place by `finish()`;
// `flush()` at checkpoints keeps the temporary name current for resume.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace hydem {

class CsvSeries {
 public:
  CsvSeries() = default;
  CsvSeries(const std::string& path, const std::vector<std::string>& columns, bool append_existing_tmp = false);
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(CsvSeries&& o) noexcept;
  ~CsvSeries();

  void row(const std::vector<double>& values);
  void flush();
  long bytes();  // size of the partial file after a flush
  // Cuts a partial series back to `bytes` (resume from a checkpoint).
  static void truncate_partial(const std::string& path, long bytes);
  void finish();
  bool open() const { return f_ != nullptr; }
  const std::string& partial_path() const { return tmp_; }

  static std::string partial_name(const std::string& path) { return path + ".partial"; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_, tmp_;
  std::size_t ncols_ = 0;
};

}  // namespace hydem
