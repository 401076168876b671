#pragma once

// From material strength to the Bond number (section "The Model" and theory-notes.md):
//   contact tensile strength sigma_yy
//     -> aggregate tensile strength sigma_yy^a = sigma_yy phi cos(45 deg) / sqrt(3)
//     -> cohesion sigma_c = sigma_yy^a tan(theta)
//     -> B = sigma_c d^2 / (rho d^3 g) = sigma_c / (rho d g), with g the surface gravity.
// The paper's footnote corrects the cube root of 3 in its source to sqrt(3); the paper's
// eq. (bond) writes sigma_yy^a where the failure laws need sigma_c (docs/theory.md).

namespace regolith::theory {

/// How the surface gravity of a uniform sphere is evaluated.
enum class GravityModel {
  exact,                ///< g = (4/3) pi G rho R
  paper_approximation,  ///< g ~ 4 G rho R, the paper's rounding that gives B ~ 1100 / (d R)
};

/// [Pa] sigma_yy^a from the contact tensile strength [Pa] and the filling fraction in (0, 1].
double aggregate_tensile_strength(double contact_tensile_strength, double filling_fraction);

/// [Pa] Mohr-Coulomb cohesion from the aggregate tensile strength [Pa], friction angle [rad].
double cohesion_from_tensile_strength(double aggregate_tensile_strength, double friction_angle);

/// [m/s^2] surface gravity of a uniform sphere of density [kg/m^3] and radius [m].
double surface_gravity(double density, double radius, GravityModel model = GravityModel::exact);

/// Bond number of a grain of size grain_size [m] and density [kg/m^3] in regolith of cohesion
/// [Pa] on a body of radius body_radius [m] and the same density.
double bond_number(double cohesion, double density, double grain_size, double body_radius,
                   GravityModel model = GravityModel::exact);

/// [m] grain size at which B = 1 (the paper's d = 1100 / R for 3 Pa and 3200 kg/m^3).
double grain_size_at_unit_bond(double cohesion, double density, double body_radius,
                               GravityModel model = GravityModel::exact);

}  // namespace regolith::theory
