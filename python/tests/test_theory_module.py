"""The Python module against closed forms of the paper and against the scalar C++ results."""

import math

import numpy as np
import pytest

import regolith

THETA = np.radians(35.0)


def test_failure_spin_broadcasts_and_matches_closed_forms():
    lat = np.radians(np.array([0.0, 10.0, 30.0, 60.0]))
    spin = regolith.failure_spin(lat, 0.0, THETA)
    assert spin.shape == (4,)
    # B = 0 is pure landslide: Omega_L^2 = sin(theta) / (cos d sin(d + theta)).
    expected = np.sqrt(np.sin(THETA) / (np.cos(lat) * np.sin(lat + THETA)))
    np.testing.assert_allclose(spin, expected, rtol=1e-14)
    grid = regolith.failure_spin(lat[:, None], np.array([0.0, 2.0])[None, :], THETA)
    assert grid.shape == (4, 2)
    np.testing.assert_allclose(grid[0, 1], math.sqrt(3.0), rtol=1e-14)


def test_failure_mode_names():
    lat = np.radians([0.0, 20.0, 45.0, 90.0])
    modes = regolith.failure_mode(lat, 1.0)
    assert list(modes) == ["fission", "fission", "complex", "none"]


def test_first_failure_paper_values():
    first = regolith.first_failure(0.0, THETA)
    assert math.degrees(first["latitude_lo"]) == pytest.approx(27.5, abs=1e-12)
    assert first["spin"] == pytest.approx(math.sqrt(2 * math.sin(THETA) / (1 + math.sin(THETA))))
    band = regolith.first_failure(1.0, THETA)
    assert math.degrees(band["latitude_hi"]) == pytest.approx(45.0)
    assert band["spin"] == pytest.approx(math.sqrt(2.0))
    bonds = np.array([2.0, 5.0])
    np.testing.assert_allclose(regolith.first_failure_spin(bonds, THETA), np.sqrt(1 + bonds))


def test_escape_latitude_is_nan_below_unit_bond_and_follows_the_inequality():
    esc = regolith.escape_latitude(np.array([0.5, 3.0]))
    assert math.isnan(esc[0])
    assert math.degrees(esc[1]) == pytest.approx(54.7356103, abs=1e-6)
    np.testing.assert_allclose(regolith.escape_line_bond(esc[1]), 3.0, rtol=1e-12)


def test_failed_region_and_orbit():
    region = regolith.failed_region(1.0, 0.0, THETA)
    assert len(region) == 1
    lo, hi, mode = region[0]
    assert mode == "landslide"
    assert math.degrees(hi) == pytest.approx(55.0, abs=1e-8)
    orbit = regolith.fission_orbit(0.0, 1.2)
    assert orbit["e"] == pytest.approx(0.44)
    assert orbit["bound"]


def test_bond_number_paper_scaling():
    b = regolith.bond_number(3.0, 3200.0, 1.0, 1.0, paper_approximation=True)
    assert 1050 < b < 1150  # the paper's "B ~ 1100 / (d R)", two significant figures
    exact = regolith.bond_number(3.0, 3200.0, np.array([1.0, 2.0]), 1.0)
    np.testing.assert_allclose(exact, b * 3 / math.pi / np.array([1.0, 2.0]), rtol=1e-12)


def test_period_spin_round_trip():
    spin = regolith.spin_from_period(np.array([3600.0, 7200.0]), 2000.0)
    np.testing.assert_allclose(regolith.period_from_spin(spin, 2000.0), [3600.0, 7200.0])


def test_bad_input_raises_value_error_naming_the_argument():
    with pytest.raises(ValueError, match="friction_angle"):
        regolith.failure_spin(0.1, 0.5, 2.0)
    with pytest.raises(regolith.InputError, match="bond"):
        regolith.first_failure(-1.0, THETA)
    with pytest.raises(ValueError, match="pressed"):
        regolith.fission_orbit(0.5, 0.9)


def test_shipped_catalog_and_survey_agree_with_scalar_theory():
    cat = regolith.read_lcdb_catalog(regolith.shipped_catalog_path(), min_quality="3")
    n = len(cat["period_h"])
    assert n > 3000
    assert cat["skipped_quality"] > 0
    res = regolith.assess_asteroids(cat["diameter_km"][:200] * 1e3, cat["period_h"][:200] * 3600.0,
                                    3.0, 2000.0, 0.01, THETA)
    spin = regolith.spin_from_period(cat["period_h"][:200] * 3600.0, 2000.0)
    np.testing.assert_allclose(res["spin"], spin, rtol=1e-14)
    failed = res["first_failure_spin"] <= res["spin"]
    assert list(np.asarray(res["outcome"])[~failed]) == ["intact"] * int((~failed).sum())


def test_record_functions_broadcast_and_equal_their_scalar_calls():
    bonds = np.array([[0.0, 0.3], [1.0, 2.0]])
    table = regolith.first_failure(bonds, np.radians(35.0))
    for index in np.ndindex(bonds.shape):
        one = regolith.first_failure(float(bonds[index]), np.radians(35.0))
        assert table["spin"][index] == one["spin"] and table["mode"][index] == one["mode"]
    orbits = regolith.fission_orbit(np.radians([0.0, 10.0, 20.0]), 1.6)
    assert orbits["e"].shape == (3,)
    assert orbits["e"][0] == regolith.fission_orbit(0.0, 1.6)["e"]


def test_arrays_that_do_not_broadcast_raise_value_error():
    with pytest.raises(ValueError, match=r"failure_spin: arguments of shapes \[\(3,\), \(2,\)"):
        regolith.failure_spin(np.zeros(3), np.zeros(2), 0.6)
    with pytest.raises(ValueError, match="first_failure"):
        regolith.first_failure(np.zeros(3), np.zeros(2))
    with pytest.raises(ValueError, match="scalars only"):
        regolith.failed_region(np.ones(2), 0.1, 0.6)


def test_every_public_function_says_what_it_does():
    for name in dir(regolith):
        f = getattr(regolith, name)
        if name.startswith("_") or not callable(f) or isinstance(f, type):
            continue
        doc = (f.__doc__ or "").strip()
        # pybind11's own docstring is only the signature: a description must follow it.
        described = [l for l in doc.splitlines() if l.strip() and not l.startswith(f"{name}(")]
        assert described, f"regolith.{name} has no description"
