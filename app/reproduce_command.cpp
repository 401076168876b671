#include "reproduce_command.hpp"

#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "core/input_error.hpp"
#include "figures_command.hpp"
#include "lune/lune_config.hpp"
#include "lune/lune_run.hpp"

namespace regolith::app {

namespace {

namespace fs = std::filesystem;

struct ReproduceOptions {
  std::string out;
  std::string config;  // base config; empty: the reduced-scale lune below
  std::vector<double> bonds{0.0, 5e-4, 0.7, 2.0};
  double duration = 300.0;
  bool quiet = false;
};

// The reduced scale that fits a sitting on two cores: 500 grains on a 0.3 m core (the layer is
// about four grains thick, as the paper's), every other setting the paper's.
constexpr const char* reduced_lune =
    "[body]\ncore_radius = 0.3\nregolith_thickness = 0.1\n[grains]\ncount = 500\n";

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open the config", path.string()));
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The base config with a case's [run] keys set (replacing any the base gives).
std::string case_config(const std::string& base, const std::string& source, const fs::path& bed,
                        double bond, double duration) {
  toml::table root;
  try {
    root = toml::parse(base, source);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}: {}", source, e.source().begin.line, e.description()));
  }
  if (!root.contains("run")) root.insert("run", toml::table{});
  toml::table* run = root["run"].as_table();
  if (!run) throw InputError(fmt::format("{}: run must be a table", source));
  for (const char* key : {"spin", "spin_over_critical", "bond", "settled", "enabled"})
    run->erase(key);
  if (toml::table* contact = (*run)["contact"].as_table()) contact->erase("tensile_strength");
  run->insert_or_assign("settled", bed.string());
  run->insert_or_assign("bond", bond);
  run->insert_or_assign("spin_up", true);
  // The paper's spin-up is far faster than any real one; its frame has no Euler force, whose
  // ramps would here exceed gravity a hundredfold (the run warns when it is on).
  run->insert_or_assign("euler", false);
  run->insert_or_assign("duration", duration);
  std::ostringstream text;
  text << root << '\n';
  return text.str();
}

void reproduce(const ReproduceOptions& o) {
  const fs::path out = fs::absolute(o.out);
  const std::string base = o.config.empty() ? std::string(reduced_lune) : read_text(o.config);
  const fs::path base_dir =
      o.config.empty() ? fs::current_path() : fs::absolute(o.config).parent_path();
  lune::DriverOptions options;
  options.quiet = o.quiet;
  fs::create_directories(out);
  const fs::path bed = out / "settled";
  if (!fs::exists(bed / "summary.json")) {
    if (fs::exists(bed / "config.resolved.toml")) {
      lune::resume_lune_run(bed, options);
    } else {
      options.with_run = false;
      const lune::LuneConfig config = lune::parse_lune_config(base, "reproduce base", base_dir);
      lune::start_lune_run(config, bed, options);
    }
  }
  options.with_run = true;
  for (double bond : o.bonds) {
    const fs::path dir = out / fmt::format("B_{:g}", bond);
    if (fs::exists(dir / "summary.json")) continue;  // done in an earlier call
    if (fs::exists(dir / "config.resolved.toml")) {
      lune::resume_lune_run(dir, options);
      continue;
    }
    const std::string text =
        case_config(base, o.config.empty() ? "reproduce base" : o.config, bed, bond, o.duration);
    const lune::LuneConfig config =
        lune::parse_lune_config(text, fmt::format("reproduce case B = {:g}", bond), base_dir);
    if (!o.quiet) fmt::print(stderr, "== case B = {:g}\n", bond);
    lune::start_lune_run(config, dir, options);
  }
  std::vector<std::string> args{out.string()};
  for (double bond : o.bonds) args.push_back(fmt::format("B_{:g}", bond));
  exec_python_module("regolith.reproduce", args);
}

}  // namespace

void add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* cmd = app.add_subcommand(
      "reproduce",
      "Run the paper's four Bond-number regimes on one settled lune with its spin-up, and write "
      "report.md (onset latitude, spin and mode against the theory) with figures");
  cmd->add_option("--out", o->out, "Output folder (a second call resumes or skips finished cases)")
      ->required();
  cmd->add_option("--config", o->config,
                  "Base lune config (default: 500 grains on a 0.3 m core; "
                  "examples/lune/paper_lune.toml for the paper's scale)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--bonds", o->bonds, "Bond numbers of the cases (default 0 5e-4 0.7 2)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", o->duration, "Simulated seconds of each run (default 300)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", o->quiet, "No progress lines");
  cmd->callback([o] { reproduce(*o); });
}

}  // namespace regolith::app
