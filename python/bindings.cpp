// Python bindings of the failure theory. Functions that take numbers are vectorised over numpy
// arrays. Angles are radians (as numpy's own trigonometry); see regolith/__init__.py.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <limits>

#include "core/input_error.hpp"
#include "io/lcdb_catalog.hpp"
#include "engine_bindings.hpp"
#include "shape_bindings.hpp"
#include "theory/asteroid_regolith.hpp"
#include "theory/bond_number.hpp"
#include "theory/failed_region.hpp"
#include "theory/failure_criteria.hpp"
#include "theory/first_failure.hpp"
#include "theory/fission_orbit.hpp"
#include "theory/phase_diagram.hpp"
#include "theory/spin_rate.hpp"

namespace py = pybind11;
using namespace regolith;
using namespace regolith::theory;

namespace {

GravityModel gravity(bool paper_approximation) {
  return paper_approximation ? GravityModel::paper_approximation : GravityModel::exact;
}

py::dict first_failure_dict(double bond, double friction_angle) {
  const auto f = first_failure(bond, friction_angle);
  py::dict d;
  d["latitude_lo"] = f.latitude_lo;
  d["latitude_hi"] = f.latitude_hi;
  d["spin"] = f.spin;
  d["mode"] = std::string(to_string(f.mode));
  return d;
}

py::list failed_region_list(double spin, double bond, double friction_angle) {
  py::list out;
  for (const auto& i : failed_region(spin, bond, friction_angle)) {
    out.append(py::make_tuple(i.lo, i.hi, std::string(to_string(i.mode))));
  }
  return out;
}

py::dict fission_orbit_dict(double latitude, double spin) {
  const auto o = fission_orbit(latitude, spin);
  py::dict d;
  d["e"] = o.eccentricity;
  d["a_over_r"] = o.semi_major_axis_over_radius;
  d["energy_over_mu_r"] = o.energy_over_mu_r;
  d["apoapsis_over_r"] = o.apoapsis_over_radius;
  d["inclination"] = o.inclination;
  d["argument_of_periapsis"] = o.argument_of_periapsis;
  d["node_offset"] = o.node_offset;
  d["bound"] = o.bound;
  return d;
}

py::dict read_catalog(const std::string& path, const std::string& min_quality,
                      bool include_period_limits, bool include_wide_field_surveys) {
  io::CatalogFilter filter;
  filter.min_quality = io::QualityCode::parse(min_quality, "min_quality");
  filter.include_period_limits = include_period_limits;
  filter.include_wide_field_surveys = include_wide_field_surveys;
  const auto selection = io::read_lcdb_catalog(path, filter);
  const auto n = static_cast<py::ssize_t>(selection.entries.size());
  py::array_t<double> diameter_km(n);
  py::array_t<double> period_h(n);
  py::list names;
  py::list quality;
  py::list survey;
  py::list diameter_source;
  auto d = diameter_km.mutable_unchecked<1>();
  auto p = period_h.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto& e = selection.entries[static_cast<std::size_t>(i)];
    d(i) = e.diameter_km;
    p(i) = e.period_h;
    names.append(e.name.empty() ? e.designation : e.name);
    quality.append(e.quality);
    survey.append(e.survey);
    diameter_source.append(e.diameter_source);
  }
  py::dict out;
  out["diameter_km"] = diameter_km;
  out["period_h"] = period_h;
  out["name"] = names;
  out["quality"] = quality;
  out["survey"] = survey;
  out["diameter_source"] = diameter_source;
  out["rows"] = selection.rows;
  out["skipped_no_diameter"] = selection.skipped_no_diameter;
  out["skipped_no_period"] = selection.skipped_no_period;
  out["skipped_quality"] = selection.skipped_quality;
  out["skipped_period_limit"] = selection.skipped_period_limit;
  out["skipped_wide_field_survey"] = selection.skipped_survey;
  return out;
}

py::dict assess_asteroids(py::array_t<double> diameter, py::array_t<double> period, double cohesion,
                          double density, double grain_size, double friction_angle,
                          bool paper_approximation) {
  auto dia = diameter.unchecked<1>();
  auto per = period.unchecked<1>();
  if (dia.shape(0) != per.shape(0)) {
    throw InputError("assess_asteroids: diameter and period must have the same length");
  }
  const RegolithMaterial material{cohesion, density, grain_size, friction_angle,
                                  gravity(paper_approximation)};
  const auto n = dia.shape(0);
  py::array_t<double> spin(n), bond(n), cap(n), first_spin(n);
  py::array_t<bool> escape(n);
  py::list outcomes;
  auto s = spin.mutable_unchecked<1>();
  auto b = bond.mutable_unchecked<1>();
  auto c = cap.mutable_unchecked<1>();
  auto f = first_spin.mutable_unchecked<1>();
  auto e = escape.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto a = assess_asteroid(dia(i), per(i), material);
    s(i) = a.spin;
    b(i) = a.bond;
    c(i) = a.retained_cap_latitude;
    f(i) = a.first_failure.spin;
    e(i) = a.equatorial_ejecta_escape;
    outcomes.append(std::string(to_string(outcome(a))));
  }
  py::dict out;
  out["spin"] = spin;
  out["bond"] = bond;
  out["retained_cap_latitude"] = cap;
  out["first_failure_spin"] = first_spin;
  out["equatorial_ejecta_escape"] = escape;
  out["outcome"] = outcomes;
  return out;
}

}  // namespace

