#include "app/commands.hpp"
#include "core/parallel.hpp"

namespace hydem::app {
namespace {
std::string g_command;
}

void add_common(CLI::App* cmd, CommonOptions& o) {
  cmd->add_option("--threads", o.threads, "worker threads (0 = all cores); results do not depend on it")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("--quiet", o.quiet, "no progress line");
  cmd->add_flag("--overwrite", o.overwrite, "replace existing outputs");
  cmd->add_option("--set", o.overrides, "scene override key.path=value (repeatable)");
}

void apply_threads(const CommonOptions& o) { parallel::set_threads(o.threads); }

void set_command_line(int argc, char** argv) {
  g_command.clear();
  // --threads is left out: results do not depend on it, so neither does provenance.
  for (int k = 0; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--threads") {
      ++k;
      continue;
    }
    if (a.rfind("--threads=", 0) == 0) continue;
    g_command += (g_command.empty() ? "" : " ") + a;
  }
}

std::string command_line() { return g_command; }

}  // namespace hydem::app
