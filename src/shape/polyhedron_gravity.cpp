#include "shape/polyhedron_gravity.hpp"

#include <cmath>
#include <unordered_map>
#include <vector>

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
    faces_.push_back({a, b, c, normals[f],
                      cross(vertices_[b] - vertices_[a], vertices_[c] - vertices_[a])});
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
      edges_.push_back({i, j, norm(d), e});
    }
  }
}

GravityAt PolyhedronGravity::at(const Vec3& point) const {
  // Each vertex's offset and distance once (a vertex has about six edges and six facets).
  thread_local std::vector<Vec3> offset;
  thread_local std::vector<double> distance;
  offset.resize(vertices_.size());
  distance.resize(vertices_.size());
  for (std::size_t v = 0; v < vertices_.size(); ++v) {
    offset[v] = vertices_[v] - point;
    distance[v] = norm(offset[v]);
  }
  double potential = 0.0, solid = 0.0;
  Vec3 pull;  // sum_e E_e r_e L_e - sum_f F_f r_f omega_f
  for (const Edge& e : edges_) {
    const Vec3& ri = offset[e.i];
    const double s = distance[e.i] + distance[e.j];
    // ln((s + e) / (s - e)) as log1p(2e / (s - e)): far from the edge s - e is close to s and
    // the ratio close to 1, where log would lose the digits that the sums below keep.
    const double l = std::log1p(2.0 * e.length / (s - e.length));
    const Vec3 er = times(e.dyad, ri);
    potential += dot(ri, er) * l;
    pull += l * er;
  }
  for (const Face& f : faces_) {
    const Vec3 &r1 = offset[f.a], &r2 = offset[f.b], &r3 = offset[f.c];
    const double d1 = distance[f.a], d2 = distance[f.b], d3 = distance[f.c];
    // r1 . (r2 x r3) = r1 . ((v2 - v1) x (v3 - v1)): exact where r2 and r3 are nearly parallel.
    const double omega =
        2.0 * std::atan2(dot(r1, f.edges_cross),
                         d1 * d2 * d3 + d1 * dot(r2, r3) + d2 * dot(r3, r1) + d3 * dot(r1, r2));
    const double nr = dot(f.normal, r1);
    potential -= nr * nr * omega;
    pull -= (omega * nr) * f.normal;
    solid += omega;
  }
  return {0.5 * g_rho_ * potential, -g_rho_ * pull, solid};
}

}  // namespace regolith::shape
