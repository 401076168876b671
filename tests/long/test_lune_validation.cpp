// A shortened case of the reproduction, as validation against the theory: a strongly cohesive
// layer (B = 2) held at 1.3 Omega_c fails by fission first at the equator and only inside the
// theory's fission band, |latitude| < acos(sqrt((1 + B)) / Omega) = 39.7 deg here, with the lofted
// grains on the orbits the theory gives. 150 grains on a 0.2 m core, ~20 s; labelled "long".

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "lune/lune_config.hpp"
#include "lune/lune_run.hpp"

namespace regolith::lune {
namespace {

namespace fs = std::filesystem;

const char* const tiny =
    "[body]\ncore_radius = 0.2\nregolith_thickness = 0.08\n[grains]\ncount = 150\n"
    "[settle]\ngravity_stages = [9.81, 0.0981, 0.000981, 9.81e-6]\nflatten_stages = 1\n"
    "max_stage_time = 60.0\nrelax_max_time = 300.0\n";

TEST(LuneValidation, StrongCohesionFailsFirstAtTheEquatorInsideTheFissionBand) {
  const fs::path out = fs::temp_directory_path() / fmt::format("regolith_validate_{}", ::getpid());
  fs::remove_all(out);
  DriverOptions options;
  options.quiet = true;
  options.with_run = false;
  ASSERT_EQ(start_lune_run(parse_lune_config(tiny, "tiny", "."), out / "bed", options),
            DriverResult::finished);
  const double bond = 2.0, over = 1.3;
  const std::string text =
      std::string(tiny) + fmt::format(
                              "[run]\nsettled = \"{}\"\nbond = {}\nspin_over_critical = {}\n"
                              "duration = 160.0\nescape_height = 0.5\n",
                              (out / "bed").string(), bond, over);
  const LuneConfig config = parse_lune_config(text, "case", ".");
  EXPECT_NEAR(config.run.critical_spin, std::sqrt(1.0 + bond), 1e-12);  // the theory, B > 1
  options.with_run = true;
  ASSERT_EQ(start_lune_run(config, out / "case", options), DriverResult::finished);

  const auto summary = nlohmann::json::parse(std::ifstream(out / "case" / "summary.json"));
  const auto& failure = summary["failure"];
  ASSERT_FALSE(failure["first_lofted"].is_null()) << failure.dump();
  EXPECT_LT(std::abs(failure["first_lofted"]["latitude_deg"].get<double>()), 15.0);
  const double omega = over * std::sqrt(1.0 + bond);
  const double band = std::acos(std::sqrt(1.0 + bond) / omega) * 180.0 / 3.141592653589793;
  std::ifstream lofted(out / "case" / "lofted_grains.csv");
  std::string row;
  std::getline(lofted, row);  // header
  std::size_t count = 0;
  while (std::getline(lofted, row)) {
    std::stringstream cells(row);
    std::string cell;
    for (int k = 0; k < 6; ++k) std::getline(cells, cell, ',');  // ... latitude_deg is the 6th
    EXPECT_LT(std::abs(std::stod(cell)), band + 6.0) << row;     // two 3-deg bins of slack
    ++count;
  }
  EXPECT_GT(count, 0u);
  fs::remove_all(out);
}

}  // namespace
}  // namespace regolith::lune
