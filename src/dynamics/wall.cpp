#include "dynamics/wall.hpp"

#include <cstring>
#include <stdexcept>

#include <fmt/format.h>

#include "core/flat_columns.hpp"
#include "core/vector_clones.hpp"

namespace regolith::dynamics {

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal) : point_(point) {
  const double length = norm(normal);
  if (!(length > 0.0)) throw std::invalid_argument("plane wall: the normal must be non-zero");
  normal_ = normal / length;
}

void Wall::signed_distances(const Vec3* x, const double* radius, std::size_t n, double* distance,
                            Vec3* normal) const {
  // (A wall of many grains overrides this with a loop of its own: two virtual calls per grain.)
  for (std::size_t k = 0; k < n; ++k) {
    if (may_touch(x[k], radius[k])) {
      distance[k] = signed_distance(x[k], normal[k]);
    } else {
      distance[k] = radius[k];
      normal[k] = {};
    }
  }
}

double PlaneWall::signed_distance(const Vec3& x, Vec3& normal) const {
  normal = normal_;
  return dot(x - point_, normal_);
}

namespace {

// PlaneWall::signed_distances eight grains at a time over the flat columns
// (core/flat_columns.hpp): dot(x - point, normal) with the same products and sums, in the same
// order, as a grain at a time (which the portable build kept scalar).
REGOLITH_VECTOR_CLONES void plane_distances(const Vec3& point, const Vec3& unit_normal,
                                            const Vec3* x, std::size_t n, double* distance,
                                            Vec3* normal) {
  using namespace flat;
  const Flat p = repeated(point);
  const Flat u = repeated(unit_normal);
  std::size_t k = 0;
  for (; k + group <= n; k += group) {
    const Flat position = load(x + k);
    Flat product;
    for (int part = 0; part < 3; ++part) {
      product.part[part] = (position.part[part] - p.part[part]) * u.part[part];
      store(normal + k, part, u.part[part]);
    }
    const Components c = components(product);
    const Double8 d = c.x + c.y + c.z;
    std::memcpy(distance + k, &d, sizeof d);
  }
  for (; k < n; ++k) {
    normal[k] = unit_normal;
    distance[k] = dot(x[k] - point, unit_normal);
  }
}

}  // namespace

void PlaneWall::signed_distances(const Vec3* x, const double* /*radius*/, std::size_t n,
                                 double* distance, Vec3* normal) const {
  plane_distances(point_, normal_, x, n, distance, normal);
}

std::string PlaneWall::describe() const {
  return fmt::format("plane through ({}, {}, {}) m, normal ({}, {}, {})", point_.x, point_.y,
                     point_.z, normal_.x, normal_.y, normal_.z);
}

SurfaceWall::SurfaceWall(DistanceFunction distance, std::string description)
    : distance_(std::move(distance)), description_(std::move(description)) {}

double SurfaceWall::signed_distance(const Vec3& x, Vec3& normal) const {
  return distance_(x, normal);
}

}  // namespace regolith::dynamics
