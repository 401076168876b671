#include "shape/surface_failure.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/constants.hpp"
#include "shape/polyhedron_gravity.hpp"
#include "theory/failure_criteria.hpp"

namespace regolith::shape {

SurfaceModel::SurfaceModel(const Polyhedron& mesh, double density) {
  const PolyhedronGravity gravity(mesh, density);
  const MassProperties m = mass_properties(mesh);
  r_eq_ = std::cbrt(3.0 * m.volume / (4.0 * pi));
  g_ref_ = gravity.gm() / (r_eq_ * r_eq_);
  spin_unit_ = std::sqrt(gravity.gm() / (r_eq_ * r_eq_ * r_eq_));
  const std::size_t n = mesh.facets.size();
  centroid_.resize(n);
  normal_.resize(n);
  gravity_.resize(n);
  potential_.resize(n);
  area_.resize(n);
  // Each facet's centroid against every edge and facet: independent, so shared out.
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t f = 0; f < n; ++f) {
    centroid_[f] = facet_centroid(mesh, f);
    normal_[f] = facet_normal(mesh, f);
    area_[f] = facet_area(mesh, f);
    const GravityAt at = gravity.at(centroid_[f]);
    gravity_[f] = at.acceleration;
    potential_[f] = at.potential;
  }
}

double SurfaceModel::latitude(std::size_t f) const {
  const Vec3& c = centroid_[f];
  return std::atan2(c.z, std::hypot(c.x, c.y));
}

SurfaceLoad SurfaceModel::load(std::size_t f, double omega) const {
  const Vec3& c = centroid_[f];
  const Vec3 a = gravity_[f] + omega * omega * Vec3{c.x, c.y, 0.0};
  SurfaceLoad l;
  l.acceleration = a;
  l.normal = -dot(a, normal_[f]);
  l.along = norm(a + l.normal * normal_[f]);
  l.slope = std::atan2(l.along, l.normal);
  l.geopotential = -potential_[f] - 0.5 * omega * omega * (c.x * c.x + c.y * c.y);
  return l;
}

bool SurfaceModel::fails(std::size_t f, double omega, double cohesion, double tan_theta,
                         theory::FailureMode* mode) const {
  const SurfaceLoad l = load(f, omega);
  if (l.normal > 0.0) {
    *mode = theory::FailureMode::landslide;
    return l.along >= l.normal * tan_theta + cohesion;
  }
  *mode = theory::FailureMode::fission;
  return norm(l.acceleration) >= cohesion;
}

FacetFailure SurfaceModel::failure(std::size_t f, double bond, double friction_angle,
                                   double max_spin) const {
  theory::validate_bond(bond);
  theory::validate_friction_angle(friction_angle);
  const double cohesion = bond * g_ref_, tan_theta = std::tan(friction_angle);
  FacetFailure out;
  out.spin = std::numeric_limits<double>::infinity();
  theory::FailureMode mode{};
  if (fails(f, 0.0, cohesion, tan_theta, &mode)) {
    out.spin = 0.0;
    out.mode = mode;
  } else {
    const int steps = 2000;
    double lo = 0.0;
    for (int k = 1; k <= steps; ++k) {
      const double hi = max_spin * k / steps;
      if (!fails(f, hi, cohesion, tan_theta, &mode)) {
        lo = hi;
        continue;
      }
      double top = hi;
      while (top - lo > 1e-12 * top) {
        const double mid = 0.5 * (lo + top);
        (fails(f, mid, cohesion, tan_theta, &mode) ? top : lo) = mid;
      }
      fails(f, top, cohesion, tan_theta, &mode);
      out.spin = top;
      out.mode = mode;
      break;
    }
  }
  if (out.mode == theory::FailureMode::fission) {
    const Vec3& c = centroid_[f];
    const double v = out.spin * std::hypot(c.x, c.y);
    out.escapes = 0.5 * v * v >= potential_[f];
  }
  return out;
}

std::vector<FacetFailure> facet_failures(const SurfaceModel& model, double bond,
                                         double friction_angle, double max_spin) {
  theory::validate_bond(bond);  // here, not inside the threads
  theory::validate_friction_angle(friction_angle);
  std::vector<FacetFailure> out(model.facets());
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t f = 0; f < out.size(); ++f)
    out[f] = model.failure(f, bond, friction_angle, max_spin);
  return out;
}

double bond_number(const SurfaceModel& model, double cohesion, double grain_density,
                   double grain_size) {
  return cohesion / (grain_density * grain_size * model.reference_gravity());
}

BodyFailure body_failure(const SurfaceModel& model, const std::vector<FacetFailure>& facets,
                         const std::vector<double>& spins) {
  BodyFailure b;
  double total = 0.0, at_rest = 0.0;
  bool spun = false;
  b.first_spun.spin = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < facets.size(); ++f) {
    total += model.area(f);
    if (facets[f].spin < facets[b.first_facet].spin) b.first_facet = f;
    if (facets[f].spin == 0.0) at_rest += model.area(f);
    if (facets[f].spin > 0.0 && (!spun || facets[f].spin < facets[b.first_spun_facet].spin)) {
      b.first_spun_facet = f;
      spun = true;
    }
  }
  if (!facets.empty()) b.first = facets[b.first_facet];
  if (spun) b.first_spun = facets[b.first_spun_facet];
  b.failed_at_rest_area_fraction = total > 0.0 ? at_rest / total : 0.0;
  for (const double s : spins) {
    double failed = 0.0;
    for (std::size_t f = 0; f < facets.size(); ++f)
      if (facets[f].spin <= s) failed += model.area(f);
    b.failed_area_fraction.push_back(total > 0.0 ? failed / total : 0.0);
  }
  return b;
}

}  // namespace regolith::shape
