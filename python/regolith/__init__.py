"""regolith: failure of cohesive regolith on fast-spinning asteroids.

The analytic theory of Sanchez & Scheeres, "Cohesive Regolith on Fast Rotating Asteroids",
as implemented in the C++ library (see docs/theory.md). Every function taking numbers accepts
numpy arrays and broadcasts (failed_region, whose result is a list, takes scalars only); arrays
that do not broadcast together raise ValueError.

Units: SI; angles in radians (use numpy.radians / numpy.degrees at your edge); spin is the
non-dimensional Omega = omega / sqrt(mu / R^3); Bond number B = cohesive force / grain weight.
Bad input raises regolith.InputError (a ValueError) naming the argument and its allowed range.
"""

import numpy as _np

from ._regolith import (  # noqa: F401  (re-exported API)
    MODE_NAMES,
    InputError,
    RunDiverged,
    Shape,
    Simulation,
    Snapshot,
    aggregate_tensile_strength,
    assess_asteroids,
    bond_number,
    cohesion_from_tensile_strength,
    complex_line_latitude,
    escape_latitude,
    escape_line_bond,
    failed_region,
    failure_spin,
    first_failure,
    first_failure_latitude,
    first_failure_spin,
    fission_orbit,
    fission_spin,
    grain_size_at_unit_bond,
    landslide_spin,
    period_from_spin,
    read_lcdb_catalog,
    run_lune,
    retained_cap_latitude,
    spin_from_period,
    surface_gravity,
    surface_orbit_rate,
    transition_spin,
)
from ._regolith import failure_mode_code as _failure_mode_code
from ._numeric import wrapped as _wrapped
from .engine import write_scene  # noqa: F401

globals().update(_wrapped())

#: The paper's angle of friction of the regolith aggregate, 35 deg [rad].
PAPER_FRICTION_ANGLE = _np.radians(35.0)


def failure_mode(latitude, bond, friction_angle=PAPER_FRICTION_ANGLE):
    """Mode that fails first at each latitude [rad]: 'landslide', 'fission', 'complex' or 'none'."""
    codes = _np.asarray(_failure_mode_code(latitude, bond, friction_angle))
    return _np.asarray(MODE_NAMES, dtype=object)[codes]


def shipped_catalog_path():
    """Path of the LCDB spin-diameter catalog shipped in data/lcdb/."""
    from ._paths import data_dir

    return f"{data_dir()}/lcdb/lcdb_spin_diameter.csv"
