// The leapfrog's loops over flat columns (sim/leapfrog.hpp) against the scheme written a grain at
// a time: the same bits in every column for every length and start (the vector loop's tails),
// and the same answer to "did a grain cross the limits" at their edges: on a periodic face, at
// NaN, on a closed axis, and with each component of the distance moved just under a third of
// the limit, where the vector loop's screen passes and the exact test must still find the grain.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "sim/leapfrog.hpp"

namespace regolith::sim {
namespace {

struct Grains {
  std::vector<Vec3> position, velocity, angular_velocity, drift_velocity, drift_angular_velocity,
      force, torque;
  std::vector<double> inverse_mass, inverse_inertia;

  LeapfrogColumns columns() {
    return {position.data(),
            velocity.data(),
            angular_velocity.data(),
            drift_velocity.data(),
            drift_angular_velocity.data(),
            force.data(),
            torque.data(),
            inverse_mass.data(),
            inverse_inertia.data()};
  }
};

Grains random_grains(std::size_t n, unsigned seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), positive(0.5, 2.0);
  auto vec = [&](double scale) {
    return Vec3{scale * unit(random), scale * unit(random), scale * unit(random)};
  };
  Grains g;
  for (std::size_t i = 0; i < n; ++i) {
    g.position.push_back(vec(0.5) + Vec3{0.5, 0.5, 0.5});  // inside [0, 1)^3
    g.velocity.push_back(vec(0.3));
    g.angular_velocity.push_back(vec(20.0));
    g.drift_velocity.push_back(vec(0.3));
    g.drift_angular_velocity.push_back(vec(20.0));
    g.force.push_back(vec(1e-2));
    g.torque.push_back(vec(1e-5));
    // Every eleventh grain fixed (zero inverses), as the lune's floor.
    g.inverse_mass.push_back(i % 11 == 3 ? 0.0 : 1.0 / (1e-3 * positive(random)));
    g.inverse_inertia.push_back(i % 11 == 3 ? 0.0 : 1.0 / (1e-8 * positive(random)));
  }
  return g;
}

// The scheme as documented, a grain at a time.
bool reference_drift(Grains& g, std::size_t begin, std::size_t end, double dt,
                     const MoveLimits& limits) {
  const double half = 0.5 * dt;
  bool moves = false;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec3 accel = g.force[i] * g.inverse_mass[i];
    const Vec3 alpha = g.torque[i] * g.inverse_inertia[i];
    const Vec3 v_half = g.velocity[i] + half * accel;
    const Vec3 w_half = g.angular_velocity[i] + half * alpha;
    const Vec3 p = g.position[i] + dt * v_half;
    g.position[i] = p;
    g.drift_velocity[i] = v_half;
    g.drift_angular_velocity[i] = w_half;
    g.velocity[i] = v_half + half * accel;
    g.angular_velocity[i] = w_half + half * alpha;
    const double x[] = {p.x, p.y, p.z};
    const double lo[] = {limits.box_lo.x, limits.box_lo.y, limits.box_lo.z};
    const double hi[] = {limits.box_hi.x, limits.box_hi.y, limits.box_hi.z};
    for (int a = 0; a < 3; ++a)
      if (limits.periodic[a] && !(x[a] >= lo[a] && x[a] < hi[a])) moves = true;
    if (limits.positions_at_build != nullptr &&
        norm2(p - limits.positions_at_build[i]) > limits.max_move2)
      moves = true;
  }
  return moves;
}

