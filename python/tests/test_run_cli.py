"""`regolith run`: the example scenes run, outputs are complete, bad scenes are refused clearly
and leave nothing behind."""

import csv
import json
import math
import os
import pathlib
import subprocess

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True)


@pytest.mark.parametrize("scene", ["binary_collision", "oblique_impact"])
def test_example_scene_runs_and_writes_every_output(cli, tmp_path, scene):
    out = tmp_path / scene
    proc = run(cli, "run", str(EXAMPLES / f"{scene}.toml"), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "time step: automatic" in proc.stderr
    names = set(os.listdir(out))
    assert {"energy.csv", "contacts.csv", "grains.pvd", "grains_000000.csv",
            "grains_000000.vtp"} <= names
    rows = list(csv.DictReader(open(out / "energy.csv")))
    assert len(rows) >= 10
    total = [float(r["total_j"]) for r in rows]
    # The ledger balances: to ~1e-4 for the dashpots (trapezoidal, second order); the Coulomb
    # limits are booked at first order (0.4 % in the oblique impact at the automatic step,
    # 0.1 % at a tenth of it).
    assert max(total) - min(total) < 1e-2 * max(total)
    assert float(rows[-1]["dissipated_normal_damping_j"]) > 0.0
    grains = list(csv.DictReader(open(out / "grains_000000.csv")))
    assert len(grains) == 2 and "radius_m" in grains[0]
    assert not [n for n in os.listdir(tmp_path) if n.startswith(".")]  # no staging left


def write_scene(tmp_path, body):
    path = tmp_path / "scene.toml"
    path.write_text(body)
    return path


GOOD = """
[run]
duration = 0.001
[contact]
friction = 0.5
[[grains.grain]]
position = [0.0, 0.0, 0.0]
radius = 0.01
[[grains.grain]]
position = [0.03, 0.0, 0.0]
radius = 0.01
"""


@pytest.mark.parametrize("change, needle", [
    (("friction = 0.5", "frction = 0.5"), "unknown key contact.frction (did you mean contact.friction?)"),
    (("friction = 0.5", "friction = -0.5"), "contact.friction = -0.5: must be non-negative"),
    (("radius = 0.01\n[[grains.grain]]", "radius = -0.01\n[[grains.grain]]"),
     "grains.grain[0] radius = -0.01: must be positive"),
    (("[0.03, 0.0, 0.0]", "[0.015, 0.0, 0.0]"), "overlap by 0.005 m at the start"),
    (("duration = 0.001", "duraton = 0.001"), "missing key run.duration"),
    (("friction = 0.5", "damping = \"tsuji\""), "contact.damping = \"tsuji\": must be one of"),
    (("duration = 0.001", "duration = 0.001\nreorder_interval = -5"),
     "run.reorder_interval = -5: must be a whole number of steps"),
    (("duration = 0.001", "duration = 0.001\nreorder_interval = 2.5"),
     "run.reorder_interval = 2.5: must be a whole number of steps"),
    (("friction = 0.5", "adhesion = \"jrk\""), "contact.adhesion = \"jrk\": must be one of"),
    (("friction = 0.5", "adhesion = \"jkr\""),
     "contact.adhesion = \"jkr\" needs surface_energy > 0"),
    (("friction = 0.5", "adhesion = \"jkr\"\nsurface_energy = 1.0\ntensile_strength = 5.0"),
     "replaces the constant cohesion: tensile_strength must be 0"),
    (("friction = 0.5", "adhesion = \"jkr\"\nsurface_energy = 1.0\njkr_rupture = \"late\""),
     "contact.jkr_rupture = \"late\": must be one of"),
    (("duration = 0.001\n[contact]\nfriction = 0.5",
      "duration = 0.001\nskin = 1e-7\n[contact]\nadhesion = \"jkr\"\nsurface_energy = 1.0"),
     "set run.skin above"),
])
def test_bad_scene_is_refused_naming_key_value_and_range(cli, tmp_path, change, needle):
    scene = write_scene(tmp_path, GOOD.replace(*change))
    out = tmp_path / "out"
    proc = run(cli, "run", str(scene), "--out", str(out))
    assert proc.returncode == 2
    assert needle in proc.stderr
    assert "scene.toml:" in proc.stderr or "grains" in proc.stderr
    assert not out.exists()
    assert sorted(os.listdir(tmp_path)) == ["scene.toml"]


def test_failed_run_keeps_the_earlier_good_output(cli, tmp_path):
    scene = write_scene(tmp_path, GOOD)
    out = tmp_path / "out"
    assert run(cli, "run", str(scene), "--out", str(out)).returncode == 0
    before = sorted(os.listdir(out))
    bad = write_scene(tmp_path, GOOD.replace("friction = 0.5", "friction = -1"))
    assert run(cli, "run", str(bad), "--out", str(out)).returncode == 2
    assert sorted(os.listdir(out)) == before


def test_grain_csv_output_reads_back_as_a_scene(cli, tmp_path):
    first = tmp_path / "first"
    assert run(cli, "run", str(EXAMPLES / "binary_collision.toml"), "--out", str(first)).returncode == 0
    scene = write_scene(tmp_path, "[run]\nduration = 0.001\n[grains]\nfile = \"first/grains_000000.csv\"\n")
    proc = run(cli, "run", str(scene), "--out", str(tmp_path / "second"))
    assert proc.returncode == 0, proc.stderr


def test_materials_are_named_and_checked(cli, tmp_path):
    body = """
[run]
duration = 0.001
[[materials]]
name = "basalt"
youngs_modulus = 1e8
[[materials]]
name = "soft"
youngs_modulus = 1e7
poisson_ratio = 0.3
[[grains.grain]]
position = [0.0, 0.0, 0.0]
radius = 0.01
material = "soft"
[[grains.grain]]
position = [0.03, 0.0, 0.0]
radius = 0.01
"""
    scene = write_scene(tmp_path, body)
    out = tmp_path / "out"
    proc = run(cli, "run", str(scene), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    rows = list(csv.DictReader(open(out / "grains_000000.csv")))
    assert [r["material"] for r in rows] == ["1", "0"]  # the default is the first material
    bad = write_scene(tmp_path, body.replace('material = "soft"', 'material = "granite"'))
    proc = run(cli, "run", str(bad), "--out", str(tmp_path / "bad"))
    assert proc.returncode == 2
    assert 'grains.grain[0].material = "granite": no such [[materials]] name' in proc.stderr
    # A wall beside [[materials]] must be given its own modulus: the contact's default (1e7 Pa)
    # would make it far softer than the grains, silently.
    floor = "[[walls.plane]]\npoint = [0.0, 0.0, -0.02]\nnormal = [0.0, 0.0, 1.0]\n"
    proc = run(cli, "run", str(write_scene(tmp_path, body + floor)), "--out", str(tmp_path / "w"))
    assert proc.returncode == 2 and "walls.youngs_modulus: with [[materials]]" in proc.stderr
    assert not (tmp_path / "w").exists()
    given = body + "[walls]\nyoungs_modulus = 1e8\n" + floor
    proc = run(cli, "run", str(write_scene(tmp_path, given)), "--out", str(tmp_path / "w2"))
    assert proc.returncode == 0, proc.stderr


def test_periodic_domain(cli, tmp_path):
    body = """
[run]
duration = 0.05
time_step = 1e-4
[domain]
periodic = ["x"]
lo = [0.0, -0.1, -0.1]
hi = [0.2, 0.1, 0.1]
[[grains.grain]]
position = [0.19, 0.0, 0.0]
velocity = [1.0, 0.0, 0.0]
radius = 0.01
"""
    scene = write_scene(tmp_path, body)
    out = tmp_path / "out"
    proc = run(cli, "run", str(scene), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    last = sorted(n for n in os.listdir(out) if n.endswith(".csv") and n.startswith("grains_"))[-1]
    x = float(list(csv.DictReader(open(out / last)))[0]["x_m"])
    assert x == pytest.approx(0.19 + 0.05 - 0.2, abs=1e-9)  # wrapped through the x faces
    bad = write_scene(tmp_path, body.replace('periodic = ["x"]', 'periodic = ["w"]'))
    proc = run(cli, "run", str(bad), "--out", str(tmp_path / "bad"))
    assert proc.returncode == 2 and "domain.periodic" in proc.stderr


def pile_scene(tmp_path, name, rows, extra=""):
    """The example pile with its grains written in the order of `rows`, run for 400 steps."""
    (tmp_path / f"{name}.csv").write_text("".join(rows))
    text = (EXAMPLES / "pile_in_box.toml").read_text()
    text = text.replace("duration = 1.0", "duration = 0.02" + extra)
    text = text.replace("output_interval = 0.05", "output_interval = 0.02")
    text = text.replace("pile_in_box_grains.csv", f"{name}.csv")
    return write_scene(tmp_path, text).rename(tmp_path / f"{name}.toml")


def final_grains(out):
    names = sorted(n for n in os.listdir(out) if n.startswith("grains_") and n.endswith(".csv"))
    return list(csv.DictReader(open(out / names[-1])))


def test_the_order_a_scene_lists_its_grains_in_does_not_change_the_run(cli, tmp_path):
    # The run sorts the grains in space when it loads them (run.reorder_interval): the same
    # scene written in a shuffled order gives each grain the same trajectory up to the order of
    # the force sums (round-off, grown over 400 steps of a falling pile: well under a
    # nanometre), and the outputs list the grains by id, in the scene's own order.
    import random
    header, *rows = (EXAMPLES / "pile_in_box_grains.csv").read_text().splitlines(keepends=True)
    order = list(range(len(rows)))
    random.Random(7).shuffle(order)
    runs = {}
    for name, listed, extra in [("given", rows, ""), ("shuffled", [rows[k] for k in order], ""),
                                ("unsorted", rows, "\nreorder_interval = 0")]:
        scene = pile_scene(tmp_path, name, [header] + listed, extra)
        out = tmp_path / f"out_{name}"
        proc = run(cli, "run", str(scene), "--out", str(out))
        assert proc.returncode == 0, proc.stderr
        runs[name] = final_grains(out)
        assert [int(g["id"]) for g in runs[name]] == list(range(len(rows)))
    # Row j of the shuffled scene (id j) is row order[j] of the given one.
    worst = 0.0
    for j, k in enumerate(order):
        for axis in ("x_m", "y_m", "z_m"):
            worst = max(worst, abs(float(runs["shuffled"][j][axis]) - float(runs["given"][k][axis])))
            worst = max(worst, abs(float(runs["unsorted"][k][axis]) - float(runs["given"][k][axis])))
    assert worst < 1e-9
    # ... and the grains did move (the comparison is not of the initial state).
    moved = max(abs(float(runs["given"][k]["z_m"]) - float(rows[k].split(",")[3]))
                for k in range(len(rows)))
    assert moved > 1e-4


def test_the_jkr_example_catches_its_grains_at_the_zero_load_overlap(cli, tmp_path):
    out = tmp_path / "jkr"
    proc = run(cli, "run", str(EXAMPLES / "jkr_capture.toml"), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    # JKR (Johnson, Kendall & Roberts 1971) for two 1 cm grains: R* = 5 mm, E* = E / (2 (1 -
    # nu^2)), c = sqrt(pi gamma / E*); at zero load a0^3 = 9 c^2 R*^2 and the overlap is
    # a0^2 / R* - 2 c sqrt(a0); forming the contact loses (6/5) E* c^2 a_s^2, a_s^(3/2) = 2 c R*.
    r_eff, gamma = 0.005, 0.5
    e_star = 1e8 / (2.0 * (1.0 - 0.25 ** 2))
    c = math.sqrt(math.pi * gamma / e_star)
    a0 = (9.0 * c * c * r_eff * r_eff) ** (1.0 / 3.0)
    rest = a0 * a0 / r_eff - 2.0 * c * math.sqrt(a0)
    a_s = (2.0 * c * r_eff) ** (2.0 / 3.0)
    forming = 1.2 * e_star * c * c * a_s * a_s
    last = sorted(out.glob("grains_*.csv"))[-1]
    grains = list(csv.DictReader(open(last)))
    overlap = 0.02 - (float(grains[1]["x_m"]) - float(grains[0]["x_m"]))
    # 0.5 s is eleven decay times of the dashpot (2 m* / eta): at rest to well under 1 %.
    assert overlap == pytest.approx(rest, rel=1e-2)
    rows = list(csv.DictReader(open(out / "energy.csv")))
    # The contact forms at the first step past touching, up to v dt = 9e-8 m in, where it pulls
    # with (8/3) pi gamma R* = 21 mN: up to 2e-9 J, 5 % of the loss, off in either entry.
    assert float(rows[-1]["dissipated_adhesion_j"]) == pytest.approx(forming, rel=5e-2)
    total = [float(r["total_j"]) for r in rows]
    assert max(total) - min(total) < 5e-2 * forming


def test_contact_models_lists_every_sub_model_with_its_keys_and_citation(cli):
    proc = subprocess.run([str(cli), "contact-models", "--json"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    models = json.loads(proc.stdout)
    names = {(m["family"], m["name"]) for m in models}
    assert {("normal", "hertz"), ("cohesion", "tensile_pull"), ("cohesion", "dmt"),
            ("cohesion", "jkr"), ("damping", "linear_dashpot"),
            ("tangential", "spring_coulomb"), ("rolling", "rolling_spring")} <= names
    families = [m["family"] for m in models]
    assert families == sorted(families, key=["normal", "damping", "cohesion", "tangential",
                                             "rolling"].index)
    for m in models:
        assert m["parameters"] and m["ledger"] and len(m["citation"]) > 10, m
    text = subprocess.run([str(cli), "contact-models"], capture_output=True, text=True).stdout
    assert "Johnson, Kendall & Roberts (1971)" in text and "limit_force" in text
