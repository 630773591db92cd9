#include "app/data_paths.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "core/error.hpp"
#include "protocols/simulation.hpp"

namespace hydem::app {
namespace {

namespace fs = std::filesystem;

fs::path executable_dir() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : self.parent_path();
}

// Candidates in search order: install layout first (subdir "scenes" or "data"), then
// the checkout layout (checkout_subdir, e.g. "config/scenes").
std::string find(const std::string& name, const std::string& subdir, const std::string& checkout_subdir) {
  std::vector<fs::path> tried;
  if (const char* env = std::getenv("HYDEM_DATA_DIR"); env && *env) tried.push_back(fs::path(env) / subdir / name);
  if (const fs::path exe = executable_dir(); !exe.empty())
    tried.push_back(exe.parent_path() / "share" / "hydem" / subdir / name);
  tried.push_back(fs::path(HYDEM_SOURCE_DIR) / checkout_subdir / name);
  tried.push_back(fs::path(checkout_subdir) / name);
  for (const fs::path& p : tried) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  std::string where;
  for (const fs::path& p : tried) where += (where.empty() ? "" : ", ") + p.string();
  throw Error(ExitCode::bad_input, name + ": shipped file not found (looked in " + where +
                                       "; set HYDEM_DATA_DIR to an installed share/hydem)");
}

}  // namespace

std::string shipped_scene(const std::string& name) { return find(name, "scenes", "config/scenes"); }

std::string shipped_data(const std::string& name) { return find(name, "data", "data"); }

std::string version_with_commit() { return hydem_version() + " (commit " + HYDEM_COMMIT + ")"; }

}  // namespace hydem::app
