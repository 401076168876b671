// The lune's per-grain loops run eight grains at a time over flat columns
// (core/flat_columns.hpp): the rotating frame's forces and the curved side walls' distances.
// Each is checked here against its definition a grain at a time (frame_forces;
// LuneSideWall::may_touch and signed_distance), bit for bit, for every start and length of the
// range (the vector loop's tails), with fixed grains among them and latitudes past the sine
// series' range (where a group goes a grain at a time, through libm); and both side walls as one
// wall of two faces against the two one-sided walls.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/flat_columns.hpp"
#include "scenario/lune_geometry.hpp"
#include "scenario/rotating_frame.hpp"
#include "state/particle_state.hpp"

namespace regolith::scenario {
namespace {

constexpr double radius = 1.58;  // the paper's core [m]

// Grains over the lune's latitudes (about +-85 degrees), every seventh fixed, and one past the
// sine series' range (|latitude| > 1.75 rad) in each of two groups of eight.
state::ParticleState lune_grains(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), height(0.0, 0.12), size(0.01, 0.015);
  state::ParticleState state;
  for (std::size_t i = 0; i < n; ++i) {
    double latitude = 1.48 * unit(random);
    if (i == 11) latitude = 1.9;
    if (i == 30) latitude = -2.2;
    state.add_grain(i, {latitude * radius, 0.05 * unit(random), height(random)},
                    {unit(random), unit(random), unit(random)}, {}, size(random), 3200.0,
                    i % 7 == 2);
  }
  return state;
}

TEST(LuneVectorLoops, InterleaveUndoesComponents) {
  flat::Flat f;
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 8; ++l) f.part[k][l] = 8 * k + l + 0.5;
  const flat::Flat g = flat::interleave(flat::components(f));
  for (int k = 0; k < 3; ++k)
    for (int l = 0; l < 8; ++l) EXPECT_EQ(g.part[k][l], f.part[k][l]) << k << " " << l;
  const flat::Components c = flat::components(f);
  for (int l = 0; l < 8; ++l) {  // grain l's components are elements 3l, 3l + 1, 3l + 2
    EXPECT_EQ(c.x[l], 3 * l + 0.5);
    EXPECT_EQ(c.y[l], 3 * l + 1.5);
    EXPECT_EQ(c.z[l], 3 * l + 2.5);
  }
}

