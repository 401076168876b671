#include "lune/scenario.hpp"

#include <fmt/format.h>

#include "core/input_error.hpp"
#include "lune/lune_scenario.hpp"
#include "lune/sphere_scenario.hpp"

namespace regolith::lune {

const std::vector<std::string>& scenario_names() {
  static const std::vector<std::string> names{"lune", "sphere"};
  return names;
}

std::unique_ptr<Scenario> make_scenario(const LuneConfig& config) {
  if (config.scenario == "lune") return std::make_unique<LuneScenario>(config);
  if (config.scenario == "sphere") return std::make_unique<SphereScenario>(config);
  throw InputError(fmt::format("{}: scenario = \"{}\": not one of {}", config.source,
                               config.scenario, fmt::join(scenario_names(), ", ")));
}

}  // namespace regolith::lune
