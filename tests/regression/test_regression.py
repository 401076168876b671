"""The regression tier: stored outputs of five small runs that a refactor must reproduce. A
binary collision, an oblique impact with friction and rolling resistance, a collision under JKR
adhesion (the contact formed, held in tension and broken), 2000 steps of the 250-grain pile and
a settled-then-held tiny lune, each compared with its reference in reference/. The collisions and the pile must agree to 1e-12 relative (a few ulps of rounding
order may change under a refactor that reorders sums; the physics may not); the lune, a long
chaotic run, must give the same bits (the engine's promise on any thread count and instruction
set), so any change there is a change of the physics or of the platform's libm.

Regenerate the references after an intended change of the physics, and say why in the commit:
    REGOLITH_UPDATE_REFERENCES=1 REGOLITH_CLI=build/app/regolith \\
        /usr/bin/python3 -m pytest tests/regression
"""

import csv
import os
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
REFERENCE = pathlib.Path(__file__).resolve().parent / "reference"
UPDATE = os.environ.get("REGOLITH_UPDATE_REFERENCES") == "1"
COLUMNS = ("x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s", "wy_rad_s", "wz_rad_s")


@pytest.fixture(scope="module")
def cli():
    return os.environ.get("REGOLITH_CLI") or shutil.which("regolith")


def run(cli, *args):
    proc = subprocess.run([cli, *map(str, args)], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return proc


def rows(path):
    return sorted(csv.DictReader(open(path)), key=lambda r: int(r["id"]))


def compare(produced, name, relative):
    reference = REFERENCE / name
    if UPDATE:
        shutil.copyfile(produced, reference)
        pytest.skip(f"reference {name} written")
    if relative == 0.0:
        assert produced.read_bytes() == reference.read_bytes(), (
            f"{name}: not the reference's bits (a physics change, or another libm: see the "
            "module's docstring)")
        return
    got, want = rows(produced), rows(reference)
    assert [r["id"] for r in got] == [r["id"] for r in want]
    worst = 0.0
    for g, w in zip(got, want):
        for k in COLUMNS:
            a, b = float(g[k]), float(w[k])
            scale = max(abs(b), 1e-300)
            worst = max(worst, abs(a - b) / scale if b != 0.0 else abs(a))
    assert worst <= relative, f"{name}: differs from the reference by {worst:.3g} (relative)"


def last_grains(out):
    return sorted(out.glob("grains_*.csv"))[-1]


@pytest.mark.parametrize("scene", ["binary_collision", "oblique_impact"])
def test_collisions_reproduce_their_references(cli, tmp_path, scene):
    out = tmp_path / scene
    run(cli, "run", ROOT / "examples" / f"{scene}.toml", "--out", out, "--quiet", "--threads", 1)
    compare(last_grains(out), f"{scene}_final.csv", 1e-12)


def test_a_jkr_collision_reproduces_its_reference(cli, tmp_path):
    # The JKR example's grains at 3 mm/s each, above the 1.8 mm/s that would catch them, with no
    # dashpot: they part after holding on in tension.
    text = (ROOT / "examples" / "jkr_capture.toml").read_text()
    text = text.replace("normal_damping = 0.3", "normal_damping = 0.0")
    text = text.replace("velocity = [0.001,", "velocity = [0.003,")
    text = text.replace("velocity = [-0.001,", "velocity = [-0.003,")
    text = text.replace("duration = 0.5 ", "duration = 0.05 ")
    scene = tmp_path / "jkr.toml"
    scene.write_text(text)
    out = tmp_path / "jkr"
    run(cli, "run", scene, "--out", out, "--quiet", "--threads", 1)
    final = last_grains(out)
    grains = rows(final)
    assert float(grains[1]["x_m"]) - float(grains[0]["x_m"]) > 0.02  # parted
    assert float(grains[1]["vx_m_s"]) > 0.0
    compare(final, "jkr_collision_final.csv", 1e-12)


def test_2000_steps_of_the_pile_reproduce_their_reference(cli, tmp_path):
    # The example's own step (printed by the run) taken 2000 times: one output at the end.
    text = (ROOT / "examples" / "pile_in_box.toml").read_text()
    dt = 6.294237624699355e-06
    text = re.sub(r"\[run\][^\[]*", f"[run]\nduration = {2000 * dt!r}\noutput_interval = "
                  f"{2000 * dt!r}\ntime_step = {dt!r}\n\n", text, count=1)
    scene = tmp_path / "pile.toml"
    scene.write_text(text.replace('file = "pile_in_box_grains.csv"',
                                  f'file = "{ROOT / "examples" / "pile_in_box_grains.csv"}"'))
    out = tmp_path / "pile"
    proc = run(cli, "run", scene, "--out", out)
    assert "2000 steps" in proc.stderr, proc.stderr
    compare(last_grains(out), "pile_2000_steps.csv", 1e-12)


def test_a_tiny_lune_settled_and_held_gives_the_reference_bits(cli, tmp_path):
    out = tmp_path / "lune"
    run(cli, "simulate", ROOT / "examples" / "lune" / "tiny_lune.toml", "--out", out, "--quiet")
    compare(out / "final_grains.csv", "tiny_lune_final_grains.csv", 0.0)
