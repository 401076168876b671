#include "scenario/lune_geometry.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"

namespace regolith::scenario {

void LuneGeometry::validate() const {
  require_positive("lune.radius", radius, "m");
  require_open_interval("lune.width_angle", width_angle, 0.0, pi, "rad");
}

double LuneGeometry::width(double x, double z) const {
  return (radius + z) * std::cos(latitude(x)) * width_angle;
}

double LuneGeometry::pole_to_pole_length() const { return pi * radius; }

std::unique_ptr<dynamics::Wall> lune_side_wall(const LuneGeometry& lune, int side) {
  lune.validate();
  const double s = side > 0 ? 1.0 : -1.0;
  return std::make_unique<dynamics::SurfaceWall>(
      [lune, s](const Vec3& x, Vec3& n) {
        const double half = 0.5 * lune.width_angle;
        const double delta = lune.latitude(x.x);
        const double w = (lune.radius + x.z) * std::cos(delta) * half;
        const double w_x = -(lune.radius + x.z) / lune.radius * std::sin(delta) * half;
        const double w_z = std::cos(delta) * half;
        // f = w - s y is positive inside; its gradient points into the lune.
        const Vec3 gradient{w_x, -s, w_z};
        const double length = norm(gradient);
        n = gradient / length;
        return (w - s * x.y) / length;
      },
      fmt::format("lune side wall y = {}w(x, z), d_lambda = {} rad", side > 0 ? "+" : "-",
                  lune.width_angle));
}

}  // namespace regolith::scenario
