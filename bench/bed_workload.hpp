#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>

#include "contact/contact_parameters.hpp"
#include "sim/simulation.hpp"

// The benchmark workload of issue 4, defined once: grains with diameters uniform in [2, 3] cm,
// density 3200 kg/m^3, poured under 9.81 m/s^2 onto a flat floor in a box periodic in x and y
// (5.3 m long, 0.3 m or 0.1 m wide), settled, then stepped at dt = 5e-5 s with the full contact
// model (Hertz from E = 1e7 Pa and nu = 0.25, a normal dashpot, tangential linear history with
// mu = 0.5, rolling resistance with mu_r = 0.1, no cohesion) and a 2 mm neighbour skin.
// bench/compare_lammps.py maps the same bed and model onto LAMMPS' pair granular.

namespace regolith::bench {

inline constexpr double bed_length = 5.3;  // [m], periodic along x
inline constexpr double time_step = 5e-5;  // [s]
inline constexpr double skin = 0.002;      // [m], as LAMMPS' 'neighbor 0.002 bin'

struct BedBox {
  double length = bed_length;  ///< [m] along x
  double width = 0.3;          ///< [m] along y
};

/// The workload's contact parameters, mapped onto LAMMPS' in bench/compare_lammps.py.
contact::ContactParameters bed_contact();

/// A simulation of `grains` in `box` (periodic in x and y, floor plane at z = 0, gravity), with
/// `threads` OpenMP threads (0: the engine's default), re-ordering the grains every
/// `reorder_interval` steps (0: never; SimulationOptions::reorder_interval).
std::unique_ptr<sim::Simulation> make_bed_simulation(state::ParticleState grains, const BedBox& box,
                                                     bool time_phases = false, int threads = 0,
                                                     std::size_t reorder_interval = 0);

/// `n` grains on a loose lattice above the floor with random velocities (seeded).
state::ParticleState poured_grains(std::size_t n, const BedBox& box, unsigned seed);

/// Pours and settles `n` grains for 1 s of simulated time, zeroes their velocities and returns
/// them; the bed is also written to `csv` (a grain CSV, for the LAMMPS run).
state::ParticleState settled_bed(std::size_t n, const BedBox& box,
                                 const std::filesystem::path& csv);

/// The bed settled_bed wrote to `csv`, read back bit for bit (the CSV holds 17 significant
/// digits). Throws InputError naming the file and line when a column is missing or unreadable.
state::ParticleState read_bed(const std::filesystem::path& csv);

/// `copies` of a settled bed side by side across it (along y), in a box `copies` times wider:
/// the bed of issue 4's scaling target, as thick and as dense as the original.
std::pair<state::ParticleState, BedBox> repeated_bed(const state::ParticleState& bed,
                                                     const BedBox& box, std::size_t copies);

/// The settled bed set sliding: grain i given (0.5 + 0.01 (i mod 7), 0.2, 0) m/s, so the
/// grains shear past each other and cross the periodic faces, and the neighbour list is rebuilt
/// every few steps (every 6 on the 0.3 m bed): a bed that flows, as in a landslide, where the
/// settled bed rebuilds about once in a thousand steps.
state::ParticleState stirred_bed(state::ParticleState bed);

}  // namespace regolith::bench
