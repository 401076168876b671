#pragma once

#include <toml++/toml.h>

#include "contact/contact_parameters.hpp"
#include "io/toml_reader.hpp"

// The [contact] table of scenes and configs: read strictly (defaults from `defaults`), and
// written back with every value resolved.

namespace regolith::io {

/// Reads the contact keys of `table` over `defaults`. Does not call finish() (the caller may
/// read more keys of the same table) nor validate().
contact::ContactParameters read_contact_table(TomlReader& table,
                                              contact::ContactParameters defaults);

/// Every contact key with its value, as read_contact_table reads them.
toml::table contact_table(const contact::ContactParameters& p);

}  // namespace regolith::io
