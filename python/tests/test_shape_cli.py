"""`regolith shape`: a shipped model's mass properties and facet-by-facet failure, its VTK file,
and bad models and options refused with one line, exit 2, nothing written."""

import csv
import json
import pathlib
import subprocess
import xml.etree.ElementTree as ET

DATA = pathlib.Path(__file__).resolve().parents[2] / "data" / "shapes"
ITOKAWA = DATA / "25143_Itokawa_gaskell_q8.obj"


def run(cli, *args):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True)


def index_row(name):
    return next(r for r in csv.DictReader(open(DATA / "index.csv")) if r["file"] == name)


def test_info_gives_the_indexed_volume_and_a_spin_unit(cli):
    proc = run(cli, "shape", "info", ITOKAWA, "--density", 1900, "--format", "json")
    assert proc.returncode == 0, proc.stderr
    info = json.loads(proc.stdout)
    assert info["facets"] == 768
    volume_km3 = float(index_row(ITOKAWA.name)["volume_km3"])
    assert abs(info["volume_m3"] / 1e9 / volume_km3 - 1) < 1e-5
    # sqrt(G M / R^3) = sqrt(4 pi G rho / 3) for any shape: the spin unit depends on rho only.
    expected = (4.0 / 3.0 * 3.141592653589793 * 6.6743e-11 * 1900) ** 0.5
    assert abs(info["spin_unit_rad_s"] / expected - 1) < 1e-9


def test_failure_writes_a_summary_facets_and_a_vtk_mesh(cli, tmp_path):
    vtk = tmp_path / "itokawa.vtp"
    proc = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--period", 12.132,
               "--bond", 0.5, "--format", "json", "--vtk", vtk)
    assert proc.returncode == 0, proc.stderr
    s = json.loads(proc.stdout)
    assert s["first_failure_mode"] in ("landslide", "fission")
    assert 0.0 <= s["failed_area_fraction"] <= 1.0
    cells = ET.parse(vtk).getroot().find("PolyData/Piece")
    assert cells.get("NumberOfPolys") == "768"
    names = [a.get("Name") for a in cells.find("CellData")]
    assert {"slope_deg", "failure_spin_rad_s", "failure_mode", "geopotential_m2_s2"} <= set(names)
    rows = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--bond", 0.5, "--facets",
               "--format", "csv")
    assert rows.returncode == 0, rows.stderr
    facets = list(csv.DictReader(rows.stdout.splitlines()))
    assert len(facets) == 768
    # The summary's first facet is the one with the lowest failure spin.
    lowest = min(facets, key=lambda r: float(r["failure_spin_rad_s"]))
    assert abs(float(lowest["failure_spin_rad_s"]) / s["first_failure_spin_rad_s"] - 1) < 1e-12


def test_bad_models_and_options_are_refused_and_nothing_is_written(cli, tmp_path):
    text = ITOKAWA.read_text().splitlines(keepends=True)
    last_facet = max(k for k, l in enumerate(text) if l.startswith("f "))
    open_mesh = tmp_path / "open.obj"
    open_mesh.write_text("".join(text[:last_facet] + text[last_facet + 1:]))
    quad = tmp_path / "quad.obj"
    quad.write_text("".join(text) + "f 1 2 3 4\n")
    vtk = tmp_path / "out.vtp"
    for args, needle in [
        ((open_mesh, "--density", 1900), "not closed"),
        ((quad, "--density", 1900), "quad.obj:"),
        ((ITOKAWA, "--density", -1), "--density = -1: must be positive"),
        ((ITOKAWA, "--density", 1900, "--period", 0), "--period = 0"),
        ((tmp_path / "missing.obj", "--density", 1900), "missing.obj"),
        ((ITOKAWA, "--density", 1900, "--units", "au"), "--units = 'au'"),
    ]:
        proc = run(cli, "shape", "failure", *args, "--vtk", vtk)
        assert proc.returncode == 2, (args, proc.stderr)
        assert needle in proc.stderr, (args, proc.stderr)
        assert len(proc.stderr.strip().splitlines()) == 1, proc.stderr
        assert not vtk.exists()
    # A folder where the VTK file should go is refused before any work.
    (tmp_path / "folder.vtp").mkdir()
    proc = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--vtk", tmp_path / "folder.vtp")
    assert proc.returncode == 2 and "folder.vtp" in proc.stderr


def test_figures_of_a_shape_from_its_facet_rows(cli, tmp_path):
    facets = tmp_path / "facets.csv"
    proc = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--facets", "--format", "csv",
               "--output", facets)
    assert proc.returncode == 0, proc.stderr
    out = tmp_path / "figs"
    proc = run(cli, "figures", "--shape", facets, "--period", 12.132, "--out", out)
    assert proc.returncode == 0, proc.stderr
    assert {"shape_failure_map.png", "shape_failed_area.png"} <= set(p.name for p in out.iterdir())
    # Rows that are not the command's: refused by name before anything is written.
    bad = tmp_path / "bad.csv"
    bad.write_text("latitude_deg,longitude_deg\n1,2\n")
    proc = run(cli, "figures", "--shape", bad, "--out", tmp_path / "none")
    assert proc.returncode == 2 and "no area_m2" in proc.stderr, proc.stderr
    assert not (tmp_path / "none").exists()
