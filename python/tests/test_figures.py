"""The figure maker writes every figure as a non-empty PNG and PDF, and refuses bad options."""

import json
import os

import pytest

from regolith import figures


def test_figures_are_written(tmp_path, capsys):
    assert figures.main(["--out", str(tmp_path)]) == 0
    assert json.load(open(tmp_path / "regolith-output.json"))["kind"] == "figures"
    names = sorted(n for n in os.listdir(tmp_path) if n != "regolith-output.json")
    expected = sorted(f"{n}.{e}" for n in ("phase_diagram", "failure_spin", "lcdb_survey")
                      for e in ("png", "pdf"))
    assert names == expected
    for name in names:
        with open(tmp_path / name, "rb") as f:
            head = f.read(8)
        assert head.startswith(b"\x89PNG" if name.endswith("png") else b"%PDF")
        assert os.path.getsize(tmp_path / name) > 10_000
    assert "survey outcomes" in capsys.readouterr().out


@pytest.mark.parametrize("args", [["--friction-angle", "0"], ["--density", "-5"],
                                  ["--min-quality", "9"]])
def test_bad_options_exit_2(tmp_path, args):
    assert figures.main(["--out", str(tmp_path), *args]) == 2


def test_first_failure_trace_drops_across_the_unit_band():
    import numpy as np

    b, y = figures.first_failure_trace(np.radians(35.0), np.array([0.5, 2.0]))
    assert list(b) == [0.5, 1.0, 1.0, 2.0]
    assert y[1] == 45.0 and y[2] == 0.0 and y[3] == 0.0
