// hydem: DEM laboratory for gas-hydrate-bearing sand. Exit codes: see core/error.hpp
// and README ("Exit codes").
#include <cstdio>
#include <exception>

#include "app/commands.hpp"
#include "app/data_paths.hpp"
#include "core/error.hpp"
#include "console/interrupt.hpp"
#include "protocols/simulation.hpp"

int main(int argc, char** argv) {
  using namespace hydem;
  app::set_command_line(argc, argv);
  CLI::App cli{"hydem " + hydem_version() + " - discrete element laboratory for gas-hydrate-bearing sand"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "hydem " + app::version_with_commit());
  std::vector<std::pair<CLI::App*, std::function<int()>>> actions;
  const auto add = [&](std::function<int()> (*reg)(CLI::App&)) {
    const std::size_t before = cli.get_subcommands({}).size();
    auto fn = reg(cli);
    actions.emplace_back(cli.get_subcommands({})[before], fn);
  };
  add(app::register_import);
  add(app::register_export);
  add(app::register_info);
  add(app::register_pack);
  add(app::register_seed);
  add(app::register_alpha);
  add(app::register_triaxial);
  add(app::register_run);
  add(app::register_effects);
  add(app::register_bench);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = cli.exit(e);
    return rc == 0 ? 0 : static_cast<int>(ExitCode::bad_input);
  }
  install_interrupt_handlers();
  try {
    for (auto& [cmd, fn] : actions)
      if (cmd->parsed()) return fn();
  } catch (const Error& e) {
    std::fprintf(stderr, "hydem: error: %s\n", e.what());
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hydem: error: %s\n", e.what());
    return static_cast<int>(ExitCode::runtime);
  }
  return 0;
}
