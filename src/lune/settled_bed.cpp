#include "lune/settled_bed.hpp"

#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/checkpoint.hpp"

namespace regolith::lune {

namespace fs = std::filesystem;

sim::Snapshot load_settled_bed(const LuneConfig& c) {
  fs::path dir = c.run.settled;
  if (dir.is_relative()) dir = c.base_directory / dir;
  const fs::path file = dir / "settled.ckpt";
  io::Checkpoint settled = io::read_checkpoint_file(file);
  const auto it = settled.attachments.find("config");
  if (it == settled.attachments.end()) {
    throw InputError(fmt::format("{}: not a settled bed (no config attached)", file.string()));
  }
  const LuneConfig bed = parse_lune_config(it->second, file.string() + " (its config)", dir);
  auto differs = [](double a, double b) { return std::abs(a - b) > 1e-12 * std::abs(b); };
  if (differs(bed.body.core_radius, c.body.core_radius) ||
      differs(bed.body.regolith_thickness, c.body.regolith_thickness) ||
      differs(bed.body.grain_density, c.body.grain_density) ||
      differs(bed.body.filling_fraction, c.body.filling_fraction) ||
      differs(bed.width_angle, c.width_angle) || bed.grains.count != c.grains.count ||
      bed.scenario != c.scenario) {
    throw InputError(
        fmt::format("run.settled = {}: that bed was settled for another body, lune, grain count or "
                    "scenario ([body], [grains].count, [lune], scenario must match the settle "
                    "config)",
                    c.run.settled));
  }
  return settled.snapshot;
}

}  // namespace regolith::lune
