// A frictionless wall's force on the grains that touch it (sim/wall_contacts.hpp), eight grains
// at a time: checked against its definition written out a grain at a time here, bit for bit,
// for every start and length of the range (the vector loop's tails), with fixed grains, grains
// just touching and just apart, two materials, and both ways of setting k_n; then against the
// Hertz law's own numbers for one grain at rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "contact/contact_tally.hpp"
#include "core/flat_columns.hpp"
#include "sim/wall_contacts.hpp"

namespace regolith::sim {
namespace {

struct Grains {
  std::vector<double> radius, distance;
  std::vector<Vec3> velocity, normal, force;
  std::vector<std::uint8_t> fixed;
  std::vector<std::uint16_t> material;
};

// n grains, about half of them touching the wall (overlaps up to a tenth of a radius), every
// seventh fixed, one exactly at contact (xi = 0, no force) and one a hair inside.
Grains grains(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), size(0.01, 0.015);
  Grains g;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = size(random);
    g.radius.push_back(r);
    double d = r * (1.0 + 0.1 * unit(random));
    if (i == 9) d = r;
    if (i == 10) d = std::nextafter(r, 0.0);
    g.distance.push_back(d);
    g.velocity.push_back({unit(random), unit(random), 0.1 * unit(random)});
    const Vec3 n_raw{0.3 * unit(random), 0.3 * unit(random), 1.0};
    g.normal.push_back(n_raw / norm(n_raw));
    g.force.push_back({unit(random), unit(random), unit(random)});
    g.fixed.push_back(i % 7 == 3);
    g.material.push_back(static_cast<std::uint16_t>(i % 2));
  }
  return g;
}

// The definition, a grain at a time, in the order the engine's header gives it.
void reference(const WallContactColumns& c, std::size_t i, double distance, const Vec3& n,
               contact::ContactTally& t) {
  const double xi = c.radius[i] - distance;
  if (xi <= 0.0 || c.fixed[i]) return;
  const double kn = c.given_stiffness > 0.0
                        ? c.given_stiffness
                        : 4.0 / 3.0 * c.wall_modulus[c.material[i]] * std::sqrt(c.radius[i]);
  const double rate = -dot(c.velocity[i], n);
  const double f_hertz = kn * xi * std::sqrt(xi);
  const double f = std::max(0.0, f_hertz + c.damping * rate);
  c.force[i] += f * n;
  t.wall_energy += 0.4 * kn * xi * xi * std::sqrt(xi);
  t.wall_damping += (f - f_hertz) * rate * c.time_step;
  t.max_overlap_ratio = std::max(t.max_overlap_ratio, xi / c.radius[i]);
  ++t.wall_contacts;
}

TEST(WallContacts, AreThoseOfAGrainAtATime) {
  const std::size_t n = 40;
  const Grains start = grains(n, 11);
  const double moduli[] = {6.0e6, 2.5e7};
  for (const double given : {0.0, 3.0e5}) {
    for (std::size_t begin = 0; begin <= 9; ++begin) {
      for (std::size_t end = begin; end <= n; ++end) {
        Grains fast = start, slow = start;
        auto columns = [&](Grains& g) {
          return WallContactColumns{g.radius.data(),
                                    g.velocity.data(),
                                    g.fixed.data(),
                                    g.material.data(),
                                    moduli,
                                    given,
                                    0.8,
                                    5e-5,
                                    g.force.data()};
        };
        contact::ContactTally t_fast, t_slow;
        t_fast.wall_energy = t_slow.wall_energy = 0.25;  // (the sums go on from what they hold)
        add_wall_contacts(columns(fast), begin, end, fast.distance.data() + begin,
                          fast.normal.data() + begin, t_fast);
        const WallContactColumns c_slow = columns(slow);
        for (std::size_t i = begin; i < end; ++i)
          reference(c_slow, i, slow.distance[i], slow.normal[i], t_slow);
        for (std::size_t i = 0; i < n; ++i) {
          ASSERT_EQ(fast.force[i], slow.force[i])
              << "grain " << i << ", [" << begin << ", " << end << "), k_n given " << given;
        }
        ASSERT_EQ(t_fast.wall_energy, t_slow.wall_energy) << begin << " " << end;
        ASSERT_EQ(t_fast.wall_damping, t_slow.wall_damping) << begin << " " << end;
        ASSERT_EQ(t_fast.max_overlap_ratio, t_slow.max_overlap_ratio) << begin << " " << end;
        ASSERT_EQ(t_fast.wall_contacts, t_slow.wall_contacts) << begin << " " << end;
      }
    }
  }
}

