#pragma once

#include <CLI/CLI.hpp>

namespace regolith::app {

/// Registers `regolith contact-models [--json]`: the contact law's sub-models, the keys each
/// owns, the ledger entries it books and its citation (contact/sub_models.hpp).
void add_contact_models_command(CLI::App& app);

}  // namespace regolith::app
