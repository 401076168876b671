#pragma once

#include <algorithm>
#include <cmath>

#include "contact/cohesion.hpp"
#include "contact/contact_history.hpp"
#include "contact/contact_parameters.hpp"
#include "contact/contact_tally.hpp"
#include "contact/hertz.hpp"
#include "contact/jkr_adhesion.hpp"
#include "contact/normal_damping.hpp"
#include "contact/tangential_spring.hpp"
#include "core/vec3.hpp"

// The paper's contact law, composed at compile time from its sub-models:
//   normal      f_n = [k_n xi^(3/2) + gamma d(xi)/dt]_(>= 0 if NoAttraction) - f_c
//               or, with JKR adhesion, [(4/3) E* a^3 / R* + gamma d(xi)/dt]_(>= 0) - 4 E* c a^(3/2)
//               (contact/jkr_adhesion.hpp: a from xi; the contact holds into tension)
//   tangential  spring k_t on the accumulated slip, viscous gamma_t, |f_t| <= mu F_lim
//   rolling     spring k_r on the accumulated relative rotation, |M_r| <= mu_r R_r F_lim
// with F_lim = |f_n| (LimitForce::total) or the Hertz part (LimitForce::hertz). The options are
// template arguments so the pair loop carries no option branches, and the law itself has none
// either (selects only): contact/contact_batch.hpp runs it on several contacts per instruction.

namespace regolith::contact {

/// Which cohesion a batch of pairs is evaluated with (evaluate_batch picks it from
/// ContactParameters::jkr and ::cohesive): a compile-time choice of the loop, so a law without
/// cohesion computes no pull, and the paper's law no contact radius.
enum class CohesionKernel {
  none,  ///< no pull: exactly the results of `pull` with zero strength and surface energy
  pull,  ///< the constant pulls: the paper's and DMT's (cohesion.hpp)
  jkr,   ///< JKR adhesion (jkr_adhesion.hpp) in place of the Hertz force and the pull
};

/// One touching pair as seen from grain i; n points from i to j.
struct PairKinematics {
  Vec3 normal;     ///< unit vector from i to j
  double overlap;  ///< xi = r_i + r_j - distance [m]: > 0, or > -delta_c in a JKR contact
  double radius_i, radius_j;
  double effective_radius;                ///< R* = r_i r_j / (r_i + r_j) [m]
  double inverse_mass_i, inverse_mass_j;  ///< 0 for a fixed grain
  /// v_i - v_j, from the predicted end-of-step velocities (for the dashpots)
  Vec3 relative_velocity;
  Vec3 angular_velocity_i, angular_velocity_j;
  /// The same from the mid-step velocities, by which the grains actually moved during this step:
  /// the springs are extended by them, so they track the true slip and store exactly the work
  /// done on them.
  Vec3 relative_drift_velocity;
  Vec3 drift_angular_velocity_i, drift_angular_velocity_j;
  double normal_stiffness;  ///< k_n of this pair [N/m^1.5]
};

struct PairForces {
  Vec3 force_on_i;  ///< the force on j is its opposite
  Vec3 torque_on_i;
  Vec3 torque_on_j;
};

template <class Damping, LimitForce Limit, bool NoAttraction>
struct ContactLaw {
  /// Whether the law reads the pair's inverse masses (only the damping may).
  static constexpr bool uses_mass = Damping::uses_mass;
  const ContactParameters* parameters;
  double damping_parameter;  ///< gamma_n [kg/s] or the calibrated alpha

