#pragma once

// The energy ledger every run writes: what is stored now and what each mechanism has dissipated
// since the start [J]. With every mechanism counted, total() stays constant up to the
// integrator's error; tests and users read the drift from it.

namespace regolith::sim {

struct EnergyLedger {
  double time = 0.0;  ///< [s]
  double kinetic_translational = 0.0;
  double kinetic_rotational = 0.0;
  double hertz = 0.0;     ///< grain-grain normal springs
  double cohesion = 0.0;  ///< -f_c xi summed over contacts
  double tangential_spring = 0.0;
  double rolling_spring = 0.0;
  double wall_elastic = 0.0;
  double field_potential = 0.0;  ///< external fields (gravity)
  double dissipated_normal_damping = 0.0;
  double dissipated_tangential_damping = 0.0;
  double dissipated_sliding = 0.0;
  double dissipated_rolling = 0.0;
  double dissipated_wall_damping = 0.0;
  double dissipated_field = 0.0;  ///< drag
  double dissipated_adhesion = 0.0;  ///< JKR: the stored energy lost as contacts form and break
  /// Mechanical energy that left with grains removed from the run (lost through the top).
  double carried_off = 0.0;
  /// Energy the run's protocol put in at its changes (a gravity cut, re-randomised velocities,
  /// a new field): the jump in kinetic + stored energy at each change, summed.
  double supplied = 0.0;

  double kinetic() const { return kinetic_translational + kinetic_rotational; }
  double mechanical() const { return kinetic() + stored(); }
  double stored() const {
    return hertz + cohesion + tangential_spring + rolling_spring + wall_elastic + field_potential;
  }
  double dissipated() const {
    return dissipated_normal_damping + dissipated_tangential_damping + dissipated_sliding +
           dissipated_rolling + dissipated_wall_damping + dissipated_field + dissipated_adhesion;
  }
  /// Kinetic + stored + dissipated + carried off - supplied: conserved by the physics.
  double total() const { return mechanical() + dissipated() + carried_off - supplied; }
};

/// Calls f(name, value) for each of the ledger's entries (time and the derived sums left out),
/// in energy.csv's order: for diagnoses that name an entry and for bindings that list them.
template <class F>
void for_each_ledger_entry(const EnergyLedger& e, F&& f) {
  f("kinetic_translational", e.kinetic_translational);
  f("kinetic_rotational", e.kinetic_rotational);
  f("hertz", e.hertz);
  f("cohesion", e.cohesion);
  f("tangential_spring", e.tangential_spring);
  f("rolling_spring", e.rolling_spring);
  f("wall_elastic", e.wall_elastic);
  f("field_potential", e.field_potential);
  f("dissipated_normal_damping", e.dissipated_normal_damping);
  f("dissipated_tangential_damping", e.dissipated_tangential_damping);
  f("dissipated_sliding", e.dissipated_sliding);
  f("dissipated_rolling", e.dissipated_rolling);
  f("dissipated_wall_damping", e.dissipated_wall_damping);
  f("dissipated_field", e.dissipated_field);
  f("dissipated_adhesion", e.dissipated_adhesion);
  f("carried_off", e.carried_off);
  f("supplied", e.supplied);
}

}  // namespace regolith::sim
