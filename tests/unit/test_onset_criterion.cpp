// The onset criterion on synthetic profiles: a creep that grows is failure, an elastic answer to a
// spin raise that decays is not, nor is noise, however fast any single profile looks.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "lune/onset_criterion.hpp"

namespace {

using regolith::lune::OnsetCriterion;
using regolith::lune::OnsetSettings;

constexpr double d = 0.025;  // [m] mean diameter
constexpr std::size_t bins = 60;

std::vector<double> quiet(double level = 1e-6) { return std::vector<double>(bins, level); }

TEST(OnsetCriterion, ACreepThatKeepsGrowingIsFailureAtTheFirstProfileItPassesTheMark) {
  OnsetCriterion onset(d, OnsetSettings{});
  // Bin 40 creeps at 0.6 mm per profile from profile 5 on; the mark is 0.1 d = 2.5 mm.
  std::optional<std::size_t> found;
  int at = -1;
  for (int k = 0; k < 40 && !found; ++k) {
    std::vector<double> p = quiet();
    p[40] = k < 5 ? 1e-6 : 6e-4 * (k - 4);
    found = onset.observe(p);
    at = k;
  }
  ASSERT_TRUE(found);
  EXPECT_EQ(*found, 40u);
  EXPECT_EQ(at, 9);  // 3.0 mm: the first profile past the mark, rising for 3 before
}

TEST(OnsetCriterion, AnElasticAnswerThatDecaysIsNotFailure) {
  OnsetCriterion onset(d, OnsetSettings{});
  // After each raise every bin jumps by up to 4 mm (past the mark) and relaxes back.
  for (int raise = 0; raise < 10; ++raise) {
    for (int k = 0; k < 8; ++k) {
      std::vector<double> p(bins);
      for (std::size_t b = 0; b < bins; ++b) p[b] = 4e-3 * std::exp(-k / 1.5) + 1e-5 * b;
      EXPECT_FALSE(onset.observe(p)) << "raise " << raise << " profile " << k;
    }
  }
}

TEST(OnsetCriterion, NoiseAboveTheMarkIsNotFailure) {
  OnsetCriterion onset(d, OnsetSettings{});
  std::mt19937_64 random(7);
  // 3 um: a settled bed's jiggle is microns; the rise over three intervals is 25 um.
  std::normal_distribution<double> jitter(0.0, 3e-6);
  for (int k = 0; k < 2000; ++k) {
    std::vector<double> p(bins);
    for (double& x : p) x = 3e-3 + jitter(random);  // past the mark, but not going anywhere
    const auto found = onset.observe(p);
    // Four profiles in a row rising by chance (1 in 24 per bin) must also gain 0.001 d = 25 um
    // over three intervals: six standard deviations of that gain.
    if (found) {
      ADD_FAILURE() << "profile " << k << " bin " << *found;
      break;
    }
  }
}

TEST(OnsetCriterion, TheSlowestCreepThePaperSeesIsCaughtAtFiveSecondProfiles) {
  OnsetCriterion onset(d, OnsetSettings{});
  // 2.1e-6 m/s from a start at rest, profiles every 5 s: 10.5 um per profile, the mark (2.5 mm)
  // passed at profile 239 (1195 s); the criterion must fire there.
  std::optional<std::size_t> found;
  int at = -1;
  for (int k = 0; k < 400 && !found; ++k) {
    std::vector<double> p = quiet();
    p[17] = 2.1e-6 * 5.0 * k;
    found = onset.observe(p);
    at = k;
  }
  ASSERT_TRUE(found);
  EXPECT_EQ(*found, 17u);
  EXPECT_EQ(at, 239);
}

TEST(OnsetCriterion, ABinWithoutFreeGrainsNeverFails) {
  OnsetCriterion onset(d, OnsetSettings{});
  for (int k = 0; k < 10; ++k) {
    std::vector<double> p = quiet();
    p[3] = k % 2 ? -1.0 : 1.0 * k;  // comes and goes
    EXPECT_FALSE(onset.observe(p));
  }
}

TEST(OnsetCriterion, ItsStateSurvivesACheckpoint) {
  OnsetCriterion a(d, OnsetSettings{}), b(d, OnsetSettings{});
  for (int k = 0; k < 7; ++k) {
    std::vector<double> p = quiet();
    p[20] = 5e-4 * k;
    a.observe(p);
  }
  b.load(nlohmann::json::parse(a.save().dump()));
  std::vector<double> p = quiet();
  p[20] = 5e-4 * 7;
  EXPECT_EQ(a.observe(p), b.observe(p));
}

}  // namespace