  // Always inlined: the batch loop's clones for wider instruction sets (contact_batch.hpp) may
  // not otherwise inline a function compiled for the baseline, and a call stops vectorisation.
  // Cohesion = none: the caller knows there is no cohesion (ContactParameters::cohesive), and
  // the pull (a division per pair) is left out; the results are those of `pull`, to the bit.
  // contact_radius: JKR's slice of the history [m] (> 0 while its contact holds, in tension
  // too), read and written by the jkr kernel only.
  template <CohesionKernel Cohesion = CohesionKernel::pull>
  [[gnu::always_inline]] PairForces evaluate(const PairKinematics& k, ContactHistory& history,
                                             double& contact_radius, double dt,
                                             ContactTally& tally) const {
    constexpr bool jkr = Cohesion == CohesionKernel::jkr;
    const ContactParameters& p = *parameters;
    const Vec3& n = k.normal;
    const double xi = k.overlap;
    const double lever_i = k.radius_i - 0.5 * xi;  // centre to contact point
    const double lever_j = k.radius_j - 0.5 * xi;
    const double m_eff = 1.0 / (k.inverse_mass_i + k.inverse_mass_j);
    const double r_eff = k.effective_radius;

    // Lever of the spins in the slip velocity: the torque's lever, or the radius (LAMMPS).
    const double slip_shift = p.slip_lever == SlipLever::contact_point ? 0.5 * xi : 0.0;
    const double slip_lever_i = k.radius_i - slip_shift;
    const double slip_lever_j = k.radius_j - slip_shift;
    const Vec3 v_rel =
        k.relative_velocity +
        cross(slip_lever_i * k.angular_velocity_i + slip_lever_j * k.angular_velocity_j, n);
    const double overlap_rate = dot(v_rel, n);
    const Vec3 v_t = v_rel - overlap_rate * n;
    const Vec3 drift_rel =
        k.relative_drift_velocity +
        cross(slip_lever_i * k.drift_angular_velocity_i + slip_lever_j * k.drift_angular_velocity_j,
              n);
    const Vec3 slip = drift_rel - dot(drift_rel, n) * n;

    // The normal force: its repulsive elastic part f_hertz and the pull f_c.
    double f_hertz, f_c, gamma;
    // JKR only: whether the pair is in contact now (it may be in tension), its contact radius
    // then, and the loss of the contact's forming or breaking at this step.
    bool engaged = true;
    double radius_now = 0.0, hysteresis = 0.0, hertz_stored = 0.0, cohesion_stored = 0.0;
    if constexpr (jkr) {
      const double e_star = 0.75 * k.normal_stiffness / std::sqrt(r_eff);  // k_n = (4/3) E* R*^0.5
      const double c = jkr_length(p.surface_energy, e_star);
      const double a_before = contact_radius;
      const double rupture = p.jkr_rupture == JkrRupture::pull_off
                                 ? jkr_pull_off_separation(r_eff, c)
                                 : jkr_separation(r_eff, c);
      engaged = xi >= 0.0 || (a_before > 0.0 && xi > -rupture);
      radius_now = engaged ? jkr_contact_radius(xi, r_eff, c) : 0.0;
      const double a = engaged ? radius_now : a_before;  // (finite either way)
      f_hertz = jkr_hertz_force(a, r_eff, e_star);
      f_c = jkr_pull(a, e_star, c);
      // The dashpot sees the Hertz overlap of the contact radius, a^2 / R* (> 0 in tension).
      gamma = Damping::coefficient(damping_parameter, a * a / r_eff, k.normal_stiffness, m_eff);
      hertz_stored = jkr_hertz_energy(a, r_eff, e_star);
      cohesion_stored = jkr_adhesion_energy(a, r_eff, e_star, c);
      // Forming: the stored energy drops from 0 to U(a); breaking: from the last step's U to 0.
      const double u = hertz_stored + cohesion_stored;
      hysteresis = engaged ? (a_before > 0.0 ? 0.0 : -u) : (a_before > 0.0 ? u : 0.0);
    } else {
      f_hertz = hertz_force(xi, k.normal_stiffness);
      gamma = Damping::coefficient(damping_parameter, xi, k.normal_stiffness, m_eff);
      // No cohesion gives a pull of exactly +0 either way (radii are positive).
      f_c = Cohesion == CohesionKernel::pull
                ? cohesive_pull(k.radius_i, k.radius_j, r_eff, p.tensile_strength, p.surface_energy)
                : 0.0;
    }
    double f_elastic_damped = f_hertz + gamma * overlap_rate;
    if constexpr (NoAttraction) f_elastic_damped = std::max(0.0, f_elastic_damped);
    const double f_n = f_elastic_damped - f_c;
    const double f_limit = Limit == LimitForce::total ? std::abs(f_n) : f_hertz;

    ContactHistory& h = history;
    h.tangential = project_keep_length(h.tangential, n);
    const double tangential_before = 0.5 * p.tangential_stiffness * norm2(h.tangential);
    Vec3 f_t;
    const bool sliding = limited_spring(h.tangential, slip * dt, p.tangential_stiffness,
                                        -p.tangential_damping * v_t, p.friction * f_limit, f_t);
    const double tangential_after = 0.5 * p.tangential_stiffness * norm2(h.tangential);
    const Vec3 w_rel = k.drift_angular_velocity_i - k.drift_angular_velocity_j;
    const Vec3 w_roll = w_rel - dot(w_rel, n) * n;
    h.rolling = project_keep_length(h.rolling, n);
    const double rolling_before = 0.5 * p.rolling_stiffness * norm2(h.rolling);
    Vec3 m_r;
    const bool rolling_slips = limited_spring(h.rolling, w_roll * dt, p.rolling_stiffness, Vec3{},
                                              p.rolling_friction * r_eff * f_limit, m_r);
    const double rolling_after = 0.5 * p.rolling_stiffness * norm2(h.rolling);
    // Below its limit a spring is conservative (its energy change is exact) and only the dashpot
    // dissipates, gamma_t |v_t|^2 per second. At the limit, the work the relative motion did
    // against the limited force, less what the spring now stores more, was lost to slip.
    auto slip_loss = [dt](const Vec3& force, const Vec3& rate, double before, double after) {
      return -dot(force, rate) * dt - (after - before);
    };

    if constexpr (jkr) {
      if (!engaged) {
        // Apart (or just broken): no force, and the springs' energy is lost, as when any
        // contact ends (sim/pair_loop.cpp, end_contact).
        tally.adhesion_hysteresis += hysteresis;
        tally.sliding += tangential_before;
        tally.rolling_slip += rolling_before;
        h = {};
        contact_radius = 0.0;
        return {};
      }
      contact_radius = radius_now;
      tally.adhesion_hysteresis += hysteresis;
      tally.hertz_energy += hertz_stored;
      tally.cohesion_energy += cohesion_stored;
    } else {
      tally.hertz_energy += 0.4 * f_hertz * xi;  // (2/5) k_n xi^(5/2), its square root reused
      tally.cohesion_energy -= f_c * xi;
    }
    tally.tangential_energy += tangential_after;
    tally.rolling_energy += rolling_after;
    const double normal_power = (f_elastic_damped - f_hertz) * overlap_rate;
    tally.normal_damping += 0.5 * (h.normal_damping_power + normal_power) * dt;
    h.normal_damping_power = normal_power;
    const double tangential_power = sliding ? 0.0 : p.tangential_damping * norm2(v_t);
    tally.sliding += sliding ? slip_loss(f_t, slip, tangential_before, tangential_after) : 0.0;
    tally.tangential_damping +=
        sliding ? 0.0 : 0.5 * (h.tangential_damping_power + tangential_power) * dt;
    h.tangential_damping_power = tangential_power;
    tally.rolling_slip +=
        rolling_slips ? slip_loss(m_r, w_roll, rolling_before, rolling_after) : 0.0;
    tally.max_overlap_ratio =
        std::max(tally.max_overlap_ratio, xi / std::min(k.radius_i, k.radius_j));
    ++tally.contacts;

    return {-f_n * n + f_t, lever_i * cross(n, f_t) + m_r, lever_j * cross(n, f_t) - m_r};
  }
};

}  // namespace regolith::contact
