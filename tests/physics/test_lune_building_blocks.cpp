// The pieces the lune run is built from, each against its closed form: the Stokes drag, the
// ledger across grain removal and protocol changes, the closing side walls, the lattice, the
// layer tags and the width angle; and the config's strictness and round trip.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/random.hpp"
#include "dynamics/stokes_drag.hpp"
#include "lune/lune_config.hpp"
#include "lune/lune_packing.hpp"
#include "lune/repose_angle.hpp"
#include "lune/spin_protocol.hpp"
#include "scenario/lune_geometry.hpp"
#include "two_grains.hpp"

namespace regolith::lune {
namespace {

using testing::Grain;
using testing::make_simulation;

TEST(StokesDrag, VelocityRelaxesExponentiallyAndTheLedgerBalances) {
  const double tau = 0.05;
  std::vector<std::unique_ptr<dynamics::ExternalField>> fields;
  fields.push_back(std::make_unique<dynamics::StokesDrag>(tau));
  auto sim = make_simulation({{{0, 0, 0}, {0.3, -0.1, 0.2}, {}, 0.01, 3200, false}},
                             testing::elastic_hertz(), 1e-4, std::move(fields));
  const double e0 = sim->energy().total();
  sim->run(1000);  // 0.1 s = 2 tau
  const Vec3 v = sim->state().velocity[0];
  const double decay = std::exp(-sim->time() / tau);
  // Verlet with the predicted velocity is second order: error ~ (dt / tau)^2 per unit time.
  EXPECT_NEAR(v.x / (0.3 * decay), 1.0, 1e-5);
  EXPECT_NEAR(v.z / (0.2 * decay), 1.0, 1e-5);
  EXPECT_NEAR(sim->energy().total() / e0, 1.0, 1e-5);
}

TEST(GrainRemoval, CarriesItsEnergyOffAndKeepsTheRest) {
  std::vector<Grain> grains{{{0, 0, 0.01}, {}, {}, 0.01, 3200, true},
                            {{0, 0, 0.0299}, {}, {}, 0.01, 3200, false},
                            {{0, 0, 0.5}, {0.02, 0, 0.1}, {0, 1, 0}, 0.01, 3200, false}};
  auto sim = make_simulation(grains, testing::elastic_hertz(), 1e-5, testing::earth_gravity());
  sim->run(100);
  const double before = sim->energy().total();
  const Vec3 v = sim->state().velocity[2];
  const Vec3 w = sim->state().angular_velocity[2];
  const double z = sim->state().position[2].z;
  const double m = sim->state().mass[2];
  const state::ParticleState gone = sim->remove_grains({0, 0, 1});
  ASSERT_EQ(gone.owned, 1u);
  EXPECT_EQ(gone.id[0], 2u);
  EXPECT_EQ(sim->state().owned, 2u);
  const double expected = 0.5 * m * norm2(v) + 0.2 * m * 1e-4 * norm2(w) + m * 9.81 * z;
  EXPECT_NEAR(sim->energy().carried_off / expected, 1.0, 1e-12);
  EXPECT_NEAR(sim->energy().total(), before, 1e-12 * std::abs(before));
  sim->run(100);  // the remaining pair goes on in contact
  EXPECT_GT(sim->last_tally().contacts, 0u);
}

TEST(ProtocolChange, IsBookedAsSuppliedSoTheTotalStaysContinuous) {
  std::vector<Grain> grains{{{0, 0, 0.01}, {}, {}, 0.01, 3200, true},
                            {{0, 0, 0.0298}, {}, {}, 0.01, 3200, false}};
  auto sim = make_simulation(grains, testing::elastic_hertz(), 1e-5, testing::earth_gravity());
  sim->run(500);
  const double total = sim->energy().total();
  sim::Snapshot snapshot = sim->snapshot();
  snapshot.grains.velocity[1] = {0.05, 0, 0};  // the protocol re-randomises a velocity
  sim::SimulationSetup setup = testing::make_setup(grains, testing::elastic_hertz(), 1e-5);
  setup.fields.push_back(std::make_unique<dynamics::UniformGravity>(Vec3{0, 0, -0.981}));
  sim::Simulation next(std::move(setup));
  next.continue_from(snapshot, sim->energy().mechanical());
  EXPECT_NEAR(next.energy().total(), total, 1e-12 * std::abs(total));
  EXPECT_NE(next.energy().supplied, 0.0);
  const double after_change = next.energy().total();
  next.run(2000);
  // After the change only Verlet's error moves the total: second order, with dt = 1e-5 s about
  // 1/1000 of this loaded contact's period (~0.01 s), so far below 1e-4 of it. (The booking itself
  // is checked to 1e-12 above: unbooked, the 0.05 m/s kick would be a 0.4 % jump.)
  EXPECT_NEAR(next.energy().total() / after_change, 1.0, 1e-4);
}

TEST(LuneSideWall, ClosesFromFlatPlanesOntoTheLune) {
  const scenario::LuneGeometry lune{1.0, 0.2};
  const scenario::WallClosing closing{0.5, 1.0, 2.0};
  scenario::LuneSideWall wall(lune, 1, closing);
  const auto fixed = scenario::lune_side_wall(lune, 1);
  Vec3 n;
  const Vec3 p{0.4, 0.0, 0.05};
  wall.set_time(0.5);  // before the start: the plane y = 0.5
  EXPECT_NEAR(wall.signed_distance(p, n), 0.5, 1e-15);
  EXPECT_NEAR(n.y, -1.0, 1e-15);
  wall.set_time(2.0);  // half way: half-width midway between 0.5 and the lune's
  const double w_lune = 0.5 * lune.width(p.x, p.z);
  EXPECT_NEAR(wall.signed_distance({p.x, 0.5 * (0.5 + w_lune), p.z}, n), 0.0, 1e-15);
  wall.set_time(3.5);  // closed: the lune's wall
  Vec3 m;
  EXPECT_DOUBLE_EQ(wall.signed_distance(p, n), fixed->signed_distance(p, m));
  EXPECT_EQ(n, m);
}

TEST(LuneSideWall, ItsCheapBoundNeverSkipsAContact) {
  const scenario::LuneGeometry lune{1.6, 0.11};
  RandomStream random(42);
  std::size_t skipped = 0;
  for (double closed_at : {0.0, 0.5, 1.0}) {
    scenario::LuneSideWall wall(lune, random.uniform() < 0.5 ? 1 : -1, {0.2, 0.0, 1.0});
    wall.set_time(closed_at);
    for (int k = 0; k < 200000; ++k) {
      const Vec3 x{random.uniform(-0.5 * pi * 1.6, 0.5 * pi * 1.6), random.uniform(-0.2, 0.2),
                   random.uniform(0.0, 0.5)};
      const double radius = random.uniform(0.005, 0.02);
      Vec3 n;
      const bool touches = wall.signed_distance(x, n) < radius;
      const bool may = wall.may_touch(x, radius);
      if (touches) {
        EXPECT_TRUE(may) << x.x << " " << x.y << " " << x.z << " " << radius;
      }
      skipped += !may;
    }
  }
  EXPECT_GT(skipped, 300000u);  // and it does skip most of the far ones
}

LuneConfig small_config() {
  return parse_lune_config(
      "[body]\ncore_radius = 0.3\nregolith_thickness = 0.1\n[grains]\ncount = 500\n", "test", ".");
}

TEST(LuneConfig, WidthAngleFillsTheLayerOfTheMappedLune) {
  const LuneConfig c = small_config();
  // Integrate the lune's width w(x, z) = (R + z) cos(x / R) d_lambda over the layer, by midpoints.
  const double r = c.body.core_radius, h = c.body.regolith_thickness;
  double volume = 0.0;
  const int n = 400;
  for (int i = 0; i < n; ++i) {
    const double x = -0.5 * pi * r + (i + 0.5) * pi * r / n;
    for (int k = 0; k < n; ++k) {
      const double z = (k + 0.5) * h / n;
      volume += c.lune().width(x, z) * (pi * r / n) * (h / n);
    }
  }
  const double grains = 500 * pi / 6.0 * (std::pow(0.03, 4) - std::pow(0.02, 4)) / (4 * 0.01);
  // Midpoint rule on 400 x 400 cells: relative error ~ (pi/400)^2 / 24 ~ 3e-6 in x, exact in z.
  EXPECT_NEAR(grains / (volume * c.body.filling_fraction), 1.0, 1e-4);
}

TEST(LuneConfig, UnknownKeysAndImpossibleValuesAreNamed) {
  auto error_of = [](const std::string& text) {
    try {
      parse_lune_config(text, "cfg.toml", ".");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("[grains]\ncout = 10\n").find("did you mean grains.count"), std::string::npos);
  EXPECT_NE(error_of("[body]\ncore_radius = -1.0\n").find("body.core_radius"), std::string::npos);
  EXPECT_NE(error_of("[settle]\ngravity_stages = [1.0, 2.0]\n").find("strictly decreasing"),
            std::string::npos);
  EXPECT_NE(error_of("[grains]\ncount = 5\n").find("less than one grain"), std::string::npos);
  EXPECT_NE(error_of("[run]\nbond = 1.0\n[run.contact]\ntensile_strength = 5.0\n").find("give one"),
            std::string::npos);
}

TEST(LuneConfig, ResolvedFileReadsBackToTheSameConfig) {
  LuneConfig c = parse_lune_config(
      "[body]\ncore_radius = 0.3\nregolith_thickness = 0.1\n[grains]\ncount = 500\n[run]\n"
      "bond = 2.0\nspin = 0.8\n",
      "test", ".");
  const std::string once = resolved_toml(c);
  const LuneConfig again = parse_lune_config(once, "resolved", ".");
  EXPECT_EQ(resolved_toml(again), once);
  EXPECT_DOUBLE_EQ(again.run.bond, 2.0);
  EXPECT_EQ(again.settle.gravity_stages, c.settle.gravity_stages);
  // Decades from 9.81 down to the body's gravity order.
  EXPECT_DOUBLE_EQ(c.settle.gravity_stages.front(), 9.81);
  EXPECT_GE(c.settle.gravity_stages.back(), c.body.surface_gravity());
  EXPECT_LT(c.settle.gravity_stages.back() / 10.0, c.body.surface_gravity());
}

TEST(InitialLattice, IsTheConfiguredHcpInsideTheBoxWithoutContacts) {
  const LuneConfig c = small_config();
  const Lattice lattice = initial_lattice(c);
  const auto& g = lattice.grains;
  ASSERT_EQ(g.owned, 500u);
  const double a = c.settle.lattice_spacing * c.grains.diameter_max;
  double nearest = 1e9;
  for (std::size_t i = 0; i < g.owned; ++i) {
    EXPECT_GE(2 * g.radius[i], c.grains.diameter_min);
    EXPECT_LE(2 * g.radius[i], c.grains.diameter_max);
    EXPECT_LT(std::abs(g.position[i].y) + g.radius[i], lattice.start_half_width);
    EXPECT_LT(std::abs(g.position[i].x), 0.5 * pi * c.body.core_radius);
    EXPECT_GT(g.position[i].z - g.radius[i], 0.0);
    for (std::size_t j = i + 1; j < g.owned; ++j) {
      nearest = std::min(nearest, norm(g.position[j] - g.position[i]));
    }
  }
  EXPECT_NEAR(nearest / a, 1.0, 1e-9);  // HCP: every nearest neighbour at the spacing
  // Sites are thinned to the lune's width, so the share of grains beyond 60 deg is the share of
  // the lune's area there, 1 - sin(60 deg) = 0.134 (binomial spread over 500 grains ~0.015; the
  // partial top layer, filled from the equator out, takes a little off).
  std::size_t polar = 0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    polar += std::abs(g.position[i].x / c.body.core_radius) > pi / 3.0;
  }
  EXPECT_NEAR(static_cast<double>(polar) / 500.0, 1.0 - std::sin(pi / 3.0), 0.04);
}

TEST(LayerTags, FloorIsFixedAndOnlyUncoveredGrainsAreUppermost) {
  state::ParticleState g;
  g.add_grain(0, {0, 0, 0.0100}, {}, {}, 0.01, 3200, false);     // on the floor
  g.add_grain(1, {0, 0, 0.0299}, {}, {}, 0.01, 3200, false);     // on top of it
  g.add_grain(2, {0.05, 0, 0.0105}, {}, {}, 0.01, 3200, false);  // alone, near the floor
  g.add_grain(3, {0.005, 0, 0.049}, {}, {}, 0.01, 3200, false);  // covers grain 1
  EXPECT_EQ(fix_floor_grains(g, 0.001), 2u);
  EXPECT_TRUE(g.fixed[0] && g.fixed[2] && !g.fixed[1] && !g.fixed[3]);
  EXPECT_EQ(g.inverse_mass[0], 0.0);
  EXPECT_EQ(tag_uppermost_layer(g), 1u);
  EXPECT_EQ(g.tag[3], uppermost_layer);
  EXPECT_EQ(g.tag[1], bulk);
  EXPECT_EQ(g.tag[0], floor_layer);
}

}  // namespace
}  // namespace regolith::lune