PYBIND11_MODULE(_regolith, m) {
  m.doc() =
      "Analytic failure theory of cohesive regolith on fast-spinning asteroids (compiled core)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);

  const py::arg lat("latitude"), bond_arg("bond"), theta("friction_angle"), spin_arg("spin");

  m.def("failure_spin",
        py::vectorize([](double l, double b, double t) { return failure_spin(l, b, t).spin; }), lat,
        bond_arg, theta, "Failure spin Omega at latitude [rad] (inf at the poles)");
  m.def("failure_mode_code", py::vectorize([](double l, double b, double t) {
          return static_cast<int>(failure_spin(l, b, t).mode);
        }),
        lat, bond_arg, theta, "Failure mode as an index into MODE_NAMES");
  m.attr("MODE_NAMES") = py::make_tuple("none", "landslide", "fission", "complex");
  m.def("landslide_spin", py::vectorize(&landslide_spin), lat, bond_arg, theta);
  m.def("fission_spin", py::vectorize(&fission_spin), lat, bond_arg);
  m.def("transition_spin", py::vectorize(&transition_spin), lat);
  m.def("first_failure", &first_failure_dict, bond_arg, theta,
        "dict(latitude_lo, latitude_hi [rad], spin, mode)");
  m.def("first_failure_latitude",
        py::vectorize([](double b, double t) { return first_failure(b, t).latitude_lo; }), bond_arg,
        theta);
  m.def("first_failure_spin",
        py::vectorize([](double b, double t) { return first_failure(b, t).spin; }), bond_arg,
        theta);
  m.def("failed_region", &failed_region_list, spin_arg, bond_arg, theta,
        "List of (lo, hi [rad], mode) failed at this spin");
  m.def("retained_cap_latitude", py::vectorize(&retained_cap_latitude), spin_arg, bond_arg, theta);
  m.def("complex_line_latitude", py::vectorize(&complex_line_latitude), bond_arg);
  m.def("escape_line_bond", py::vectorize(&escape_line_bond), lat);
  m.def("escape_latitude", py::vectorize([](double b) {
          return escape_latitude(b).value_or(std::numeric_limits<double>::quiet_NaN());
        }),
        bond_arg, "Highest latitude [rad] whose fission ejecta escape; NaN for B < 1");
  m.def("fission_orbit", &fission_orbit_dict, lat, spin_arg);
  m.def("aggregate_tensile_strength", py::vectorize(&aggregate_tensile_strength),
        py::arg("contact_tensile_strength"), py::arg("filling_fraction") = 0.55);
  m.def("cohesion_from_tensile_strength", py::vectorize(&cohesion_from_tensile_strength),
        py::arg("aggregate_tensile_strength"), theta);
  m.def("surface_gravity", py::vectorize([](double rho, double r, bool paper) {
          return surface_gravity(rho, r, gravity(paper));
        }),
        py::arg("density"), py::arg("radius"), py::arg("paper_approximation") = false);
  m.def("bond_number", py::vectorize([](double c, double rho, double d, double r, bool paper) {
          return bond_number(c, rho, d, r, gravity(paper));
        }),
        py::arg("cohesion"), py::arg("density"), py::arg("grain_size"), py::arg("body_radius"),
        py::arg("paper_approximation") = false);
  m.def("grain_size_at_unit_bond", py::vectorize([](double c, double rho, double r, bool paper) {
          return grain_size_at_unit_bond(c, rho, r, gravity(paper));
        }),
        py::arg("cohesion"), py::arg("density"), py::arg("body_radius"),
        py::arg("paper_approximation") = false);
  m.def("surface_orbit_rate", py::vectorize(&surface_orbit_rate), py::arg("density"));
  m.def("spin_from_period", py::vectorize(&spin_from_period), py::arg("period"),
        py::arg("density"));
  m.def("period_from_spin", py::vectorize(&period_from_spin), spin_arg, py::arg("density"));
  m.def("read_lcdb_catalog", &read_catalog, py::arg("path"), py::arg("min_quality") = "2-",
        py::arg("include_period_limits") = false, py::arg("include_wide_field_surveys") = true,
        "Read an LCDB-layout spin catalog: dict of diameter_km, period_h arrays, name, quality, "
        "survey and diameter_source lists, and the counts of rows kept and skipped (why)");
  m.def("assess_asteroids", &assess_asteroids, py::arg("diameter"), py::arg("period"),
        py::arg("cohesion"), py::arg("density"), py::arg("grain_size"), theta,
        py::arg("paper_approximation") = false,
        "Vectorised assess_asteroid: diameters [m], periods [s] -> dict of arrays");
  bind_shape(m);
  bind_engine(m);
}
