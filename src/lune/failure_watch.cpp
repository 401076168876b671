#include "lune/failure_watch.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <unordered_set>

#include <fmt/format.h>

#include "core/angles.hpp"
#include "core/input_error.hpp"
#include "theory/fission_orbit.hpp"

namespace regolith::lune {

using json = nlohmann::json;

void FailureWatch::start(const state::ParticleState& g) {
  start_.clear();
  for (std::size_t i = 0; i < g.owned; ++i) start_[g.id[i]] = g.position[i];
}

FailureWatch::FailureWatch(const LuneConfig& config, const Scenario& scenario)
    : c_(&config),
      scene_(&scenario),
      criterion_(config.grains.mean_diameter(),
                 OnsetSettings{config.run.onset_displacement, config.run.onset_rising_intervals,
                               config.run.onset_rise}) {}

std::vector<double> FailureWatch::bin_mean_displacements(const state::ParticleState& g) const {
  std::vector<double> sum(latitude_bins, 0.0);
  std::vector<std::size_t> count(latitude_bins, 0);
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.fixed[i]) continue;
    const auto it = start_.find(g.id[i]);
    if (it == start_.end()) continue;
    const std::size_t b = latitude_bin(radians_to_degrees(scene_->latitude(it->second)));
    sum[b] += norm(g.position[i] - it->second);
    ++count[b];
  }
  std::vector<double> mean(latitude_bins, -1.0);
  for (std::size_t b = 0; b < latitude_bins; ++b) {
    if (count[b]) mean[b] = sum[b] / static_cast<double>(count[b]);
  }
  return mean;
}

std::vector<double> FailureWatch::bin_displacements(const state::ParticleState& g) const {
  std::vector<double> largest(latitude_bins, -1.0);
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.fixed[i]) continue;
    const auto it = start_.find(g.id[i]);
    if (it == start_.end()) continue;
    const double lat = radians_to_degrees(scene_->latitude(it->second));
    const std::size_t b = latitude_bin(lat);
    largest[b] = std::max(largest[b], norm(g.position[i] - it->second));
  }
  return largest;
}

bool FailureWatch::observe_profile(double time, double run_time, double spin,
                                   const std::vector<double>& bins,
                                   const state::ParticleState& grains) {
  const auto top = std::max_element(bins.begin(), bins.end());
  // The noise window: the bed's own motion before anything can fail (its settling residual and
  // its elastic answer to the first spin), the first spin-up interval or a tenth of a hold.
  const double window = c_->run.spin_up ? c_->run.spin_up_interval : 0.1 * c_->run.duration;
  if (noise_ < 0.0 || run_time < window) {
    noise_ = std::max(noise_, *top);
    return false;
  }
  if (!onset_.is_null()) return false;
  // Failure is sustained motion (onset_criterion.hpp): an elastic answer to a spin raise moves
  // grains fast but by microns, and it fades.
  const std::vector<double> mean = bin_mean_displacements(grains);
  const std::optional<std::size_t> found = criterion_.observe(mean);
  if (!found) return false;
  const std::size_t failed = *found;
  const std::vector<double> moved = bin_displacements(grains);
  const double lat_lo = -90.0 + 3.0 * static_cast<double>(failed);
  onset_ = {{"time_s", time},
            {"run_time_s", run_time},
            {"spin", spin},
            {"spin_over_critical", spin / c_->run.critical_spin},
            {"latitude_deg", lat_lo + 1.5},
            {"speed_m_s", bins[failed]},
            {"largest_displacement_m", moved[failed]},
            {"mean_displacement_m", mean[failed]},
            {"rising_profiles", criterion_.rising_profiles()},
            {"noise_m_s", noise_}};
  return true;
}

