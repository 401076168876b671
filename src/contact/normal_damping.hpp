#pragma once

#include <cmath>

// Normal damping sub-models. Each gives the dashpot coefficient gamma [kg/s] of
// f_d = gamma * d(xi)/dt for the current overlap, stiffness and effective mass.

namespace regolith::contact {

/// The paper's linear dashpot: a constant gamma_n [kg/s]. With Hertz the restitution then
/// depends on the impact speed (it rises toward 1 as the speed grows).
struct LinearDashpot {
  static constexpr bool uses_mass = false;  ///< the pair loop then gathers no masses
  static double coefficient(double gamma_n, double /*overlap*/, double /*kn*/, double /*m_eff*/) {
    return gamma_n;
  }
};

/// Constant restitution (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71, 239, form):
/// gamma = alpha sqrt(m* k_n) xi^(1/4), which makes the restitution independent of impact speed.
/// alpha comes from restitution_damping_alpha() (calibrated by integrating the contact
/// equation, not from Tsuji's fitted curve). It uses the Hertz stiffness only, so it stays
/// finite when cohesion is on. Here the `gamma` argument carries alpha.
struct ConstantRestitution {
  static constexpr bool uses_mass = true;
  static double coefficient(double alpha, double overlap, double kn, double m_eff) {
    return alpha * std::sqrt(m_eff * kn * std::sqrt(overlap));
  }
};

/// alpha of ConstantRestitution for a target restitution e in (0, 1]. With `no_attraction` the
/// elastic+dashpot force is clamped at zero, as in the engine's default. Throws InputError
/// outside (0, 1].
double restitution_damping_alpha(double restitution, bool no_attraction);

/// Restitution of the non-dimensional contact x'' = -x^(3/2) - alpha x^(1/4) x', x(0) = 0,
/// x'(0) = 1, integrated by RK4 to 1e-10.
double restitution_of_alpha(double alpha, bool no_attraction);

}  // namespace regolith::contact
