#include "contact_models_command.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "contact/sub_models.hpp"

namespace regolith::app {

namespace {

nlohmann::json history_json(const contact::SubModel& m) {
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& h : m.history) {
    parts.push_back({{"what", h.what},
                     {"unit", h.unit},
                     {"doubles", h.doubles},
                     {"odd_under_exchange", h.odd_under_exchange}});
  }
  return parts;
}

// By family, in the order a contact's force is built (normal, damping, cohesion, tangential,
// rolling).
std::vector<const contact::SubModel*> by_family() {
  std::vector<const contact::SubModel*> models;
  for (const auto& m : contact::sub_models()) models.push_back(&m);
  std::stable_sort(models.begin(), models.end(),
                   [](const auto* a, const auto* b) { return a->family < b->family; });
  return models;
}

void print_models(bool as_json) {
  if (as_json) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto* model : by_family()) {
      const auto& m = *model;
      out.push_back({{"family", contact::family_name(m.family)},
                     {"name", m.name},
                     {"force", m.summary},
                     {"parameters", m.parameters},
                     {"ledger", m.ledger},
                     {"history", history_json(m)},
                     {"time_step_limit", m.step_limit != nullptr},
                     {"citation", m.citation}});
    }
    fmt::print("{}\n", out.dump(2));
    return;
  }
  for (const auto* model : by_family()) {
    const auto& m = *model;
    std::vector<std::string> history;
    for (const auto& h : m.history) history.push_back(fmt::format("{} [{}]", h.what, h.unit));
    fmt::print("{} / {}: {}\n  keys: {}\n  ledger: {}\n  history: {}\n  {}\n",
               contact::family_name(m.family), m.name, m.summary, fmt::join(m.parameters, ", "),
               fmt::join(m.ledger, ", "),
               history.empty() ? "none" : fmt::format("{}", fmt::join(history, ", ")), m.citation);
  }
  fmt::print("the law: {} (how the sub-models are put together; docs/dem.md)\n",
             fmt::join(contact::law_parameters(), ", "));
}

}  // namespace

void add_contact_models_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand(
      "contact-models",
      "The contact law's sub-models: the keys of a scene's [contact] or a config's "
      "settle.contact / run.contact each owns, the energy ledger entries it books, its citation");
  auto as_json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *as_json, "print them as JSON");
  cmd->callback([as_json] { print_models(*as_json); });
}

}  // namespace regolith::app
