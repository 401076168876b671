#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "core/vec3.hpp"

// Frictionless analytic walls. A wall is a surface given by its signed distance: positive on the
// side where grains live, with the unit normal pointing there. A grain of radius r touches the
// wall when its distance d < r, with overlap r - d. The force loop asks a wall for a block of
// grains at once (signed_distances): one virtual call per block, not two per grain and wall,
// which on a settled bed were a large share of the walls-and-fields phase.

namespace regolith::dynamics {

class Wall {
 public:
  virtual ~Wall() = default;
  /// Signed distance [m] of point x from the wall; writes the unit normal at the nearest point.
  virtual double signed_distance(const Vec3& x, Vec3& normal) const = 0;
  virtual std::string describe() const = 0;
  /// Moves a wall that moves (the lune's closing side walls) to its place at `time` [s]; called
  /// by the simulation before each force evaluation.
  virtual void set_time(double /*time*/) {}
  /// False only when a grain of radius r at x certainly does not touch the wall: a cheap bound
  /// that lets the force loop skip an expensive signed distance (the lune's trigonometry).
  virtual bool may_touch(const Vec3& /*x*/, double /*radius*/) const { return true; }
  /// signed_distance of n grains at x[0..n) with radii radius[0..n), into distance and normal;
  /// a grain that may_touch rules out gets its radius as distance (no overlap) and a zero normal.
  /// A wall of several faces writes each face's: face f of grain k at f * n + k (and overrides
  /// this, which knows one face).
  virtual void signed_distances(const Vec3* x, const double* radius, std::size_t n,
                                double* distance, Vec3* normal) const;
  /// Surfaces that share their work at a grain are one wall of several faces (the lune's two
  /// side walls: one latitude's sine and cosine for both). For such a wall, signed_distance is
  /// the nearest face's and may_touch is true where any face may touch.
  virtual std::size_t faces() const { return 1; }
  static constexpr std::size_t max_faces = 2;  ///< the most a simulation takes (its scratch)
};

/// The plane through `point` with unit `normal` pointing into the domain.
class PlaneWall final : public Wall {
 public:
  PlaneWall(const Vec3& point, const Vec3& normal);
  double signed_distance(const Vec3& x, Vec3& normal) const override;
  void signed_distances(const Vec3* x, const double* radius, std::size_t n, double* distance,
                        Vec3* normal) const override;
  std::string describe() const override;

 private:
  Vec3 point_;
  Vec3 normal_;
};

/// Any surface given by a function returning the signed distance and writing the normal (the
/// lune's curved side walls are one).
class SurfaceWall final : public Wall {
 public:
  using DistanceFunction = std::function<double(const Vec3&, Vec3&)>;
  SurfaceWall(DistanceFunction distance, std::string description);
  double signed_distance(const Vec3& x, Vec3& normal) const override;
  std::string describe() const override { return description_; }

 private:
  DistanceFunction distance_;
  std::string description_;
};

}  // namespace regolith::dynamics
