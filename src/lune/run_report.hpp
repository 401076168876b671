#pragma once

#include <optional>
#include <string>

#include "lune/lune_config.hpp"
#include "lune/lune_run.hpp"

// What a lune run says about itself on the terminal: the run it is about to make, the warning
// its spin-up may deserve, and its progress line (the same figures DriverOptions::on_progress
// receives, so the terminal and a caller read one account).

namespace regolith::lune {

/// The lune and its grains, in one line.
std::string describe_lune(const LuneConfig& config);

/// The body, the cohesion and the protocol, in one line.
std::string describe_body_and_run(const LuneConfig& config);

/// A warning when the Euler force of the spin-up's ramps exceeds a tenth of the surface gravity
/// (the paper's protocol raises the spin far faster than YORP ever would); none otherwise.
std::optional<std::string> euler_force_warning(const LuneConfig& config);

/// The progress line of `progress`; `may_end_early`: a settling stage, whose length and ETA are
/// upper bounds.
std::string progress_text(const LuneProgress& progress, bool may_end_early);

}  // namespace regolith::lune
