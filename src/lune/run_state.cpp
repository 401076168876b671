#include "lune/run_state.hpp"

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "io/run_output.hpp"

namespace regolith::lune {

const char* const lost_header =
    "step,time_s,id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,radius_m,mass_kg,"
    "latitude_deg,tag";

DriverState DriverState::from(const io::Attachments& a, const std::string& where) {
  try {
    return nlohmann::json::parse(a.at("driver")).get<DriverState>();
  } catch (const std::exception& e) {
    throw InputError(
        fmt::format("checkpoint {}: its run state is unreadable ({})", where, e.what()));
  }
}

std::string RunLogs::energy_header() {
  return fmt::format("step,stage,spin,spin_over_critical,{}\n", io::energy_csv_header);
}

void RunLogs::create(const std::filesystem::path& out) {
  energy.emplace(out / "energy.csv");
  energy->append(energy_header());
  events.emplace(out / "events.jsonl");
  lost.emplace(out / "lost_grains.csv");
  lost->append(std::string(lost_header) + "\n");
  snapshots.emplace(out / "snapshots.csv");
  snapshots->append("time_s,file\n");
  profile.emplace(out / "speed_profile.csv");
  profile->append(profile_header);
}

void RunLogs::reopen(const std::filesystem::path& out, const DriverState& d) {
  auto at = [](std::uint64_t n) { return static_cast<std::int64_t>(n); };
  energy.emplace(out / "energy.csv", at(d.energy_bytes));
  events.emplace(out / "events.jsonl", at(d.events_bytes));
  lost.emplace(out / "lost_grains.csv", at(d.lost_bytes));
  snapshots.emplace(out / "snapshots.csv", at(d.snapshots_bytes));
  profile.emplace(out / "speed_profile.csv", at(d.profile_bytes));
}

void RunLogs::sync_into(DriverState& d) {
  for (auto* log : {&energy, &events, &lost, &snapshots, &profile}) (*log)->sync();
  d.energy_bytes = energy->size();
  d.events_bytes = events->size();
  d.lost_bytes = lost->size();
  d.snapshots_bytes = snapshots->size();
  d.profile_bytes = profile->size();
}

}  // namespace regolith::lune
