#include "sphere/shell_packing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "core/random.hpp"

namespace regolith::sphere {

std::vector<Vec3> fibonacci_sphere(std::size_t count, double radius) {
  const double golden_angle = pi * (3.0 - std::sqrt(5.0));
  std::vector<Vec3> points(count);
  const auto n = static_cast<double>(count);
  for (std::size_t k = 0; k < count; ++k) {
    const double s = static_cast<double>(k) + 0.5;
    const double z = 1.0 - 2.0 * s / n;
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    const double phi = golden_angle * s;
    points[k] = radius * Vec3{rho * std::cos(phi), rho * std::sin(phi), z};
  }
  return points;
}

double least_spacing(const std::vector<Vec3>& points, double radius) {
  if (points.size() < 2) return std::numeric_limits<double>::infinity();
  double best2 = std::numeric_limits<double>::infinity();
  // Two points closer than d differ by less than d in z: with a z step of 2 radius / count per
  // point, only the next d count / (2 radius) + 1 points can be the nearer.
  const double dz = 2.0 * radius / static_cast<double>(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const double gap = static_cast<double>(j - i - 1) * dz;
      if (gap * gap >= best2) break;
      best2 = std::min(best2, norm2(points[j] - points[i]));
    }
  }
  return std::sqrt(best2);
}

namespace {

// The most points of a Fibonacci lattice on a sphere of `radius` no two closer than `spacing`.
std::vector<Vec3> layer(double radius, double spacing) {
  // Start from the count of a triangular net of that spacing covering the sphere, then fewer.
  auto count = static_cast<std::size_t>(
      std::max(1.0, 4.0 * pi * radius * radius / (spacing * spacing * std::sqrt(3.0) / 2.0)));
  while (count > 1) {
    std::vector<Vec3> points = fibonacci_sphere(count, radius);
    if (least_spacing(points, radius) >= spacing) return points;
    count = std::min(count - 1, static_cast<std::size_t>(0.98 * static_cast<double>(count)));
  }
  return fibonacci_sphere(1, radius);
}

}  // namespace

ShellPacking shell_packing(const ShellPackingSpec& s) {
  require_positive("shell packing: core radius", s.core_radius, "m");
  require_positive("shell packing: diameter_min", s.diameter_min, "m");
  require_positive("shell packing: density", s.density, "kg/m^3");
  if (!(s.diameter_max >= s.diameter_min) || !(s.spacing >= s.diameter_max)) {
    throw InputError(fmt::format(
        "shell packing: need diameter_min <= diameter_max <= spacing (got {} m, {} m, {} m)",
        s.diameter_min, s.diameter_max, s.spacing));
  }
  if (!(s.diameter_max < s.core_radius)) {
    throw InputError(
        fmt::format("shell packing: grains of {} m on a core of {} m: the grains "
                    "must be smaller than the core",
                    s.diameter_max, s.core_radius));
  }
  ShellPacking out;
  RandomStream sizes(s.seed);
  RandomStream turns(s.seed ^ 0x5be7e11ULL);
  const double layer_step = s.spacing * std::sqrt(2.0 / 3.0);
  std::size_t placed = 0;
  for (std::size_t k = 0; placed < s.count; ++k) {
    const double height = 0.5 * s.spacing + static_cast<double>(k) * layer_step;
    std::vector<Vec3> sites = layer(s.core_radius + height, s.spacing);
    const double turn = 2.0 * pi * turns.uniform();
    const double c = std::cos(turn), sn = std::sin(turn);
    for (Vec3& p : sites) p = {c * p.x - sn * p.y, sn * p.x + c * p.y, p.z};
    // A partial last sphere fills from the equator out, so the shell stays symmetric about it.
    std::stable_sort(sites.begin(), sites.end(),
                     [](const Vec3& p, const Vec3& q) { return std::abs(p.z) < std::abs(q.z); });
    for (const Vec3& site : sites) {
      if (placed == s.count) break;
      const double d = sizes.uniform(s.diameter_min, s.diameter_max);
      out.grains.add_grain(placed, site, {}, {}, 0.5 * d, s.density, false);
      out.top = std::max(out.top, height + 0.5 * d);
      ++placed;
    }
  }
  return out;
}

}  // namespace regolith::sphere
