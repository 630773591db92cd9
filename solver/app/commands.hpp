// Sub-commands of the `hydem` executable; each file registers one.
#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace hydem::app {

// Options every simulating command shares.
struct CommonOptions {
  int threads = 0;
  bool quiet = false;
  bool overwrite = false;
  std::vector<std::string> overrides;
};
void add_common(CLI::App* cmd, CommonOptions& o);
void apply_threads(const CommonOptions& o);

// The command line as one string, for provenance.
std::string command_line();
void set_command_line(int argc, char** argv);

// Each returns the action to run when its sub-command was chosen.
std::function<int()> register_import(CLI::App& app);
std::function<int()> register_export(CLI::App& app);
std::function<int()> register_info(CLI::App& app);
std::function<int()> register_run(CLI::App& app);
std::function<int()> register_effects(CLI::App& app);
std::function<int()> register_bench(CLI::App& app);
std::function<int()> register_pack(CLI::App& app);
std::function<int()> register_triaxial(CLI::App& app);
std::function<int()> register_seed(CLI::App& app);
std::function<int()> register_alpha(CLI::App& app);

}  // namespace hydem::app
