"""scripts/paraview_grains.py renders a run's grains as spheres off-screen to a PNG that shows
them (not a blank frame), when ParaView's pvpython is installed."""

import os
import pathlib
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
PVPYTHON = shutil.which("pvpython")


@pytest.mark.skipif(PVPYTHON is None, reason="ParaView is not installed (pvpython not on PATH; "
                                             "Debian: apt-get install paraview xvfb)")
def test_the_paraview_script_renders_the_grains(cli, tmp_path):
    out = tmp_path / "pile"
    proc = subprocess.run([cli, "run", ROOT / "examples" / "pile_in_box.toml", "--out", out,
                           "--quiet"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    png = tmp_path / "frame.png"
    command = [PVPYTHON, str(ROOT / "scripts" / "paraview_grains.py"), str(out / "grains.pvd"),
               "--screenshot", str(png)]
    if not os.environ.get("DISPLAY"):
        if shutil.which("xvfb-run") is None:
            pytest.skip("no display and no xvfb-run for ParaView's off-screen frame")
        command = ["xvfb-run", "-a", *command]
    proc = subprocess.run(command, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr
    import matplotlib.image
    image = matplotlib.image.imread(png)
    assert image.shape[:2] == (800, 1200)
    # The grains and the colour bar make many distinct colours; a blank frame has one or two.
    colours = {tuple(p) for p in (image[::8, ::8, :3] * 255).astype(int).reshape(-1, 3)}
    assert len(colours) > 50
