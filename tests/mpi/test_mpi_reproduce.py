"""`regolith reproduce` under mpirun: every case run once, by one rank, with the bits of a
`--jobs 1` run; a case killed mid-run is reported with its log while the others finish, and the
same command run again resumes it to the same bits."""

import json
import os
import pathlib
import signal
import subprocess
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
TINY = ROOT / "examples" / "lune" / "tiny_lune.toml"

# Files that carry wall times, run ids, command lines or locks: every other file of a case is
# compared byte for byte, and summary.json without its wall-clock keys.
VOLATILE = {".regolith.lock", "events.jsonl", "regolith-output.json", "run.json", "stages.csv",
            "summary.json"}


def reproduce_args(out, duration, seeds):
    return ["reproduce", "--config", str(TINY), "--bonds", "0", "2", "--seeds", str(seeds),
            "--duration", str(duration), "--out", str(out)]


def without_wall(value):
    if isinstance(value, dict):
        return {k: without_wall(v) for k, v in value.items() if "wall" not in k}
    if isinstance(value, list):
        return [without_wall(v) for v in value]
    return value


def assert_same_case(a, b):
    files = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file()
                   and p.name not in VOLATILE and "checkpoints" not in p.parts)
    assert pathlib.Path("final_grains.csv") in files and pathlib.Path("energy.csv") in files
    for f in files:
        assert (a / f).read_bytes() == (b / f).read_bytes(), f"{a.name}/{f} differs"
    assert (without_wall(json.loads((a / "summary.json").read_text()))
            == without_wall(json.loads((b / "summary.json").read_text())))


def report_rows(out):
    # The report's last column is the wall clock.
    return [line.rsplit("|", 2)[0] for line in (out / "report.md").read_text().splitlines()]


def reference(cli, tmp_path, duration, seeds):
    """A --jobs 1 run made at the path the MPI run will use, then moved aside (the configs hold
    absolute paths, so both must run at the same one)."""
    out = tmp_path / "ens"
    proc = subprocess.run([cli, *reproduce_args(out, duration, seeds), "--quiet"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return out.rename(tmp_path / "reference")


def test_three_ranks_run_each_case_once_with_the_bits_of_one_process(cli, mpirun, mpi_env,
                                                                     tmp_path):
    ref = reference(cli, tmp_path, 4, 2)
    out = tmp_path / "ens"
    proc = subprocess.run([mpirun, "-np", "3", cli, *reproduce_args(out, 4, 2)],
                          capture_output=True, text=True, env=mpi_env, timeout=600)
    assert proc.returncode == 0, proc.stderr
    cases = ["settled", "settled_seed2", "B_0", "B_2", "B_0_seed2", "B_2_seed2"]
    started = [line for line in proc.stderr.splitlines() if " started on rank " in line]
    assert sorted(line.split()[1] for line in started) == sorted(cases)
    assert len({line.split()[5] for line in started}) > 1, "one rank ran every case"
    for name in cases:
        events = [json.loads(l) for l in (out / name / "events.jsonl").read_text().splitlines()]
        assert [e["event"] for e in events].count("start") == 1, name
        assert_same_case(ref / name, out / name)
    assert report_rows(out) == report_rows(ref)
    record = json.loads((out / "run.json").read_text())
    assert record["command"] == "reproduce" and record["sessions"][0]["mpi_ranks"] == 3


def child_running(case_dir):
    """The pid of the child `regolith` running this case: its command line names the case's own
    config (OUT/cases/CASE.toml) or folder (--resume OUT/CASE); other tests' cases have other
    paths."""
    mine = {str(case_dir.parent / "cases" / f"{case_dir.name}.toml").encode(),
            str(case_dir).encode()}
    for proc in pathlib.Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            args = (proc / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"simulate" in args and mine & set(args):
            return int(proc.name)
    return None


def test_a_killed_case_is_reported_the_others_finish_and_a_rerun_completes_it(
        cli, mpirun, mpi_env, tmp_path):
    duration = 150
    ref = reference(cli, tmp_path, duration, 1)
    out = tmp_path / "ens"
    args = [mpirun, "-np", "3", cli, *reproduce_args(out, duration, 1)]
    farm = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=mpi_env)
    victim = out / "B_2"
    deadline = time.monotonic() + 300
    pid = None
    while time.monotonic() < deadline and farm.poll() is None:
        pid = child_running(victim)
        if pid and list((victim / "checkpoints").glob("*.ckpt")):
            break
        time.sleep(0.05)
    assert pid, "the case never started"
    os.kill(pid, signal.SIGKILL)
    _, stderr = farm.communicate(timeout=600)
    assert farm.returncode != 0
    assert "B_2 was killed by signal 9" in stderr and "logs/B_2.log" in stderr, stderr
    assert (out / "B_0" / "summary.json").is_file(), "the other rank's case did not finish"
    assert not (victim / "summary.json").exists()
    again = subprocess.run(args, capture_output=True, text=True, env=mpi_env, timeout=600)
    assert again.returncode == 0, again.stderr
    started = [line.split()[1] for line in again.stderr.splitlines() if " started on rank " in line]
    assert started == ["B_2"], again.stderr  # finished ones skipped, the killed one resumed
    events = [json.loads(l) for l in (victim / "events.jsonl").read_text().splitlines()]
    assert [e["event"] for e in events].count("resumed") >= 1
    for name in ("settled", "B_0", "B_2"):
        assert_same_case(ref / name, out / name)
    assert report_rows(out) == report_rows(ref)


def test_a_bad_config_is_refused_once_before_any_rank_works(cli, mpirun, mpi_env, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(TINY.read_text().replace("count = 150", "count = 150\ndiameter_min = -0.01"))
    out = tmp_path / "r"
    proc = subprocess.run([mpirun, "-np", "3", cli, "reproduce", "--config", str(bad), "--bonds",
                           "2", "--out", str(out)], capture_output=True, text=True, env=mpi_env,
                          timeout=300)
    assert proc.returncode == 2, proc.stderr
    assert [l for l in proc.stderr.splitlines() if "regolith: error:" in l and "diameter_min" in l]
    assert proc.stderr.count("diameter_min") == 1, proc.stderr
    assert not (out / "settled").exists() and not (out / "logs").exists()


def test_sigterm_to_mpirun_checkpoints_every_running_case_and_a_rerun_resumes(
        cli, mpirun, mpi_env, tmp_path):
    out = tmp_path / "ens"
    args = [mpirun, "-np", "3", cli, *reproduce_args(out, 150, 1)]
    farm = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            env=mpi_env)
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and farm.poll() is None:
        if all(list((out / c / "checkpoints").glob("*.ckpt")) for c in ("B_0", "B_2")):
            break
        time.sleep(0.05)
    farm.send_signal(signal.SIGTERM)
    _, stderr = farm.communicate(timeout=300)
    # Open MPI's mpirun exits 1 once signalled, whatever its ranks return (they return 3).
    assert farm.returncode != 0
    stopped = [line.split()[1] for line in stderr.splitlines() if "stopped with a checkpoint" in line]
    assert sorted(stopped) == ["B_0", "B_2"], stderr
    for name in stopped:
        assert not (out / name / "summary.json").exists()
        assert list((out / name / "checkpoints").glob("*.ckpt"))
    again = subprocess.run(args, capture_output=True, text=True, env=mpi_env, timeout=600)
    assert again.returncode == 0, again.stderr
    assert all((out / name / "summary.json").is_file() for name in stopped)
