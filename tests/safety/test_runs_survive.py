"""Runs that are killed, stopped, fed another run's checkpoint, edited, blown up or starved of
disk: each is refused by name or resumed bit for bit, and no garbage is reported as success."""

import json
import os
import pathlib
import resource
import shutil
import signal
import subprocess
import time

import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[2] / "examples"
COLLISION = EXAMPLES / "binary_collision.toml"
TINY = EXAMPLES / "lune" / "tiny_lune.toml"


def run(cli, *args, env=None, timeout=600, **kw):
    full = dict(os.environ, OMP_NUM_THREADS="1")
    full.update(env or {})
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True, env=full,
                          timeout=timeout, **kw)


def files(folder, pattern="*"):
    return {p.relative_to(folder).as_posix(): p.read_bytes()
            for p in sorted(folder.rglob(pattern)) if p.is_file()}


# A longer scene: 27 grains dropped in a box, enough steps to be stopped in the middle.
PILE = (EXAMPLES / "pile_in_box.toml")


@pytest.fixture(scope="module")
def reference_run(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("ref") / "run"
    proc = run(cli, "run", PILE, "--out", out, "--quiet")
    assert proc.returncode == 0, proc.stderr
    return out


def outputs(folder):
    """The run's published files; in contacts.csv without neighbor_list_builds, which counts the
    list's rebuilds and so also the one a resume makes (the physics is the same bits); without
    run.json, whose sessions (one per start and resume, with times) differ by design."""
    out = {k: v for k, v in files(folder).items()
           if not k.startswith(".") and k not in ("regolith-output.json", "run.json")}
    if "contacts.csv" in out:
        rows = out["contacts.csv"].decode().splitlines()
        out["contacts.csv"] = "\n".join(r.rsplit(",", 1)[0] for r in rows)
    return out


def test_run_stopped_by_sigterm_resumes_bit_for_bit(cli, tmp_path, reference_run):
    out = tmp_path / "run"
    proc = subprocess.Popen([cli, "run", str(PILE), "--out", str(out), "--quiet"],
                            env=dict(os.environ, OMP_NUM_THREADS="1"),
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 60
    while not (out / ".partial-run" / "grains_000002.csv").exists() and time.monotonic() < deadline:
        time.sleep(0.02)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 3, err
    assert "--resume" in err
    assert not (out / "energy.csv").exists()  # nothing published before the run completes
    proc = run(cli, "run", "--resume", out, "--quiet")
    assert proc.returncode == 0, proc.stderr
    assert outputs(out) == outputs(reference_run)


@pytest.mark.parametrize("fault", ["checkpoint.ckpt@3", "grains_000004.vtp", "grains.pvd"])
def test_run_killed_while_writing_resumes_bit_for_bit(cli, tmp_path, reference_run, fault):
    out = tmp_path / "run"
    proc = run(cli, "run", PILE, "--out", out, "--quiet",
               env={"REGOLITH_FAULT_BEFORE_RENAME": fault})
    assert proc.returncode == -signal.SIGKILL
    proc = run(cli, "run", "--resume", out, "--quiet")
    assert proc.returncode == 0, proc.stderr
    assert outputs(out) == outputs(reference_run)
    assert not [p for p in out.rglob(".*.tmp-*")]
    # The killed session still shows in run.json: as it began, or, killed while publishing
    # (grains.pvd is written then), as finished computing.
    sessions = json.loads((out / "run.json").read_text())["sessions"]
    first = "finished" if fault == "grains.pvd" else "running"
    assert [s["status"] for s in sessions] == [first, "finished"]
    assert (sessions[0]["end_utc"] is None) == (first == "running")


@pytest.fixture(scope="module")
def tiny_reference(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("tiny") / "ref"
    proc = run(cli, "settle", TINY, "--out", out, "--quiet")
    assert proc.returncode == 0, proc.stderr
    return out


def lune_outputs(folder):
    """The settled bed and the stage table without its wall-clock column."""
    keep = {"final_grains.csv", "settled_grains.csv", "stages.csv"}
    out = {k: v for k, v in files(folder).items() if k in keep}
    rows = [r.split(",") for r in out["stages.csv"].decode().splitlines()]
    out["stages.csv"] = [r[:5] + r[6:] for r in rows]
    return out


@pytest.mark.parametrize("fault", ["checkpoint_@1", "checkpoint_@3", "summary.json",
                                   "stages.csv"])
def test_lune_killed_at_any_write_resumes_to_the_same_bed(cli, tmp_path, tiny_reference, fault):
    out = tmp_path / "lune"
    proc = run(cli, "settle", TINY, "--out", out, "--quiet",
               env={"REGOLITH_FAULT_BEFORE_RENAME": fault})
    assert proc.returncode == -signal.SIGKILL
    if fault == "checkpoint_@1":
        # Killed writing its first checkpoint: nothing computed; a fresh start is allowed.
        proc = run(cli, "settle", "--resume", out)
        assert proc.returncode == 2 and "start it again" in proc.stderr
        proc = run(cli, "settle", TINY, "--out", out, "--quiet")
    else:
        proc = run(cli, "settle", "--resume", out, "--quiet")
    assert proc.returncode == 0, proc.stderr
    assert lune_outputs(out) == lune_outputs(tiny_reference)
    assert (out / "summary.json").exists()
    assert not [p for p in out.rglob(".*.tmp-*")]


def test_another_runs_checkpoint_and_an_edited_config_are_refused(cli, tmp_path):
    a, b = tmp_path / "a", tmp_path / "b"
    config_b = tmp_path / "b.toml"
    config_b.write_text(TINY.read_text().replace("count = 150", "count = 120"))
    for out, config in ((a, TINY), (b, config_b)):
        proc = run(cli, "simulate", config, "--out", out, "--quiet", "--stop-at-time", "0.3")
        assert proc.returncode == 3, proc.stderr
    newest_b = sorted((b / "checkpoints").glob("*.ckpt"))[-1]
    shutil.copy(newest_b, a / "checkpoints" / "checkpoint_999999999999.ckpt")
    proc = run(cli, "simulate", "--resume", a, "--stop-at-time", "0.35", "--quiet")
    assert "checkpoint_999999999999.ckpt: it belongs to run" in proc.stderr
    assert proc.returncode == 3, proc.stderr  # its own older checkpoint was used
    (a / "checkpoints" / "checkpoint_999999999999.ckpt").unlink()

    config = a / "config.resolved.toml"
    original = config.read_text()
    config.write_text(original.replace("seed = 1", "seed = 7"))
    proc = run(cli, "simulate", "--resume", a, "--accept-config-change")
    assert proc.returncode == 2
    assert "grains.seed 1 -> 7" in proc.stderr and "only run.duration" in proc.stderr
    config.write_text(original.replace("duration = 2.0", "duration = 0.4"))
    proc = run(cli, "simulate", "--resume", a)
    assert proc.returncode == 2 and "--accept-config-change" in proc.stderr
    proc = run(cli, "simulate", "--resume", a, "--accept-config-change", "--quiet")
    assert proc.returncode == 0, proc.stderr
    events = [json.loads(line) for line in (a / "events.jsonl").read_text().splitlines()]
    changed = [e for e in events if e["event"] == "config_changed"]
    assert changed and "run.duration 2.0 -> 0.4" in changed[0]["changes"][0]
    summary = json.loads((a / "summary.json").read_text())
    assert summary["grains"] == 150


COINCIDENT = """
[run]
duration = 0.01
overlap_tolerance = 2.0
[[grains.grain]]
position = [0.0, 0.0, 0.0]
radius = 0.01
[[grains.grain]]
position = [0.0, 0.0, 0.0]
radius = 0.01
"""


@pytest.mark.parametrize("kind", ["step_100x_too_large", "coincident_grains"])
def test_a_run_that_blows_up_stops_with_exit_4(cli, tmp_path, kind):
    if kind == "coincident_grains":
        body = COINCIDENT
    else:
        # The pile's automatic step is 6.3e-6 s (1/50 of the Hertz contact time at 2 m/s).
        shutil.copy(EXAMPLES / "pile_in_box_grains.csv", tmp_path)
        body = PILE.read_text().replace("duration = 1.0", "duration = 1.0\ntime_step = 6.3e-4")
    scene = tmp_path / "scene.toml"
    scene.write_text(body)
    out = tmp_path / "out"
    proc = run(cli, "run", scene, "--out", out, "--quiet")
    assert proc.returncode == 4, proc.stderr
    assert "the run diverged at step" in proc.stderr
    assert not (out / "energy.csv").exists()  # nothing published
    for f in out.rglob("*.csv"):
        text = f.read_text().lower()
        assert "nan" not in text and "inf" not in text, f


def test_a_lune_that_blows_up_stops_with_exit_4_and_keeps_its_checkpoint(cli, tmp_path):
    config = tmp_path / "fast.toml"
    # The first settling stage's time step from an impact speed of 1e-10 m/s: far too large.
    config.write_text(TINY.read_text().replace("flatten_stages = 1",
                                               "flatten_stages = 1\nmax_impact_speed_first = 1e-10")
                      )
    out = tmp_path / "lune"
    proc = run(cli, "settle", config, "--out", out, "--quiet")
    assert proc.returncode == 4, proc.stderr
    assert "the run diverged" in proc.stderr
    assert not (out / "summary.json").exists() and not (out / "settled.ckpt").exists()
    events = [json.loads(l) for l in (out / "events.jsonl").read_text().splitlines()]
    assert events[-1]["event"] == "diverged"
    assert list((out / "checkpoints").glob("*.ckpt"))
    assert "nan" not in (out / "energy.csv").read_text().lower()


def test_a_full_disk_fails_with_the_reason_and_keeps_the_earlier_output(cli, tmp_path):
    out = tmp_path / "out"
    assert run(cli, "run", PILE, "--out", out, "--quiet").returncode == 0
    before = outputs(out)

    def limit_file_size():
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # write() then fails with EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (20000, 20000))

    proc = run(cli, "run", PILE, "--out", out, "--quiet", "--overwrite",
               preexec_fn=limit_file_size)
    assert proc.returncode != 0
    assert "File too large" in proc.stderr
    assert outputs(out) == before
