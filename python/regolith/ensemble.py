"""An ensemble of lune runs: the same case with several seeds (the paper averaged six).

`regolith reproduce --seeds N` names a case's runs CASE, CASE_seed2, ... CASE_seedN. This module
groups them, averages their speed profiles bin by bin (mean, standard deviation, min, max over
the seeds that have grains in the bin), and sums up their failure records: the onset's latitude,
spin and time as mean and standard deviation over the seeds that failed, the modes counted, and
the latitudes that stayed intact in every seed."""

import math
import os
import re

import numpy as np

from regolith import lune_figures

_SEED = re.compile(r"_seed\d+$")

PROFILE_COLUMNS = ("profile,run_time_s,latitude_lo_deg,latitude_hi_deg,seeds,"
                   "mean_speed_m_s,std_speed_m_s,min_speed_m_s,max_speed_m_s")


def seed_groups(names):
    """[(case, [run names])] in the order the cases first appear."""
    groups = {}
    for name in names:
        groups.setdefault(_SEED.sub("", name), []).append(name)
    return list(groups.items())


def _profiles(run_dir):
    """The run's speed profiles in time order: [(run_time_s, lat_lo, speed)], bins without grains
    as NaN."""
    rows = lune_figures._rows(os.path.join(run_dir, "speed_profile.csv"))
    by_step = {}
    for r in rows:
        by_step.setdefault(int(r["step"]), []).append(r)
    out = []
    for step in sorted(by_step):
        sel = sorted(by_step[step], key=lambda r: float(r["latitude_lo_deg"]))
        lat = np.array([float(r["latitude_lo_deg"]) for r in sel])
        speed = np.array([float(r["mean_horizontal_speed_m_s"]) if int(r["grains"]) > 0
                          else math.nan for r in sel])
        out.append((float(sel[0]["run_time_s"]), lat, speed))
    return out


def profile_statistics(run_dirs):
    """Per profile index common to every run (the k-th profile of each; the runs share their
    cadence): (mean run time, bin lower edges, seeds with grains, mean, std, min, max) over the
    runs. The standard deviation is the sample one (n - 1); NaN where fewer than two seeds have
    grains in the bin."""
    runs = [_profiles(d) for d in run_dirs]
    count = min(len(p) for p in runs)
    stats = []
    for k in range(count):
        lat = runs[0][k][1]
        for p in runs:
            if p[k][1].shape != lat.shape or np.any(p[k][1] != lat):
                raise ValueError("the runs' speed profiles have different latitude bins")
        speeds = np.vstack([p[k][2] for p in runs])
        have = np.sum(~np.isnan(speeds), axis=0)
        with np.errstate(invalid="ignore"):
            mean = np.where(have > 0, np.nansum(speeds, axis=0) / np.maximum(have, 1), math.nan)
            dev = np.where(have > 0, np.nansum((speeds - mean) ** 2, axis=0), math.nan)
            std = np.where(have > 1, np.sqrt(dev / np.maximum(have - 1, 1)), math.nan)
        filled = np.where(np.isnan(speeds), np.inf, speeds)
        lo = np.where(have > 0, filled.min(axis=0), math.nan)
        filled = np.where(np.isnan(speeds), -np.inf, speeds)
        hi = np.where(have > 0, filled.max(axis=0), math.nan)
        time = float(np.mean([p[k][0] for p in runs]))
        stats.append((time, lat, have, mean, std, lo, hi))
    return stats


def write_profile_csv(path, stats):
    lines = [PROFILE_COLUMNS]
    for k, (time, lat, have, mean, std, lo, hi) in enumerate(stats):
        for j in range(len(lat)):
            lines.append(f"{k},{time:.6g},{lat[j]:g},{lat[j] + 3:g},{have[j]},{mean[j]:.6g},"
                         f"{std[j]:.6g},{lo[j]:.6g},{hi[j]:.6g}")
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def mean_peaks(stats):
    """The fastest bin of the last mean profile in each hemisphere: [(lat centre, speed)] S, N."""
    _, lat, have, mean, *_ = stats[-1]
    centres = lat + 1.5
    peaks = []
    for hemisphere in (centres < 0, centres >= 0):
        sel = hemisphere & (have > 0)
        if not np.any(sel):
            peaks.append((math.nan, math.nan))
            continue
        j = np.flatnonzero(sel)[np.argmax(mean[sel])]
        peaks.append((float(centres[j]), float(mean[j])))
    return peaks


def _mean_std(values):
    if not values:
        return math.nan, math.nan
    mean = sum(values) / len(values)
    if len(values) < 2:
        return mean, math.nan
    return mean, math.sqrt(sum((v - mean) ** 2 for v in values) / (len(values) - 1))


def summarize(rows):
    """The failure records of one case's seeds (rows as regolith.reproduce.case_row makes them)."""
    onsets = [r["onset"] for r in rows if r["onset"]]
    lofted = [r["first_lofted"] for r in rows if r["first_lofted"]]
    modes = {}
    for r in rows:
        modes[r["mode"]] = modes.get(r["mode"], 0) + 1
    intact_all = set.intersection(*(set(r["intact_centres"]) for r in rows)) if rows else set()
    return {
        "seeds": len(rows),
        "with_onset": len(onsets),
        "onset_abs_latitude_deg": _mean_std([abs(o["latitude_deg"]) for o in onsets]),
        "onset_spin_over_critical": _mean_std([o["spin_over_critical"] for o in onsets]),
        "onset_time_s": _mean_std([o["run_time_s"] for o in onsets]),
        "with_lofted": len(lofted),
        "lofted_abs_latitude_deg": _mean_std([abs(o["latitude_deg"]) for o in lofted]),
        "modes": modes,
        "intact_in_every_seed": sorted(intact_all),
        "wall_s": sum(r["wall_s"] for r in rows),
    }


def profile_figure(stats, out_dir, name, save):
    """The mean speed profile with its spread over the seeds, at up to four times."""
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    picks = sorted(set(np.linspace(0, len(stats) - 1, min(4, len(stats))).round().astype(int)))
    for k in picks:
        time, lat, have, mean, std, lo, hi = stats[k]
        centres = lat + 1.5
        line, = ax.semilogy(centres, mean, marker=".", label=f"t = {time:.0f} s")
        ax.fill_between(centres, lo, hi, color=line.get_color(), alpha=0.15)
    ax.set_xlabel("latitude [deg]")
    ax.set_ylabel("mean horizontal speed [m/s]")
    ax.set_xlim(-90, 90)
    ax.grid(True, which="both", alpha=0.3)
    ax.set_title(f"{name}: mean over {int(max(stats[-1][2]))} seeds (band: min-max)")
    ax.legend(fontsize=7)
    return save(fig, out_dir, "ensemble_speed_profile")
