"""regolith.ensemble: seeds grouped by case, speed profiles averaged bin by bin, failure records
summed up, on hand-made run folders whose statistics are known exactly."""

import math

import pytest

from regolith import ensemble

HEADER = ("step,time_s,run_time_s,spin,spin_over_critical,latitude_lo_deg,latitude_hi_deg,grains,"
          "mean_horizontal_speed_m_s\n")


def write_run(path, profiles):
    """profiles: [(step, run_time, {lat_lo: (grains, speed)})]"""
    path.mkdir()
    lines = [HEADER]
    for step, t, bins in profiles:
        for lat in range(-90, 90, 3):
            grains, speed = bins.get(lat, (0, 0.0))
            lines.append(f"{step},{t},{t},1,1,{lat},{lat + 3},{grains},{speed}\n")
    (path / "speed_profile.csv").write_text("".join(lines))
    return path


def test_seed_groups_keep_case_order():
    names = ["B_0", "B_2", "B_0_seed2", "B_2_hold1.05", "B_2_seed2", "B_0_seed3"]
    assert ensemble.seed_groups(names) == [("B_0", ["B_0", "B_0_seed2", "B_0_seed3"]),
                                           ("B_2", ["B_2", "B_2_seed2"]),
                                           ("B_2_hold1.05", ["B_2_hold1.05"])]


def test_profiles_average_bin_by_bin_over_the_seeds_with_grains(tmp_path):
    runs = [write_run(tmp_path / "a", [(10, 0.0, {0: (3, 1e-6)}), (20, 5.0, {0: (3, 2e-5), 27: (2, 4e-5)})]),
            write_run(tmp_path / "b", [(11, 0.0, {0: (3, 3e-6)}), (21, 5.0, {0: (3, 4e-5)}),
                                       (31, 10.0, {0: (3, 1.0)})]),
            write_run(tmp_path / "c", [(12, 0.0, {0: (3, 5e-6)}), (22, 5.0, {0: (3, 6e-5), 27: (2, 8e-5)})])]
    stats = ensemble.profile_statistics(runs)
    assert len(stats) == 2  # the third profile exists in one run only
    time, lat, have, mean, std, lo, hi = stats[1]
    assert time == 5.0
    j0, j27 = list(lat).index(0), list(lat).index(27)
    assert have[j0] == 3 and mean[j0] == pytest.approx(4e-5) and std[j0] == pytest.approx(2e-5)
    assert lo[j0] == pytest.approx(2e-5) and hi[j0] == pytest.approx(6e-5)
    assert have[j27] == 2 and mean[j27] == pytest.approx(6e-5)
    assert std[j27] == pytest.approx(math.sqrt(2) * 2e-5)
    assert have[list(lat).index(30)] == 0 and math.isnan(mean[list(lat).index(30)])
    south, north = ensemble.mean_peaks(stats)
    assert math.isnan(south[0])  # no southern bin has grains
    assert north == (pytest.approx(28.5), pytest.approx(6e-5))
    out = tmp_path / "p.csv"
    ensemble.write_profile_csv(str(out), stats)
    rows = out.read_text().splitlines()
    assert rows[0] == ensemble.PROFILE_COLUMNS and len(rows) == 1 + 2 * 60


def test_summary_counts_modes_and_keeps_only_bins_intact_everywhere():
    def row(onset_lat, spin, mode, intact):
        onset = {"latitude_deg": onset_lat, "spin_over_critical": spin, "run_time_s": 100.0} \
            if onset_lat is not None else None
        return {"onset": onset, "first_lofted": None, "mode": mode, "intact_centres": intact,
                "wall_s": 10.0}
    s = ensemble.summarize([row(-27.0, 1.0, "landslide", [-79.5, 79.5, 76.5]),
                            row(31.0, 0.9, "landslide", [79.5, 76.5]),
                            row(None, 0.0, "none", [-79.5, 79.5])])
    assert s["seeds"] == 3 and s["with_onset"] == 2
    assert s["onset_abs_latitude_deg"][0] == pytest.approx(29.0)
    assert s["onset_abs_latitude_deg"][1] == pytest.approx(math.sqrt(8.0))
    assert s["onset_spin_over_critical"][0] == pytest.approx(0.95)
    assert s["modes"] == {"landslide": 2, "none": 1}
    assert s["intact_in_every_seed"] == [79.5]
    assert s["with_lofted"] == 0 and math.isnan(s["lofted_abs_latitude_deg"][0])
    assert s["wall_s"] == 30.0
