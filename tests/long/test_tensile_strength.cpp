// The direct tension test of `regolith calibrate` (src/lune/tensile_strength.hpp) on the default
// grains: its answer must be a property of the aggregate, not of the test. Pulled at half the
// speed the same bed gives the same strength (the pull is quasi-static); the strength lies below
// Rumpf's estimate, which has every contact across the breaking plane pull its full F_c along
// the axis at once. (In units of sigma_yy it is not independent of B: a stronger cohesion keeps
// more contacts through the unloading, 0.21 sigma_yy at B = 1 and 0.24 at B = 2 measured.)

#include <gtest/gtest.h>

#include "core/input_error.hpp"
#include "lune/lune_config.hpp"
#include "lune/tensile_strength.hpp"

namespace regolith::lune {
namespace {

TEST(TensileStrength, IsQuasiStaticAndBelowRumpfsBound) {
  const LuneConfig config = parse_lune_config("[run]\nbond = 1.0\n", "test", ".");
  TensileSettings settings;
  settings.seeds = 1;
  const TensileResult a = measure_tensile_strength(config, config.run.contact, settings, {});
  settings.pull_per_step *= 0.5;
  const TensileResult b = measure_tensile_strength(config, config.run.contact, settings, {});
  EXPECT_NEAR(b.ratio, a.ratio, 0.1 * a.ratio);  // measured: 3 % apart
  EXPECT_NEAR(b.strength / config.run.contact.tensile_strength, b.ratio, 1e-12);
  EXPECT_EQ(a.packing, b.packing);  // one bed: the pull comes after the packing is measured
  EXPECT_GT(a.ratio, 0.05);
  EXPECT_LT(a.strength, a.rumpf_strength);
  EXPECT_GT(a.packing, 0.4);
  EXPECT_LT(a.packing, 0.65);
}

TEST(TensileStrength, ACohesionlessLawIsRefused) {
  const LuneConfig config = parse_lune_config("", "test", ".");
  EXPECT_THROW(measure_tensile_strength(config, config.run.contact, TensileSettings{}, {}),
               InputError);
}

}  // namespace
}  // namespace regolith::lune
