// The output-folder rules (io/output_folder.hpp): which names an --overwrite may remove, and that
// it removes those and nothing else.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "core/input_error.hpp"
#include "io/output_folder.hpp"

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

}  // namespace
}  // namespace regolith::io
