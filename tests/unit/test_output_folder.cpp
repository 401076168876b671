// The output-folder rules (io/output_folder.hpp, lune/lune_folder.hpp): which names an
// --overwrite may remove, and that it removes those and nothing else.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/input_error.hpp"
#include "io/output_folder.hpp"
#include "lune/lune_folder.hpp"

namespace regolith::io {
namespace {

namespace fs = std::filesystem;

TEST(OutputFolder, RecordedNamesMatchWithinOnePathPart) {
  EXPECT_TRUE(matches_recorded_name("energy.csv", "energy.csv"));
  EXPECT_FALSE(matches_recorded_name("energy.csv", "energy.csv.bak"));
  EXPECT_TRUE(matches_recorded_name("*_grains.csv", "settle_9.81_grains.csv"));
  EXPECT_FALSE(matches_recorded_name("*_grains.csv", "snapshots/x_grains.csv"));  // '*' stops at '/'
  EXPECT_TRUE(matches_recorded_name("snapshots/grains_*.vtp", "snapshots/grains_000012.vtp"));
  EXPECT_FALSE(matches_recorded_name("snapshots/grains_*.vtp", "snapshots/notes.vtp"));
  EXPECT_FALSE(matches_recorded_name("*.png", "mine/figure.png"));
}

TEST(OutputFolder, AnOverwriteRemovesOnlyWhatTheOutputWrote) {
  const fs::path dir = fs::temp_directory_path() / ("regolith-folder-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  {
    OutputFolder folder = OutputFolder::claim(dir, "run", false);
    folder.record("energy.csv");
    folder.record("grains_*.csv");
    std::ofstream(dir / "energy.csv") << "x";
    std::ofstream(dir / "grains_000001.csv") << "x";
    std::ofstream(dir / "notes.txt") << "mine";  // the user's, added later
    fs::create_directory(dir / "mine");
    std::ofstream(dir / "mine" / "grains_000001.csv") << "mine";
    folder.complete();
  }
  EXPECT_THROW(OutputFolder::check_new(dir, "run", false), InputError);     // needs --overwrite
  EXPECT_THROW(OutputFolder::check_new(dir, "lune", true), InputError);     // another kind
  OutputFolder again = OutputFolder::claim(dir, "run", true);
  EXPECT_EQ(again.remove_recorded_files(), 2u);
  EXPECT_FALSE(fs::exists(dir / "energy.csv"));
  EXPECT_FALSE(fs::exists(dir / "grains_000001.csv"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "mine" / "grains_000001.csv"));
  fs::remove_all(dir);
}

// The driver keeps its newest checkpoints and resumes from them: a file of the user's in the
// same folder is neither read nor removed.
TEST(OutputFolder, TheDriverPrunesAndReadsOnlyItsOwnCheckpoints) {
  const fs::path dir =
      fs::temp_directory_path() / ("regolith-checkpoints-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "checkpoints");
  for (const char* name : {"checkpoint_000000000010.ckpt", "checkpoint_000000000020.ckpt",
                           "checkpoint_000000000030.ckpt", "mine.ckpt", "zz_mine.ckpt"}) {
    std::ofstream(dir / "checkpoints" / name) << "x";
  }
  const auto found = lune::checkpoints_newest_first(dir / "checkpoints");
  ASSERT_EQ(found.size(), 3u);
  EXPECT_EQ(found.front().filename(), "checkpoint_000000000030.ckpt");
  EXPECT_EQ(found.back().filename(), "checkpoint_000000000010.ckpt");
  lune::keep_newest_checkpoints(dir / "checkpoints", 1);
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "checkpoint_000000000030.ckpt"));
  EXPECT_FALSE(fs::exists(dir / "checkpoints" / "checkpoint_000000000020.ckpt"));
  EXPECT_FALSE(fs::exists(dir / "checkpoints" / "checkpoint_000000000010.ckpt"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "mine.ckpt"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "zz_mine.ckpt"));
  EXPECT_TRUE(lune::has_checkpoint(dir));
  fs::remove(dir / "checkpoints" / "checkpoint_000000000030.ckpt");
  EXPECT_FALSE(lune::has_checkpoint(dir));  // the user's files are not the run's checkpoints
  fs::remove_all(dir);
}

}  // namespace
}  // namespace regolith::io
