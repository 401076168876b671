#pragma once

#include <string>

#include "core/vec3.hpp"
#include "dynamics/wall.hpp"

// A frictionless spherical wall: the body's core, with grains outside it, or a container with
// grains inside. Its force is the walls' Hertz and dashpot law (sim/wall_contacts), the sphere
// taken as a flat at the contact (valid while the grains are much smaller than the sphere).

namespace regolith::sphere {

enum class SphereSide { outside, inside };

class SphereWall final : public dynamics::Wall {
 public:
  SphereWall(const Vec3& centre, double radius, SphereSide side);
  double signed_distance(const Vec3& x, Vec3& normal) const override;
  std::string describe() const override;

 private:
  Vec3 centre_;
  double radius_;
  SphereSide side_;
};

}  // namespace regolith::sphere
