// A mutation fuzzer over every reader of user input: scenes, lune configs, grain tables, the
// LCDB catalog and checkpoints. Each seed file is mutated (bytes flipped, inserted, deleted,
// lines duplicated or cut, numbers replaced by extremes) a bounded number of times with a fixed
// seed; every mutant must be read or refused with InputError, never crash, hang or throw
// anything else. Run by CTest (label safety) and under the sanitizers by .ci/run.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

#include "core/input_error.hpp"
#include "io/checkpoint.hpp"
#include "io/lcdb_catalog.hpp"
#include "io/scene.hpp"
#include "lune/lune_config.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : random_(seed) {}
  std::string operator()(std::string text) {
    const int edits = 1 + static_cast<int>(pick(4));
    for (int e = 0; e < edits; ++e) edit(text);
    return text;
  }

 private:
  std::size_t pick(std::size_t n) { return n ? random_() % n : 0; }
  void edit(std::string& t) {
    static const char* extremes[] = {"nan", "-inf", "1e308", "-1e308", "0", "-0", "1e-320",
                                     "\"\"", "[]", "[1,2]", "true", "18446744073709551616",
                                     "-1", "\"x\"", "{}", "9e9999"};
    const std::size_t at = pick(t.size() + 1);
    switch (pick(7)) {
      case 0:  // flip a byte
        if (!t.empty()) t[pick(t.size())] ^= static_cast<char>(1u << pick(8));
        break;
      case 1:  // insert a random byte
        t.insert(t.begin() + static_cast<std::ptrdiff_t>(at), static_cast<char>(pick(256)));
        break;
      case 2:  // delete a run
        t.erase(at, pick(16));
        break;
      case 3:  // cut the file
        t.resize(at);
        break;
      case 4: {  // replace a number by an extreme
        const std::size_t start = t.find_first_of("0123456789", at);
        if (start == std::string::npos) break;
        const std::size_t end = t.find_first_not_of("0123456789.e-+", start);
        t.replace(start, (end == std::string::npos ? t.size() : end) - start,
                  extremes[pick(std::size(extremes))]);
        break;
      }
      case 5: {  // duplicate a line
        const std::size_t begin = t.rfind('\n', at == 0 ? 0 : at - 1);
        const std::size_t b = begin == std::string::npos ? 0 : begin + 1;
        const std::size_t e = t.find('\n', b);
        if (e != std::string::npos) t.insert(b, t.substr(b, e - b + 1));
        break;
      }
      default:  // swap two bytes
        if (t.size() > 1) std::swap(t[pick(t.size())], t[pick(t.size())]);
        break;
    }
  }
  std::mt19937_64 random_;
};

// How many mutants per seed file: REGOLITH_FUZZ_ITERATIONS, default 2000 (a few seconds).
int iterations() {
  const char* n = std::getenv("REGOLITH_FUZZ_ITERATIONS");
  return n ? std::max(1, std::atoi(n)) : 2000;
}

void fuzz(const std::string& name, const std::string& seed_text, const fs::path& file,
          const std::function<void(const fs::path&)>& reader) {
  Mutator mutate(std::hash<std::string>{}(name));
  std::size_t refused = 0, read_ok = 0;
  for (int k = 0; k < iterations(); ++k) {
    const std::string mutant = mutate(seed_text);
    {
      std::ofstream out(file, std::ios::binary | std::ios::trunc);
      out << mutant;
    }
    try {
      reader(file);
      ++read_ok;
    } catch (const regolith::InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << name << " mutant " << k << " threw " << typeid(e).name() << ": "
                    << e.what() << "\n--- input ---\n"
                    << mutant.substr(0, 2000);
    }
  }
  // The fuzzer must reach both sides: a fuzzer whose every mutant is refused tests nothing.
  EXPECT_GT(refused, 0u) << name;
  std::cout << name << ": " << read_ok << " read, " << refused << " refused\n";
}

class FuzzInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("regolith-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const fs::path source_ = REGOLITH_SOURCE_DIR;
};

TEST_F(FuzzInputs, ScenesAreReadOrRefusedByName) {
  fs::copy_file(source_ / "examples/pile_in_box_grains.csv", dir_ / "pile_in_box_grains.csv");
  for (const char* scene : {"binary_collision.toml", "oblique_impact.toml"}) {
    fuzz(scene, read(source_ / "examples" / scene), dir_ / "scene.toml",
         [](const fs::path& p) { regolith::io::load_scene(p); });
  }
}

TEST_F(FuzzInputs, GrainTablesAreReadOrRefusedByName) {
  std::string grains = read(source_ / "examples/pile_in_box_grains.csv");
  grains.resize(std::min<std::size_t>(grains.size(), 4000));
  grains.resize(grains.rfind('\n') + 1);
  std::ofstream(dir_ / "scene.toml") << "[run]\nduration = 0.001\n[grains]\nfile = \"g.csv\"\n";
  const fs::path scene = dir_ / "scene.toml";
  fuzz("grain table", grains, dir_ / "g.csv",
       [&](const fs::path&) { regolith::io::load_scene(scene); });
}

TEST_F(FuzzInputs, LuneConfigsAreReadOrRefusedByName) {
  for (const char* config : {"lune/tiny_lune.toml", "lune/paper_lune.toml"}) {
    fuzz(config, read(source_ / "examples" / config), dir_ / "lune.toml",
         [](const fs::path& p) { regolith::lune::load_lune_config(p); });
  }
}

TEST_F(FuzzInputs, CatalogsAreReadOrRefusedByName) {
  std::string catalog = read(source_ / "data/lcdb/lcdb_spin_diameter.csv");
  catalog.resize(catalog.find('\n', 6000) + 1);
  fuzz("LCDB catalog", catalog, dir_ / "catalog.csv", [](const fs::path& p) {
    regolith::io::read_lcdb_catalog(p, regolith::io::CatalogFilter{});
  });
}

TEST_F(FuzzInputs, CheckpointsAreReadOrRefusedByName) {
  regolith::sim::Snapshot s;
  for (std::uint64_t i = 0; i < 4; ++i) {
    s.grains.add_grain(i, {0.03 * static_cast<double>(i), 0, 0}, {0.1, 0, 0}, {}, 0.01, 3200.0,
                       false, 0);
  }
  s.time = 1.5;
  s.steps = 7;
  regolith::io::write_checkpoint(dir_ / "seed.ckpt", s, {{"driver", "{\"stage\": 1}"}});
  fuzz("checkpoint", read(dir_ / "seed.ckpt"), dir_ / "c.ckpt",
       [](const fs::path& p) { regolith::io::read_checkpoint_file(p); });
}

}  // namespace
