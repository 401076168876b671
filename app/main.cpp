// The `regolith` command line: the analytic failure theory, its figures, the DEM scene runner and
// the asteroid lune runs.

#include <cmath>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "contact_models_command.hpp"
#include "core/build_info.hpp"
#include "core/input_error.hpp"
#include "figures_command.hpp"
#include "install_paths.hpp"
#include "lune_commands.hpp"
#include "reproduce_command.hpp"
#include "run_command.hpp"
#include "run_record.hpp"
#include "shape_commands.hpp"
#include "sim/health_check.hpp"
#include "theory_commands.hpp"

namespace {

// Bad input of any kind exits with this code, as the CLI's contract says.
constexpr int usage_error = 2;
// A run that went non-finite or blew up: stopped with a diagnosis, its last good checkpoint kept.
constexpr int diverged = 4;

// CLI11 reads "nan", "inf" and 1e999 as doubles and "" as 0; no option of regolith takes any of
// them, so every floating-point option of every command is checked here, in one place.
void require_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& text) -> std::string {
        if (text.empty()) return "an empty string is not a number";
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0') return "'" + text + "' is not a number";
        if (!std::isfinite(value)) return "'" + text + "' is not a finite number";
        return {};
      },
      "finite number");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_name().find("FLOAT") != std::string::npos) option->check(finite);
  }
  for (CLI::App* sub : app.get_subcommands({})) require_finite_numbers(*sub);
}

}  // namespace

// `regolith --version --verbose`: the build, for a bug report or a methods section.
bool print_verbose_version(int argc, char** argv) {
  bool version = false, verbose = false;
  for (int k = 1; k < argc; ++k) {
    version = version || std::strcmp(argv[k], "--version") == 0;
    verbose = verbose || std::strcmp(argv[k], "--verbose") == 0;
  }
  if (!(version && verbose)) return false;
  const auto build = regolith::app::build_record();
  fmt::print("regolith {}\n", build["version"].get<std::string>());
  for (const auto& [key, value] : build.items()) {
    if (key != "version") fmt::print("{}: {}\n", key, value.get<std::string>());
  }
  fmt::print("engine vector version on this processor: {}\n", regolith::engine_vector_version());
  fmt::print("processor: {}\n", regolith::processor_name());
  fmt::print("mpi: {}\n", REGOLITH_HAVE_MPI ? "yes (regolith reproduce under mpirun/srun)" : "no");
  return true;
}

int main(int argc, char** argv) {
  regolith::app::set_command_line(argc, argv);
  if (print_verbose_version(argc, argv)) return 0;
  CLI::App app{
      "regolith: failure of cohesive regolith on fast-spinning asteroids "
      "(Sanchez & Scheeres, 'Cohesive Regolith on Fast Rotating Asteroids')",
      "regolith"};
  app.set_version_flag("--version", std::string("regolith ") + REGOLITH_VERSION +
                                        " (--version --verbose: the build)");
  app.require_subcommand(1);
  const auto data = regolith::app::find_data_dir();
  regolith::app::add_theory_commands(
      app, data.empty() ? std::string() : (data / "lcdb" / "lcdb_spin_diameter.csv").string());
  regolith::app::add_contact_models_command(app);
  regolith::app::add_figures_command(app);
  regolith::app::add_run_command(app);
  regolith::app::add_lune_commands(app);
  regolith::app::add_reproduce_command(app);
  regolith::app::add_shape_commands(app);
  require_finite_numbers(app);

  try {
    for (int k = 1; k < argc; ++k) {
      if (argv[k][0] == '\0') {
        throw CLI::ValidationError(fmt::format(
            "argument {} is empty (after '{}'): an empty string is neither a value nor a path", k,
            k > 1 ? argv[k - 1] : "regolith"));
      }
    }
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
  } catch (const regolith::sim::RunDiverged& e) {
    fmt::print(stderr, "regolith: error: {}\n", e.what());
    return diverged;
  } catch (const std::exception& e) {
    fmt::print(stderr, "regolith: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
