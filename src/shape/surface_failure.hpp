#pragma once

#include <vector>

#include "core/vec3.hpp"
#include "shape/polyhedron.hpp"
#include "theory/failure_mode.hpp"

// The paper's failure criterion on a real shape, facet by facet. A body spinning at omega about
// z (the mesh in its principal frame, in_principal_frame) carries a thin regolith layer; a
// grain at rest on facet f feels, per unit mass, the effective acceleration
//   a = g(c_f) + omega^2 (c_x, c_y, 0)
// (the polyhedron's gravity at the facet's centroid c_f plus the centrifugal term). With n_f the
// outward normal, the load pressing it onto the surface is N = -a . n_f and the load along it
// T = |a + N n_f|; the cohesion holds a grain with c = B g_ref per unit mass, where g_ref is the
// body's reference gravity G M / R_eq^2 (R_eq the radius of the sphere of the same volume), so
// that B is the paper's Bond number on a sphere. The facet fails
//   by landslide while N > 0, once T >= N tan(theta) + c  (the paper's landslide criterion),
//   by fission once N <= 0 and |a| >= c                    (its fission criterion),
// which on a sphere are the paper's equations exactly (T = f_t, N = 1 - f_r in units of g).

namespace regolith::shape {

/// What a grain at rest on a facet feels at one spin.
struct SurfaceLoad {
  Vec3 acceleration;     ///< gravity + centrifugal [m/s^2]
  double normal = 0.0;   ///< N = -a . n [m/s^2], > 0 pressed onto the surface
  double along = 0.0;    ///< T [m/s^2]
  double slope = 0.0;    ///< angle between -a and the inward normal [rad]
  double geopotential = 0.0;  ///< -U - omega^2 (x^2 + y^2) / 2 [m^2/s^2]
};

/// A facet's failure as the spin rises from zero.
struct FacetFailure {
  double spin = 0.0;  ///< [rad/s], +infinity if it does not fail below the scan's top
  theory::FailureMode mode = theory::FailureMode::none;
  bool escapes = false;  ///< a grain lofted there (fission) is unbound: (omega r_perp)^2 / 2 >= U
};

class SurfaceModel {
 public:
  /// `mesh` in its principal frame (spin about z), `density` [kg/m^3]; the gravity and
  /// potential at every facet's centroid are computed here (O(facets^2)).
  SurfaceModel(const Polyhedron& mesh, double density);

  std::size_t facets() const { return centroid_.size(); }
  SurfaceLoad load(std::size_t f, double omega) const;
  /// `bond` >= 0, `friction_angle` in (0, pi/2) [rad]; the spin scanned from 0 to `max_spin`
  /// [rad/s] in 2000 steps, the first crossing then bisected to 1e-12 of it.
  FacetFailure failure(std::size_t f, double bond, double friction_angle, double max_spin) const;

  double reference_gravity() const { return g_ref_; }  ///< G M / R_eq^2 [m/s^2]
  double spin_unit() const { return spin_unit_; }      ///< sqrt(G M / R_eq^3) [rad/s]
  double equivalent_radius() const { return r_eq_; }   ///< [m]
  /// The facet centroid's latitude (from the equatorial plane z = 0) [rad] and area [m^2].
  double latitude(std::size_t f) const;
  double area(std::size_t f) const { return area_[f]; }
  const Vec3& centroid(std::size_t f) const { return centroid_[f]; }
  const Vec3& normal(std::size_t f) const { return normal_[f]; }  ///< outward, unit

 private:
  bool fails(std::size_t f, double omega, double cohesion, double tan_theta,
             theory::FailureMode* mode) const;
  std::vector<Vec3> centroid_, normal_, gravity_;
  std::vector<double> potential_, area_;
  double g_ref_ = 0.0, spin_unit_ = 0.0, r_eq_ = 0.0;
};

/// Every facet's failure (SurfaceModel::failure), the facets shared among the threads.
std::vector<FacetFailure> facet_failures(const SurfaceModel& model, double bond,
                                         double friction_angle, double max_spin);

/// The Bond number of grains of size `grain_size` [m] and density `grain_density` [kg/m^3] held
/// by a regolith cohesion `cohesion` [Pa] on this body: B = sigma_c / (rho d g_ref), the sphere
/// theory's definition (theory/bond_number.hpp) with the body's reference gravity.
double bond_number(const SurfaceModel& model, double cohesion, double grain_density,
                   double grain_size);

/// The first facet to fail (the lowest failure spin; the first such facet on a tie) and the
/// failed fraction of the surface area at each of `spins` [rad/s].
struct BodyFailure {
  std::size_t first_facet = 0;
  FacetFailure first;
  /// The same among the facets that stand at rest (failure spin > 0): where spinning the body
  /// up starts a failure, when the steepest facets of a rough model fail at rest already.
  std::size_t first_spun_facet = 0;
  FacetFailure first_spun;
  double failed_at_rest_area_fraction = 0.0;
  std::vector<double> failed_area_fraction;
};
BodyFailure body_failure(const SurfaceModel& model, const std::vector<FacetFailure>& facets,
                         const std::vector<double>& spins);

}  // namespace regolith::shape
