"""What regolith promises about a user's files: it never deletes or replaces what it did not
write, refuses a bad --out / --output before any work (exit 2), and keeps one writer per folder."""

import os
import pathlib
import stat
import subprocess
import time

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"
COLLISION = EXAMPLES / "binary_collision.toml"
TINY = EXAMPLES / "lune" / "tiny_lune.toml"


def run(cli, *args, cwd=None, timeout=300, **kw):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, cwd=cwd,
                          timeout=timeout, **kw)


def test_a_users_folder_is_refused_and_kept(cli, tmp_path):
    keep = tmp_path / "keep"
    keep.mkdir()
    (keep / "notes.txt").write_text("mine")
    proc = run(cli, "run", COLLISION, "--out", keep, "--quiet")
    assert proc.returncode == 2
    assert "not a regolith output" in proc.stderr and "notes.txt" in proc.stderr
    assert sorted(os.listdir(keep)) == ["notes.txt"]
    assert (keep / "notes.txt").read_text() == "mine"


@pytest.mark.parametrize("command", [["run", COLLISION], ["simulate", TINY], ["settle", TINY]])
def test_a_file_a_device_and_the_current_folder_are_refused(cli, tmp_path, command):
    notes = tmp_path / "notes.txt"
    notes.write_text("mine")
    for out, needle in [(notes, "is not a folder (a file)"), ("/dev/null", "(a device)"),
                        ("/", "the root folder"), (".", "current folder"), ("..", "current folder"),
                        (tmp_path, "current folder")]:
        start = time.monotonic()
        proc = run(cli, *command, "--out", out, "--quiet", cwd=tmp_path)
        assert proc.returncode == 2, (out, proc.stderr)
        assert needle in proc.stderr, (out, proc.stderr)
        assert time.monotonic() - start < 5.0  # refused before any work
    assert notes.read_text() == "mine"
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    assert sorted(os.listdir(tmp_path)) == ["notes.txt"]


def test_output_option_never_replaces_a_special_file(cli, tmp_path):
    proc = run(cli, "theory", "first-failure", "--bond", "1", "--output", "/dev/null")
    assert proc.returncode == 2 and "not a regular file (a device)" in proc.stderr
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    folder = tmp_path / "folder"
    folder.mkdir()
    proc = run(cli, "theory", "first-failure", "--bond", "1", "--output", folder)
    assert proc.returncode == 2 and "(a folder)" in proc.stderr
    good = tmp_path / "ok.csv"
    assert run(cli, "theory", "first-failure", "--bond", "1", "--format", "csv",
               "--output", good).returncode == 0
    assert good.read_text().strip()


def test_a_trailing_slash_works_and_a_rerun_needs_overwrite(cli, tmp_path):
    out = tmp_path / "newdir"
    proc = run(cli, "run", COLLISION, "--out", str(out) + "/", "--quiet")
    assert proc.returncode == 0, proc.stderr
    first = (out / "energy.csv").read_bytes()
    proc = run(cli, "run", COLLISION, "--out", out, "--quiet")
    assert proc.returncode == 2 and "--overwrite" in proc.stderr
    (out / "my_analysis.py").write_text("print(1)")
    proc = run(cli, "run", COLLISION, "--out", out, "--quiet", "--overwrite")
    assert proc.returncode == 0, proc.stderr
    assert (out / "my_analysis.py").read_text() == "print(1)"  # not the run's: kept
    assert (out / "energy.csv").read_bytes() == first
    assert not (out / ".partial-run").exists()
    # A file the user named like one of the run's outputs is never replaced either.
    (out / "grains_000099.csv").write_text("mine")
    scene = tmp_path / "longer.toml"
    scene.write_text(COLLISION.read_text().replace("duration = 0.02", "duration = 0.2"))
    proc = run(cli, "run", scene, "--out", out, "--quiet", "--overwrite")
    assert proc.returncode != 0 and "did not write" in proc.stderr, proc.stderr
    assert (out / "grains_000099.csv").read_text() == "mine"
    assert (out / "energy.csv").read_bytes() == first  # the earlier output, untouched


def test_simulate_never_writes_into_a_users_folder(cli, tmp_path):
    out = tmp_path / "lune"
    out.mkdir()
    (out / "energy.csv").write_text("my own energy table\n")
    proc = run(cli, "simulate", TINY, "--out", out, "--quiet")
    assert proc.returncode == 2
    assert (out / "energy.csv").read_text() == "my own energy table\n"


