#include "sphere/sphere_wall.hpp"

#include <fmt/format.h>

#include "core/input_error.hpp"

namespace regolith::sphere {

SphereWall::SphereWall(const Vec3& centre, double radius, SphereSide side)
    : centre_(centre), radius_(radius), side_(side) {
  require_positive("sphere wall radius", radius, "m");
}

double SphereWall::signed_distance(const Vec3& x, Vec3& normal) const {
  const Vec3 d = x - centre_;
  const double r = norm(d);
  // At the centre every direction is as near: any unit vector does.
  const Vec3 outward = r > 0.0 ? (1.0 / r) * d : Vec3{0.0, 0.0, 1.0};
  if (side_ == SphereSide::outside) {
    normal = outward;
    return r - radius_;
  }
  normal = -1.0 * outward;
  return radius_ - r;
}

std::string SphereWall::describe() const {
  return fmt::format("sphere wall of radius {} m about ({}, {}, {}) m, grains {}", radius_,
                     centre_.x, centre_.y, centre_.z,
                     side_ == SphereSide::outside ? "outside" : "inside");
}

}  // namespace regolith::sphere
