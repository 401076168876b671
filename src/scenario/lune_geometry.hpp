#pragma once

#include <memory>

#include "dynamics/wall.hpp"

// The lune of the paper mapped to a box: x along the meridian (latitude = x / R, from -pi R / 2
// at the south pole to +pi R / 2 at the north pole), y across, z up from the core surface
// (r = R + z). At latitude delta and height z the lune is r cos(delta) d_lambda wide, so its two
// frictionless side walls are the surfaces y = +-w(x, z), w = (R + z) cos(x / R) d_lambda / 2,
// which meet at the poles.

namespace regolith::scenario {

struct LuneGeometry {
  double radius;       ///< R [m], the core surface (the floor)
  double width_angle;  ///< d_lambda [rad], in (0, pi)

  void validate() const;
  double latitude(double x) const { return x / radius; }
  /// [m] full width of the lune at meridian coordinate x and height z.
  double width(double x, double z) const;
  double pole_to_pole_length() const;  ///< pi R [m]
};

/// How the side walls close in from outside (the paper's preparation): from the flat planes
/// y = +-start_half_width at start_time to the lune at start_time + duration, blending the two
/// half-widths linearly in time.
struct WallClosing {
  double start_half_width = 0.0;  ///< [m]
  double start_time = 0.0;        ///< [s]
  double duration = 0.0;          ///< [s]; 0: the walls are the lune's from the start
};

/// The side wall at y = +w (side = +1) or y = -w (side = -1), as a signed-distance surface:
/// d ~ (w - |y|) / |grad|, accurate to first order in the wall's slope, which is below
/// d_lambda / 2 everywhere. Or both (BothSides): one wall of two faces, y = +w then y = -w,
/// which share the work at each grain (its latitude's sine and cosine, the gradient): the same
/// distances as two walls of one side each, in half the time.
class LuneSideWall final : public dynamics::Wall {
 public:
  struct BothSides {};
  LuneSideWall(const LuneGeometry& lune, int side, WallClosing closing = {});
  LuneSideWall(const LuneGeometry& lune, BothSides, WallClosing closing = {});
  double signed_distance(const Vec3& x, Vec3& normal) const override;
  std::string describe() const override;
  void set_time(double time) override;
  /// cos(d) >= 1 - d^2/2 bounds the half-width from below and the gradient's length from above
  /// without trigonometry: far from the wall no contact is possible.
  bool may_touch(const Vec3& x, double radius) const override;
  /// The block's distances with both functions above inlined: the base's loop made two virtual
  /// calls per grain (the side walls took 8-10 % of a lune step on one thread).
  void signed_distances(const Vec3* x, const double* radius, std::size_t n, double* distance,
                        Vec3* normal) const override;
  std::size_t faces() const override { return faces_; }
  /// 0 while the walls are at their start, 1 once they form the lune.
  double closed_fraction() const { return closed_; }
  /// What the distances read, at the current time: R, d_lambda / 2, the closed fraction and the
  /// start half-width.
  struct Shape {
    double radius, half, closed, start_half_width;
  };
  Shape shape() const;

 private:
  LuneGeometry lune_;
  double sides_[2];  ///< +-1 of each face
  std::size_t faces_;
  WallClosing closing_;
  double closed_ = 1.0;
};

std::unique_ptr<dynamics::Wall> lune_side_wall(const LuneGeometry& lune, int side);

}  // namespace regolith::scenario
