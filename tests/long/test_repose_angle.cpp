// The column-collapse calibration responds to the contact law the way granular physics says it
// must: frictionless spheres keep only a low heap (their macroscopic friction comes from geometry
// alone, ~6 deg for packings of ideal ones; a rough floor and the finite stop add to it), friction
// and strong rolling resistance raise the angle well above that. A consistency check of the
// measurement, not a value from theory: about 40 s here, labelled "long".

#include <gtest/gtest.h>

#include <cmath>

#include "lune/lune_config.hpp"
#include "lune/repose_angle.hpp"

namespace regolith::lune {
namespace {

TEST(ReposeAngle, FrictionAndRollingResistanceRaiseTheHeap) {
  const LuneConfig config = parse_lune_config(
      "[body]\ncore_radius = 0.2\nregolith_thickness = 0.08\n[grains]\ncount = 150\n", "test", ".");
  ReposeSettings settings;
  settings.seeds = 1;
  contact::ContactParameters frictionless = config.run.contact;
  frictionless.friction = 0.0;
  frictionless.rolling_friction = 0.0;
  contact::ContactParameters rough = config.run.contact;
  rough.friction = 0.5;
  rough.rolling_friction = 0.6;
  const ReposeResult flat = measure_repose_angle(config, frictionless, settings, {});
  const ReposeResult steep = measure_repose_angle(config, rough, settings, {});
  const double deg = 180.0 / 3.141592653589793;
  EXPECT_LT(flat.angle * deg, 18.0);
  EXPECT_GT(steep.angle * deg, flat.angle * deg + 8.0);
  EXPECT_LT(steep.angle * deg, 45.0);
  EXPECT_LT(flat.uncertainty * deg, 3.0);
  EXPECT_LT(steep.uncertainty * deg, 3.0);
  // The springs were raised to the rigid limit: slip of mu F / k_t within 1 % of a diameter.
  EXPECT_GE(steep.tangential_stiffness, config.run.contact.tangential_stiffness);
}

}  // namespace
}  // namespace regolith::lune
