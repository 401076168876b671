// The `regolith` command line: the analytic failure theory, its figures, the DEM scene runner and
// the asteroid lune runs.

#include <exception>
#include <iostream>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "core/input_error.hpp"
#include "figures_command.hpp"
#include "lune_commands.hpp"
#include "reproduce_command.hpp"
#include "run_command.hpp"
#include "theory_commands.hpp"

namespace {

// Bad input of any kind exits with this code, as the CLI's contract says.
constexpr int usage_error = 2;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "regolith: failure of cohesive regolith on fast-spinning asteroids "
      "(Sanchez & Scheeres, 'Cohesive Regolith on Fast Rotating Asteroids')",
      "regolith"};
  app.set_version_flag("--version", std::string("regolith ") + REGOLITH_VERSION);
  app.require_subcommand(1);
  regolith::app::add_theory_commands(
      app, std::string(REGOLITH_DATA_DIR) + "/lcdb/lcdb_spin_diameter.csv");
  regolith::app::add_figures_command(app);
  regolith::app::add_run_command(app);
  regolith::app::add_lune_commands(app);
  regolith::app::add_reproduce_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that ends without error but not done (e.g. stopped)
  } catch (const CLI::ParseError& e) {
    fmt::print(stderr, "regolith: error: {}\n", e.what());
    fmt::print(stderr, "run with --help for usage\n");
    return usage_error;
  } catch (const regolith::InputError& e) {
    fmt::print(stderr, "regolith: error: {}\n", e.what());
    return usage_error;
  } catch (const std::exception& e) {
    fmt::print(stderr, "regolith: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
