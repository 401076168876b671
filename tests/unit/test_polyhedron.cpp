// Shape models (shape/polyhedron.hpp) and their gravity (shape/polyhedron_gravity.hpp): the
// mesh checks refuse what is not a closed outward surface, the mass properties of a box are
// the textbook ones, and the polyhedron's field matches what it must: the solid-angle sum
// inside and outside, a point mass far away, a sphere at its surface, and an independent
// Gauss-Legendre cubature of the volume integral for a cube.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>

#include <fmt/format.h>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "shape/polyhedron.hpp"
#include "shape/polyhedron_gravity.hpp"
#include "shape/surface_failure.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/first_failure.hpp"

namespace {

using namespace regolith;
using namespace regolith::shape;

// A box [0, a] x [0, b] x [0, c] as OBJ text, 12 triangles counter-clockwise seen from outside.
std::string box_obj(double a, double b, double c) {
  std::string t;
  for (int k = 0; k < 8; ++k)
    t += fmt::format("v {} {} {}\n", (k & 1) * a, ((k >> 1) & 1) * b, ((k >> 2) & 1) * c);
  // Vertex k has x = bit 0, y = bit 1, z = bit 2 (1-based in the file).
  const int quads[6][4] = {{1, 3, 4, 2}, {5, 6, 8, 7}, {1, 2, 6, 5},
                           {3, 7, 8, 4}, {1, 5, 7, 3}, {2, 4, 8, 6}};
  for (const auto& q : quads)
    t += fmt::format("f {} {} {}\nf {} {} {}\n", q[0], q[1], q[2], q[0], q[2], q[3]);
  return t;
}

// An icosahedron's faces subdivided `levels` times, vertices pushed onto the sphere of radius r.
Polyhedron icosphere(int levels, double r) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v{{-1, t, 0}, {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                      {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Facet> f{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p = p / norm(p);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middle;
    auto mid = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      Vec3 m = 0.5 * (v[a] + v[b]);
      v.push_back(m / norm(m));
      return middle[key] = static_cast<std::uint32_t>(v.size() - 1);
    };
    std::vector<Facet> g;
    for (const auto& [a, b, c] : f) {
      const auto ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      g.insert(g.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = g;
  }
  Polyhedron mesh;
  for (const auto& p : v) mesh.vertices.push_back(r * p);
  mesh.facets = f;
  mesh.source = "icosphere";
  check_closed_outward(mesh);
  return mesh;
}

std::string refusal(const std::string& text) {
  try {
    parse_obj(text, "model.obj", 1.0);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Polyhedron, ReadsABoxAndGivesItsVolumeCentroidAndInertia) {
  const Polyhedron box = parse_obj(box_obj(2.0, 3.0, 4.0), "box.obj", 1000.0);  // km -> m
  const MassProperties m = mass_properties(box);
  const double a = 2000.0, b = 3000.0, c = 4000.0, v = a * b * c;
  EXPECT_NEAR(m.volume, v, 1e-9 * v);
  EXPECT_NEAR(m.centroid.x, a / 2, 1e-9 * a);
  EXPECT_NEAR(m.centroid.y, b / 2, 1e-9 * b);
  EXPECT_NEAR(m.centroid.z, c / 2, 1e-9 * c);
  // A box's principal moments per unit density: V (b^2 + c^2) / 12 and the like, ascending:
  // the smallest about the longest side (z), the largest about the shortest (x).
  const double ix = v * (b * b + c * c) / 12, iy = v * (a * a + c * c) / 12,
               iz = v * (a * a + b * b) / 12;
  EXPECT_NEAR(m.principal_moments[0], iz, 1e-9 * ix);
  EXPECT_NEAR(m.principal_moments[1], iy, 1e-9 * ix);
  EXPECT_NEAR(m.principal_moments[2], ix, 1e-9 * ix);
  EXPECT_NEAR(std::abs(m.principal_axes[2].x), 1.0, 1e-12);  // the spin axis: x
  EXPECT_NEAR(m.inertia[0][1], 0.0, 1e-9 * ix);
  // In the principal frame the centroid is the origin and the spin axis (largest moment) is z.
  const MassProperties p = mass_properties(in_principal_frame(box, m));
  EXPECT_NEAR(norm(p.centroid), 0.0, 1e-9 * a);
  EXPECT_NEAR(p.inertia[2][2], ix, 1e-9 * ix);
}

TEST(Polyhedron, APoleGivenInTheModelsFrameBecomesTheSpinAxis) {
  const Polyhedron box = parse_obj(box_obj(1, 2, 3), "box.obj", 1.0);
  const MassProperties m = mass_properties(box);
  auto extent = [](const Polyhedron& p, double Vec3::*axis) {
    double lo = 1e30, hi = -1e30;
    for (const Vec3& v : p.vertices) {
      lo = std::min(lo, v.*axis);
      hi = std::max(hi, v.*axis);
    }
    return hi - lo;
  };
  // The model's x as the pole: its 1 m side along z, centred; the model's z is the new x's
  // neighbour (x made perpendicular to the pole falls back on y).
  const Polyhedron along_x = in_pole_frame(box, m, {2.0, 0.0, 0.0});
  EXPECT_NEAR(extent(along_x, &Vec3::z), 1.0, 1e-12);
  EXPECT_NEAR(extent(along_x, &Vec3::x), 2.0, 1e-12);
  EXPECT_NEAR(mass_properties(along_x).volume, 6.0, 1e-12);  // a rotation: still outward
  EXPECT_NEAR(norm(mass_properties(along_x).centroid), 0.0, 1e-12);
  // The model's own z as the pole keeps the axes.
  const Polyhedron same = in_pole_frame(box, m, {0.0, 0.0, 1.0});
  EXPECT_NEAR(extent(same, &Vec3::z), 3.0, 1e-12);
  EXPECT_THROW(in_pole_frame(box, m, {0.0, 0.0, 0.0}), InputError);
}

TEST(Polyhedron, RefusesWhatIsNotAClosedOutwardTriangleMesh) {
  const std::string box = box_obj(1, 1, 1);
  EXPECT_NE(refusal(box + "f 1 2 3 4\n").find("model.obj:21: a facet of 4 vertices"),
            std::string::npos);
  // One facet dropped: an open edge.
  const std::string open = box.substr(0, box.rfind("f "));
  EXPECT_NE(refusal(open).find("not closed"), std::string::npos);
  // One facet turned over: its edges run the same way as their neighbours'.
  std::string flipped = box;
  flipped.replace(flipped.find("f 1 3 4"), 7, "f 1 4 3");
  EXPECT_NE(refusal(flipped).find("not consistently oriented"), std::string::npos);
  // Every facet turned over: a closed mesh whose normals point in.
  std::string inward;
  std::istringstream lines(box);
  for (std::string l; std::getline(lines, l);) {
    if (l[0] == 'f') {
      std::istringstream f(l.substr(2));
      int i, j, k;
      f >> i >> j >> k;
      l = fmt::format("f {} {} {}", i, k, j);
    }
    inward += l + "\n";
  }
  EXPECT_NE(refusal(inward).find("point inward"), std::string::npos);
  EXPECT_NE(refusal("v 0 0 nan\n" + box).find("model.obj:1: vertex coordinate 'nan'"),
            std::string::npos);
  EXPECT_NE(refusal(box + "f 1 2 99\n").find("vertex 99 does not exist"), std::string::npos);
  EXPECT_NE(refusal(box + "f 1 1 2\n").find("degenerate"), std::string::npos);
  EXPECT_NE(refusal(box + "l 1 2\n").find("'l' is not read"), std::string::npos);
  EXPECT_NE(refusal("# nothing\n").find("no facets"), std::string::npos);
  // Negative references and the i/t/n forms read as the plain ones.
  std::string relative = box;
  relative.replace(relative.find("f 1 3 4"), 7, "f 1/1/1 -6//2 4/4");
  EXPECT_EQ(refusal(relative), "");
}

TEST(PolyhedronGravity, TheSolidAnglesSumToFourPiInsideAndZeroOutside) {
  const Polyhedron mesh = icosphere(2, 1000.0);
  const PolyhedronGravity g(mesh, 2000.0);
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{300, -200, 500}, Vec3{0, 0, 950}})
    EXPECT_NEAR(g.at(p).solid_angle, 4.0 * pi, 1e-10) << p.x << " " << p.y << " " << p.z;
  for (const Vec3& p : {Vec3{0, 0, 1100}, Vec3{2000, 1000, -500}, Vec3{1e6, 0, 0}})
    EXPECT_NEAR(g.at(p).solid_angle, 0.0, 1e-10) << p.x << " " << p.y << " " << p.z;
}

TEST(PolyhedronGravity, FarAwayACubeIsAPointMass) {
  // A cube's quadrupole vanishes, so at 1000 sides the field is GM / r^2 to (1/1000)^4.
  const Polyhedron cube = parse_obj(box_obj(1, 1, 1), "cube.obj", 1000.0);
  const MassProperties m = mass_properties(cube);
  const PolyhedronGravity g(cube, 2500.0);
  EXPECT_NEAR(g.gm(), gravitational_constant * 2500.0 * 1e9, 1e-9 * g.gm());
  for (const Vec3& dir : {Vec3{1, 0, 0}, Vec3{0.6, 0.8, 0}, Vec3{0.48, -0.6, 0.64}}) {
    const Vec3 p = m.centroid + 1e6 * dir;  // 1000 sides away
    const GravityAt at = g.at(p);
    const double r = norm(p - m.centroid);
    EXPECT_NEAR(at.potential, g.gm() / r, 1e-9 * g.gm() / r);
    const Vec3 point_mass = -g.gm() / (r * r * r) * (p - m.centroid);
    EXPECT_NEAR(norm(at.acceleration - point_mass), 0.0, 1e-9 * norm(point_mass));
  }
}

TEST(PolyhedronGravity, ASphereMeshGivesGMOverRSquaredAtItsSurfaceAndConverges) {
  // Just above the vertices' sphere (radius R) the mesh's field against the true sphere's:
  // off by about the mesh's missing volume, and less at each refinement.
  const double r = 1000.0, rho = 2000.0;
  const double gm_sphere = gravitational_constant * rho * 4.0 / 3.0 * pi * r * r * r;
  double previous = 1.0;
  for (int levels = 1; levels <= 4; ++levels) {
    const Polyhedron mesh = icosphere(levels, r);
    const double missing = 1.0 - mass_properties(mesh).volume / (4.0 / 3.0 * pi * r * r * r);
    const PolyhedronGravity g(mesh, rho);
    double worst = 0.0;
    for (const Vec3& dir : {Vec3{0, 0, 1}, Vec3{0.6, 0, 0.8}, Vec3{0.36, 0.48, -0.8}}) {
      const Vec3 p = 1.001 * r * dir;
      const double expected = gm_sphere / (norm(p) * norm(p));
      worst = std::max(worst, std::abs(norm(g.at(p).acceleration) / expected - 1.0));
    }
    EXPECT_LT(worst, 2.0 * missing) << levels << " subdivisions";
    EXPECT_LT(worst, previous) << levels << " subdivisions";
    previous = worst;
  }
  EXPECT_LT(previous, 3e-3);  // 642 vertices
}

// Gauss-Legendre nodes and weights on [-1, 1] by Newton's method on P_n.
void gauss_legendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(pi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

TEST(PolyhedronGravity, ACubesFieldIsTheVolumeIntegralsCubature) {
  // a(p) = G rho  int (x - p) / |x - p|^3 dV over the unit cube (in km), by a 32^3-point
  // Gauss-Legendre rule (the integrand is smooth there: the points are outside), and the
  // potential G rho int dV / |x - p| the same way.
  const Polyhedron cube = parse_obj(box_obj(1, 1, 1), "cube.obj", 1000.0);
  const double rho = 2500.0;
  const PolyhedronGravity g(cube, rho);
  std::vector<double> x, w;
  gauss_legendre(32, x, w);
  for (const Vec3& p : {Vec3{2500, 500, 500}, Vec3{-800, 1700, 300}, Vec3{1600, 1600, 1600}}) {
    Vec3 a;
    double u = 0.0;
    for (int i = 0; i < 32; ++i)
      for (int j = 0; j < 32; ++j)
        for (int k = 0; k < 32; ++k) {
          const Vec3 q{500.0 * (1 + x[i]), 500.0 * (1 + x[j]), 500.0 * (1 + x[k])};
          const double weight = w[i] * w[j] * w[k] * 1.25e8;  // (500 m)^3 per unit cube
          const Vec3 d = q - p;
          const double dist = norm(d);
          a += weight / (dist * dist * dist) * d;
          u += weight / dist;
        }
    a = gravitational_constant * rho * a;
    u *= gravitational_constant * rho;
    const GravityAt at = g.at(p);
    EXPECT_NEAR(at.potential, u, 1e-9 * u);
    EXPECT_NEAR(norm(at.acceleration - a), 0.0, 1e-8 * norm(a));
  }
}

TEST(Polyhedron, TheShippedItokawaModelReadsClosedWithItsIndexedVolume) {
  const auto path = std::filesystem::path(REGOLITH_DATA_DIR) / "shapes" /
                    "25143_Itokawa_gaskell_q8.obj";
  const Polyhedron mesh = read_obj(path, 1000.0);
  EXPECT_EQ(mesh.facets.size(), 768u);
  EXPECT_EQ(mesh.vertices.size(), 386u);
  // data/shapes/index.csv: volume 0.0172887 km^3 (its 6 digits).
  EXPECT_NEAR(mass_properties(mesh).volume, 0.0172887e9, 5e-6 * 0.0172887e9);
  const PolyhedronGravity g(mesh, 1900.0);
  EXPECT_NEAR(g.at(mass_properties(mesh).centroid).solid_angle, 4.0 * pi, 1e-9);
}


// On a finely meshed sphere the facets fail where and when the paper's sphere theory says
// (theory::failure_spin at each facet's latitude), within the mesh's error, and the body's first
// failure is the theory's first failure.
TEST(SurfaceFailure, ASphereMeshFailsAsTheSphereTheory) {
  const Polyhedron mesh = icosphere(4, 1000.0);  // 5120 facets
  const SurfaceModel model(in_principal_frame(mesh, mass_properties(mesh)), 2000.0);
  const double theta = 35.0 * pi / 180.0;
  for (const double bond : {0.0, 0.3, 2.0}) {
    std::vector<FacetFailure> facets;
    double worst = 0.0;
    for (std::size_t f = 0; f < model.facets(); ++f) {
      facets.push_back(model.failure(f, bond, theta, 3.0 * model.spin_unit()));
      const auto theory = theory::failure_spin(model.latitude(f), bond, theta);
      if (!(theory.spin < 2.9)) continue;  // beyond the scan's top, 3 spin units
      const double spin = facets.back().spin / model.spin_unit();
      worst = std::max(worst, std::abs(spin / theory.spin - 1.0));
      if (std::abs(spin / theory.spin - 1.0) < 0.01 && theory.mode != theory::FailureMode::complex) {
        EXPECT_EQ(facets.back().mode, theory.mode) << "B " << bond << " facet " << f;
      }
    }
    EXPECT_LT(worst, 0.006) << "B = " << bond;  // seen: 0.38 %, 0.27 %, 0.13 % (the mesh's gravity)
    const BodyFailure body = body_failure(model, facets, {});
    const auto first = theory::first_failure(bond, theta);
    EXPECT_NEAR(body.first.spin / model.spin_unit(), first.spin, 0.01 * first.spin) << bond;
    EXPECT_GE(std::abs(model.latitude(body.first_facet)), first.latitude_lo - 0.05) << bond;
    EXPECT_LE(std::abs(model.latitude(body.first_facet)), first.latitude_hi + 0.05) << bond;
  }
}

TEST(SurfaceFailure, ASteepFacetSlidesAtRestAndTheFailedAreaGrowsWithSpin) {
  // A cube: its facets meet its gravity at up to about 35 deg off their normal near the
  // edges, so without cohesion some slide at rest with a 30 deg friction angle; the failed
  // area fraction never falls as the spin rises and reaches the whole surface.
  const Polyhedron cube = parse_obj(box_obj(1, 1, 1), "cube.obj", 1000.0);
  const SurfaceModel model(in_principal_frame(cube, mass_properties(cube)), 2000.0);
  std::vector<FacetFailure> facets;
  for (std::size_t f = 0; f < model.facets(); ++f)
    facets.push_back(model.failure(f, 0.0, 30.0 * pi / 180.0, 3.0 * model.spin_unit()));
  std::vector<double> spins;
  for (int k = 0; k <= 30; ++k) spins.push_back(0.1 * k * model.spin_unit());
  const BodyFailure body = body_failure(model, facets, spins);
  for (std::size_t k = 1; k < spins.size(); ++k)
    EXPECT_GE(body.failed_area_fraction[k], body.failed_area_fraction[k - 1]);
  EXPECT_DOUBLE_EQ(body.failed_area_fraction.back(), 1.0);
  // At rest every facet is pressed onto the cube, and those that slide are those steeper than
  // the friction angle.
  double steep = 0.0, total = 0.0;
  for (std::size_t f = 0; f < model.facets(); ++f) {
    const SurfaceLoad rest = model.load(f, 0.0);
    EXPECT_GT(rest.normal, 0.0);
    total += model.area(f);
    if (rest.slope >= 30.0 * pi / 180.0) steep += model.area(f);
    EXPECT_EQ(facets[f].spin == 0.0, rest.slope >= 30.0 * pi / 180.0) << f;
  }
  EXPECT_DOUBLE_EQ(body.failed_area_fraction.front(), steep / total);
  EXPECT_DOUBLE_EQ(body.failed_at_rest_area_fraction, steep / total);
  // The first facet to fail as the cube spins up stands at rest, and fails before any other
  // that stands.
  EXPECT_GT(body.first_spun.spin, 0.0);
  for (const FacetFailure& f : facets) {
    if (f.spin > 0.0) {
      EXPECT_GE(f.spin, body.first_spun.spin);
    }
  }
}

}  // namespace
