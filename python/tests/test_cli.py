"""The command line's contract: field names, formats, exit codes, messages, atomic output."""

import csv
import io
import json
import math
import os
import subprocess

import pytest


def run(cli, *args, check=True):
    proc = subprocess.run([cli, *args], capture_output=True, text=True)
    if check and proc.returncode != 0:
        raise AssertionError(f"{args} exited {proc.returncode}: {proc.stderr}")
    return proc


def run_json(cli, *args):
    return json.loads(run(cli, *args, "--format", "json").stdout)


def test_failure_spin_rows(cli):
    rows = run_json(cli, "theory", "failure-spin", "--bond", "0", "--latitudes", "0:90:30")
    assert [r["latitude_deg"] for r in rows] == [0, 30, 60, 90]
    assert set(rows[0]) == {"latitude_deg", "spin", "mode"}
    assert rows[-1]["spin"] is None and rows[-1]["mode"] == "none"  # the pole never fails
    theta = math.radians(35)
    lat = math.radians(30)
    assert rows[1]["spin"] == pytest.approx(
        math.sqrt(math.sin(theta) / (math.cos(lat) * math.sin(lat + theta))), rel=1e-12)


def test_first_failure_fields(cli):
    out = run_json(cli, "theory", "first-failure", "--bond", "1")
    assert list(out) == ["bond", "friction_angle_deg", "latitude_deg", "latitude_band_deg", "spin",
                         "mode"]
    assert out["latitude_band_deg"] == pytest.approx([0.0, 45.0])
    assert out["spin"] == pytest.approx(math.sqrt(2))


def test_failed_region_intervals(cli):
    rows = run_json(cli, "theory", "failed-region", "--bond", "0.2", "--spin", "1.2")
    assert [r["mode"] for r in rows] == ["landslide", "fission", "landslide"]
    assert rows[1]["latitude_lo_deg"] == pytest.approx(-rows[1]["latitude_hi_deg"])
    assert rows[1]["latitude_hi_deg"] == pytest.approx(math.degrees(math.atan(0.2)))
    empty = run(cli, "theory", "failed-region", "--bond", "0.2", "--spin", "0.5").stdout
    assert "nothing has failed" in empty


def test_orbit_fields(cli):
    out = run_json(cli, "theory", "orbit", "--latitude", "30", "--spin", "1.5")
    assert list(out) == ["e", "a_over_r", "energy_over_mu_r", "apoapsis_over_r", "inclination_deg",
                         "argument_of_periapsis_deg", "bound"]
    x = (1.5 * math.cos(math.radians(30))) ** 2
    assert out["e"] == pytest.approx(x - 1)
    assert out["argument_of_periapsis_deg"] == pytest.approx(90)
    south = run_json(cli, "theory", "orbit", "--latitude", "-30", "--spin", "1.5")
    assert south["argument_of_periapsis_deg"] == pytest.approx(-90)


def test_escape_latitude(cli):
    assert run_json(cli, "theory", "escape-latitude", "--bond", "3")["latitude_deg"] == \
        pytest.approx(54.7356103, abs=1e-6)
    assert run_json(cli, "theory", "escape-latitude", "--bond", "0.5")["latitude_deg"] is None


def test_bond_both_ways_agree(cli):
    from_tensile = run_json(cli, "theory", "bond", "--tensile-strength", "25", "--density", "3200",
                            "--grain-size", "0.025", "--body-radius", "1.7")
    from_cohesion = run_json(cli, "theory", "bond", "--cohesion", str(from_tensile["cohesion_pa"]),
                             "--density", "3200", "--grain-size", "0.025", "--body-radius", "1.7")
    assert from_cohesion["bond"] == pytest.approx(from_tensile["bond"], rel=1e-9)
    assert from_cohesion["contact_tensile_strength_pa"] == pytest.approx(25, rel=1e-9)
    paper = run_json(cli, "theory", "bond", "--cohesion", "3", "--density", "3200",
                     "--grain-size", "1", "--body-radius", "1", "--paper-approximation")
    assert paper["gravity"] == "paper-approximation"
    assert 1050 < paper["bond"] < 1150


