#include "shape/polyhedron_gravity.hpp"

#include <cmath>
#include <unordered_map>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace regolith::shape {

namespace {

std::array<double, 9> outer(const Vec3& a, const Vec3& b) {
  return {a.x * b.x, a.x * b.y, a.x * b.z, a.y * b.x, a.y * b.y,
          a.y * b.z, a.z * b.x, a.z * b.y, a.z * b.z};
}

Vec3 times(const std::array<double, 9>& m, const Vec3& v) {
  return {m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
          m[6] * v.x + m[7] * v.y + m[8] * v.z};
}

}  // namespace

PolyhedronGravity::PolyhedronGravity(const Polyhedron& mesh, double density)
    : vertices_(mesh.vertices) {
  require_positive("density", density, "kg/m^3");
  g_rho_ = gravitational_constant * density;
  gm_ = g_rho_ * mass_properties(mesh).volume;
  const std::size_t nf = mesh.facets.size();
  std::vector<Vec3> normals(nf);
  faces_.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    normals[f] = facet_normal(mesh, f);
    const auto& [a, b, c] = mesh.facets[f];
    faces_.push_back({a, b, c, outer(normals[f], normals[f])});
  }
  // Each edge once, from the facet that runs it i -> j with i < j; the facet across runs j -> i.
  const auto n = static_cast<std::uint64_t>(mesh.vertices.size());
  std::unordered_map<std::uint64_t, std::size_t> facet_of;
  facet_of.reserve(3 * nf);
  for (std::size_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      facet_of.emplace(mesh.facets[f][k] * n + mesh.facets[f][(k + 1) % 3], f);
  edges_.reserve(3 * nf / 2);
  for (std::size_t f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t i = mesh.facets[f][k], j = mesh.facets[f][(k + 1) % 3];
      if (i > j) continue;
      const std::size_t g = facet_of.at(j * n + i);  // the mesh was checked closed
      const Vec3 d = vertices_[j] - vertices_[i];
      // The edge's outward normal in a facet's plane: the edge's direction in that facet
      // crossed with the facet's normal (the facets list their vertices counter-clockwise).
      Vec3 in_f = cross(d, normals[f]);
      Vec3 in_g = cross(-d, normals[g]);
      in_f = in_f / norm(in_f);
      in_g = in_g / norm(in_g);
      const auto a = outer(normals[f], in_f), b = outer(normals[g], in_g);
      std::array<double, 9> e{};
      for (int q = 0; q < 9; ++q) e[q] = a[q] + b[q];
      edges_.push_back({i, j, e});
    }
  }
}

GravityAt PolyhedronGravity::at(const Vec3& point) const {
  double potential = 0.0, solid = 0.0;
  Vec3 pull;  // sum_e E_e r_e L_e - sum_f F_f r_f omega_f
  for (const Edge& e : edges_) {
    const Vec3 ri = vertices_[e.i] - point, rj = vertices_[e.j] - point;
    const double di = norm(ri), dj = norm(rj), length = norm(vertices_[e.j] - vertices_[e.i]);
    // ln((s + e) / (s - e)) as log1p(2e / (s - e)): far from the edge s - e is close to s and
    // the ratio close to 1, where log would lose the digits that the sums below keep.
    const double l = std::log1p(2.0 * length / (di + dj - length));
    const Vec3 er = times(e.dyad, ri);
    potential += dot(ri, er) * l;
    pull += l * er;
  }
  for (const Face& f : faces_) {
    const Vec3 r1 = vertices_[f.a] - point, r2 = vertices_[f.b] - point,
               r3 = vertices_[f.c] - point;
    const double d1 = norm(r1), d2 = norm(r2), d3 = norm(r3);
    const double omega =
        // r1 . (r2 x r3) from the facet's edges, exact where r2 and r3 are nearly parallel.
        2.0 * std::atan2(dot(r1, cross(vertices_[f.b] - vertices_[f.a],
                                       vertices_[f.c] - vertices_[f.a])),
                         d1 * d2 * d3 + d1 * dot(r2, r3) + d2 * dot(r3, r1) + d3 * dot(r1, r2));
    const Vec3 fr = times(f.dyad, r1);
    potential -= dot(r1, fr) * omega;
    pull -= omega * fr;
    solid += omega;
  }
  return {0.5 * g_rho_ * potential, -g_rho_ * pull, solid};
}

}  // namespace regolith::shape
