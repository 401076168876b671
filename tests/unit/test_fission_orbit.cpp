#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/angles.hpp"
#include "core/input_error.hpp"
#include "theory/fission_orbit.hpp"

namespace regolith::theory {
namespace {

using Vec = std::array<double, 3>;

Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

struct Elements {
  double e, a, energy, inclination, argument_of_periapsis, node_longitude;
};

// Classical two-body elements from a state vector (mu = R = 1): an independent route to the
// paper's closed forms. Grain at longitude 0 and latitude d, velocity omega z x r.
Elements elements_from_state(double latitude, double spin) {
  const Vec r = {std::cos(latitude), 0.0, std::sin(latitude)};
  const Vec v = cross({0.0, 0.0, spin}, r);
  const Vec h = cross(r, v);
  const double rn = norm(r);
  const double energy = 0.5 * dot(v, v) - 1.0 / rn;
  const Vec vxh = cross(v, h);
  const Vec e_vec = {vxh[0] - r[0] / rn, vxh[1] - r[1] / rn, vxh[2] - r[2] / rn};
  const Vec node = cross({0.0, 0.0, 1.0}, h);
  const double e = norm(e_vec);
  const double inclination = std::acos(h[2] / norm(h));
  double argument = std::acos(std::clamp(dot(node, e_vec) / (norm(node) * e), -1.0, 1.0));
  if (e_vec[2] < 0.0) argument = -argument;
  return {e, -1.0 / (2.0 * energy), energy, inclination, argument, std::atan2(node[1], node[0])};
}

TEST(FissionOrbit, MatchesTwoBodyElementsFromTheReleaseState) {
  for (double lat_deg : {-60.0, -20.0, 10.0, 35.0, 70.0}) {
    const double latitude = degrees_to_radians(lat_deg);
    for (double x : {1.05, 1.3, 1.8, 2.5}) {  // x = (Omega cos d)^2
      const double spin = std::sqrt(x) / std::cos(latitude);
      const auto orbit = fission_orbit(latitude, spin);
      const auto ref = elements_from_state(latitude, spin);
      EXPECT_NEAR(orbit.eccentricity, ref.e, 1e-12);
      EXPECT_NEAR(orbit.semi_major_axis_over_radius, ref.a, 1e-10 * std::abs(ref.a));
      EXPECT_NEAR(orbit.energy_over_mu_r, ref.energy, 1e-12);
      EXPECT_NEAR(orbit.inclination, ref.inclination, 1e-12);
      EXPECT_NEAR(orbit.argument_of_periapsis, ref.argument_of_periapsis, 1e-7);
      EXPECT_NEAR(orbit.node_offset, ref.node_longitude, 1e-12);  // grain at longitude 0
      EXPECT_EQ(orbit.bound, ref.energy < 0.0);
      if (orbit.bound) {
        EXPECT_NEAR(orbit.apoapsis_over_radius, ref.a * (1.0 + ref.e), 1e-10 * ref.a);
      } else {
        EXPECT_TRUE(std::isinf(orbit.apoapsis_over_radius));
      }
    }
  }
}

TEST(FissionOrbit, PaperClosedForms) {
  // Equator at Omega = 1.2: x = 1.44, e = 0.44, a = R / 0.56, bound.
  const auto orbit = fission_orbit(0.0, 1.2);
  EXPECT_NEAR(orbit.eccentricity, 0.44, 1e-14);
  EXPECT_NEAR(orbit.semi_major_axis_over_radius, 1.0 / 0.56, 1e-13);
  EXPECT_NEAR(orbit.energy_over_mu_r, -(1.0 - 0.72), 1e-14);
  EXPECT_NEAR(orbit.apoapsis_over_radius, 1.44 / 0.56, 1e-13);
  EXPECT_TRUE(orbit.bound);
  EXPECT_TRUE(std::isnan(orbit.argument_of_periapsis));  // undefined for an equatorial orbit
  // Parabolic at x = 2.
  const auto parabolic = fission_orbit(0.0, std::sqrt(2.0));
  EXPECT_FALSE(parabolic.bound);
  EXPECT_NEAR(parabolic.eccentricity, 1.0, 1e-15);
}

TEST(FissionOrbit, RefusesAGrainStillPressedToTheSurface) {
  EXPECT_THROW(fission_orbit(degrees_to_radians(30.0), 1.1), InputError);
}

}  // namespace
}  // namespace regolith::theory
