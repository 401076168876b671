#pragma once

#include <filesystem>
#include <optional>
#include <cstdint>
#include <string>
#include <vector>

#include "contact/contact_tally.hpp"
#include "io/append_file.hpp"
#include "sim/energy_ledger.hpp"
#include "state/particle_state.hpp"

// Writers for a run's outputs: grain states as CSV and VTK PolyData (.vtp, with a .pvd series
// for ParaView), the energy ledger and contact statistics as CSV. Every column names its unit.
// Grain files and series are written whole to a temporary name and renamed, so a reader never
// sees half of one and a crash never replaces a good one.

namespace regolith::io {

/// Grain states in the grain_csv_header layout (readable back as a scene's grains.file).
/// `time` [s] is the simulated time of the state, written in every row's time_s column
/// (empty when the state has none, e.g. a bed built for a benchmark).
void write_grain_csv(const std::filesystem::path& path, const state::ParticleState& state,
                     std::optional<double> time);

/// A per-grain number for the .vtp files beyond the state itself (e.g. latitude_deg).
struct GrainScalar {
  std::string name;  ///< with its unit, e.g. "latitude_deg"
  std::vector<double> values;
};

/// Grain states as VTK XML PolyData: points with radius, velocity, angular velocity, fixed,
/// material, id, tag and the `extra` arrays.
void write_grain_vtp(const std::filesystem::path& path, const state::ParticleState& state,
                     const std::vector<GrainScalar>& extra = {});

/// A ParaView time series (.pvd) of the .vtp files written so far.
class PvdSeries {
 public:
  void add(double time, const std::string& file) { entries_.push_back({time, file}); }
  void write(const std::filesystem::path& path) const;

 private:
  struct Entry {
    double time;
    std::string file;
  };
  std::vector<Entry> entries_;
};

/// The energy.csv header and one row of it (no newline): every ledger entry in joules.
extern const char* const energy_csv_header;
std::string energy_csv_row(const sim::EnergyLedger& ledger);

/// energy.csv: one row per output, every ledger entry in joules. `resume_at` >= 0 continues a
/// file cut back to that many bytes (the size its checkpoint recorded); < 0 starts a new one.
class EnergyCsv {
 public:
  explicit EnergyCsv(const std::filesystem::path& path, std::int64_t resume_at = -1);
  void append(const sim::EnergyLedger& ledger);
  AppendFile& file() { return out_; }

 private:
  AppendFile out_;
};

/// contacts.csv: contact counts, coordination number, largest overlap, neighbour-list builds.
class ContactCsv {
 public:
  explicit ContactCsv(const std::filesystem::path& path, std::int64_t resume_at = -1);
  void append(double time, const contact::ContactTally& tally, std::size_t grains,
              std::size_t list_builds);
  AppendFile& file() { return out_; }

 private:
  AppendFile out_;
};

}  // namespace regolith::io
