"""regolith.sphere: the shell packing overlaps nowhere and rests its fixed layer on the core;
coordinates and the latitude speed profile against hand-made cases."""

import numpy as np
import pytest

from regolith.sphere import latitude_speed_profile, shell_packing, sphere_coordinates


def test_the_packing_overlaps_nowhere_and_its_floor_touches_the_core():
    core, radius = 0.15, 0.01
    x, r, fixed = shell_packing(core, radius, loose_layers=2, seed=3)
    assert len(x) == len(r) == len(fixed) and fixed.sum() > 0 and (~fixed).sum() > 0
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    gap = d - (r[:, None] + r[None, :])
    np.fill_diagonal(gap, np.inf)
    assert gap.min() > -1e-12  # touching at most (the floor's lattice), never overlapping
    floor = np.linalg.norm(x[fixed], axis=1) - r[fixed]
    # Resting on the core: a millionth of a radius above it, so nothing starts overlapping.
    assert ((floor - core > 0) & (floor - core < 2e-6 * radius)).all()
    assert (np.linalg.norm(x[~fixed], axis=1) - r[~fixed] > core + 2 * radius).all()
    with pytest.raises(ValueError):
        shell_packing(0.01, 0.02)


def test_coordinates_about_another_axis():
    lat, lon, r = sphere_coordinates([[0.0, 0.0, 2.0], [1.0, 0.0, 0.0]], axis=(1.0, 0.0, 0.0))
    assert np.allclose(np.degrees(lat), [0.0, 90.0]) and np.allclose(r, [2.0, 1.0])


def test_the_speed_profile_averages_the_horizontal_speed_per_band():
    # Two grains at 10 deg moving east at 1 and 3 m/s (plus a radial part, which is left out),
    # one at -40 deg moving north at 2 m/s, one fixed at 10 deg left out by the mask.
    def at(lat_deg, lon_deg=0.0):
        a, b = np.radians(lat_deg), np.radians(lon_deg)
        return np.array([np.cos(a) * np.cos(b), np.cos(a) * np.sin(b), np.sin(a)])
    east = np.array([0.0, 1.0, 0.0])
    north40 = np.array([np.sin(np.radians(40.0)), 0.0, np.cos(np.radians(40.0))])
    x = np.array([at(10), at(10), at(-40), at(10.5)])
    v = np.array([1.0 * east + 5.0 * at(10), 3.0 * east, 2.0 * north40, 9.0 * east])
    lo, grains, mean = latitude_speed_profile(x, v, select=[True, True, True, False])
    assert len(lo) == 60 and lo[0] == -90.0
    band = list(lo).index(9.0)
    assert grains[band] == 2 and mean[band] == pytest.approx(2.0, rel=1e-12)
    south = list(lo).index(-42.0)
    assert grains[south] == 1 and mean[south] == pytest.approx(2.0, rel=1e-12)
    assert grains.sum() == 3 and (mean[grains == 0] == 0).all()
    with pytest.raises(ValueError, match="shape"):
        latitude_speed_profile(x, v[:2])
