#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "box_scene.hpp"
#include "core/input_error.hpp"
#include "dynamics/external_field.hpp"
#include "io/checkpoint.hpp"

namespace regolith::testing {
namespace {

// A frictional, cohesive pile with rolling resistance: every kind of contact history is live.
std::unique_ptr<sim::Simulation> pile() {
  auto grains = lattice_grains(5, 5, 4, 0.026, 0.01, 0.0125, 0.2, 3);
  auto p = frictional_rolling(1e8);
  p.normal_damping = 0.5;
  p.tensile_strength = 20.0;
  contact::WallParameters wall;
  wall.youngs_modulus = 1e8;
  wall.normal_damping = 1.0;
  auto fields = earth_gravity();
  return make_simulation(grains, p, 2e-5, std::move(fields), box_walls(0.13, 0.13, 0.3), wall);
}

std::filesystem::path temp_file(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

TEST(Checkpoint, RestoredRunContinuesBitForBit) {
  auto original = pile();
  original->run(3000);
  const auto path = temp_file("regolith_checkpoint_test.ckpt");
  io::write_checkpoint(path, original->snapshot());
  original->run(3000);

  auto resumed = pile();  // the same setup, fresh from t = 0
  resumed->restore(io::read_checkpoint(path));
  resumed->run(3000);
  ASSERT_GT(original->last_tally().contacts, 10u);  // histories are in play
  EXPECT_EQ(resumed->steps_taken(), original->steps_taken());
  EXPECT_EQ(resumed->time(), original->time());
  for (std::size_t i = 0; i < original->state().owned; ++i) {
    ASSERT_EQ(resumed->state().position[i], original->state().position[i]) << "grain " << i;
    ASSERT_EQ(resumed->state().velocity[i], original->state().velocity[i]) << "grain " << i;
    ASSERT_EQ(resumed->state().angular_velocity[i], original->state().angular_velocity[i]);
  }
  EXPECT_EQ(resumed->energy().total(), original->energy().total());
  std::filesystem::remove(path);
}

TEST(Checkpoint, TruncatedOrCorruptedFilesAreRefused) {
  auto sim = pile();
  sim->run(100);
  const auto path = temp_file("regolith_checkpoint_bad.ckpt");
  io::write_checkpoint(path, sim->snapshot());
  std::string bytes;
  {
    std::ifstream in(path, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  auto expect_refused = [&](const std::string& content, const char* needle) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << content;
    try {
      io::read_checkpoint(path);
      FAIL() << "expected InputError for " << needle;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_refused(bytes.substr(0, bytes.size() / 2), "truncated");
  std::string flipped = bytes;
  flipped[bytes.size() - 100] ^= 0x5a;
  expect_refused(flipped, "checksum mismatch");
  expect_refused("not a checkpoint at all, just text", "not a regolith checkpoint");
  std::filesystem::remove(path);
}

TEST(Checkpoint, RefusesASnapshotOfOtherGrains) {
  auto sim = pile();
  auto snapshot = sim->snapshot();
  snapshot.grains.id[0] = 999;
  EXPECT_THROW(sim->restore(snapshot), InputError);
}

}  // namespace
}  // namespace regolith::testing