std::size_t FailureWatch::check_lofting(const sim::Simulation& sim, double run_time, double omega,
                                        double spin) {
  const state::ParticleState& g = sim.state();
  const auto& list = sim.neighbors();
  std::vector<std::uint16_t> contacts(g.size(), 0);
  for (std::size_t i = 0; i < g.owned; ++i) {
    for (std::size_t e = list.begin(i); e < list.end(i); ++e) {
      const std::size_t j = list.neighbor(e);
      const double range = g.radius[i] + g.radius[j];
      if (norm2(g.position[j] - g.position[i]) < range * range) {
        ++contacts[i];
        ++contacts[j];
      }
    }
  }
  const double r2 = c_->body.surface_radius();
  const double mu = c_->body.surface_gravity() * r2 * r2;
  // Lofted grains that touch something again have come down (re-impacted).
  for (std::size_t i = 0; i < g.owned && !in_flight_.empty(); ++i) {
    if (contacts[i] == 0 && scene_->height(g.position[i]) >= g.radius[i]) continue;
    if (in_flight_.erase(g.id[i]) == 0) continue;
    const double lat = radians_to_degrees(scene_->latitude(g.position[i]));
    ++(lat >= 0.0 ? landed_north_ : landed_south_);
    landed_rows_ += fmt::format("{},{:.9g},{:.9g},{},{:.6g}\n", sim.steps_taken(), sim.time(),
                                run_time, g.id[i], lat);
  }
  std::size_t found = 0;
  for (std::size_t i = 0; i < g.owned; ++i) {
    if (g.fixed[i] || contacts[i] > 0) continue;
    const Vec3& x = g.position[i];
    const Vec3& v = g.velocity[i];
    const double height = scene_->height(x);
    if (height < g.radius[i] || scene_->side_clearance(x) < g.radius[i]) continue;
    const auto it = start_.find(g.id[i]);
    if (it == start_.end() || height - scene_->height(it->second) < 0.5 * g.radius[i] ||
        scene_->upward_speed(x, v) <= 0.0)
      continue;
    if (!lofted_.insert(g.id[i]).second) continue;  // recorded once
    in_flight_.insert(g.id[i]);
    // Two-body elements from the state (the position from the centre, the inertial velocity).
    const OrbitState orbit_now = scene_->orbit_state(x, v, omega);
    const double lat = orbit_now.latitude;
    ++(lat >= 0.0 ? lofted_north_ : lofted_south_);
    ++found;
    const double r = orbit_now.radius;
    const Vec3& inertial = orbit_now.velocity;
    const double energy = 0.5 * norm2(inertial) - mu / r;
    const double h = norm(cross(orbit_now.position, inertial));
    const double e = std::sqrt(std::max(0.0, 1.0 + 2.0 * energy * h * h / (mu * mu)));
    const double a_over_r = -mu / (2.0 * energy) / r2;
    const bool bound = energy < 0.0;
    (bound ? bound_ : escaping_)++;
    std::string theory = "nan,nan,";
    try {
      const auto orbit = theory::fission_orbit(lat, spin);
      theory = fmt::format("{:.6g},{:.6g},{}", orbit.eccentricity,
                           orbit.semi_major_axis_over_radius, orbit.bound ? 1 : 0);
    } catch (const InputError&) {
      // At this spin the theory keeps a grain at this latitude on the surface: it was thrown.
    }
    lofted_rows_ += fmt::format(
        "{},{:.9g},{:.9g},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{},{"
        "}"
        "\n",
        sim.steps_taken(), sim.time(), run_time, g.id[i], g.tag[i], radians_to_degrees(lat), height,
        spin, spin / c_->run.critical_spin, v.x, v.y, v.z, e, a_over_r, bound ? 1 : 0, theory);
    if (first_lofted_.is_null()) {
      first_lofted_ = {
          {"time_s", sim.time()}, {"run_time_s", run_time},
          {"grain", g.id[i]},     {"latitude_deg", radians_to_degrees(lat)},
          {"spin", spin},         {"spin_over_critical", spin / c_->run.critical_spin}};
    }
  }
  return found;
}

const char* FailureWatch::lofted_header() {
  return "step,time_s,run_time_s,id,tag,latitude_deg,z_m,spin,spin_over_critical,vx_m_s,vy_m_s,"
         "vz_m_s,eccentricity,a_over_r,bound,theory_eccentricity,theory_a_over_r,theory_bound";
}

