// regolith.Shape: a shape model in its spin frame, its surface loads and its regolith's failure
// facet by facet, as numpy arrays (the C++ of src/shape/, docs/shapes.md).

#include "shape_bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "core/constants.hpp"
#include "core/input_error.hpp"
#include "shape/polyhedron.hpp"
#include "shape/surface_failure.hpp"
#include "theory/failure_criteria.hpp"

namespace py = pybind11;

namespace regolith {

namespace {

class Shape {
 public:
  Shape(const std::string& path, double density, const std::string& units,
        std::optional<std::pair<double, double>> pole)
      : density_(density) {
    if (!(density > 0.0) || !std::isfinite(density))
      throw InputError("density must be a positive number [kg/m^3]");
    double unit = 0.0;
    if (units == "km") unit = 1000.0;
    else if (units == "m") unit = 1.0;
    else throw InputError("units = '" + units + "': must be km or m");
    const shape::Polyhedron read = shape::read_obj(path, unit);
    properties_ = shape::mass_properties(read);
    if (pole) {
      const auto [lon, lat] = *pole;
      if (!(std::abs(lat) <= pi / 2)) throw InputError("pole latitude must be in [-pi/2, pi/2]");
      const Vec3 axis{std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)};
      mesh_ = shape::in_pole_frame(read, properties_, axis);
    } else {
      mesh_ = shape::in_principal_frame(read, properties_);
    }
    py::gil_scoped_release unlocked;  // the O(facets^2) gravity pass, on OpenMP threads
    model_ = std::make_unique<shape::SurfaceModel>(mesh_, density);
  }

  std::size_t facets() const { return model_->facets(); }

