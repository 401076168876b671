// A small lune (500 grains on a 0.3 m core) settled by the paper's procedure with the default
// stages, from the HCP lattice down to the body's own shell gravity: it must come to rest, pack
// like a granular bed, have a flat top and keep every grain inside the lune. About 20 s here;
// labelled "long" so CI can leave it out of the sanitizer pass.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "io/checkpoint.hpp"
#include "lune/lune_config.hpp"
#include "lune/lune_packing.hpp"
#include "lune/lune_run.hpp"

namespace regolith::lune {
namespace {

namespace fs = std::filesystem;

TEST(LuneSettling, SmallLuneComesToRestFlatAndPacked) {
  const LuneConfig config = parse_lune_config(
      "[body]\ncore_radius = 0.3\nregolith_thickness = 0.1\n[grains]\ncount = 500\n", "test", ".");
  const fs::path out = fs::temp_directory_path() / fmt::format("regolith_settle_{}", ::getpid());
  fs::remove_all(out);
  DriverOptions options;
  options.with_run = false;
  options.quiet = true;
  ASSERT_EQ(start_lune_run(config, out, options), DriverResult::finished);

  const auto summary = nlohmann::json::parse(std::ifstream(out / "summary.json"));
  for (const auto& stage : summary["stages"]) {
    EXPECT_EQ(stage["end"], "kinetic energy below the threshold") << stage["stage"];
  }
  const sim::Snapshot settled = io::read_checkpoint(out / "settled.ckpt");
  const auto& g = settled.grains;
  ASSERT_EQ(g.owned, 500u);

  // At rest: the kinetic energy of the free grains against the weight scale N m g d at the
  // body's gravity (the last stage's threshold is 1e-6 of it).
  const double gravity = config.body.surface_gravity();
  const double d = config.grains.mean_diameter();
  double kinetic = 0.0, weight_scale = 0.0;
  std::size_t fixed = 0, top = 0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    fixed += g.fixed[i];
    top += g.tag[i] == uppermost_layer;
    if (g.fixed[i]) continue;
    kinetic += 0.5 * g.mass[i] * norm2(g.velocity[i]);
    weight_scale += g.mass[i] * gravity * d;
  }
  EXPECT_LT(kinetic / weight_scale, 1e-6);
  EXPECT_GT(fixed, 30u);  // a floor layer (~1/4 of the grains in a layer ~4 grains thick)
  EXPECT_GT(top, 30u);

  const BedMeasures bed = measure_bed(g, config);
  EXPECT_GE(bed.packing, 0.5);
  EXPECT_LE(bed.packing, 0.64);
  // Flat to within 1.5 mean diameters: the highest grain top of 20 bins of ~17 grains scatters
  // by realization (six seeds: 1.4 to 2.6 cm); the fault this guards against, grains piled
  // toward the poles, leaves a range of several centimetres (docs/lune.md).
  EXPECT_LT(bed.surface_range, 1.5 * d);
  EXPECT_NEAR(bed.thickness / config.body.regolith_thickness, 1.0, 0.2);
  EXPECT_EQ(bed.outside, 0u);
  EXPECT_LT(bed.max_wall_overlap, 0.02 * 0.5 * config.grains.diameter_min);
  fs::remove_all(out);
}

}  // namespace
}  // namespace regolith::lune
