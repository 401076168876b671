"""Every .vtp the runs write, read back through VTK itself (Debian's python3-vtk9): the grains'
positions, velocities and radii equal the grain CSV's to the bit, every array is there, and the
.pvd series names existing files in time order; the shape mesh's cells equal its rows."""

import csv
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

vtk = pytest.importorskip("vtk", reason="python3-vtk9 is not installed (scripts/setup.sh installs it)")
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]


def read_vtp(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(str(path))
    reader.Update()
    assert reader.GetErrorCode() == 0, path
    return reader.GetOutput()


def point_array(data, name):
    array = data.GetPointData().GetArray(name)
    assert array is not None, name
    return vtk_to_numpy(array)


def test_every_vtp_of_a_scene_run_equals_its_grain_csv(cli, tmp_path):
    out = tmp_path / "pile"
    proc = subprocess.run([cli, "run", ROOT / "examples" / "pile_in_box.toml", "--out", out,
                           "--quiet"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    vtps = sorted(out.glob("grains_*.vtp"))
    assert len(vtps) > 10
    for vtp in vtps:
        data = read_vtp(vtp)
        ids = point_array(data, "id")
        rows = {int(r["id"]): r for r in csv.DictReader(open(vtp.with_suffix(".csv")))}
        assert data.GetNumberOfPoints() == len(rows) == data.GetNumberOfVerts()

        def column(*keys):
            return np.array([[float(rows[i][k]) for k in keys] for i in ids])

        assert np.array_equal(vtk_to_numpy(data.GetPoints().GetData()), column("x_m", "y_m", "z_m"))
        assert np.array_equal(point_array(data, "velocity_m_s"), column("vx_m_s", "vy_m_s", "vz_m_s"))
        assert np.array_equal(point_array(data, "angular_velocity_rad_s"),
                              column("wx_rad_s", "wy_rad_s", "wz_rad_s"))
        assert np.array_equal(point_array(data, "radius_m"), column("radius_m")[:, 0])
        assert np.array_equal(point_array(data, "fixed"), column("fixed")[:, 0].astype(np.uint8))
        for name in ("material", "tag"):
            point_array(data, name)
    series = ET.parse(out / "grains.pvd").getroot().findall("Collection/DataSet")
    assert [d.get("file") for d in series] == [v.name for v in vtps]
    times = [float(d.get("timestep")) for d in series]
    assert times == sorted(times) and times[0] == 0.0


def test_a_lune_snapshot_reads_back_with_its_latitudes(cli, tmp_path):
    out = tmp_path / "lune"
    proc = subprocess.run([cli, "simulate", ROOT / "examples" / "lune" / "tiny_lune.toml", "--out",
                           out, "--quiet"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    last = sorted((out / "snapshots").glob("grains_*.vtp"))[-1]
    data = read_vtp(last)
    latitude = point_array(data, "latitude_deg")
    assert data.GetNumberOfPoints() > 100 and np.all(np.abs(latitude) <= 90.0)


def test_the_shape_mesh_reads_back_with_its_cells(cli, tmp_path):
    model = ROOT / "data" / "shapes" / "25143_Itokawa_gaskell_q8.obj"
    vtp = tmp_path / "itokawa.vtp"
    rows = tmp_path / "rows.csv"
    proc = subprocess.run([cli, "shape", "failure", model, "--density", "1900", "--period",
                           "12.132", "--facets", "--format", "csv", "--output", rows, "--vtk", vtp],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    data = read_vtp(vtp)
    assert data.GetNumberOfPolys() == 768
    cells = data.GetCellData()
    slope = vtk_to_numpy(cells.GetArray("slope_deg"))
    table = list(csv.DictReader(open(rows)))
    # The .vtp carries 17 digits, the CSV 12: hence rtol 1e-10.
    assert np.allclose(slope, [float(r["slope_deg"]) for r in table], rtol=1e-10, atol=0)
