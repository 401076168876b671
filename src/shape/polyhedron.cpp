#include "shape/polyhedron.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::shape {

namespace {

// One vertex reference of an `f` line ("7", "7/2", "7//3", "7/2/3", or negative: counted back
// from the last vertex read), as a 0-based index.
std::uint32_t vertex_reference(const std::string& token, std::size_t vertices_so_far,
                               const std::string& where) {
  const std::string number = token.substr(0, token.find('/'));
  long long k = 0;
  std::size_t used = 0;
  try {
    k = std::stoll(number, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != number.size() || k == 0) {
    throw InputError(fmt::format("{}: '{}' is not a vertex index", where, token));
  }
  const long long index = k > 0 ? k - 1 : static_cast<long long>(vertices_so_far) + k;
  if (index < 0 || index >= static_cast<long long>(vertices_so_far)) {
    throw InputError(fmt::format("{}: vertex {} does not exist ({} vertices so far)", where, k,
                                 vertices_so_far));
  }
  return static_cast<std::uint32_t>(index);
}

}  // namespace

Polyhedron parse_obj(const std::string& text, const std::string& source, double metres_per_unit) {
  require_positive("length unit [m]", metres_per_unit, "m");
  Polyhedron mesh;
  mesh.source = source;
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string key;
    if (!(fields >> key)) continue;
    const std::string where = fmt::format("{}:{}", source, number);
    if (key == "v") {
      double c[3];
      for (double& x : c) {
        std::string token;
        if (!(fields >> token)) throw InputError(where + ": a vertex needs x y z");
        std::size_t used = 0;
        try {
          x = std::stod(token, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != token.size() || !std::isfinite(x)) {
          throw InputError(fmt::format("{}: vertex coordinate '{}' is not a finite number", where,
                                       token));
        }
      }
      mesh.vertices.push_back(Vec3{c[0], c[1], c[2]} * metres_per_unit);
    } else if (key == "f") {
      std::vector<std::string> refs;
      for (std::string token; fields >> token;) refs.push_back(token);
      if (refs.size() != 3) {
        throw InputError(fmt::format(
            "{}: a facet of {} vertices: only triangles are read (triangulate the mesh first)",
            where, refs.size()));
      }
      Facet f{};
      for (int k = 0; k < 3; ++k) f[k] = vertex_reference(refs[k], mesh.vertices.size(), where);
      mesh.facets.push_back(f);
    } else if (key == "vn" || key == "vt" || key == "o" || key == "g" || key == "s" ||
               key == "usemtl" || key == "mtllib") {
      continue;  // normals, texture, names, groups, materials: no geometry
    } else {
      throw InputError(fmt::format(
          "{}: '{}' is not read (a shape model holds 'v' vertices and 'f' triangles)", where, key));
    }
  }
  if (mesh.facets.empty()) throw InputError(source + ": no facets ('f' lines)");
  check_closed_outward(mesh);
  return mesh;
}

Polyhedron read_obj(const std::filesystem::path& path, double metres_per_unit) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot open the shape model", path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_obj(text.str(), path.string(), metres_per_unit);
}

Vec3 facet_normal(const Polyhedron& mesh, std::size_t f) {
  const auto& [a, b, c] = mesh.facets[f];
  const Vec3 n = cross(mesh.vertices[b] - mesh.vertices[a], mesh.vertices[c] - mesh.vertices[a]);
  return n / norm(n);
}

double facet_area(const Polyhedron& mesh, std::size_t f) {
  const auto& [a, b, c] = mesh.facets[f];
  return 0.5 * norm(cross(mesh.vertices[b] - mesh.vertices[a],
                          mesh.vertices[c] - mesh.vertices[a]));
}

Vec3 facet_centroid(const Polyhedron& mesh, std::size_t f) {
  const auto& [a, b, c] = mesh.facets[f];
  return (mesh.vertices[a] + mesh.vertices[b] + mesh.vertices[c]) / 3.0;
}