namespace regolith::lune {
namespace {

TEST(SpinProtocol, RaisesByStepsWithRampsAndFreezes) {
  SpinProtocol p;
  p.spin_up = true;
  p.critical = 0.85;
  p.start = 0.9;
  p.step = 0.1;
  p.end = 1.1;
  p.interval = 10.0;
  p.ramp = 2.0;
  EXPECT_DOUBLE_EQ(p.spin(0.0), 0.9 * 0.85);
  EXPECT_DOUBLE_EQ(p.spin(9.99), 0.9 * 0.85);
  EXPECT_NEAR(p.spin(11.0), 0.95 * 0.85, 1e-15);  // half way up the first ramp
  EXPECT_NEAR(p.spin(15.0), 1.0 * 0.85, 1e-15);
  EXPECT_NEAR(p.spin(25.0), 1.1 * 0.85, 1e-15);
  EXPECT_NEAR(p.spin(500.0), 1.1 * 0.85, 1e-15);  // stays at the last level
  EXPECT_TRUE(p.raising(15.0));
  EXPECT_FALSE(p.raising(25.0));
  // The rate integrates to the levels (midpoint rule over the ramps is exact: constant rate).
  double integral = 0.0;
  const double dt = 1e-3;
  for (double t = 0.5 * dt; t < 40.0; t += dt) integral += p.spin_rate(t) * dt;
  EXPECT_NEAR(integral, p.spin(40.0) - p.spin(0.0), 1e-9);
  // Frozen at t = 11: the spin stays there, its rate is zero.
  EXPECT_NEAR(p.spin(30.0, 11.0), 0.95 * 0.85, 1e-15);
  EXPECT_EQ(p.spin_rate(11.5, 11.0), 0.0);
  SpinProtocol held;
  held.hold = 0.7;
  EXPECT_EQ(held.spin(123.0), 0.7);
  EXPECT_EQ(held.spin_rate(123.0), 0.0);
}

TEST(SpinProtocol, GoesOnPastTheEndInFinerSteps) {
  SpinProtocol p;
  p.spin_up = true;
  p.critical = 0.85;
  p.start = 0.9;
  p.step = 0.1;
  p.end = 1.0;
  p.interval = 100.0;
  p.ramp = 1.0;
  p.beyond_step = 0.02;
  p.beyond_interval = 50.0;
  p.beyond_end = 1.1;
  // Coarse: 0.9 until 100 s, 1.0 from 101 s, held one whole interval, to 200 s.
  EXPECT_NEAR(p.spin(150.0), 1.0 * 0.85, 1e-15);
  EXPECT_NEAR(p.spin(199.9), 1.0 * 0.85, 1e-15);
  // Fine: +0.02 at 200 s (over the ramp), at 250 s, ... up to 1.1 (five raises).
  EXPECT_NEAR(p.spin(200.5), 1.01 * 0.85, 1e-15);
  EXPECT_NEAR(p.spin(230.0), 1.02 * 0.85, 1e-15);
  EXPECT_NEAR(p.spin(280.0), 1.04 * 0.85, 1e-15);
  EXPECT_TRUE(p.raising(280.0));
  EXPECT_NEAR(p.spin(420.0), 1.1 * 0.85, 1e-15);
  EXPECT_NEAR(p.spin(5000.0), 1.1 * 0.85, 1e-15);
  EXPECT_FALSE(p.raising(420.0));
  double integral = 0.0;
  const double dt = 1e-3;
  for (double t = 0.5 * dt; t < 500.0; t += dt) integral += p.spin_rate(t) * dt;
  EXPECT_NEAR(integral, p.spin(500.0) - p.spin(0.0), 1e-9);
  EXPECT_NEAR(p.spin(600.0, 260.0), 1.04 * 0.85, 1e-15);  // frozen in the fine phase
}

}  // namespace
}  // namespace regolith::lune

namespace regolith::lune {
namespace {

TEST(HeapFit, RecoversTheSlopeOfAPlateauRampFloorProfile) {
  // A crest plateau at 0.2 m, a 30 deg ramp, the floor at 0.02 m, sampled every 1 cm, with a
  // +-2 mm saw-tooth roughness: the fit over 20..80 % of the height sees only the ramp.
  const double slope = std::tan(pi / 6.0);
  std::vector<std::pair<double, double>> profile;
  for (int k = 0; k < 100; ++k) {
    const double x = 0.005 + 0.01 * k;
    const double ramp = 0.2 - slope * (x - 0.1);
    const double h = std::clamp(ramp, 0.02, 0.2) + (k % 2 == 0 ? 0.002 : -0.002);
    profile.push_back({x, h});
  }
  double error = 0.0;
  const double angle = fit_heap_angle(profile, error);
  EXPECT_NEAR(angle, pi / 6.0, 2.0 * error + 1e-3);
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 0.01);  // rad
  std::vector<std::pair<double, double>> flat{{0.0, 0.1}, {0.1, 0.1}};
  EXPECT_THROW(fit_heap_angle(flat, error), std::invalid_argument);
}

}  // namespace
}  // namespace regolith::lune
