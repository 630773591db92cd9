#include "io/atomic_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/error.hpp"

namespace hydem {

std::string temporary_name(const std::string& path) {
  return path + ".tmp." + std::to_string(::getpid());
}

void commit_output(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw io_error(path, "cannot move finished output into place: " + why);
  }
}

void refuse_overwrite(const std::string& path, bool overwrite) {
  if (!overwrite && std::filesystem::exists(path))
    throw io_error(path, "output exists; refusing to overwrite (pass --overwrite to replace it)");
}

void check_writable(const std::string& path) {
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) dir = ".";
  if (!std::filesystem::is_directory(dir)) throw io_error(path, "output directory " + dir.string() + " does not exist");
  if (::access(dir.c_str(), W_OK) != 0) throw io_error(path, "output directory " + dir.string() + " is not writable");
}

}  // namespace hydem
