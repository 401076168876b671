"""run.json: every output folder says what made it (the build, the command line, the host, the
engine's instruction set, the threads, the time step and its reason, start and end times), one
session per start or resume; `--threads` fixes the team; `--version --verbose` prints the build."""

import json
import pathlib
import re
import subprocess

ROOT = pathlib.Path(__file__).resolve().parents[2]
TINY = ROOT / "examples" / "lune" / "tiny_lune.toml"
UTC = re.compile(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")


def run(cli, *args):
    return subprocess.run([cli, *map(str, args)], capture_output=True, text=True)


def check_session(session, args, status):
    assert session["command_line"][1:] == [str(a) for a in args]
    assert session["status"] == status
    assert UTC.match(session["start_utc"]) and UTC.match(session["end_utc"])
    assert session["start_utc"] <= session["end_utc"]
    build = session["build"]
    assert re.match(r"^([0-9a-f]{40}( \(uncommitted changes\))?|unknown.*)$", build["git_commit"])
    assert build["compiler"] and build["version"]
    assert session["engine_vector_version"] in ("x86-64-v4", "x86-64-v3", "baseline")
    assert session["host"]


def test_a_scene_run_records_its_session_time_step_and_scene(cli, tmp_path):
    scene = ROOT / "examples" / "binary_collision.toml"
    out = tmp_path / "run"
    args = ["run", scene, "--out", out, "--threads", 1, "--quiet"]
    proc = run(cli, *args)
    assert proc.returncode == 0, proc.stderr
    record = json.loads((out / "run.json").read_text())
    assert record["command"] == "run" and len(record["sessions"]) == 1
    session = record["sessions"][0]
    check_session(session, args, "finished")
    assert session["threads"]["omp_num_threads_env"] == "1"
    assert session["threads"]["omp_max_threads"] == 1
    assert session["time_step"]["time_step_s"] > 0 and session["time_step"]["reason"]
    # The time step the run announces is the one recorded.
    loud = run(cli, "run", scene, "--out", tmp_path / "loud")
    said = next(l for l in loud.stderr.splitlines() if l.startswith("time step: "))
    assert said == "time step: " + session["time_step"]["reason"]
    assert (out / "scene.toml").read_text() == scene.read_text()
    assert session["scene"] == str(scene.resolve())
    # Both are in the manifest: an --overwrite replaces them with the rest.
    manifest = json.loads((out / "regolith-output.json").read_text())
    assert {"run.json", "scene.toml"} <= set(manifest["files"])


def test_a_lune_run_gets_a_session_per_start_and_resume(cli, tmp_path):
    out = tmp_path / "lune"
    first = ["simulate", TINY, "--out", out, "--stop-at-time", 29.0, "--quiet"]
    proc = run(cli, *first)
    assert proc.returncode == 3, proc.stderr
    record = json.loads((out / "run.json").read_text())
    check_session(record["sessions"][0], first, "stopped")
    second = ["simulate", "--resume", out, "--threads", 2, "--quiet"]
    proc = run(cli, *second)
    assert proc.returncode == 0, proc.stderr
    record = json.loads((out / "run.json").read_text())
    assert [s["status"] for s in record["sessions"]] == ["stopped", "finished"]
    check_session(record["sessions"][1], second, "finished")
    assert record["sessions"][1]["threads"]["omp_num_threads_env"] == "2"
    steps = record["sessions"][1]["time_steps"]
    events = [json.loads(l) for l in (out / "events.jsonl").read_text().splitlines()]
    starts = [e for e in events if e["event"] == "stage_start"]
    assert [s["stage"] for s in steps] == [e["stage"] for e in starts]
    assert all(s["reason"] and s["time_step_s"] > 0 for s in steps)
    assert (out / "config.resolved.toml").is_file()


def test_version_verbose_names_the_build(cli):
    proc = run(cli, "--version", "--verbose")
    assert proc.returncode == 0
    lines = dict(l.split(": ", 1) for l in proc.stdout.splitlines()[1:])
    assert proc.stdout.startswith("regolith ")
    assert {"git_commit", "compiler", "build_type", "flags", "processor", "mpi"} <= set(lines)
    assert lines["engine vector version on this processor"] in ("x86-64-v4", "x86-64-v3",
                                                                "baseline")
    assert run(cli, "run", "--threads", 0, "x.toml", "--out", "y").returncode == 2
