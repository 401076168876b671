#pragma once

// The Bond number of a DEM run, relating the grains' contact tensile strength sigma_yy to the
// theory's B: the cohesive pull between two mean grains, f_c = pi r^2 sigma_yy (the contact
// model's 2 pi r1^2 r2^2 / (r1^2 + r2^2) sigma_yy at r1 = r2 = r), over the weight of a mean grain
// at the surface gravity g, m g = (4/3) pi r^3 rho g:
//   B = 3 sigma_yy / (4 r rho g).
// (The theory's B = sigma_c dA / (m g) uses the aggregate's cohesion; this definition is the
// grain-scale one the simulation controls, as the paper's DEM section uses it.)

namespace regolith::scenario {

/// B from sigma_yy [Pa], mean grain radius [m], grain density [kg/m^3], surface gravity [m/s^2].
double dem_bond_number(double tensile_strength, double mean_radius, double density, double gravity);

/// sigma_yy [Pa] that gives Bond number B.
double tensile_strength_for_bond(double bond, double mean_radius, double density, double gravity);

}  // namespace regolith::scenario
