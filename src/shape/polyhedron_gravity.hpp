#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"
#include "shape/polyhedron.hpp"

// The gravity of a constant-density polyhedron, exact for the mesh (Werner & Scheeres 1997,
// Celest. Mech. Dyn. Astron. 65:313, eqs. 15-16, with the solid angle of their eq. 27): with
// r_e and r_f vectors from the field point to a point of edge e and of facet f,
//   U = G rho / 2 (sum_e r_e . E_e r_e L_e - sum_f r_f . F_f r_f omega_f)
//   grad U = -G rho (sum_e E_e r_e L_e - sum_f F_f r_f omega_f),  lap U = -G rho sum_f omega_f
// where F_f = n_f n_f^T (n_f the facet's outward normal), E_e = n_A n_A,e^T + n_B n_B,e^T over
// the two facets A, B of the edge (n_X,e the edge's outward normal in facet X's plane),
// L_e = ln((r_i + r_j + e) / (r_i + r_j - e)) from the distances r_i, r_j to the edge's ends and
// its length e, and omega_f the solid angle the facet subtends. The solid angles sum to 4 pi
// inside, 2 pi on a facet and 0 outside: the sum tells where a point is. U > 0 (U = GM / r far
// away) and the acceleration is grad U. Valid inside, on and outside the surface (L_e is
// infinite only on an edge's line segment itself).

namespace regolith::shape {

struct GravityAt {
  double potential = 0.0;  ///< U [m^2/s^2], positive
  Vec3 acceleration;       ///< grad U [m/s^2]
  double solid_angle = 0.0;  ///< sum of the facets' solid angles [sr]: 4 pi inside, 0 outside
};

class PolyhedronGravity {
 public:
  /// `density` [kg/m^3] > 0; the mesh as read (checked closed and outward).
  PolyhedronGravity(const Polyhedron& mesh, double density);

  GravityAt at(const Vec3& point) const;
  /// G M [m^3/s^2] of the solid.
  double gm() const { return gm_; }

 private:
  struct Edge {
    std::uint32_t i, j;
    double length;
    std::array<double, 9> dyad;  // E_e, row-major
  };
  struct Face {
    std::uint32_t a, b, c;
    Vec3 normal;        // F_f = n n^T, applied as n (n . r)
    Vec3 edges_cross;   // (v_b - v_a) x (v_c - v_a), for the solid angle's numerator
  };
  std::vector<Vec3> vertices_;
  std::vector<Edge> edges_;
  std::vector<Face> faces_;
  double g_rho_ = 0.0;
  double gm_ = 0.0;
};

}  // namespace regolith::shape
