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
    assert abs(info["volume_m3"] / 1e9 / volume_km3 - 1) < 1e-5  # the index has 6 digits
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


def test_figures_from_a_model_include_the_slope_map_and_the_mesh(cli, tmp_path):
    out = tmp_path / "figs"
    proc = run(cli, "figures", "--shape", ITOKAWA, "--density", 1900, "--period", 12.132,
               "--cohesion", 1, "--grain-size", 0.01, "--out", out)
    assert proc.returncode == 0, proc.stderr
    names = set(p.name for p in out.iterdir())
    assert {"shape_failure_map.png", "shape_slope_map.png", "shape_failed_area.png",
            "shape_failure_mesh.png"} <= names
    for args, needle in [((), "needs --density"),
                         (("--density", 1900, "--cohesion", 1), "go together"),
                         (("--density", 1900, "--bond", -1), "bond = -1")]:
        proc = run(cli, "figures", "--shape", ITOKAWA, *args, "--out", tmp_path / "none")
        assert proc.returncode == 2 and needle in proc.stderr, (args, proc.stderr)
        assert not (tmp_path / "none").exists()


def test_surface_at_rest_agrees_with_the_cohesionless_failure_at_rest(cli, tmp_path):
    # At rest a facet fails cohesionless exactly when its slope passes the friction angle, so the
    # surface's steep area and the failure's area failing at rest are one number, computed apart.
    vtk = tmp_path / "surface.vtp"
    surface = run(cli, "shape", "surface", ITOKAWA, "--density", 1900, "--friction-angle", 30,
                  "--format", "json", "--vtk", vtk)
    assert surface.returncode == 0, surface.stderr
    s = json.loads(surface.stdout)
    failure = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--friction-angle", 30,
                  "--format", "json")
    f = json.loads(failure.stdout)
    assert s["steeper_than_friction_angle_area_fraction"] > 0.01
    assert abs(s["steeper_than_friction_angle_area_fraction"]
               - f["failed_at_rest_area_fraction"]) < 1e-12
    assert s["pulled_off_area_fraction"] == 0.0 and s["period_h"] is None
    names = [a.get("Name") for a in ET.parse(vtk).getroot().find("PolyData/Piece/CellData")]
    assert {"slope_deg", "normal_acceleration_m_s2", "tangential_acceleration_m_s2"} <= set(names)
    # Spun well past its surface orbit rate, part of the surface is pulled off.
    fast = json.loads(run(cli, "shape", "surface", ITOKAWA, "--density", 1900, "--spin", 2e-3,
                          "--format", "json").stdout)
    assert fast["pulled_off_area_fraction"] > 0.5
    rows = list(csv.DictReader(run(cli, "shape", "surface", ITOKAWA, "--density", 1900,
                                   "--facets", "--format", "csv").stdout.splitlines()))
    assert len(rows) == 768
    # The VTK file's cells are the rows (which CSV rounds to 12 digits).
    slope = next(a for a in ET.parse(vtk).getroot().find("PolyData/Piece/CellData")
                 if a.get("Name") == "slope_deg").text.split()
    assert len(slope) == 768
    for x, r in zip(slope, rows):
        assert abs(float(x) - float(r["slope_deg"])) <= 1e-10 * max(1.0, float(x))
    # The normal and tangential parts make up the whole effective acceleration (each read from
    # 12-digit CSV: 1e-9).
    for r in rows[:50]:
        n, t = float(r["normal_acceleration_m_s2"]), float(r["tangential_acceleration_m_s2"])
        assert abs((n * n + t * t) ** 0.5 / float(r["effective_acceleration_m_s2"]) - 1) < 1e-9


def test_cohesion_and_grain_size_give_the_bond_number_of_the_sphere_theory(cli):
    # B = sigma_c / (rho d g_ref) with g_ref = G M / R_eq^2 = (4/3) pi G rho R_eq: the sphere
    # theory's bond_number at the equivalent radius, exactly.
    info = json.loads(run(cli, "shape", "info", ITOKAWA, "--density", 1900,
                          "--format", "json").stdout)
    proc = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--cohesion", 25,
               "--grain-size", 0.01, "--format", "json")
    assert proc.returncode == 0, proc.stderr
    s = json.loads(proc.stdout)
    g = 4.0 / 3.0 * 3.141592653589793 * 6.6743e-11 * 1900 * info["equivalent_radius_m"]
    assert abs(s["bond"] / (25 / (1900 * 0.01 * g)) - 1) < 1e-9
    assert "--cohesion 25 Pa" in s["bond_from"]
    # So strong a regolith does not fail on this body within the scan: no facet is named.
    assert s["first_failure_spin_rad_s"] is None and s["first_failure_facet"] is None
    for args, needle in [(("--cohesion", 25), "go together"),
                         (("--cohesion", -1, "--grain-size", 0.01), "--cohesion = -1"),
                         (("--grain-size", 0.01, "--cohesion", 1, "--bond", 1), "excludes")]:
        proc = run(cli, "shape", "failure", ITOKAWA, "--density", 1900, *args)
        assert proc.returncode == 2 and needle in proc.stderr, (args, proc.stderr)


def test_survey_with_shapes_adds_the_shape_verdict_of_the_same_material(cli, tmp_path):
    # One catalogued body (Itokawa) and one that has no model: the first gets shape_* columns
    # equal to `regolith shape failure` with the survey's material, the second nulls.
    catalog = tmp_path / "cat.csv"
    lcdb = (DATA.parent / "lcdb" / "lcdb_spin_diameter.csv").read_text().splitlines()
    catalog.write_text("\n".join([lcdb[0], next(l for l in lcdb if l.startswith("25143,")),
                                  next(l for l in lcdb if l.startswith("4,"))]) + "\n")
    shapes = tmp_path / "shapes"
    shapes.mkdir()
    (shapes / ITOKAWA.name).write_bytes(ITOKAWA.read_bytes())
    (shapes / "index.csv").write_text(f"file,lcdb_number,n_facets,units\n{ITOKAWA.name},25143,768,km\n")
    material = ("--grain-size", 0.001, "--cohesion", 1e-6, "--density", 1900,
                "--friction-angle", 30)
    proc = run(cli, "theory", "survey", "--catalog", catalog, *material, "--shapes", shapes,
               "--format", "json")
    assert proc.returncode == 0, proc.stderr
    survey = json.loads(proc.stdout)
    assert survey["summary"]["with_shape_model"] == 1
    itokawa, vesta = survey["asteroids"]
    assert vesta["shape_model"] is None and vesta["shape_failed_area_fraction"] is None
    direct = json.loads(run(cli, "shape", "failure", ITOKAWA, "--density", 1900, "--cohesion", 1e-6,
                            "--grain-size", 0.001, "--friction-angle", 30, "--period", 12.132,
                            "--format", "json").stdout)
    assert itokawa["shape_model"] == ITOKAWA.name
    assert abs(itokawa["shape_bond"] / direct["bond"] - 1) < 1e-12
    assert itokawa["shape_failed_area_fraction"] == direct["failed_area_fraction"] > 0.01
    assert itokawa["shape_first_failure_mode"] == direct["first_spun_failure_mode"]
    # An index naming a model that is not there is refused with its line.
    (shapes / "index.csv").write_text("file,lcdb_number,n_facets\ngone.obj,25143,768\n")
    proc = run(cli, "theory", "survey", "--catalog", catalog, *material, "--shapes", shapes)
    assert proc.returncode == 2 and "index.csv:2" in proc.stderr and "gone.obj" in proc.stderr
