#pragma once

#include <optional>
#include <string>
#include <vector>

#include "contact/contact_parameters.hpp"

// The contact law's sub-models as one catalogue: for each, its family (normal, damping,
// cohesion, tangential, rolling), its name, the ContactParameters keys it owns (as a scene or a
// config names them), the energy ledger's entries it books (energy.csv's columns, less "_j"),
// its part of the contact history (and how that flips with the pair's order), when a
// ContactParameters turns it on, its time-step limit and its citation. The time step
// (sim/time_step.cpp) is the shortest limit of the sub-models a law has on; the contact table's
// reader and writer (io/contact_table.cpp) and docs/dem.md are held to the keys by tests.
//
// The forces themselves are not here: they are inlined in ContactLaw::evaluate from each
// sub-model's header (hertz.hpp, normal_damping.hpp, cohesion.hpp, jkr_adhesion.hpp,
// tangential_spring.hpp), where the vector loop needs them (contact_batch.hpp).

namespace regolith::contact {

enum class Family { normal, damping, cohesion, tangential, rolling };

/// The scales of the shortest contacts a set of grains can make (the smallest grains against
/// each other, the stiffest pair of materials).
struct StepScales {
  double radius = 0.0;             ///< [m] the smallest grain's
  double mass = 0.0;               ///< [kg] the lightest grain's
  double effective_radius = 0.0;   ///< [m] R* of two smallest grains
  double effective_mass = 0.0;     ///< [kg] m* of two lightest grains
  double normal_stiffness = 0.0;   ///< [N/m^1.5] k_n of that pair
  double effective_modulus = 0.0;  ///< [Pa] E* = 3 k_n / (4 sqrt(R*)), so k_n given also holds
  double max_impact_speed = 0.0;   ///< [m/s]
};

/// A period [s] the time step must resolve, and what it is (for the step's reason).
struct StepLimit {
  double period = 0.0;
  std::string what;
};

/// A part of what a contact keeps between steps (contact_history.hpp, and JKR's slice of its own
/// beside it, NeighborList::contact_radii).
struct HistoryPart {
  const char* what;
  const char* unit;
  int doubles;
  /// Negated when the neighbour list stores the pair the other way round (a vector from one
  /// grain's side); an even part (a power, a radius) is kept as it is.
  bool odd_under_exchange;
};

struct SubModel {
  Family family;
  const char* name;
  const char* summary;                  ///< the force, in one line
  const char* citation;                 ///< where the model comes from
  std::vector<const char*> parameters;  ///< the ContactParameters keys it owns
  std::vector<const char*> ledger;      ///< the ledger entries it books
  std::vector<HistoryPart> history;     ///< what it keeps between steps
  bool (*active)(const ContactParameters&);
  /// Its time-step limit, or none (nullptr: it never has one).
  std::optional<StepLimit> (*step_limit)(const ContactParameters&, const StepScales&);
};

/// Every sub-model, in the order their limits are compared (the first of equal periods names
/// the step's reason).
const std::vector<SubModel>& sub_models();

/// The sub-models `p` turns on.
std::vector<const SubModel*> active_sub_models(const ContactParameters& p);

/// The keys no sub-model owns but the law as a whole reads: how it composes them.
const std::vector<const char*>& law_parameters();

const char* family_name(Family family);

}  // namespace regolith::contact