json FailureWatch::summary(const state::ParticleState& g, double interval) const {
  json out = {{"onset", onset_},
              {"first_lofted", first_lofted_},
              {"lofted", lofted_.size()},
              {"lofted_bound", bound_},
              {"lofted_escaping", escaping_},
              {"pre_spin_noise_m_s", noise_},
              {"lofted_north", lofted_north_},
              {"lofted_south", lofted_south_},
              {"landed_north", landed_north_},
              {"landed_south", landed_south_},
              {"in_flight", in_flight_.size()}};
  std::string mode = "none";
  if (!onset_.is_null()) {
    const bool lofted_early =
        !first_lofted_.is_null() &&
        first_lofted_["time_s"].get<double>() <= onset_["time_s"].get<double>() + interval;
    mode = lofted_early ? "fission" : "landslide";
  } else if (!first_lofted_.is_null()) {
    mode = "fission";
  }
  out["mode"] = mode;
  // Intact bins: no free grain in them moved a tenth of a mean diameter from its start.
  const double limit = 0.1 * c_->grains.mean_diameter();
  const std::vector<double> largest = bin_displacements(g);
  std::vector<int> moved(latitude_bins, 0), present(latitude_bins, 0);
  for (std::size_t b = 0; b < latitude_bins; ++b) {
    present[b] = largest[b] >= 0.0;
    moved[b] = largest[b] > limit;
  }
  // Grains that left the run moved too.
  const std::unordered_set<std::uint64_t> here(g.id.begin(),
                                               g.id.begin() + static_cast<std::ptrdiff_t>(g.owned));
  for (const auto& [id, x] : start_) {
    if (!here.count(id)) {
      const double lat = radians_to_degrees(scene_->latitude(x));
      moved[latitude_bin(lat)] = 1;
    }
  }
  json intact = json::array();
  for (std::size_t b = 0; b < 60; ++b) {
    if (present[b] && !moved[b]) intact.push_back(-90.0 + 3.0 * static_cast<double>(b) + 1.5);
  }
  out["intact_bin_centres_deg"] = intact;
  return out;
}

std::string FailureWatch::save() const {
  json j = {{"noise", noise_},
            {"onset", onset_},
            {"criterion", criterion_.save()},
            {"first_lofted", first_lofted_},
            {"lofted", lofted_},
            {"bound", bound_},
            {"escaping", escaping_},
            {"in_flight", in_flight_},
            {"hemispheres", {lofted_north_, lofted_south_, landed_north_, landed_south_}},
            {"landed_rows", landed_rows_},
            {"rows", lofted_rows_}};
  std::string starts;
  for (const auto& [id, x] : start_)
    starts += fmt::format("{} {:.17g} {:.17g} {:.17g}\n", id, x.x, x.y, x.z);
  j["starts"] = starts;
  return j.dump();
}

void FailureWatch::load(const std::string& text) {
  const json j = json::parse(text);
  noise_ = j.at("noise").get<double>();
  onset_ = j.at("onset");
  criterion_.load(j.at("criterion"));
  first_lofted_ = j.at("first_lofted");
  lofted_ = j.at("lofted").get<std::set<std::uint64_t>>();
  bound_ = j.at("bound").get<std::size_t>();
  escaping_ = j.at("escaping").get<std::size_t>();
  in_flight_ = j.at("in_flight").get<std::set<std::uint64_t>>();
  const auto h = j.at("hemispheres").get<std::vector<std::size_t>>();
  lofted_north_ = h.at(0), lofted_south_ = h.at(1), landed_north_ = h.at(2),
  landed_south_ = h.at(3);
  landed_rows_ = j.at("landed_rows").get<std::string>();
  lofted_rows_ = j.at("rows").get<std::string>();
  start_.clear();
  std::istringstream lines(j.at("starts").get<std::string>());
  std::uint64_t id = 0;
  Vec3 x;
  while (lines >> id >> x.x >> x.y >> x.z) start_[id] = x;
}

}  // namespace regolith::lune