def test_csv_and_table_formats(cli):
    text = run(cli, "theory", "failure-spin", "--bond", "2", "--latitudes", "0,45",
               "--format", "csv").stdout
    rows = list(csv.DictReader(io.StringIO(text)))
    assert [r["mode"] for r in rows] == ["fission", "fission"]
    assert float(rows[0]["spin"]) == pytest.approx(math.sqrt(3), rel=1e-10)
    table = run(cli, "theory", "first-failure", "--bond", "0").stdout
    assert "latitude_deg" in table and "27.5" in table


def test_survey_json_and_counts(cli, tmp_path):
    catalog = tmp_path / "cat.csv"
    catalog.write_text(
        "number,name,desig,diam_km,period_h,period_flag,U,survey\n"
        "1,Slow,,1.0,10.0,,3,\n"
        "2,Fast,,0.02,0.01,,3,\n"
        "3,Limit,,1.0,1.0,>,3,\n")
    out = run_json(cli, "theory", "survey", "--catalog", str(catalog), "--grain-size", "0.01",
                   "--cohesion", "3", "--density", "3200")
    assert out["summary"]["rows"] == 3
    assert out["summary"]["assessed"] == 2
    assert out["summary"]["skipped_period_limit"] == 1
    slow, fast = out["asteroids"]
    assert slow["prediction"] == "intact" and slow["failed_latitudes_deg"] == []
    assert fast["prediction"] == "escape" and fast["equatorial_ejecta_escape"] is True
    assert 0 < fast["retained_cap_latitude_deg"] < 90


@pytest.mark.parametrize("args, needle", [
    (["theory", "first-failure", "--bond", "0.1", "--friction-angle", "95"], "--friction-angle = 95"),
    (["theory", "first-failure", "--bond", "-1"], "--bond = -1"),
    (["theory", "failure-spin", "--bond", "0", "--latitudes", "0:100:10"], "--latitudes = 100"),
    (["theory", "orbit", "--latitude", "30", "--spin", "0.5"], "pressed to the surface"),
    (["theory", "spin", "--period", "0", "--density", "2000"], "--period = 0"),
    (["theory", "bond", "--cohesion", "3", "--density", "3200", "--grain-size", "-1",
      "--body-radius", "10"], "--grain-size = -1"),
    (["theory", "first-failure", "--bond", "1", "--bnd", "2"], "--bnd"),
    (["theory", "survey", "--grain-size", "0.01", "--cohesion", "3", "--density", "3200",
      "--min-quality", "5"], "--min-quality = '5'"),
])
def test_bad_input_exits_2_with_one_clear_line(cli, args, needle):
    proc = run(cli, *args, check=False)
    assert proc.returncode == 2
    assert needle in proc.stderr
    assert proc.stdout == ""


def test_malformed_catalog_row_is_named(cli, tmp_path):
    catalog = tmp_path / "bad.csv"
    catalog.write_text("name,diam_km,period_h,U\nA,1.0,2.0,3\nB,1.0,abc,3\n")
    proc = run(cli, "theory", "survey", "--catalog", str(catalog), "--grain-size", "0.01",
               "--cohesion", "3", "--density", "3200", check=False)
    assert proc.returncode == 2
    assert f"{catalog}:3" in proc.stderr and "period_h = 'abc'" in proc.stderr


def test_output_file_is_written_whole_or_not_at_all(cli, tmp_path):
    target = tmp_path / "region.json"
    run(cli, "theory", "failed-region", "--bond", "0", "--spin", "1", "--format", "json",
        "--output", str(target))
    good = target.read_text()
    assert json.loads(good)[0]["mode"] == "landslide"
    proc = run(cli, "theory", "failed-region", "--bond", "-3", "--spin", "1", "--format", "json",
               "--output", str(target), check=False)
    assert proc.returncode == 2
    assert target.read_text() == good  # the earlier good output survives
    assert sorted(os.listdir(tmp_path)) == ["region.json"]  # no temporary left behind