void reference_kick(Grains& g, std::size_t begin, std::size_t end, double dt) {
  const double half = 0.5 * dt;
  for (std::size_t i = begin; i < end; ++i) {
    g.velocity[i] = g.drift_velocity[i] + half * (g.force[i] * g.inverse_mass[i]);
    g.angular_velocity[i] =
        g.drift_angular_velocity[i] + half * (g.torque[i] * g.inverse_inertia[i]);
  }
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

void expect_same(const Grains& a, const Grains& b, const char* what) {
  EXPECT_TRUE(same_bits(a.position, b.position)) << what;
  EXPECT_TRUE(same_bits(a.velocity, b.velocity)) << what;
  EXPECT_TRUE(same_bits(a.angular_velocity, b.angular_velocity)) << what;
  EXPECT_TRUE(same_bits(a.drift_velocity, b.drift_velocity)) << what;
  EXPECT_TRUE(same_bits(a.drift_angular_velocity, b.drift_angular_velocity)) << what;
}

MoveLimits unit_box(bool px, bool py, bool pz) {
  MoveLimits limits;
  limits.periodic[0] = px;
  limits.periodic[1] = py;
  limits.periodic[2] = pz;
  limits.box_lo = {0.0, 0.0, 0.0};
  limits.box_hi = {1.0, 1.0, 1.0};
  return limits;
}

TEST(Leapfrog, DriftAndKickGiveTheBitsOfAGrainAtATimeForEveryStartAndLength) {
  const double dt = 5e-5;
  for (std::size_t begin : {0u, 1u, 5u, 8u}) {
    for (std::size_t length = 0; length <= 27; ++length) {
      const Grains start = random_grains(40, static_cast<unsigned>(100 * begin + length));
      Grains ours = start, expected = start;
      const MoveLimits none;  // nothing checked: never a crossing
      EXPECT_FALSE(drift(ours.columns(), begin, begin + length, dt, none, false));
      EXPECT_FALSE(reference_drift(expected, begin, begin + length, dt, none));
      expect_same(ours, expected, "drift");
      // Asking ahead for the lines changes nothing.
      Grains asked = start;
      drift(asked.columns(), begin, begin + length, dt, none, true);
      expect_same(asked, expected, "drift, asking ahead");
      closing_kick(ours.columns(), begin, begin + length, dt);
      reference_kick(expected, begin, begin + length, dt);
      expect_same(ours, expected, "closing kick");
    }
  }
}

// Drifts grains [0, n) both ways with `limits`, after `edit` has placed grain k's start (so
// that the drift takes it where the case wants), and checks both say the same.
template <class Edit>
void expect_same_crossing(const MoveLimits& limits, std::size_t k, Edit edit, bool crosses,
                          const char* what) {
  const double dt = 5e-5;
  for (std::size_t n : {std::size_t{16}, std::size_t{21}}) {  // k in the vector loop, a tail
    Grains start = random_grains(n, 7);
    edit(start, k < n ? k : n - 1);
    Grains ours = start, expected = start;
    EXPECT_EQ(reference_drift(expected, 0, n, dt, limits), crosses) << what << ", n " << n;
    EXPECT_EQ(drift(ours.columns(), 0, n, dt, limits, false), crosses) << what << ", n " << n;
    expect_same(ours, expected, what);
  }
}

// Sets grain k's start so that it drifts to exactly `target` (no force, no velocity).
void place(Grains& g, std::size_t k, const Vec3& target) {
  g.force[k] = {};
  g.velocity[k] = {};
  g.position[k] = target;
}

TEST(Leapfrog, PeriodicFacesNanAndClosedAxesCrossAsTheExactTestSays) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const MoveLimits periodic_xy = unit_box(true, true, false);
  expect_same_crossing(
      periodic_xy, 10, [](Grains&, std::size_t) {}, false, "all inside");
  expect_same_crossing(
      periodic_xy, 10,
      [](Grains& g, std::size_t k) {
        place(g, k, {0.0, 0.5, 0.5});
      },
      false, "on the low face (inside)");
  expect_same_crossing(
      periodic_xy, 10,
      [](Grains& g, std::size_t k) {
        place(g, k, {0.5, 1.0, 0.5});
      },
      true, "on the high face (outside)");
  expect_same_crossing(
      periodic_xy, 10,
      [](Grains& g, std::size_t k) {
        place(g, k, {0.5, -1e-300, 0.5});
      },
      true, "a hair below the low face");
  expect_same_crossing(
      periodic_xy, 10,
      [&](Grains& g, std::size_t k) {
        place(g, k, {nan, 0.5, 0.5});
      },
      true, "NaN on a periodic axis");
  expect_same_crossing(
      periodic_xy, 10,
      [&](Grains& g, std::size_t k) {
        place(g, k, {0.5, 0.5, nan});
      },
      false, "NaN on a closed axis");
  expect_same_crossing(
      periodic_xy, 10,
      [&](Grains& g, std::size_t k) {
        place(g, k, {0.5, 0.5, std::numeric_limits<double>::infinity()});
      },
      false, "infinity on a closed axis");
  expect_same_crossing(
      periodic_xy, 10,
      [](Grains& g, std::size_t k) {
        place(g, k, {0.5, 0.5, 7.0});
      },
      false, "far out along a closed axis");
}

TEST(Leapfrog, MovedTooFarAsTheExactTestSaysAtTheLimitsEdge) {
  const double limit2 = 1e-6;  // a half skin of 1 mm
  for (const bool periodic : {false, true}) {
    MoveLimits limits = unit_box(periodic, periodic, periodic);
    limits.max_move2 = limit2;
    std::vector<Vec3> at_build;
    // Grain k ends at (0.5, 0.5, 0.5); where it was at the build decides the case.
    auto case_with = [&](const Vec3& offset, bool crosses, const char* what) {
      const std::size_t k = 10;
      at_build.assign(21, Vec3{});
      // The others were built where they end up: no move at all (the reference drift, once).
      Grains probe = random_grains(21, 7);
      place(probe, k, {0.5, 0.5, 0.5});
      reference_drift(probe, 0, 21, 5e-5, MoveLimits{});
      for (std::size_t i = 0; i < 21; ++i) at_build[i] = probe.position[i];
      at_build[k] = Vec3{0.5, 0.5, 0.5} - offset;
      limits.positions_at_build = at_build.data();
      expect_same_crossing(
          limits, k,
          [](Grains& g, std::size_t i) {
            place(g, i, {0.5, 0.5, 0.5});
          },
          crosses, what);
    };
    case_with({0.0, 0.0, 0.0}, false, "not moved");
    case_with({9.9e-4, 0.0, 0.0}, false, "just under the limit along one axis");
    case_with({1.001e-3, 0.0, 0.0}, true, "just over it along one axis");
    // Each squared component above the vector loop's screen (a 3.5th of the limit), so the
    // exact test decides: 3 x 0.32 < 1, in;
    const double under = std::sqrt(0.32 * limit2);
    case_with({under, under, under}, false, "each component 0.32 of the limit squared");
    // 3 x 0.34 > 1, out, though no component alone comes near the limit.
    const double over = std::sqrt(0.34 * limit2);
    case_with({over, over, -over}, true, "each component 0.34 of the limit squared");
  }
}

}  // namespace
}  // namespace regolith::sim
