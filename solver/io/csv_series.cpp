#include "io/csv_series.hpp"

#include <filesystem>

#include "core/error.hpp"
#include "io/atomic_output.hpp"

namespace hydem {

CsvSeries::CsvSeries(const std::string& path, const std::vector<std::string>& columns, bool append_existing_tmp)
    : path_(path), tmp_(partial_name(path)), ncols_(columns.size()) {
  check_writable(path);
  const bool append = append_existing_tmp && std::filesystem::exists(tmp_);
  f_ = std::fopen(tmp_.c_str(), append ? "a" : "w");
  if (!f_) throw io_error(path, "cannot open series file for writing");
  if (!append) {
    std::string header;
    for (const auto& c : columns) header += (header.empty() ? "" : ",") + c;
    if (std::fprintf(f_, "%s\n", header.c_str()) < 0) throw io_error(path, "write failed (disk full?)");
  }
}

CsvSeries& CsvSeries::operator=(CsvSeries&& o) noexcept {
  if (f_) std::fclose(f_);
  f_ = o.f_;
  path_ = std::move(o.path_);
  tmp_ = std::move(o.tmp_);
  ncols_ = o.ncols_;
  o.f_ = nullptr;
  return *this;
}

CsvSeries::~CsvSeries() {
  if (f_) std::fclose(f_);  // left as .partial: the run did not finish
}

void CsvSeries::row(const std::vector<double>& values) {
  for (std::size_t k = 0; k < values.size(); ++k)
    if (std::fprintf(f_, k ? ",%.17g" : "%.17g", values[k]) < 0) throw io_error(path_, "write failed (disk full?)");
  if (std::fputc('\n', f_) == EOF) throw io_error(path_, "write failed (disk full?)");
}

void CsvSeries::flush() {
  if (f_ && std::fflush(f_) != 0) throw io_error(path_, "write failed (disk full?)");
}

long CsvSeries::bytes() {
  flush();
  return std::ftell(f_);
}

void CsvSeries::truncate_partial(const std::string& path, long bytes) {
  const std::string tmp = partial_name(path);
  if (!std::filesystem::exists(tmp)) throw io_error(tmp, "partial series to resume is missing");
  if (static_cast<long>(std::filesystem::file_size(tmp)) < bytes)
    throw io_error(tmp, "partial series is shorter than the checkpoint says");
  std::filesystem::resize_file(tmp, static_cast<std::uintmax_t>(bytes));
}

void CsvSeries::finish() {
  if (!f_) return;
  const bool ok = std::fclose(f_) == 0;
  f_ = nullptr;
  if (!ok) throw io_error(path_, "write failed (disk full?)");
  commit_output(tmp_, path_);
}

}  // namespace hydem
