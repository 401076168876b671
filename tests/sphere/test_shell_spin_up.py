"""examples/sphere/shell_spin_up.toml through `regolith simulate`, reduced (a faster spin-up;
about two minutes on two cores): the driver's full sphere, a B = 2 shell spun past its failure
spin, loses its first grains within 10 deg of the equator, as the theory says for B >= 1, and
cohesion holds it at spins where a cohesionless shell would already shed there."""

import json
import os
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples" / "sphere" / "shell_spin_up.toml"
CLI = os.environ["REGOLITH_CLI"]
REDUCED = {"spin_up_start": "0.75", "spin_up_interval": "50", "duration": "380"}


def reduced_config(tmp_path):
    text = EXAMPLE.read_text()
    for key, value in REDUCED.items():
        text, n = re.subn(rf"^{key} = \S+", f"{key} = {value}", text, flags=re.M)
        assert n == 1, key
    path = tmp_path / "shell.toml"
    path.write_text(text)
    return path


def test_a_cohesive_shell_sheds_first_at_the_equator(tmp_path):
    out = tmp_path / "out"
    proc = subprocess.run([CLI, "simulate", str(reduced_config(tmp_path)), "--out", str(out)],
                          capture_output=True, text=True, timeout=1500,
                          env={**os.environ, "OMP_NUM_THREADS": "2"})
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert json.loads((out / "regolith-output.json").read_text())["kind"] == "sphere"
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"] == "sphere" and summary["settled"]["grains_outside"] == 0
    rows = (out / "lofted_grains.csv").read_text().splitlines()
    header = rows[0].split(",")
    lofted = [dict(zip(header, r.split(","))) for r in rows[1:]]
    first = lofted[:max(5, len(lofted) // 20)]
    latitudes = sorted(abs(float(r["latitude_deg"])) for r in first)
    # 10 deg is the bound, some five grain diameters of latitude on this body (what the
    # runs gave: docs/results/sphere-driver-2026-12-21.md).
    assert abs(float(lofted[0]["latitude_deg"])) <= 10.0
    assert latitudes[len(latitudes) // 2] <= 10.0, latitudes
    # At 0.75 Omega_c = 1.3 sqrt(g/R2), past the 1 sqrt(g/R2) that lifts a cohesionless grain
    # off the equator, cohesion holds the shell: it sheds only once the spin has been raised
    # (0.77 Omega_c: under half way from the first level to the next, 0.80).
    assert float(lofted[0]["spin_over_critical"]) > 0.77
    assert summary["failure"]["lofted"] == len(lofted)
