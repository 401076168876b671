#include "dynamics/wall.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace regolith::dynamics {

PlaneWall::PlaneWall(const Vec3& point, const Vec3& normal) : point_(point) {
  const double length = norm(normal);
  if (!(length > 0.0)) throw std::invalid_argument("plane wall: the normal must be non-zero");
  normal_ = normal / length;
}

void Wall::signed_distances(const Vec3* x, const double* radius, std::size_t n, double* distance,
                            Vec3* normal) const {
  signed_distances_of(*this, x, radius, n, distance, normal);
}

double PlaneWall::signed_distance(const Vec3& x, Vec3& normal) const {
  normal = normal_;
  return dot(x - point_, normal_);
}

void PlaneWall::signed_distances(const Vec3* x, const double* /*radius*/, std::size_t n,
                                 double* distance, Vec3* normal) const {
  for (std::size_t k = 0; k < n; ++k) {
    normal[k] = normal_;
    distance[k] = dot(x[k] - point_, normal_);
  }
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