TEST(LuneVectorLoops, FrameForcesAreThoseOfAGrainAtATime) {
  const std::size_t n = 40;
  const state::ParticleState state = lune_grains(n, 5);
  std::mt19937_64 random(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Vec3> start(n);
  for (auto& f : start) f = {unit(random), unit(random), unit(random)};
  const double omega = 1.3e-3, omega_rate = 2e-7;
  const SpinSchedule spin{[&](double) { return omega; }, [&](double) { return omega_rate; }};
  for (const RotatingFrameOptions options : {RotatingFrameOptions{radius, true, true, true},
                                             RotatingFrameOptions{radius, true, false, false},
                                             RotatingFrameOptions{radius, false, true, false},
                                             RotatingFrameOptions{radius, false, false, true}}) {
    const RotatingFrameField field(options, spin);
    for (std::size_t begin : {0u, 1u, 3u, 8u}) {
      for (std::size_t length = 0; length + begin <= n && length <= 32; ++length) {
        std::vector<Vec3> ours = start, expected = start;
        field.add_forces(state, 0.0, {begin, begin + length}, ours);
        for (std::size_t i = begin; i < begin + length; ++i) {
          if (state.fixed[i]) continue;
          const FrameForces f = frame_forces(state.mass[i], state.position[i], state.velocity[i],
                                             omega, omega_rate, radius);
          Vec3 total{};
          if (options.centrifugal) total += f.centrifugal;
          if (options.coriolis) total += f.coriolis;
          if (options.euler) total += f.euler;
          expected[i] += total;
        }
        ASSERT_EQ(std::memcmp(ours.data(), expected.data(), n * sizeof(Vec3)), 0)
            << "grains " << begin << " to " << begin + length << ", options " << options.centrifugal
            << options.coriolis << options.euler;
      }
    }
  }
}

TEST(LuneVectorLoops, SideWallDistancesAreThoseOfAGrainAtATime) {
  const std::size_t n = 40;
  state::ParticleState state = lune_grains(n, 7);
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> across(-0.22, 0.22);
  for (auto& x : state.position) x.y = across(random);  // about half of them near a wall
  const LuneGeometry lune{radius, 0.1};
  for (const int side : {1, -1}) {
    // Closing from |y| = 0.3 m over 2 s, seen half-way and once closed.
    LuneSideWall wall(lune, side, {0.3, 0.0, 2.0});
    for (const double time : {1.0, 3.0}) {
      wall.set_time(time);
      std::size_t near = 0, apart = 0;
      for (std::size_t begin : {0u, 1u, 3u, 8u}) {
        for (std::size_t length = 0; length + begin <= n && length <= 32; ++length) {
          std::vector<double> ours(n, -1.0), expected(n, -1.0);
          std::vector<Vec3> our_normals(n, Vec3{-1.0, -1.0, -1.0}), normals = our_normals;
          wall.signed_distances(state.position.data() + begin, state.radius.data() + begin, length,
                                ours.data() + begin, our_normals.data() + begin);
          for (std::size_t i = begin; i < begin + length; ++i) {
            if (wall.may_touch(state.position[i], state.radius[i])) {
              expected[i] = wall.signed_distance(state.position[i], normals[i]);
              ++near;
            } else {
              expected[i] = state.radius[i];
              normals[i] = {};
              ++apart;
            }
          }
          ASSERT_EQ(std::memcmp(ours.data(), expected.data(), n * sizeof(double)), 0)
              << "side " << side << ", t = " << time << ", grains " << begin << " to "
              << begin + length;
          ASSERT_EQ(std::memcmp(our_normals.data(), normals.data(), n * sizeof(Vec3)), 0)
              << "side " << side << ", t = " << time << ", grains " << begin << " to "
              << begin + length;
        }
      }
      EXPECT_GT(near, 100u);  // both branches taken, often
      EXPECT_GT(apart, 100u);
    }
  }
}

// Both side walls as one wall of two faces give, face by face, the two one-sided walls'
// distances and normals, bit for bit; its single-grain answers are the nearer face's.
TEST(LuneVectorLoops, BothSideWallsAreTheTwoSides) {
  const std::size_t n = 40;
  state::ParticleState state = lune_grains(n, 9);
  std::mt19937_64 random(10);
  std::uniform_real_distribution<double> across(-0.22, 0.22);
  for (auto& x : state.position) x.y = across(random);
  const LuneGeometry lune{radius, 0.1};
  const WallClosing closing{0.3, 0.0, 2.0};
  LuneSideWall both(lune, LuneSideWall::BothSides{}, closing);
  LuneSideWall plus(lune, 1, closing), minus(lune, -1, closing);
  ASSERT_EQ(both.faces(), 2u);
  ASSERT_EQ(plus.faces(), 1u);
  for (const double time : {1.0, 3.0}) {
    for (LuneSideWall* wall : {&both, &plus, &minus}) wall->set_time(time);
    for (std::size_t begin : {0u, 1u, 5u}) {
      for (std::size_t length = 0; length + begin <= n && length <= 27; ++length) {
        const Vec3* x = state.position.data() + begin;
        const double* r = state.radius.data() + begin;
        std::vector<double> d_both(2 * length), d_plus(length), d_minus(length);
        std::vector<Vec3> n_both(2 * length), n_plus(length), n_minus(length);
        both.signed_distances(x, r, length, d_both.data(), n_both.data());
        plus.signed_distances(x, r, length, d_plus.data(), n_plus.data());
        minus.signed_distances(x, r, length, d_minus.data(), n_minus.data());
        for (std::size_t k = 0; k < length; ++k) {
          ASSERT_EQ(std::memcmp(&d_both[k], &d_plus[k], sizeof(double)), 0) << begin << " " << k;
          ASSERT_EQ(std::memcmp(&d_both[length + k], &d_minus[k], sizeof(double)), 0)
              << begin << " " << k;
          ASSERT_EQ(n_both[k], n_plus[k]) << begin << " " << k;
          ASSERT_EQ(n_both[length + k], n_minus[k]) << begin << " " << k;
        }
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3& x = state.position[i];
      Vec3 n_two, n_one;
      const double d_two = both.signed_distance(x, n_two);
      const double d_plus = plus.signed_distance(x, n_one);
      Vec3 n_other;
      const double d_minus = minus.signed_distance(x, n_other);
      EXPECT_EQ(d_two, std::min(d_plus, d_minus)) << i;
      EXPECT_EQ(n_two, d_minus < d_plus ? n_other : n_one) << i;
      EXPECT_EQ(both.may_touch(x, state.radius[i]),
                plus.may_touch(x, state.radius[i]) || minus.may_touch(x, state.radius[i]))
          << i;
    }
  }
}

}  // namespace
}  // namespace regolith::scenario
