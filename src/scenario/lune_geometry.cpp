#include "scenario/lune_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/flat_columns.hpp"
#include "core/input_error.hpp"
#include "core/sin_cos.hpp"
#include "core/vector_clones.hpp"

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
    : lune_(lune), sides_{side > 0 ? 1.0 : -1.0, 0.0}, faces_(1), closing_(closing) {
  lune_.validate();
  require_non_negative("wall closing duration", closing_.duration, "s");
  set_time(closing_.start_time);
}

LuneSideWall::LuneSideWall(const LuneGeometry& lune, BothSides, WallClosing closing)
    : LuneSideWall(lune, 1, closing) {
  sides_[1] = -1.0;
  faces_ = 2;
}

void LuneSideWall::set_time(double time) {
  closed_ = closing_.duration > 0.0
                ? std::clamp((time - closing_.start_time) / closing_.duration, 0.0, 1.0)
                : 1.0;
}

namespace {

using SideWallShape = LuneSideWall::Shape;

// One name for both types in the templates below (flat::square_root is the vector's).
[[gnu::always_inline]] inline double square_root(double x) { return std::sqrt(x); }
using flat::square_root;

template <class T>
struct WallDistance {
  T distance, normal_x, normal_y, normal_z;
};

// What both side walls share at a point: the half-width w there (closing included), the
// gradient's x and z components over its length, and the length. (f = w - s y is positive
// inside; its gradient (w_x, -s, w_z) points into the lune, and (-s)^2 = 1 on either side.)
template <class T>
struct SideWallFrame {
  T width, normal_x, normal_z, length;
};

// On one grain or eight (T = flat::Double8), from the latitude's sine and cosine: one text for
// both, so that every lane performs the scalar's operations.
template <class T>
[[gnu::always_inline]] inline SideWallFrame<T> side_wall_frame(const SideWallShape& w, T x_z, T sin,
                                                               T cos) {
  const T w_lune = (w.radius + x_z) * cos * w.half;
  const T width = w.closed * w_lune + (1.0 - w.closed) * w.start_half_width;
  const T w_x = -w.closed * (w.radius + x_z) / w.radius * sin * w.half;
  const T w_z = w.closed * cos * w.half;
  const T length = square_root(w_x * w_x + 1.0 + w_z * w_z);
  return {width, w_x / length, w_z / length, length};
}

// signed_distance to the wall of `side` (+-1).
template <class T>
[[gnu::always_inline]] inline WallDistance<T> face_distance(const SideWallFrame<T>& f, double side,
                                                            T x_y) {
  return {(f.width - side * x_y) / f.length, f.normal_x, -side / f.length, f.normal_z};
}

template <class T>
struct WallReach {
  T width_lower;  ///< a lower bound of w: the margin w - s y is at least width_lower - s y
  T reach2;       ///< radius^2 times an upper bound of |grad|^2
};

// may_touch's bounds (see the header), on one grain or eight: no contact with the wall of side
// s where the margin m = width_lower - s y is positive and m^2 >= reach2.
template <class T>
[[gnu::always_inline]] inline WallReach<T> wall_reach(const SideWallShape& w, T delta, T x_z,
                                                      T radius) {
  const T cos_lower = 1.0 - 0.5 * delta * delta;
  const T w_lower =
      w.closed * (w.radius + x_z) * cos_lower * w.half + (1.0 - w.closed) * w.start_half_width;
  // |grad| <= sqrt(1 + (closed half)^2 ((r / R)^2 + 1)), as |sin|, |cos| <= 1.
  const T scale = (w.radius + x_z) / w.radius;
  const T g2 = 1.0 + w.closed * w.closed * w.half * w.half * (scale * scale + 1.0);
  return {w_lower, radius * radius * g2};
}

[[gnu::always_inline]] inline bool apart(const WallReach<double>& reach, double side, double x_y) {
  const double margin = reach.width_lower - side * x_y;
  return margin > 0.0 && margin * margin >= reach.reach2;
}

[[gnu::always_inline]] inline void one_wall_distance(const SideWallShape& w, double side,
                                                     const Vec3& x, double radius, double& distance,
                                                     Vec3& normal) {
  const double latitude = x.x / w.radius;
  if (apart(wall_reach(w, latitude, x.z, radius), side, x.y)) {
    distance = radius;
    normal = {};
    return;
  }
  const SinCos trig = sin_cos(latitude);
  const WallDistance<double> d =
      face_distance(side_wall_frame(w, x.z, trig.sin, trig.cos), side, x.y);
  distance = d.distance;
  normal = {d.normal_x, d.normal_y, d.normal_z};
}

// Eight grains at a time over the flat columns (core/flat_columns.hpp), touching or not, the
// distance kept where may_touch says so: a grain at a time, the side walls were a seventh of a
// one-thread step of the paper's lune. A group with a latitude past the sine series' range goes
// a grain at a time. The loop is in side_wall_loop.inc, compiled once per instruction set.
#define REGOLITH_VECTOR_VERSIONED "scenario/side_wall_loop.inc"
#include "core/vector_versions.inc"

}  // namespace

LuneSideWall::Shape LuneSideWall::shape() const {
  return {lune_.radius, 0.5 * lune_.width_angle, closed_, closing_.start_half_width};
}

double LuneSideWall::signed_distance(const Vec3& x, Vec3& n) const {
  const SinCos trig = sin_cos(lune_.latitude(x.x));
  const SideWallFrame<double> frame = side_wall_frame(shape(), x.z, trig.sin, trig.cos);
  double nearest = 0.0;
  for (std::size_t f = 0; f < faces_; ++f) {
    const WallDistance<double> d = face_distance(frame, sides_[f], x.y);
    if (f == 0 || d.distance < nearest) {
      nearest = d.distance;
      n = {d.normal_x, d.normal_y, d.normal_z};
    }
  }
  return nearest;
}

bool LuneSideWall::may_touch(const Vec3& x, double radius) const {
  const WallReach<double> reach = wall_reach(shape(), lune_.latitude(x.x), x.z, radius);
  for (std::size_t f = 0; f < faces_; ++f)
    if (!apart(reach, sides_[f], x.y)) return true;
  return false;
}

void LuneSideWall::signed_distances(const Vec3* x, const double* radius, std::size_t n,
                                    double* distance, Vec3* normal) const {
  side_wall_distances(shape(), sides_, faces_, x, radius, n, distance, normal);
}

std::string LuneSideWall::describe() const {
  const char* sides = faces_ == 2 ? "+-" : sides_[0] > 0 ? "+" : "-";
  return fmt::format("lune side wall{} y = {}w(x, z), d_lambda = {} rad{}", faces_ == 2 ? "s" : "",
                     sides, lune_.width_angle,
                     closing_.duration > 0.0
                         ? fmt::format(", closing from |y| = {} m over {} s",
                                       closing_.start_half_width, closing_.duration)
                         : std::string());
}

std::unique_ptr<dynamics::Wall> lune_side_wall(const LuneGeometry& lune, int side) {
  return std::make_unique<LuneSideWall>(lune, side);
}

}  // namespace regolith::scenario
