#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "dynamics/external_field.hpp"
#include "dynamics/wall.hpp"
#include "two_grains.hpp"

namespace regolith::testing {
namespace {

std::unique_ptr<sim::Simulation> falling_grain(std::unique_ptr<dynamics::Wall> wall, Vec3 start) {
  auto fields = earth_gravity();
  std::vector<std::unique_ptr<dynamics::Wall>> walls;
  walls.push_back(std::move(wall));
  contact::WallParameters w;
  w.youngs_modulus = 1e8;
  return make_simulation({{start, {0.3, 0.1, 0.0}, {}, 0.01}}, elastic_hertz(), 2e-6,
                         std::move(fields), std::move(walls), w);
}

// A general surface given by its signed distance must act exactly like the analytic plane
// it describes.
// A wall that rules grains out by a bound first, as the lune's side walls do.
class BoundedPlane final : public dynamics::Wall {
 public:
  double signed_distance(const Vec3& x, Vec3& normal) const override {
    normal = {0.0, 0.0, 1.0};
    return x.z;
  }
  std::string describe() const override { return "bounded plane z = 0"; }
  bool may_touch(const Vec3& x, double radius) const override { return x.z < 2.0 * radius; }
};

// The force loop asks a wall for a block of grains at once: the same distance and normal as one
// grain at a time, and for a grain that may_touch rules out its radius (no overlap).
TEST(Walls, DistancesOfABlockMatchOneGrainAtATime) {
  const dynamics::PlaneWall plane({0.1, -0.2, 0.3}, {1.0, 2.0, -0.5});
  const BoundedPlane bounded;
  std::vector<Vec3> x{{0.0, 0.0, 0.005}, {0.3, -1.0, 2.0}, {1.0, 0.5, -0.01}};
  std::vector<double> radius{0.01, 0.02, 0.015};
  // More grains, so that the plane's loop of eight at a time runs as well as its tail.
  for (int k = 3; k < 27; ++k) {
    x.push_back({0.37 * k - 4.0, std::sin(1.3 * k), 0.011 * (k % 5) - 0.02});
    radius.push_back(0.01 + 0.0003 * k);
  }
  for (const dynamics::Wall* wall :
       {static_cast<const dynamics::Wall*>(&plane), static_cast<const dynamics::Wall*>(&bounded)}) {
    double distance[27];
    Vec3 normal[27];
    wall->signed_distances(x.data(), radius.data(), x.size(), distance, normal);
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (!wall->may_touch(x[k], radius[k])) {
        EXPECT_EQ(distance[k], radius[k]) << wall->describe() << ", grain " << k;
        continue;
      }
      Vec3 n;
      EXPECT_EQ(distance[k], wall->signed_distance(x[k], n)) << wall->describe() << ", grain " << k;
      EXPECT_EQ(normal[k], n) << wall->describe() << ", grain " << k;
    }
  }
  // The bounded wall does rule the far grain out, so both branches above ran.
  EXPECT_FALSE(bounded.may_touch(x[1], radius[1]));
}

TEST(Walls, SurfaceWallOfAPlaneMatchesThePlaneWallBitForBit) {
  auto plane = falling_grain(std::make_unique<dynamics::PlaneWall>(Vec3{0, 0, 0}, Vec3{0, 0, 1}),
                             {0, 0, 0.05});
  auto surface = falling_grain(std::make_unique<dynamics::SurfaceWall>(
                                   [](const Vec3& x, Vec3& n) {
                                     n = {0, 0, 1};
                                     return x.z;
                                   },
                                   "z = 0"),
                               {0, 0, 0.05});
  bool bounced = false;
  for (int k = 0; k < 1000; ++k) {
    plane->run(100);
    surface->run(100);
    bounced |= plane->last_tally().wall_contacts > 0;
  }
  EXPECT_TRUE(bounced);
  EXPECT_EQ(plane->state().position[0], surface->state().position[0]);
  EXPECT_EQ(plane->state().velocity[0], surface->state().velocity[0]);
}

// A wall of more faces than the force loop has room for is refused when the simulation is set
// up, by name, not written past its scratch.
class ManyFacedWall final : public dynamics::Wall {
 public:
  double signed_distance(const Vec3& x, Vec3& normal) const override {
    normal = {0.0, 0.0, 1.0};
    return x.z;
  }
  std::string describe() const override { return "three-faced test wall"; }
  std::size_t faces() const override { return 3; }
};

TEST(Walls, AWallOfTooManyFacesIsRefusedByName) {
  try {
    falling_grain(std::make_unique<ManyFacedWall>(), {0, 0, 0.05});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("three-faced test wall has 3 faces"), std::string::npos)
        << e.what();
  }
}

// A grain inside a spherical bowl (a curved SurfaceWall) bounces about without damping: it never
// leaves the bowl and the ledger's total is conserved.
TEST(Walls, GrainInASphericalBowlStaysInsideAndConservesEnergy) {
  const double bowl = 0.1;  // [m]
  auto sim = falling_grain(std::make_unique<dynamics::SurfaceWall>(
                               [bowl](const Vec3& x, Vec3& n) {
                                 const double r = norm(x);
                                 n = r > 0.0 ? -1.0 * x / r : Vec3{0, 0, 1};
                                 return bowl - r;
                               },
                               "inside of a sphere"),
                           {0.02, 0.0, 0.0});
  const double e0 = sim->energy().total();
  double worst = 0.0;
  int bounces = 0;
  bool touching = false;
  for (int k = 0; k < 20000; ++k) {
    sim->run(10);  // 0.4 s in all
    worst = std::max(worst, std::abs(sim->energy().total() - e0));
    ASSERT_LT(norm(sim->state().position[0]), bowl);
    const bool now = sim->last_tally().wall_contacts > 0;
    bounces += now && !touching;
    touching = now;
  }
  EXPECT_GE(bounces, 2);
  EXPECT_LT(worst / std::abs(e0), 1e-4);
}

}  // namespace
}  // namespace regolith::testing
