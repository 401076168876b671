// The simple shear test of `regolith calibrate --shear` (src/lune/shear_strength.hpp) on the
// default grains. Mohr-Coulomb's line tau = c + sigma tan(theta) through the steady (critical
// state) stresses must have no intercept without cohesion, within the fit's scatter, and a
// clear one with it; the line fit itself is checked on exact data.

#include <gtest/gtest.h>

#include <cmath>

#include "lune/lune_config.hpp"
#include "lune/shear_strength.hpp"

namespace regolith::lune {
namespace {

TEST(ShearStrength, TheLineFitRecoversAnExactLineAndItsErrorsVanish) {
  const auto fit = fit_line({1.0, 2.0, 4.0, 8.0}, {3.5, 4.0, 5.0, 7.0});  // y = 3 + x / 2
  EXPECT_NEAR(fit[0], 3.0, 1e-12);
  EXPECT_NEAR(fit[1], 0.5, 1e-12);
  EXPECT_NEAR(fit[2], 0.0, 1e-9);
  EXPECT_NEAR(fit[3], 0.0, 1e-9);
}

// The default test (four stresses, six diameters of drag, one seed): a shorter drag or fewer
// stresses leave the steady average to a stick-slip event or two (three stresses over four
// diameters once put the cohesionless intercept at 0.15 sigma_max).
ShearSettings quick() { return ShearSettings{}; }

TEST(ShearStrength, WithoutCohesionTheLineGoesThroughTheOrigin) {
  const LuneConfig config = parse_lune_config("", "test", ".");
  const ShearResult r = measure_shear_strength(config, config.run.contact, quick(), {});
  ASSERT_EQ(r.points.size(), 4u);
  const double highest = r.points.back().normal;
  // Measured: c = 8 Pa against sigma up to 3.5 kPa, theta 27.5 deg (three seeds: 10.7 Pa,
  // 27.8 deg). The peak has an apparent cohesion of a few hundred Pa from interlocking.
  EXPECT_LT(std::abs(r.steady_cohesion), 0.1 * highest);
  EXPECT_GT(r.steady_angle, 15.0 * M_PI / 180.0);
  EXPECT_LT(r.steady_angle, 45.0 * M_PI / 180.0);
}

TEST(ShearStrength, CohesionRaisesTheIntercept) {
  const LuneConfig config =
      parse_lune_config("[run]\nbond = 2.0\n", "test", ".");
  const ShearResult r = measure_shear_strength(config, config.run.contact, quick(), {});
  // Measured at B = 2 (limit_force = total): steady c = 0.11 sigma_yy of the test, peak 0.2.
  EXPECT_GT(r.steady_cohesion, 0.03 * r.test_tensile_strength);
  EXPECT_LT(r.steady_cohesion, r.test_tensile_strength);
}

}  // namespace
}  // namespace regolith::lune
