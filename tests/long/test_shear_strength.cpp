// The simple shear test of `regolith calibrate --shear` (src/lune/shear_strength.hpp) on the
// default grains. Mohr-Coulomb's line tau = c + sigma tan(theta) through the steady (critical
// state) stresses must have no intercept without cohesion, within the fit's scatter, and a
// cohesive bed must be stronger at every normal stress; the line fit is checked on exact data.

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

TEST(ShearStrength, NoInterceptWithoutCohesionAndAStrongerBedWithIt) {
  const LuneConfig dry = parse_lune_config("", "test", ".");
  const ShearResult r = measure_shear_strength(dry, dry.run.contact, quick(), {});
  ASSERT_EQ(r.points.size(), 4u);
  const double highest = r.points.back().normal;
  // Measured: c = 8 Pa against sigma up to 3.5 kPa, theta 27.5 deg (three seeds: 10.7 Pa,
  // 27.8 deg). The peak has an apparent cohesion of a few hundred Pa from interlocking.
  EXPECT_LT(std::abs(r.steady_cohesion), 0.1 * highest);
  EXPECT_GT(r.steady_angle, 15.0 * M_PI / 180.0);
  EXPECT_LT(r.steady_angle, 45.0 * M_PI / 180.0);

  // B = 2 is stronger: over three seeds at every normal stress (steady tau +160, +160, +190 and
  // +690 Pa at 1, 2, 4 and 8 layer weights); a single seed scatters by some 20 % a point, so the
  // test compares the sum over the four (this seed: 1.26 times the dry bed's). With
  // limit_force = total the gain grows with sigma_n: a steeper line (35 deg over three seeds)
  // more than an intercept (steady c 19 Pa over three seeds).
  const LuneConfig wet = parse_lune_config("[run]\nbond = 2.0\n", "test", ".");
  const ShearResult w = measure_shear_strength(wet, wet.run.contact, quick(), {});
  ASSERT_EQ(w.points.size(), 4u);
  double dry_sum = 0.0, wet_sum = 0.0;
  for (std::size_t k = 0; k < 4; ++k) dry_sum += r.points[k].steady, wet_sum += w.points[k].steady;
  EXPECT_GT(wet_sum, 1.1 * dry_sum);
}

}  // namespace
}  // namespace regolith::lune
