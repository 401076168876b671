"""`cmake --install` into a prefix, then moved elsewhere: the binary finds its data and Python
package beside itself (no build or source path is compiled in), the theory, the main job's
figures and a reduced reproduction run from there, and `import regolith` works from the
prefix."""

import os
import pathlib
import shutil
import subprocess
import sys

BUILD = pathlib.Path(os.environ["REGOLITH_BUILD_DIR"])
SOURCE = pathlib.Path(__file__).resolve().parents[2]


def test_an_installed_and_moved_prefix_runs_on_its_own(tmp_path):
    first = tmp_path / "first"
    proc = subprocess.run(["cmake", "--install", str(BUILD), "--prefix", str(first)],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    prefix = tmp_path / "moved"
    shutil.move(str(first), str(prefix))
    binary = prefix / "bin" / "regolith"
    for part in ("share/regolith/data/lcdb/lcdb_spin_diameter.csv",
                 "share/regolith/data/shapes/index.csv",
                 "share/regolith/examples/lune/tiny_lune.toml",
                 "lib/regolith/python/regolith/__init__.py",
                 "share/bash-completion/completions/regolith",
                 "share/doc/regolith/LICENSE"):
        assert (prefix / part).is_file(), part
    # No path of the source or build tree is in the binary.
    text = binary.read_bytes()
    for tree in (SOURCE, BUILD):
        assert str(tree).encode() + b"/data" not in text
        assert str(tree).encode() + b"/python" not in text
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTHONPATH", "REGOLITH_DATA", "REGOLITH_CLI")}
    env["MPLBACKEND"] = "Agg"
    survey = subprocess.run([str(binary), "theory", "survey", "--grain-size", "0.01",
                             "--cohesion", "3", "--density", "3200", "--format", "json",
                             "--output", str(tmp_path / "survey.json")],
                            capture_output=True, text=True, env=env, cwd=tmp_path)
    assert survey.returncode == 0, survey.stderr
    repro = subprocess.run([str(binary), "reproduce", "--config",
                            str(prefix / "share/regolith/examples/lune/tiny_lune.toml"),
                            "--bonds", "2", "--duration", "2", "--out", str(tmp_path / "repro"),
                            "--quiet"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert repro.returncode == 0, repro.stderr
    assert (tmp_path / "repro" / "report.md").is_file()
    # The main job's figures: the binary runs the prefix's Python package with the prefix's data.
    figures = subprocess.run([str(binary), "figures", "--out", str(tmp_path / "figures")],
                             capture_output=True, text=True, env=env, cwd=tmp_path)
    assert figures.returncode == 0, figures.stderr
    assert (tmp_path / "figures" / "lcdb_survey.png").stat().st_size > 10000
    code = ("import regolith, sys; print(regolith.__file__); print(regolith.shipped_catalog_path());"
            "print(regolith.first_failure(0.0, 0.6108652381980153)['mode'])")
    py = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                        env={**env, "PYTHONPATH": str(prefix / "lib/regolith/python")}, cwd=tmp_path)
    assert py.returncode == 0, py.stderr
    module, catalog, mode = py.stdout.split()
    assert module.startswith(str(prefix)) and catalog.startswith(str(prefix)) and mode == "landslide"
    man = prefix / "share/man/man1/regolith.1"
    if shutil.which("help2man"):
        # Every command and sub-command's help, not only the top level's.
        text = man.read_text()
        for command in ("regolith reproduce", "regolith shape failure", "regolith theory survey"):
            assert command in text, command
