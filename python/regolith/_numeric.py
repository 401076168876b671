"""Docstrings, broadcasting and ValueError for the compiled theory functions.

Every numeric function broadcasts its arguments as numpy does (scalars give scalars); arrays
that do not broadcast together raise ValueError naming the function and the shapes. The three
functions whose result is a record broadcast too (first_failure, fission_orbit: a dict of
arrays), except failed_region, whose result is a list of intervals: it takes scalars only.
"""

import functools

import numpy as np

from . import _regolith as _c

_DOCS = {
    "failure_spin": "Failure spin Omega at latitude [rad] for Bond number B and friction angle "
                    "[rad]: the landslide or fission spin, whichever comes first (inf at the poles).",
    "landslide_spin": "Landslide spin Omega_L = sqrt((sin t + B cos t) / (cos d sin(d + t))) at "
                      "latitude d [rad], Bond number B, friction angle t [rad] (valid where "
                      "B < tan|d|).",
    "fission_spin": "Fission spin Omega_F = sqrt(1 + sqrt((B^2 - sin^2 d) / cos^2 d)) at latitude "
                    "d [rad] and Bond number B (valid where B >= tan|d|).",
    "transition_spin": "Spin at which the effective weight vanishes, 1 / cos(latitude) "
                       "(latitude [rad]).",
    "first_failure_latitude": "Lowest latitude [rad] of the band that fails first, for Bond "
                              "number B and friction angle [rad].",
    "first_failure_spin": "Spin Omega at which the surface first fails, for Bond number B and "
                          "friction angle [rad].",
    "retained_cap_latitude": "Lowest latitude [rad] from which the surface up to the pole is "
                             "intact at spin Omega (0 when nothing has failed).",
    "complex_line_latitude": "Latitude [rad] where landslide meets fission, atan(B).",
    "escape_line_bond": "Bond number above which a grain fissioned at latitude [rad] escapes, "
                        "sqrt(1 + 4 tan^2(latitude)).",
    "escape_latitude": "Highest latitude [rad] whose fission ejecta escape, "
                       "atan(sqrt(B^2 - 1) / 2); NaN for B < 1.",
    "aggregate_tensile_strength": "Aggregate tensile strength [Pa] from the contact tensile "
                                  "strength [Pa] and the filling fraction (0, 1]: "
                                  "sigma phi cos(45 deg) / sqrt(3).",
    "cohesion_from_tensile_strength": "Mohr-Coulomb cohesion [Pa] from the aggregate tensile "
                                      "strength [Pa] and friction angle [rad]: sigma tan(theta).",
    "surface_gravity": "Surface gravity [m/s^2] of a uniform sphere of density [kg/m^3] and "
                       "radius [m] (paper_approximation: 4 G rho R).",
    "bond_number": "Bond number of a grain of size [m] and density [kg/m^3] held by cohesion "
                   "[Pa] on a body of radius [m] and the same density: sigma_c / (rho d g).",
    "grain_size_at_unit_bond": "Grain size [m] at which B = 1 for cohesion [Pa], density "
                               "[kg/m^3] and body radius [m].",
    "surface_orbit_rate": "Orbit rate [rad/s] at the surface of a uniform sphere of density "
                          "[kg/m^3]: sqrt((4/3) pi G rho).",
    "spin_from_period": "Non-dimensional spin Omega from a rotation period [s] and a bulk "
                        "density [kg/m^3].",
    "period_from_spin": "Rotation period [s] at spin Omega (> 0) and bulk density [kg/m^3].",
}


def _shapes(args):
    return [np.shape(a) for a in args]


def _checked(name, compiled, doc):
    @functools.wraps(compiled)
    def function(*args, **kwargs):
        values = list(args) + list(kwargs.values())
        try:
            np.broadcast_shapes(*_shapes(values))
        except ValueError:
            raise ValueError(f"{name}: arguments of shapes {_shapes(values)} do not broadcast "
                             "together") from None
        return compiled(*args, **kwargs)

    function.__doc__ = doc + "\n\nBroadcasts over numpy arrays; ValueError for bad input."
    return function


def wrapped():
    """The checked, documented functions by name."""
    out = {name: _checked(name, getattr(_c, name), doc) for name, doc in _DOCS.items()}

    def record_over(name, compiled, keys, doc):
        @functools.wraps(compiled)
        def function(*args):
            try:
                arrays = np.broadcast_arrays(*[np.asarray(a, dtype=float) for a in args])
            except ValueError:
                raise ValueError(f"{name}: arguments of shapes {_shapes(args)} do not broadcast "
                                 "together") from None
            if arrays[0].ndim == 0:
                return compiled(*[float(a) for a in arrays])
            results = [compiled(*[float(a[i]) for a in arrays]) for i in np.ndindex(arrays[0].shape)]
            return {k: np.array([r[k] for r in results]).reshape(arrays[0].shape) for k in keys}

        function.__doc__ = doc
        return function

    out["first_failure"] = record_over(
        "first_failure", _c.first_failure, ("latitude_lo", "latitude_hi", "spin", "mode"),
        "First failure for Bond number B and friction angle [rad]: dict(latitude_lo, latitude_hi "
        "[rad] of the band that fails first, spin Omega, mode). Arrays broadcast: a dict of arrays.")
    out["fission_orbit"] = record_over(
        "fission_orbit", _c.fission_orbit,
        ("e", "a_over_r", "energy_over_mu_r", "apoapsis_over_r", "inclination",
         "argument_of_periapsis", "node_offset", "bound"),
        "Orbit of a grain lofted at latitude [rad] at spin Omega: dict(e, a_over_r, "
        "energy_over_mu_r, apoapsis_over_r, inclination, argument_of_periapsis, node_offset "
        "[rad], bound). ValueError where (Omega cos d)^2 < 1 (still pressed to the surface). "
        "Arrays broadcast: a dict of arrays.")

    @functools.wraps(_c.failed_region)
    def failed_region(spin, bond, friction_angle):
        if any(np.ndim(a) for a in (spin, bond, friction_angle)):
            raise ValueError("failed_region takes scalars only (its result is a list of "
                             "intervals); loop over your arrays")
        return _c.failed_region(spin, bond, friction_angle)

    failed_region.__doc__ = ("Latitude intervals failed at spin Omega for Bond number B and friction "
                             "angle [rad]: a list of (lo, hi [rad], mode). Scalars only.")
    out["failed_region"] = failed_region
    return out