void check_closed_outward(const Polyhedron& mesh) {
  double largest = 0.0;
  for (std::size_t f = 0; f < mesh.facets.size(); ++f)
    largest = std::max(largest, facet_area(mesh, f));
  for (std::size_t f = 0; f < mesh.facets.size(); ++f) {
    const auto& [a, b, c] = mesh.facets[f];
    if (a == b || b == c || c == a || !(facet_area(mesh, f) > 1e-12 * largest)) {
      throw InputError(fmt::format("{}: facet {} (vertices {}, {}, {}) is degenerate (no area)",
                                   mesh.source, f + 1, a + 1, b + 1, c + 1));
    }
  }
  // Each directed edge once, and its reverse once: closed, two facets per edge, one orientation.
  const auto n = static_cast<std::uint64_t>(mesh.vertices.size());
  std::unordered_map<std::uint64_t, std::size_t> directed;
  directed.reserve(3 * mesh.facets.size());
  for (std::size_t f = 0; f < mesh.facets.size(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::uint64_t i = mesh.facets[f][k], j = mesh.facets[f][(k + 1) % 3];
      const auto [it, fresh] = directed.emplace(i * n + j, f);
      if (!fresh) {
        throw InputError(fmt::format(
            "{}: facets {} and {} both run the edge {} -> {}: the mesh is not consistently "
            "oriented (or an edge has more than two facets)",
            mesh.source, it->second + 1, f + 1, i + 1, j + 1));
      }
    }
  }
  for (const auto& [key, f] : directed) {
    const std::uint64_t i = key / n, j = key % n;
    if (!directed.count(j * n + i)) {
      throw InputError(fmt::format(
          "{}: the edge {} - {} of facet {} has no facet on its other side: the mesh is not "
          "closed",
          mesh.source, i + 1, j + 1, f + 1));
    }
  }
  if (!(mass_properties(mesh).volume > 0.0)) {
    throw InputError(fmt::format(
        "{}: the facets' normals point inward (negative enclosed volume): list each facet's "
        "vertices counter-clockwise seen from outside",
        mesh.source));
  }
}

MassProperties mass_properties(const Polyhedron& mesh) {
  // The solid as tetrahedra from the origin to each facet, with signed volumes; for the
  // tetrahedron (0, a, b, c): the integral of x x^T is V/20 (a a^T + b b^T + c c^T + s s^T),
  // s = a + b + c.
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  double volume = 0.0;
  Vec3 first;
  for (const auto& [i, j, k] : mesh.facets) {
    const Vec3 &a = mesh.vertices[i], &b = mesh.vertices[j], &c = mesh.vertices[k];
    const double v = dot(a, cross(b, c)) / 6.0;
    const Vec3 s = a + b + c;
    volume += v;
    first += v / 4.0 * s;
    auto outer = [](const Vec3& p) {
      Eigen::Vector3d e(p.x, p.y, p.z);
      return Eigen::Matrix3d(e * e.transpose());
    };
    second += v / 20.0 * (outer(a) + outer(b) + outer(c) + outer(s));
  }
  MassProperties m;
  m.volume = volume;
  if (!(volume > 0.0)) return m;
  m.centroid = first / volume;
  const Eigen::Vector3d c(m.centroid.x, m.centroid.y, m.centroid.z);
  const Eigen::Matrix3d about_centroid = second - volume * c * c.transpose();
  const Eigen::Matrix3d inertia =
      about_centroid.trace() * Eigen::Matrix3d::Identity() - about_centroid;
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q) m.inertia[r][q] = inertia(r, q);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(inertia);
  Eigen::Matrix3d axes = solver.eigenvectors();
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  for (int k = 0; k < 3; ++k) {
    m.principal_moments[k] = solver.eigenvalues()(k);
    m.principal_axes[k] = {axes(0, k), axes(1, k), axes(2, k)};
  }
  return m;
}

namespace {

Polyhedron in_frame(const Polyhedron& mesh, const Vec3& origin, const std::array<Vec3, 3>& axes) {
  Polyhedron out = mesh;
  for (Vec3& v : out.vertices) {
    const Vec3 d = v - origin;
    v = {dot(d, axes[0]), dot(d, axes[1]), dot(d, axes[2])};
  }
  return out;
}

}  // namespace

Polyhedron in_principal_frame(const Polyhedron& mesh, const MassProperties& p) {
  return in_frame(mesh, p.centroid, p.principal_axes);
}

Polyhedron in_pole_frame(const Polyhedron& mesh, const MassProperties& p, Vec3 pole) {
  if (!(norm(pole) > 0.0)) throw InputError("the pole must be a direction (not zero)");
  const Vec3 z = pole / norm(pole);
  Vec3 x = Vec3{1, 0, 0} - z.x * z;
  if (norm(x) < 1e-6) x = Vec3{0, 1, 0} - z.y * z;
  x = x / norm(x);
  return in_frame(mesh, p.centroid, {x, cross(z, x), z});
}

}  // namespace regolith::shape