  py::array_t<double> vertices() const {
    py::array_t<double> a({mesh_.vertices.size(), std::size_t{3}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < mesh_.vertices.size(); ++i) {
      const Vec3& x = mesh_.vertices[i];
      v(i, 0) = x.x;
      v(i, 1) = x.y;
      v(i, 2) = x.z;
    }
    return a;
  }
  py::array_t<std::int64_t> triangles() const {
    py::array_t<std::int64_t> a({mesh_.facets.size(), std::size_t{3}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < mesh_.facets.size(); ++i)
      for (int k = 0; k < 3; ++k) v(i, k) = static_cast<std::int64_t>(mesh_.facets[i][k]);
    return a;
  }
  template <class Get>
  py::array_t<double> per_facet_vector(Get get) const {
    py::array_t<double> a({facets(), std::size_t{3}});
    auto v = a.mutable_unchecked<2>();
    for (std::size_t f = 0; f < facets(); ++f) {
      const Vec3 x = get(f);
      v(f, 0) = x.x;
      v(f, 1) = x.y;
      v(f, 2) = x.z;
    }
    return a;
  }
  template <class Get>
  py::array_t<double> per_facet(Get get) const {
    py::array_t<double> a(facets());
    auto v = a.mutable_unchecked<1>();
    for (std::size_t f = 0; f < facets(); ++f) v(f) = get(f);
    return a;
  }

  py::dict surface(double spin) const {
    if (!(spin >= 0.0) || !std::isfinite(spin)) throw InputError("spin must be >= 0 [rad/s]");
    py::dict d;
    d["acceleration"] = per_facet_vector([&](std::size_t f) { return model_->load(f, spin).acceleration; });
    d["normal"] = per_facet([&](std::size_t f) { return model_->load(f, spin).normal; });
    d["tangential"] = per_facet([&](std::size_t f) { return model_->load(f, spin).along; });
    d["slope"] = per_facet([&](std::size_t f) { return model_->load(f, spin).slope; });
    d["geopotential"] = per_facet([&](std::size_t f) { return model_->load(f, spin).geopotential; });
    return d;
  }

  py::dict failure(double bond, double friction_angle, std::optional<double> max_spin) const {
    theory::validate_bond(bond);
    theory::validate_friction_angle(friction_angle);
    const double top = max_spin.value_or(3.0 * model_->spin_unit());
    if (!(top > 0.0) || !std::isfinite(top)) throw InputError("max_spin must be > 0 [rad/s]");
    std::vector<shape::FacetFailure> out;
    {
      py::gil_scoped_release unlocked;
      out = shape::facet_failures(*model_, bond, friction_angle, top);
    }
    py::array_t<std::int8_t> mode(facets());
    py::array_t<bool> escapes(facets());
    auto m = mode.mutable_unchecked<1>();
    auto e = escapes.mutable_unchecked<1>();
    for (std::size_t f = 0; f < facets(); ++f) {
      m(f) = static_cast<std::int8_t>(out[f].mode);
      e(f) = out[f].escapes;
    }
    py::dict d;
    d["spin"] = per_facet([&](std::size_t f) { return out[f].spin; });
    d["mode_code"] = mode;
    d["escapes"] = escapes;
    return d;
  }

  double bond_number(double cohesion, double grain_size, std::optional<double> grain_density) const {
    const double rho = grain_density.value_or(density_);
    if (!(cohesion >= 0.0) || !(grain_size > 0.0) || !(rho > 0.0))
      throw InputError("cohesion >= 0 [Pa], grain_size > 0 [m], grain_density > 0 [kg/m^3]");
    return shape::bond_number(*model_, cohesion, rho, grain_size);
  }

  const shape::SurfaceModel& model() const { return *model_; }
  const shape::MassProperties& properties() const { return properties_; }
  double density() const { return density_; }

 private:
  double density_;
  shape::Polyhedron mesh_;
  shape::MassProperties properties_;
  std::unique_ptr<shape::SurfaceModel> model_;
};

}  // namespace

void bind_shape(py::module_& m) {
  py::class_<Shape>(m, "Shape", R"(A shape model in its spin frame: polyhedron gravity at every facet.

Shape(path, density, units="km", pole=None)
  path: Wavefront OBJ of triangles, checked closed and outward (data/shapes/*.obj);
  density: bulk density [kg/m^3]; units: the file's length unit, "km" or "m";
  pole: (longitude, latitude) [rad] of the spin axis in the file's frame; default: the axis of
  largest inertia. The mesh is moved to that frame: centre of mass at the origin, spin about z.
Arrays are copies, one row per facet (or vertex); lengths [m], accelerations [m/s^2].)")
      .def(py::init<const std::string&, double, const std::string&,
                    std::optional<std::pair<double, double>>>(),
           py::arg("path"), py::arg("density"), py::arg("units") = "km",
           py::arg("pole") = py::none())
      .def_property_readonly("facet_count", &Shape::facets, "Number of facets")
      .def_property_readonly("vertices", &Shape::vertices, "(V, 3) vertex positions [m], spin frame")
      .def_property_readonly("triangles", &Shape::triangles,
                             "(F, 3) vertex indices of each facet (0-based), outward order")
      .def_property_readonly("centroids", [](const Shape& s) {
          return s.per_facet_vector([&](std::size_t f) { return s.model().centroid(f); });
        }, "(F, 3) facet centroids [m]")
      .def_property_readonly("normals", [](const Shape& s) {
          return s.per_facet_vector([&](std::size_t f) { return s.model().normal(f); });
        }, "(F, 3) outward unit normals")
      .def_property_readonly("areas", [](const Shape& s) {
          return s.per_facet([&](std::size_t f) { return s.model().area(f); });
        }, "(F,) facet areas [m^2]")
      .def_property_readonly("latitudes", [](const Shape& s) {
          return s.per_facet([&](std::size_t f) { return s.model().latitude(f); });
        }, "(F,) centroid latitudes from the equatorial plane [rad]")
      .def_property_readonly("longitudes", [](const Shape& s) {
          return s.per_facet([&](std::size_t f) {
            const Vec3& c = s.model().centroid(f);
            return std::atan2(c.y, c.x);
          });
        }, "(F,) centroid longitudes in (-pi, pi] [rad]")
      .def_property_readonly("density", &Shape::density, "Bulk density [kg/m^3]")
      .def_property_readonly("volume", [](const Shape& s) { return s.properties().volume; },
                             "Volume [m^3]")
      .def_property_readonly("equivalent_radius",
                             [](const Shape& s) { return s.model().equivalent_radius(); },
                             "Radius of the sphere of the same volume [m]")
      .def_property_readonly("reference_gravity",
                             [](const Shape& s) { return s.model().reference_gravity(); },
                             "G M / R_eq^2 [m/s^2]: the gravity the Bond number is counted in")
      .def_property_readonly("spin_unit", [](const Shape& s) { return s.model().spin_unit(); },
                             "sqrt(G M / R_eq^3) [rad/s]: the theory's Omega = 1")
      .def("surface", &Shape::surface, py::arg("spin") = 0.0,
           R"(Loads on a grain at rest on each facet at spin [rad/s] (body frame):
dict of arrays: acceleration (F, 3) gravity + centrifugal [m/s^2]; normal (> 0 pressed on) and
tangential parts [m/s^2]; slope [rad]; geopotential -U - omega^2 (x^2 + y^2) / 2 [m^2/s^2].)")
      .def("failure", &Shape::failure, py::arg("bond") = 0.0,
           py::arg("friction_angle") = 35.0 * pi / 180.0, py::arg("max_spin") = py::none(),
           R"(Each facet's failure as the spin rises from 0 to max_spin [rad/s] (default 3 spin units):
dict of arrays: spin [rad/s] (0: fails at rest; inf: not within the scan), mode_code (index into
MODE_NAMES), escapes (a lofted grain is unbound). bond >= 0; friction_angle [rad].)")
      .def("bond_number", &Shape::bond_number, py::arg("cohesion"), py::arg("grain_size"),
           py::arg("grain_density") = py::none(),
           "Bond number sigma_c / (rho d g_ref) of grains of size [m] held by cohesion [Pa]; "
           "grains of the body's density unless grain_density [kg/m^3]");
}

}  // namespace regolith
