// The shapes' surface pass (issue 26): every facet centroid's polyhedron gravity against every
// edge and facet, O(facets^2), for each model in a folder, on each thread count: wall seconds
// and facet-pairs per second (centroids x (edges + facets) per second), median of the repeats.
//
// Usage: regolith_shape_benchmark [--models data/shapes] [--threads 1 2] [--repeats 3]

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "shape/polyhedron.hpp"
#include "shape/surface_failure.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Facet-pairs per second of the shapes' surface pass"};
  std::string models = "data/shapes";
  std::vector<int> threads{1, 2};
  int repeats = 3;
  std::size_t max_facets = 60000;
  app.add_option("--models", models, "Folder of OBJ models (km)")->capture_default_str();
  app.add_option("--threads", threads, "Thread counts")->capture_default_str();
  app.add_option("--repeats", repeats, "Repeats (median, min, max)")->capture_default_str();
  app.add_option("--max-facets", max_facets, "Skip models with more facets")
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(models))
      if (e.path().extension() == ".obj") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& file : files) {
      const regolith::shape::Polyhedron read = regolith::shape::read_obj(file, 1000.0);
      if (read.facets.size() > max_facets) continue;
      const auto mesh = regolith::shape::in_principal_frame(read, regolith::shape::mass_properties(read));
      const double facets = static_cast<double>(mesh.facets.size());
      const double pairs = facets * (1.5 * facets + facets);  // edges = 3F/2 on a closed mesh
      for (const int t : threads) {
        omp_set_num_threads(t);
        std::vector<double> walls;
        for (int r = 0; r < repeats; ++r) {
          const auto t0 = std::chrono::steady_clock::now();
          const regolith::shape::SurfaceModel model(mesh, 2000.0);
          walls.push_back(
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(walls.begin(), walls.end());
        const double median = walls[walls.size() / 2];
        fmt::print("{:<42} {:>6} facets, {} thread{}: {:.3g} s (min {:.3g}, max {:.3g}); {:.3g} "
                   "facet-pairs/s\n",
                   file.filename().string(), mesh.facets.size(), t, t > 1 ? "s" : " ", median,
                   walls.front(), walls.back(), pairs / median);
      }
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "regolith_shape_benchmark: {}\n", e.what());
    return 1;
  }
  return 0;
}
