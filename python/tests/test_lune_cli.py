"""`regolith settle` / `regolith simulate`: the tiny lune runs through every stage, an interrupted
run resumed gives the same bits as an uninterrupted one (also when its newest checkpoint is
truncated), a settled bed is reused, and bad input is refused clearly without touching earlier
output."""

import csv
import json
import math
import re
import pathlib
import shutil
import subprocess

import pytest

TINY = pathlib.Path(__file__).resolve().parents[2] / "examples" / "lune" / "tiny_lune.toml"


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True)


@pytest.fixture(scope="module")
def uninterrupted(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("lune") / "a"
    proc = run(cli, "simulate", str(TINY), "--out", str(out), "--progress-interval", "1")
    assert proc.returncode == 0, proc.stderr
    return out, proc.stderr


def test_every_stage_runs_and_every_output_is_written(uninterrupted):
    out, log = uninterrupted
    for name in ["config.resolved.toml", "energy.csv", "events.jsonl", "lost_grains.csv",
                 "grains.pvd", "stages.csv", "settled.ckpt", "settled_grains.csv",
                 "final_grains.csv", "summary.json"]:
        assert (out / name).is_file(), name
    stages = list(csv.DictReader(open(out / "stages.csv")))
    assert [s["stage"] for s in stages][0] == "settle_9.81"
    assert stages[-2]["stage"] == "settle_shell_gravity" and stages[-1]["stage"] == "run"
    # Each settling stage ends on its kinetic-energy threshold, not its cap.
    assert all(s["end"] == "kinetic energy below the threshold" for s in stages[:-1])
    assert "d_lambda = 17.31" in log and "Bond number" in log
    events = [json.loads(line) for line in open(out / "events.jsonl")]
    kinds = {e["event"] for e in events}
    assert {"start", "stage_start", "stage_end"} <= kinds
    ends = [e for e in events if e["event"] == "stage_end"]
    assert ends[0]["fixed_floor_grains"] > 0
    assert [e for e in ends if "uppermost_layer_grains" in e][0]["uppermost_layer_grains"] > 0
    grains = list(csv.DictReader(open(out / "final_grains.csv")))
    assert len(grains) == 150 and {g["tag"] for g in grains} == {"0", "1", "2"}
    resolved = (out / "config.resolved.toml").read_text()
    for key in ["width_angle_deg", "gravity_stages", "relax_max_time", "escape_height",
                "tangential_stiffness", "keep_checkpoints"]:
        assert key in resolved
    summary = json.loads((out / "summary.json").read_text())
    assert summary["settled"]["grains_outside"] == 0
    vtp = sorted((out / "snapshots").glob("*.vtp"))
    assert len(vtp) >= 5 and b"latitude_deg" in vtp[-1].read_bytes()
    assert len(list((out / "checkpoints").glob("*.ckpt"))) == 3  # output.keep_checkpoints


def test_ledger_of_the_run_balances(uninterrupted):
    out, _ = uninterrupted
    rows = [r for r in csv.DictReader(open(out / "energy.csv")) if r["stage"] == "run"]
    assert len(rows) >= 10
    total = [float(r["total_j"]) for r in rows]
    kinetic = max(float(r["kinetic_translational_j"]) for r in rows)
    scale = max(abs(float(r["field_potential_j"])) for r in rows)
    # Held spin, no drag: only Verlet's error and the mapped frame's O(height / R1) remainder of
    # the centrifugal potential move the total; the bed barely moves, so both stay far below
    # 1e-6 of the field energy (measured: no change in the 12 digits energy.csv prints).
    assert max(total) - min(total) < 1e-6 * scale, (min(total), max(total), kinetic)


def test_interrupted_and_resumed_run_matches_bit_for_bit(cli, tmp_path, uninterrupted):
    a, _ = uninterrupted
    stages = list(csv.DictReader(open(a / "stages.csv")))
    settled_time = sum(float(s["simulated_s"]) for s in stages[:-1])
    b = tmp_path / "b"
    proc = run(cli, "simulate", str(TINY), "--out", str(b), "--stop-at-time",
               str(settled_time + 1.2))
    assert proc.returncode == 3, proc.stderr
    assert f"--resume {b}" in proc.stderr
    assert not (b / "final_grains.csv").exists()
    checkpoints = sorted((b / "checkpoints").glob("*.ckpt"))
    assert len(checkpoints) >= 2
    # Truncate the newest: it is refused, named, kept, and an older one carries on.
    newest = checkpoints[-1]
    data = newest.read_bytes()
    newest.write_bytes(data[: len(data) // 2])
    proc = run(cli, "simulate", "--resume", str(b))
    assert proc.returncode == 0, proc.stderr
    assert "refusing checkpoint" in proc.stderr and "truncated" in proc.stderr
    assert newest.name in proc.stderr
    for name in ["final_grains.csv", "energy.csv", "lost_grains.csv", "run_grains.csv",
                 "speed_profile.csv", "snapshots.csv", "grains.pvd"]:
        assert (a / name).read_bytes() == (b / name).read_bytes(), name


def test_checkpoints_do_not_grow_with_the_run_and_both_lengths_resume(cli, tmp_path,
                                                                       uninterrupted):
    """The logs are appended files whose lengths the checkpoint records: a run three times
    longer has a checkpoint of the same size, and each resumes to the uninterrupted bits."""
    a, _ = uninterrupted
    sizes = {}
    for duration in (2.0, 6.0):
        config = tmp_path / f"hold{duration:g}.toml"
        config.write_text(TINY.read_text().replace("[run]\n", f"[run]\nsettled = \"{a}\"\n")
                          .replace("duration = 2.0", f"duration = {duration}"))
        whole, parts = tmp_path / f"whole{duration:g}", tmp_path / f"parts{duration:g}"
        proc = run(cli, "simulate", str(config), "--out", str(whole), "--quiet")
        assert proc.returncode == 0, proc.stderr
        sizes[duration] = sorted((whole / "checkpoints").glob("*.ckpt"))[-1].stat().st_size
        proc = run(cli, "simulate", str(config), "--out", str(parts), "--quiet",
                   "--stop-at-time", str(duration / 2))
        assert proc.returncode == 3, proc.stderr
        proc = run(cli, "simulate", "--resume", str(parts), "--quiet")
        assert proc.returncode == 0, proc.stderr
        for name in ["final_grains.csv", "energy.csv", "speed_profile.csv", "snapshots.csv"]:
            assert (whole / name).read_bytes() == (parts / name).read_bytes(), (duration, name)
    assert sizes[6.0] == pytest.approx(sizes[2.0], rel=0.10), sizes


def test_settled_bed_is_reused_by_a_later_run(cli, tmp_path, uninterrupted):
    a, _ = uninterrupted
    config = tmp_path / "from_settled.toml"
    config.write_text(TINY.read_text().replace(
        "[run]\n", f"[run]\nsettled = \"{a}\"\n"))
    out = tmp_path / "c"
    proc = run(cli, "simulate", str(config), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    stages = list(csv.DictReader(open(out / "stages.csv")))
    assert [s["stage"] for s in stages] == ["run"]
    # It started from the settled bed: held below Omega_c for 2 s, no grain moves a millimetre
    # (a fresh lattice would sit tens of centimetres away), and the floor layer stays fixed.
    settled = {g["id"]: g for g in csv.DictReader(open(a / "settled_grains.csv"))}
    final = list(csv.DictReader(open(out / "final_grains.csv")))
    assert len(final) == len(settled) == 150
    for g in final:
        s = settled[g["id"]]
        moved = math.dist([float(g[k]) for k in "x_m y_m z_m".split()],
                          [float(s[k]) for k in "x_m y_m z_m".split()])
        assert moved < 1e-3, g["id"]
        assert g["fixed"] == s["fixed"] and g["tag"] == s["tag"]


def test_a_bed_of_another_body_is_refused(cli, tmp_path, uninterrupted):
    a, _ = uninterrupted
    config = tmp_path / "other.toml"
    config.write_text(TINY.read_text().replace("core_radius = 0.2", "core_radius = 0.21")
                      .replace("[run]\n", f"[run]\nsettled = \"{a}\"\n"))
    proc = run(cli, "simulate", str(config), "--out", str(tmp_path / "d"))
    assert proc.returncode == 2
    assert "settled for another body" in proc.stderr


def test_existing_run_and_finished_run_are_protected(cli, uninterrupted):
    a, _ = uninterrupted
    before = (a / "final_grains.csv").read_bytes()
    proc = run(cli, "simulate", str(TINY), "--out", str(a))
    assert proc.returncode == 2 and "already holds a lune output" in proc.stderr
    proc = run(cli, "simulate", "--resume", str(a))
    assert proc.returncode == 2 and "has finished" in proc.stderr
    assert (a / "final_grains.csv").read_bytes() == before


@pytest.mark.parametrize("text, message", [
    ("[grains]\ncuont = 10\n", "did you mean grains.count"),
    ("[body]\nregolith_thickness = -0.1\n", "body.regolith_thickness"),
    ("[grains]\ncount = 3\n", "less than one grain"),
    ("[settle]\ngravity_stages = [1.0, 5.0]\n", "strictly decreasing"),
])
def test_bad_config_is_named_and_nothing_is_written(cli, tmp_path, text, message):
    config = tmp_path / "bad.toml"
    config.write_text(text)
    out = tmp_path / "never"
    proc = run(cli, "settle", str(config), "--out", str(out))
    assert proc.returncode == 2
    assert message in proc.stderr and "bad.toml" in proc.stderr
    assert not out.exists()


def test_only_corrupt_checkpoints_refuse_the_resume(cli, tmp_path):
    b = tmp_path / "b"
    proc = run(cli, "settle", str(TINY), "--out", str(b), "--stop-at-time", "0.3", "--quiet")
    assert proc.returncode == 3, proc.stderr
    for checkpoint in (b / "checkpoints").glob("*.ckpt"):
        data = bytearray(checkpoint.read_bytes())
        data[-10] ^= 0xFF
        checkpoint.write_bytes(bytes(data))
    proc = run(cli, "settle", "--resume", str(b))
    assert proc.returncode == 2
    assert "checksum mismatch" in proc.stderr and "no usable checkpoint" in proc.stderr


def test_fast_spin_lofts_grains_onto_escape_orbits_and_loses_them(cli, tmp_path, uninterrupted):
    """At 4 Omega_c (Omega = 3.4) the equatorial band is thrown off: the onset is found, lofted
    grains are on escape orbits as the theory says ((Omega cos d)^2 > 2), grains leave through the
    top with their state recorded, and the ledger, with what they carried off, still balances."""
    a, _ = uninterrupted
    config = tmp_path / "fast.toml"
    config.write_text(TINY.read_text()
                      .replace("spin = 0.9        # omega / sqrt(g(R2) / R2)\n",
                               "spin_over_critical = 4.0\nescape_height = 0.1\n")
                      .replace("duration = 2.0    # [s]", "duration = 150.0")
                      .replace("[run]\n", f"[run]\nsettled = \"{a}\"\n"))
    out = tmp_path / "fast"
    proc = run(cli, "simulate", str(config), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    failure = json.loads((out / "summary.json").read_text())["failure"]
    assert failure["onset"] is not None and failure["lofted"] > 0
    lofted = list(csv.DictReader(open(out / "lofted_grains.csv")))
    equatorial = [g for g in lofted if abs(float(g["latitude_deg"])) < 20.0]
    assert equatorial
    for g in equatorial:
        assert g["theory_bound"] == "0" and g["bound"] == "0"
    lost = list(csv.DictReader(open(out / "lost_grains.csv")))
    assert lost, "some grains must have left through the top"
    assert all(float(g["z_m"]) > 0.1 for g in lost)
    # What the ledger says they carried off is their kinetic energy plus their potential in the
    # shell gravity (zero at R1) and the centrifugal field at the moment they left. (The total
    # itself is not compared here: the mapped frame's centrifugal force is conservative only at
    # r = R1, and these grains rise half a core radius on this tiny body.)
    resolved = (out / "config.resolved.toml").read_text()
    def value(key):
        return float(re.search(rf"^{key} = ([-0-9.e+]+)$", resolved, re.M).group(1))
    r1, h, rho, phi = (value("core_radius"), value("regolith_thickness"),
                       value("grain_density"), value("filling_fraction"))
    G = 6.6743e-11
    a_coef = 4.0 / 3.0 * math.pi * G * r1 ** 3 * (rho - phi * rho)
    b_coef = 4.0 / 3.0 * math.pi * G * phi * rho
    summary = json.loads((out / "summary.json").read_text())
    omega = 4.0 * summary["critical_spin"] * summary["spin_unit_rad_s"]
    carried = 0.0
    for g in lost:
        m, rad = float(g["mass_kg"]), float(g["radius_m"])
        v2 = sum(float(g[k]) ** 2 for k in ["vx_m_s", "vy_m_s", "vz_m_s"])
        w2 = sum(float(g[k]) ** 2 for k in ["wx_rad_s", "wy_rad_s", "wz_rad_s"])
        r = r1 + float(g["z_m"])
        lat = math.radians(float(g["latitude_deg"]))
        potential = a_coef * (1 / r1 - 1 / r) + 0.5 * b_coef * (r * r - r1 * r1)
        centrifugal = -0.5 * (r * omega * math.cos(lat)) ** 2
        carried += 0.5 * m * v2 + 0.2 * m * rad * rad * w2 + m * (potential + centrifugal)
    rows = [r for r in csv.DictReader(open(out / "energy.csv")) if r["stage"] == "run"]
    assert float(rows[-1]["carried_off_j"]) == pytest.approx(carried, rel=1e-6)
    grains = list(csv.DictReader(open(out / "final_grains.csv")))
    assert len(grains) + len(lost) == 150  # nothing vanished unrecorded
    # Per hemisphere: lofted grains split by launch latitude, lost mass by latitude at exit.
    assert failure["lofted_north"] + failure["lofted_south"] == failure["lofted"]
    landed = list(csv.DictReader(open(out / "landed_grains.csv")))
    assert failure["landed_north"] + failure["landed_south"] == len(landed)
    assert len(landed) + failure["in_flight"] == failure["lofted"]
    north = sum(float(g["mass_kg"]) for g in lost if float(g["latitude_deg"]) >= 0)
    assert summary["mass_lost_north_kg"] == pytest.approx(north, rel=1e-12)
    assert summary["mass_lost_north_kg"] + summary["mass_lost_south_kg"] == pytest.approx(
        summary["mass_lost_kg"], rel=1e-12)


def test_lune_figures_are_made_from_a_run_folder(cli, tmp_path, uninterrupted):
    a, _ = uninterrupted
    out = tmp_path / "figures"
    proc = run(cli, "figures", "--lune", str(a), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    for name in ["speed_profile", "lune_views", "spin_history"]:
        for ext in ["png", "pdf"]:
            assert (out / f"{name}.{ext}").stat().st_size > 1000
    proc = run(cli, "figures", "--lune", str(tmp_path / "nothing"), "--out", str(out))
    assert proc.returncode == 2 and "speed_profile.csv" in proc.stderr


def test_critical_spin_uses_the_calibrated_friction_angle(cli, tmp_path, uninterrupted):
    """run.calibration takes theta from a calibration.json; Omega_c is then the theory's
    cohesionless first-failure spin sqrt(2 sin(theta) / (1 + sin(theta)))."""
    a, _ = uninterrupted
    calibration = tmp_path / "cal"
    calibration.mkdir()
    (calibration / "calibration.json").write_text(json.dumps({"angle_deg": 28.0}))
    config = tmp_path / "calibrated.toml"
    config.write_text(TINY.read_text().replace(
        "[run]\n", f"[run]\nsettled = \"{a}\"\ncalibration = \"{calibration}\"\n"))
    out = tmp_path / "e"
    proc = run(cli, "simulate", str(config), "--out", str(out))
    assert proc.returncode == 0, proc.stderr
    assert "measured by regolith calibrate" in proc.stderr
    theta = math.radians(28.0)
    expected = math.sqrt(2 * math.sin(theta) / (1 + math.sin(theta)))
    summary = json.loads((out / "summary.json").read_text())
    assert summary["critical_spin"] == pytest.approx(expected, rel=1e-12)
    assert "friction_angle_deg = 28.0" in (out / "config.resolved.toml").read_text()
    both = tmp_path / "both.toml"
    both.write_text(config.read_text().replace("[run]\n", "[run]\nfriction_angle_deg = 30.0\n"))
    proc = run(cli, "simulate", str(both), "--out", str(tmp_path / "f"))
    assert proc.returncode == 2 and "not both" in proc.stderr


def test_reproduce_writes_a_report_against_the_theory(cli, tmp_path):
    """A short reproduce on the tiny lune: one settled bed, one case (B = 2), the report's theory
    column is the theory's first failure for B = 2 (the equator, Omega_c = sqrt(1 + B)), and a
    second call finds the case done and only rewrites the report."""
    out = tmp_path / "repro"
    args = ["reproduce", "--config", str(TINY), "--bonds", "2", "--duration", "20", "--out",
            str(out), "--quiet"]
    proc = run(cli, *args)
    assert proc.returncode == 0, proc.stderr
    report = (out / "report.md").read_text()
    row = [line for line in report.splitlines() if line.startswith("| B_2 |")]
    assert row, report
    assert f"0.0 deg, {math.sqrt(3.0):.3f}, fission" in row[0]
    assert "first failure at the equator" in row[0]  # the paper's finding for B >= 1
    assert (out / "figures" / "theory_vs_simulation.png").stat().st_size > 1000
    assert (out / "figures" / "B_2" / "speed_profile.png").is_file()
    summary = json.loads((out / "B_2" / "summary.json").read_text())
    assert summary["bond_number"] == pytest.approx(2.0, rel=1e-9)
    before = (out / "B_2" / "final_grains.csv").read_bytes()
    proc = run(cli, *args)
    assert proc.returncode == 0, proc.stderr
    assert (out / "B_2" / "final_grains.csv").read_bytes() == before


def test_reproduce_ensemble_of_holds_in_parallel(cli, tmp_path):
    """Two seeds of one hold case run as two child processes: each seed settles its own bed, the
    hold keeps the spin fixed (no spin-up), and the report's ensemble profile is the bin-by-bin
    mean of the two runs' own last profiles."""
    out = tmp_path / "ens"
    args = ["reproduce", "--config", str(TINY), "--bonds", "2", "--hold-spins", "1.05",
            "--seeds", "2", "--jobs", "2", "--duration", "4", "--out", str(out), "--quiet"]
    proc = run(cli, *args)
    assert proc.returncode == 0, proc.stderr
    runs = [out / "B_2_hold1.05", out / "B_2_hold1.05_seed2"]
    for d in [out / "settled", out / "settled_seed2", *runs]:
        assert (d / "summary.json").is_file(), d
    assert (out / "logs" / "B_2_hold1.05_seed2.log").is_file()
    assert "seed = 2" in (out / "settled_seed2" / "config.resolved.toml").read_text()
    assert ((out / "settled" / "settled_grains.csv").read_bytes()
            != (out / "settled_seed2" / "settled_grains.csv").read_bytes())
    resolved = (runs[1] / "config.resolved.toml").read_text()
    assert "spin_up = false" in resolved
    spins = [float(r["spin_over_critical"])
             for r in csv.DictReader(open(runs[1] / "speed_profile.csv"))]
    assert min(spins) == pytest.approx(1.05, rel=1e-9) == max(spins)

    def last_profile(d):
        rows = list(csv.DictReader(open(d / "speed_profile.csv")))
        last = max(int(r["step"]) for r in rows)
        return {float(r["latitude_lo_deg"]): float(r["mean_horizontal_speed_m_s"])
                for r in rows if int(r["step"]) == last and int(r["grains"]) > 0}

    a, b = (last_profile(d) for d in runs)
    rows = list(csv.DictReader(open(out / "ensemble_B_2_hold1.05_profile.csv")))
    last = max(int(r["profile"]) for r in rows)
    checked = 0
    for r in rows:
        lat = float(r["latitude_lo_deg"])
        if int(r["profile"]) == last and lat in a and lat in b:
            assert int(r["seeds"]) == 2
            # The ensemble CSV prints 6 significant digits: rel 1e-5 covers its rounding.
            assert float(r["mean_speed_m_s"]) == pytest.approx((a[lat] + b[lat]) / 2, rel=1e-5)
            checked += 1
    assert checked > 10
    report = (out / "report.md").read_text()
    assert any(line.startswith("| B_2_hold1.05 | 2 | 2 |") for line in report.splitlines()), report
    assert (out / "figures" / "B_2_hold1.05" / "ensemble_speed_profile.png").is_file()


def test_reproduce_refuses_a_bad_case_before_running_any(cli, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text(TINY.read_text().replace("count = 150", "count = 150\ndiameter_min = -0.01"))
    out = tmp_path / "r"
    proc = run(cli, "reproduce", "--config", str(bad), "--bonds", "2", "--seeds", "2", "--jobs",
               "2", "--out", str(out), "--quiet")
    assert proc.returncode == 2
    assert "diameter_min" in proc.stderr
    assert not (out / "settled").exists() and not (out / "logs").exists()


def test_spin_up_beyond_critical_finds_the_beds_own_failure_and_holds_there(cli, tmp_path,
                                                                           uninterrupted):
    """Past Omega_c in finer steps until the onset (sustained motion), then held: on the tiny
    body (g = 1.8e-7 m/s^2) the equator's grains creep off the mark only at a few Omega_c."""
    a, _ = uninterrupted
    config = tmp_path / "beyond.toml"
    run_keys = (f'settled = "{a}"\nspin_up = true\nspin_up_start = 0.9\nspin_up_end = 1.0\n'
                "spin_up_interval = 5.0\nspin_up_beyond_step = 0.5\n"
                "spin_up_beyond_interval = 40.0\nspin_up_beyond_end = 4.0\neuler = false\n"
                "stop_on_onset = true\nstop_on_rise = false\n")
    text = TINY.read_text().replace("[run]\n", "[run]\n" + run_keys)
    text = text.replace("spin = 0.9 ", "# spin = 0.9 ").replace("duration = 2.0", "duration = 300.0")
    text = text.replace("checkpoint_interval = 0.5", "checkpoint_interval = 50.0\nprofile_interval = 0.5")
    config.write_text(text)
    out = tmp_path / "beyond"
    proc = run(cli, "simulate", str(config), "--out", str(out), "--quiet")
    assert proc.returncode == 0, proc.stderr
    events = [json.loads(l) for l in (out / "events.jsonl").read_text().splitlines()]
    onset = [e for e in events if e["event"] == "failure_onset"]
    stopped = [e for e in events if e["event"] == "spin_up_stopped"]
    assert len(onset) == 1 and len(stopped) == 1
    assert stopped[0]["reason"] == "failure onset"
    # The onset came past Omega_c, on one of the fine levels (1.5, 2, 2.5, ... Omega_c).
    level = onset[0]["spin_over_critical"]
    assert level > 1.0 and abs(level * 2 - round(level * 2)) < 1e-6
    assert onset[0]["mean_displacement_m"] >= 0.1 * 0.025 * 0.999
    # Held from there on: the last energy row's spin is the onset's.
    last = list(csv.DictReader(open(out / "energy.csv")))[-1]
    assert float(last["spin_over_critical"]) == pytest.approx(stopped[0]["spin_over_critical"])
    assert json.loads((out / "summary.json").read_text())["failure"]["onset"] is not None


def test_reproduce_beyond_writes_the_fine_protocol_into_each_case(cli, tmp_path):
    out = tmp_path / "r"
    proc = run(cli, "reproduce", "--bonds", "0.7", "--beyond", "--beyond-step", "0.05",
               "--duration", "5", "--jobs", "2", "--out", str(out), "--quiet")
    assert proc.returncode == 0, proc.stderr
    case = (out / "cases" / "B_0.7.toml").read_text()
    assert "spin_up_beyond_step = 0.05" in case and "stop_on_onset = true" in case
    resolved = (out / "B_0.7" / "config.resolved.toml").read_text()
    # The fine phase keeps the case's own interval (cohesive: 10 s).
    assert "spin_up_beyond_interval = 10.0" in resolved
    for args, needle in ((["--scale", "paper", "--config", str(TINY)], "not both"),
                         (["--scale", "huge"], "--scale")):
        proc = run(cli, "reproduce", *args, "--out", str(tmp_path / "never"))
        assert proc.returncode == 2 and needle in proc.stderr, proc.stderr
        assert not (tmp_path / "never").exists()
