"""regolith.Shape: a shipped model as numpy arrays, equal to the CLI's numbers, and bad input
raised as ValueError."""

import csv
import pathlib
import subprocess

import numpy as np
import pytest

import regolith

DATA = pathlib.Path(__file__).resolve().parents[2] / "data" / "shapes"
ITOKAWA = DATA / "25143_Itokawa_gaskell_q8.obj"


@pytest.fixture(scope="module")
def itokawa():
    return regolith.Shape(str(ITOKAWA), 1900.0)


def test_arrays_have_one_row_per_facet_and_describe_a_closed_outward_mesh(itokawa):
    f = itokawa.facet_count
    assert f == 768
    assert itokawa.vertices.shape == (386, 3) and itokawa.triangles.shape == (f, 3)
    for a in (itokawa.centroids, itokawa.normals):
        assert a.shape == (f, 3)
    assert np.allclose(np.linalg.norm(itokawa.normals, axis=1), 1.0, atol=1e-12)
    # Divergence theorem: V = sum_f A_f (c_f . n_f) / 3 for a closed, outward mesh, exact up to
    # the sums' rounding (768 terms: 1e-12 is far above it).
    volume = np.sum(itokawa.areas * np.einsum("ij,ij->i", itokawa.centroids, itokawa.normals)) / 3
    assert abs(volume / itokawa.volume - 1) < 1e-12
    # The spin frame puts the centre of mass at the origin (to rounding of km-sized coordinates:
    # 1e-9 of the radius is some 1e-7 m).
    tri = itokawa.vertices[itokawa.triangles]
    tet = np.einsum("ij,ij->i", tri[:, 0], np.cross(tri[:, 1], tri[:, 2])) / 6
    centre = (tet[:, None] * tri.sum(axis=1) / 4).sum(axis=0) / tet.sum()
    assert np.linalg.norm(centre) < 1e-9 * itokawa.equivalent_radius
    assert abs(itokawa.spin_unit ** 2 / (4 / 3 * np.pi * 6.6743e-11 * 1900) - 1) < 1e-9


def test_surface_and_failure_equal_the_cli_rows(itokawa, cli):
    rows = list(csv.DictReader(subprocess.run(
        [cli, "shape", "failure", str(ITOKAWA), "--density", "1900", "--bond", "0.3",
         "--friction-angle", "30", "--facets", "--period", "12.132", "--format", "csv"],
        capture_output=True, text=True, check=True).stdout.splitlines()))
    failure = itokawa.failure(0.3, np.radians(30.0))
    # The same code computes both; the CSV rounds to 12 significant digits: hence rtol 1e-10.
    spin = np.array([float(r["failure_spin_rad_s"]) for r in rows])
    assert np.allclose(failure["spin"], spin, rtol=1e-10)
    names = np.asarray(regolith.MODE_NAMES)[failure["mode_code"]]
    assert list(names) == [r["mode"] for r in rows]
    slope = np.degrees(itokawa.surface(2 * np.pi / (12.132 * 3600))["slope"])
    assert np.allclose(slope, [float(r["slope_deg"]) for r in rows], rtol=1e-10)
    assert np.allclose(np.degrees(itokawa.latitudes), [float(r["latitude_deg"]) for r in rows],
                       rtol=1e-10)


def test_bond_number_is_the_sphere_theorys_at_the_equivalent_radius(itokawa):
    # The same formula on both sides, evaluated in a different order: a few ulps.
    b = itokawa.bond_number(25.0, 0.01)
    assert abs(b / regolith.bond_number(25.0, 1900.0, 0.01, itokawa.equivalent_radius) - 1) < 1e-12
    assert abs(itokawa.bond_number(25.0, 0.01, grain_density=3800.0) / b - 0.5) < 1e-12


def test_a_pole_along_the_files_z_axis_keeps_the_latitudes_of_the_file(tmp_path):
    # A box 2 x 1 x 0.5 km: its largest moment is about z already, so the default frame and the
    # pole (0, pi/2) put the same facets at the same latitudes.
    box = tmp_path / "box.obj"
    v = [(x, y, z) for x in (-1, 1) for y in (-0.5, 0.5) for z in (-0.25, 0.25)]
    faces = [(1, 2, 4), (1, 4, 3), (5, 7, 8), (5, 8, 6), (1, 5, 6), (1, 6, 2),
             (3, 4, 8), (3, 8, 7), (1, 3, 7), (1, 7, 5), (2, 6, 8), (2, 8, 4)]
    box.write_text("".join(f"v {a} {b} {c}\n" for a, b, c in v)
                   + "".join(f"f {a} {b} {c}\n" for a, b, c in faces))
    default = regolith.Shape(str(box), 2000.0)
    posed = regolith.Shape(str(box), 2000.0, pole=(0.0, np.pi / 2))
    assert np.allclose(np.abs(default.latitudes), np.abs(posed.latitudes), atol=1e-12)
    assert abs(default.volume - 1.0e9) < 1e-3


def test_bad_input_raises_value_error_naming_it(itokawa, tmp_path):
    with pytest.raises(ValueError, match="missing.obj"):
        regolith.Shape(str(tmp_path / "missing.obj"), 1900.0)
    with pytest.raises(ValueError, match="density"):
        regolith.Shape(str(ITOKAWA), -1.0)
    with pytest.raises(ValueError, match="units"):
        regolith.Shape(str(ITOKAWA), 1900.0, units="au")
    with pytest.raises(ValueError, match="bond"):
        itokawa.failure(-1.0)
    with pytest.raises(ValueError, match="spin"):
        itokawa.surface(float("nan"))
