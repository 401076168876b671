#include "lune/run_summary.hpp"

#include <fmt/format.h>

namespace regolith::lune {

nlohmann::json bed_json(const BedMeasures& m) {
  return {{"thickness_m", m.thickness},
          {"packing", m.packing},
          {"surface_range_m", m.surface_range},
          {"max_wall_overlap_m", m.max_wall_overlap},
          {"grains_outside", m.outside}};
}

std::string stages_csv(const nlohmann::json& stages_done) {
  std::string out = "stage,gravity_m_s2,time_step_s,steps,simulated_s,wall_s,end\n";
  for (const auto& s : stages_done) {
    out += fmt::format("{},{:.6g},{:.6g},{},{:.6g},{:.3f},{}\n", s["stage"].get<std::string>(),
                       s["gravity_m_s2"].get<double>(), s["time_step_s"].get<double>(),
                       s["steps"].get<std::uint64_t>(), s["simulated_s"].get<double>(),
                       s["wall_s"].get<double>(), s["end"].get<std::string>());
  }
  return out;
}

std::string lost_grain_row(std::uint64_t step, double time, const state::ParticleState& gone,
                           std::size_t i, double latitude_deg) {
  const Vec3 &x = gone.position[i], &v = gone.velocity[i], &w = gone.angular_velocity[i];
  return fmt::format(
      "{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
      "{:.17g},{:.17g},{:.9g},{}\n",
      step, time, gone.id[i], x.x, x.y, x.z, v.x, v.y, v.z, w.x, w.y, w.z, gone.radius[i],
      gone.mass[i], latitude_deg, gone.tag[i]);
}

}  // namespace regolith::lune