def test_a_second_writer_is_refused_naming_the_first(cli, tmp_path):
    out = tmp_path / "lune"
    first = subprocess.Popen([cli, "settle", str(TINY), "--out", str(out), "--quiet"],
                             stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 60
        while not (out / "checkpoints").exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert first.poll() is None, "the first writer ended too early for this test"
        proc = run(cli, "settle", "--resume", out)
        assert proc.returncode == 2
        assert f"pid {first.pid}" in proc.stderr and "another regolith process" in proc.stderr
        proc = run(cli, "settle", TINY, "--out", out, "--overwrite")
        assert proc.returncode == 2 and f"pid {first.pid}" in proc.stderr
    finally:
        first.terminate()
        first.wait(timeout=60)
    assert first.returncode == 3  # SIGTERM: checkpointed and stopped
    proc = run(cli, "settle", "--resume", out, "--quiet", "--stop-at-time", "0.05")
    assert proc.returncode in (0, 3), proc.stderr


def test_non_regular_inputs_are_refused_at_once(cli, tmp_path):
    fifo = tmp_path / "scene.toml"
    os.mkfifo(fifo)
    zero = tmp_path / "zero.toml"
    zero.symlink_to("/dev/zero")
    for args in (["run", fifo, "--out", tmp_path / "a"], ["run", zero, "--out", tmp_path / "b"],
                 ["settle", fifo, "--out", tmp_path / "c"], ["simulate", zero, "--out", tmp_path / "d"],
                 ["theory", "survey", "--grain-size", "0.01", "--cohesion", "3", "--density", "3200",
                  "--catalog", fifo],
                 ["reproduce", "--config", zero, "--out", tmp_path / "e"]):
        start = time.monotonic()
        proc = run(cli, *args, timeout=20)
        assert proc.returncode == 2, (args, proc.stderr)
        assert "not a regular file" in proc.stderr, (args, proc.stderr)
        assert time.monotonic() - start < 1.0
    for name in "abcde":
        assert not (tmp_path / name).exists()


@pytest.mark.parametrize("args, needle", [
    (["theory", "bond", "--tensile-strength", "", "--density", "3200", "--grain-size", "0.025",
      "--body-radius", "1.7"], "is empty"),
    (["theory", "failure-spin", "--bond", "nan"], "not a finite number"),
    (["theory", "failure-spin", "--bond", "1e999"], "not a finite number"),
    (["reproduce", "--bonds", "nan", "--out", "never"], "not a finite number"),
])
def test_numbers_on_the_command_line_are_finite(cli, tmp_path, args, needle):
    proc = run(cli, *args, cwd=tmp_path)
    assert proc.returncode == 2 and needle in proc.stderr, proc.stderr
    assert not os.listdir(tmp_path)


@pytest.mark.parametrize("text", ["", "# only a comment\n\n"])
def test_an_empty_config_is_refused(cli, tmp_path, text):
    config = tmp_path / "empty.toml"
    config.write_text(text)
    for args in (["settle", config], ["simulate", config], ["calibrate", config],
                 ["reproduce", "--config", config]):
        proc = run(cli, *args, "--out", tmp_path / "out")
        assert proc.returncode == 2 and "nothing configured" in proc.stderr, (args, proc.stderr)
        assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("array", ["[-1e308, 0, -inf]", "[nan, 0.0, 0.0]"])
def test_arrays_in_a_scene_are_finite(cli, tmp_path, array):
    scene = tmp_path / "scene.toml"
    scene.write_text(COLLISION.read_text().replace("[-0.0105, 0.0, 0.0]", array, 1))
    proc = run(cli, "run", scene, "--out", tmp_path / "out")
    assert proc.returncode == 2 and "finite" in proc.stderr, proc.stderr
    assert not (tmp_path / "out").exists()


def test_an_absurd_density_is_refused(cli, tmp_path):
    scene = tmp_path / "scene.toml"
    scene.write_text(COLLISION.read_text().replace("density = 3200.0", "density = 1.8e308", 1))
    proc = run(cli, "run", scene, "--out", tmp_path / "out")
    assert proc.returncode == 2 and "density" in proc.stderr, proc.stderr


def test_figures_keep_a_users_folder_and_rerun_with_overwrite(cli, tmp_path):
    mine = tmp_path / "mine"
    mine.mkdir()
    (mine / "draft.tex").write_text("my paper")
    proc = run(cli, "figures", "--out", mine)
    assert proc.returncode == 2 and "not a regolith output" in proc.stderr
    assert sorted(os.listdir(mine)) == ["draft.tex"]
    out = tmp_path / "figs"
    assert run(cli, "figures", "--out", out).returncode == 0
    proc = run(cli, "figures", "--out", out)
    assert proc.returncode == 2 and "--overwrite" in proc.stderr
    proc = run(cli, "figures", "--out", out, "--overwrite")
    assert proc.returncode == 0, proc.stderr
    assert (out / "phase_diagram.png").stat().st_size > 1000
