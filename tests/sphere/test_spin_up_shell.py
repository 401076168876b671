"""examples/sphere/spin_up_shell.py, reduced (one loose layer, shorter stages; about a minute on
two cores): a B = 2 shell on the whole spinning sphere sheds first at the equator, as the theory
says for B >= 1, and the example refuses to write into a folder that holds something."""

import csv
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "examples" / "sphere" / "spin_up_shell.py"
REDUCED = ["--loose-layers", "1", "--settle-time", "600", "--spin-time", "1500",
           "--spin-start", "0.7", "--spin-end", "1.2"]


def run(*args):
    return subprocess.run([sys.executable, str(SCRIPT), *map(str, args)], capture_output=True,
                          text=True, env={**os.environ, "OMP_NUM_THREADS": "2"}, timeout=900)


def test_a_cohesive_shell_sheds_first_at_the_equator(tmp_path):
    out = tmp_path / "sphere"
    proc = run("--out", out, "--bond", 2, "--check", *REDUCED)
    assert proc.returncode == 0, proc.stderr[-3000:]
    summary = json.loads((out / "summary.json").read_text())
    assert summary["theory_first_failure"]["mode"] == "fission"
    assert summary["theory_first_failure"]["latitude_hi"] == 0.0
    # The theory's band is the equator itself; 10 deg is the bound, some five grain
    # diameters of latitude on this body (measured: first grain +0.3 deg, median of the first
    # 21 at 1.5 deg, all 21 within 2.8 deg).
    assert abs(summary["first_shed"]["latitude_deg"]) <= 10.0
    assert summary["first_shed_abs_latitude_deg_median"] <= 10.0
    rows = list(csv.DictReader(open(out / "shed.csv")))
    assert len(rows) == summary["shed_grains"] > summary["first_shed_count"]
    times = [float(r["time_s"]) for r in rows]
    assert times == sorted(times)
    # The ramp starts at 0.7 Omega_c = 1.2 sqrt(g/R2), past the spin that lifts a grain without
    # cohesion off the equator (1 sqrt(g/R2)): cohesion holds the shell there, and it sheds only
    # later in the ramp (measured at 0.93 Omega_c).
    assert summary["first_shed"]["spin_over_critical"] > 0.75
    for name in ("settle/scene.toml", "spin/scene.toml", "final_grains.csv", "slid.csv"):
        assert (out / name).is_file()


def test_a_folder_with_something_in_it_is_refused_untouched(tmp_path):
    keep = tmp_path / "notes.txt"
    keep.write_text("mine")
    proc = run("--out", tmp_path, *REDUCED)
    assert proc.returncode != 0 and "not an empty folder" in proc.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]
    assert keep.read_text() == "mine"
