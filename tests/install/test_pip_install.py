"""`pip install .` with Debian's setuptools and no download: from a copy of the source tree (so
the test writes nothing into it), into a target folder, then `import regolith` from there finds
its compiled module and its shipped data inside the package."""

import os
import pathlib
import shutil
import subprocess
import sys

SOURCE = pathlib.Path(__file__).resolve().parents[2]


def copy_of_the_source(to):
    files = subprocess.run(["git", "-C", str(SOURCE), "ls-files", "--cached", "--others",
                            "--exclude-standard"], capture_output=True, text=True)
    if files.returncode == 0:
        for name in files.stdout.splitlines():
            (to / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(SOURCE / name, to / name)
    else:  # not a git checkout: everything but build trees
        shutil.copytree(SOURCE, to, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("build*", "out", "__pycache__"))


def test_pip_install_builds_a_package_that_imports_on_its_own(tmp_path):
    source = tmp_path / "source"
    copy_of_the_source(source)
    target = tmp_path / "site"
    proc = subprocess.run([sys.executable, "-m", "pip", "install", "--no-build-isolation",
                           "--no-deps", "--no-index", "--target", str(target), str(source)],
                          capture_output=True, text=True, timeout=1200)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "REGOLITH_DATA")}
    env["PYTHONPATH"] = str(target)
    code = ("import regolith, numpy as np; print(regolith.__file__); "
            "print(regolith.shipped_catalog_path()); "
            "s = regolith.Shape(regolith._paths.data_dir() + '/shapes/25143_Itokawa_gaskell_q8.obj', "
            "1900.0); print(s.facet_count)")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env,
                         cwd=tmp_path)
    assert run.returncode == 0, run.stderr
    module, catalog, facets = run.stdout.split()
    assert module.startswith(str(target)) and catalog.startswith(str(target))
    assert facets == "768"