// One grain at rest pressed 0.2 mm into a floor, in a group of eight of which the others are
// apart: the force is k_n xi^(3/2) along the normal, with k_n = (4/3) E* sqrt(r), its energy
// (2/5) k_n xi^(5/2), and no dashpot loss (the grain does not move).
TEST(WallContacts, GiveTheHertzForceOfAGrainAtRest) {
  const double r = 0.0125, xi = 2e-4, e_star = 1.0e7;
  std::vector<double> radius(8, r), distance(8, 2.0 * r);
  distance[5] = r - xi;
  std::vector<Vec3> velocity(8), normal(8, Vec3{0, 0, 1}), force(8);
  std::vector<std::uint8_t> fixed(8, 0);
  std::vector<std::uint16_t> material(8, 0);
  const WallContactColumns c{
      radius.data(), velocity.data(), fixed.data(), material.data(), &e_star, 0.0, 2.0,
      5e-5,          force.data()};
  contact::ContactTally t;
  add_wall_contacts(c, 0, 8, distance.data(), normal.data(), t);
  const double kn = 4.0 / 3.0 * e_star * std::sqrt(r);
  // The tolerance: the loop sees xi as r - (r - xi), off by up to half an ulp of r (9e-19 m,
  // 4e-15 of xi), which xi^(3/2) and xi^(5/2) turn into 7e-15 and 1.1e-14; with the formulas'
  // few roundings each, below 2e-14. 1e-13 leaves room, and a wrong power or factor is far out.
  EXPECT_NEAR(force[5].z, kn * std::pow(xi, 1.5), 1e-13 * kn * std::pow(xi, 1.5));
  EXPECT_EQ(force[5].x, 0.0);
  EXPECT_EQ(force[5].y, 0.0);
  EXPECT_NEAR(t.wall_energy, 0.4 * kn * std::pow(xi, 2.5), 1e-13 * kn * std::pow(xi, 2.5));
  EXPECT_EQ(t.wall_damping, 0.0);
  EXPECT_EQ(t.wall_contacts, 1u);
  for (std::size_t i = 0; i < 8; ++i) {
    if (i != 5) {
      EXPECT_EQ(force[i], Vec3{}) << i;
    }
  }
}

// The bitwise helpers of the flat loops, which clones may use (core/vector_clones.hpp).
TEST(FlatHelpers, ByteMaskSelectAndLaneTests) {
  const std::uint8_t bytes[8] = {0, 1, 2, 0, 128, 255, 0, 7};
  const flat::Mask8 m = flat::byte_mask(bytes);
  for (int l = 0; l < 8; ++l) EXPECT_EQ(m[l], bytes[l] != 0 ? -1 : 0) << l;
  const flat::Double8 a = {-0.0, 1.5, NAN, -2.0, 3.0, INFINITY, 4.0, 5.0};
  const flat::Double8 b = {0.0, -1.5, 7.0, NAN, -3.0, -INFINITY, -0.0, 6.0};
  const flat::Double8 s = flat::select(m, a, b);
  for (int l = 0; l < 8; ++l) {
    const double want = bytes[l] != 0 ? a[l] : b[l];
    EXPECT_EQ(std::signbit(s[l]), std::signbit(want)) << l;
    EXPECT_TRUE(s[l] == want || (std::isnan(s[l]) && std::isnan(want))) << l;
  }
  EXPECT_TRUE(flat::any_set(m));
  EXPECT_FALSE(flat::all_set(m));
  EXPECT_FALSE(flat::any_set(flat::Mask8{}));
  EXPECT_TRUE(flat::all_set(~flat::Mask8{}));
  const flat::Double8 roots = flat::square_root(flat::Double8{} + 2.25);
  for (int l = 0; l < 8; ++l) EXPECT_EQ(roots[l], 1.5);
}

}  // namespace
}  // namespace regolith::sim
