#include "scenario/lune_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/sin_cos.hpp"

namespace regolith::scenario {

void LuneGeometry::validate() const {
  require_positive("lune.radius", radius, "m");
  require_open_interval("lune.width_angle", width_angle, 0.0, pi, "rad");
}

double LuneGeometry::width(double x, double z) const {
  return (radius + z) * std::cos(latitude(x)) * width_angle;
}

double LuneGeometry::pole_to_pole_length() const { return pi * radius; }

LuneSideWall::LuneSideWall(const LuneGeometry& lune, int side, WallClosing closing)
    : lune_(lune), side_(side > 0 ? 1.0 : -1.0), closing_(closing) {
  lune_.validate();
  require_non_negative("wall closing duration", closing_.duration, "s");
  set_time(closing_.start_time);
}

void LuneSideWall::set_time(double time) {
  closed_ = closing_.duration > 0.0
                ? std::clamp((time - closing_.start_time) / closing_.duration, 0.0, 1.0)
                : 1.0;
}

double LuneSideWall::signed_distance(const Vec3& x, Vec3& n) const {
  const double half = 0.5 * lune_.width_angle;
  const SinCos trig = sin_cos(lune_.latitude(x.x));
  const double w_lune = (lune_.radius + x.z) * trig.cos * half;
  const double w = closed_ * w_lune + (1.0 - closed_) * closing_.start_half_width;
  const double w_x = -closed_ * (lune_.radius + x.z) / lune_.radius * trig.sin * half;
  const double w_z = closed_ * trig.cos * half;
  // f = w - s y is positive inside; its gradient points into the lune.
  const Vec3 gradient{w_x, -side_, w_z};
  const double length = norm(gradient);
  n = gradient / length;
  return (w - side_ * x.y) / length;
}

bool LuneSideWall::may_touch(const Vec3& x, double radius) const {
  const double half = 0.5 * lune_.width_angle;
  const double delta = lune_.latitude(x.x);
  const double cos_lower = 1.0 - 0.5 * delta * delta;
  const double w_lower = closed_ * (lune_.radius + x.z) * cos_lower * half +
                         (1.0 - closed_) * closing_.start_half_width;
  // |grad| <= sqrt(1 + (closed half)^2 ((r / R)^2 + 1)), as |sin|, |cos| <= 1.
  const double scale = (lune_.radius + x.z) / lune_.radius;
  const double g2 = 1.0 + closed_ * closed_ * half * half * (scale * scale + 1.0);
  const double margin = w_lower - side_ * x.y;
  return !(margin > 0.0 && margin * margin >= radius * radius * g2);
}

void LuneSideWall::signed_distances(const Vec3* x, const double* radius, std::size_t n,
                                    double* distance, Vec3* normal) const {
  dynamics::signed_distances_of(*this, x, radius, n, distance, normal);
}

std::string LuneSideWall::describe() const {
  return fmt::format(
      "lune side wall y = {}w(x, z), d_lambda = {} rad{}", side_ > 0 ? "+" : "-", lune_.width_angle,
      closing_.duration > 0.0 ? fmt::format(", closing from |y| = {} m over {} s",
                                            closing_.start_half_width, closing_.duration)
                              : std::string());
}

std::unique_ptr<dynamics::Wall> lune_side_wall(const LuneGeometry& lune, int side) {
  return std::make_unique<LuneSideWall>(lune, side);
}

}  // namespace regolith::scenario
