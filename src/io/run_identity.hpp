#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "state/particle_state.hpp"

// What makes a run folder one run's own: a random run id given at the start, and hashes of the
// resolved config (or scene) and of the initial bed. Every checkpoint carries them; a resume
// compares them with the folder's, so another run's checkpoint or an edited config is refused.

namespace regolith::io {

/// 64-bit FNV-1a of a byte string, as 16 hex digits (not cryptographic: it tells accidents).
std::string content_hash(std::string_view bytes);

/// content_hash of the grains' ids, positions, velocities, spins, radii, masses, fixed flags,
/// materials and tags.
std::string bed_hash(const state::ParticleState& grains);

/// A scene's identity: content_hash of the scene file's bytes, then bed_hash of its grains (so an
/// edited scene or grains file reads as another scene). `regolith run` keeps it in the folder's
/// manifest; regolith.Simulation writes it into its checkpoints for `regolith run --from`.
std::string scene_identity(const std::filesystem::path& scene_file,
                           const state::ParticleState& bed);

/// A fresh run id: 16 hex digits from the system's random source.
std::string new_run_id();

}  // namespace regolith::io
