#pragma once

#include <string_view>

// Parameters of the grain-grain contact law (all SI). A scene or scenario fills one of these;
// validate() names any value outside its physical range.

namespace regolith::contact {

/// How the normal force is damped.
enum class NormalDamping {
  linear_dashpot,        ///< the paper's: f_d = gamma_n d(xi)/dt, gamma_n constant
  constant_restitution,  ///< Tsuji form, alpha calibrated so the restitution is `restitution`
};

/// Which normal force sets the Coulomb limits mu |f_n| and mu_r R_r |f_n|.
enum class LimitForce {
  total,  ///< |f_n| including dashpot and cohesion, as the paper literally says (default)
  hertz,  ///< the repulsive Hertz part k_n xi^(3/2) only: cohesive contacts keep their friction
};

/// The lever arm by which spins enter the relative velocity at the contact.
enum class SlipLever {
  contact_point,  ///< r - xi/2, the same lever as the torque: the friction pair's work equals its
                  ///< slip power (default)
  radius,         ///< r, as LAMMPS' pair granular does (it still applies torques at r - xi/2)
};

/// What a surface energy does (ContactParameters::surface_energy).
enum class Adhesion {
  dmt,  ///< a constant pull 4 pi gamma R* while the grains overlap, added to Hertz (default)
  jkr,  ///< JKR: the normal force of the contact radius, holding into tension
};

/// Where a JKR contact in tension breaks.
enum class JkrRupture {
  turning_point,  ///< at -delta_c, where its equilibrium branch ends (a = a0 / 6^(2/3); Thornton
                  ///< & Ning 1998) (default)
  pull_off,       ///< at the greatest tension, 3 pi gamma R*, as LAMMPS' pair granular jkr does
};

/// Elastic constants of one grain material; a grain names its material by index.
struct GrainMaterial {
  double youngs_modulus = 1e7;  ///< E [Pa]
  double poisson_ratio = 0.25;  ///< nu, in [0, 0.5)
};

struct ContactParameters {
  double youngs_modulus = 1e7;    ///< E [Pa] of the grains (k_n from E* and R*); material 0
  double poisson_ratio = 0.25;    ///< nu, in [0, 0.5); material 0
  double normal_stiffness = 0.0;  ///< k_n [N/m^1.5]; > 0 overrides E and nu
  NormalDamping damping = NormalDamping::linear_dashpot;
  double normal_damping = 0.0;        ///< gamma_n [kg/s] for the linear dashpot
  double restitution = 1.0;           ///< e in (0, 1] for constant_restitution
  double tensile_strength = 0.0;      ///< sigma_yy [Pa], contact tensile strength (cohesion)
  double surface_energy = 0.0;        ///< gamma [J/m^2], adhesion (cohesion.hpp, jkr_adhesion.hpp)
  Adhesion adhesion = Adhesion::dmt;  ///< what surface_energy does
  JkrRupture jkr_rupture = JkrRupture::turning_point;
  double tangential_stiffness = 0.0;  ///< k_t [N/m]
  double tangential_damping = 0.0;    ///< gamma_t [kg/s]
  double friction = 0.0;              ///< mu >= 0
  double rolling_stiffness = 0.0;     ///< k_r [N m/rad]
  double rolling_friction = 0.0;      ///< mu_r >= 0 (dimensionless, times R_r |f_n|)
  LimitForce limit_force = LimitForce::total;
  bool no_attraction = true;  ///< clamp elastic+dashpot >= 0 (no spurious dashpot pull)
  SlipLever slip_lever = SlipLever::contact_point;

  bool cohesive() const { return tensile_strength != 0.0 || surface_energy != 0.0; }
  /// JKR adhesion: contacts that hold into tension (the pair loop extends its touch test).
  bool jkr() const { return adhesion == Adhesion::jkr && surface_energy > 0.0; }
  /// Throws InputError naming `prefix` + the field for a value outside its range.
  void validate(std::string_view prefix = "contact.") const;
};

/// Frictionless analytic walls: Hertz with the wall as a flat of modulus E_w, plus a dashpot.
struct WallParameters {
  double youngs_modulus = 1e7;  ///< E [Pa] of the wall
  double poisson_ratio = 0.25;
  double normal_stiffness = 0.0;  ///< k_n [N/m^1.5]; > 0 overrides the moduli
  double normal_damping = 0.0;    ///< gamma_n [kg/s]

  void validate(std::string_view prefix = "walls.") const;
};

}  // namespace regolith::contact
