"""Figures of a lune run folder (`regolith simulate` output), as PNG and PDF:

  speed_profile  mean horizontal speed vs latitude (3-deg bins) at several times of the run (the
                 paper's panel a)
  lune_views     the final grains seen from above and from the side, the uppermost layer, the
                 fixed floor and the rest coloured apart (the paper's panels b-d)
  spin_history   the spin (in Omega_c) over the run, with the failure onset and the first lofted
                 grain marked
"""

import csv
import json
import os
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

TAG_STYLE = {0: ("#9e9e9e", "bulk"), 1: ("#e66101", "fixed floor"), 2: ("#2c7bb6", "uppermost layer")}


class RunError(ValueError):
    """The folder is not a finished lune run, or one of its files is unreadable."""


def _rows(path):
    try:
        with open(path, newline="") as f:
            return list(csv.DictReader(f))
    except OSError as error:
        raise RunError(f"{path}: {error.strerror}") from None


def _resolved_core_radius(run_dir):
    path = os.path.join(run_dir, "config.resolved.toml")
    try:
        with open(path, "rb") as f:
            config = tomllib.load(f)
    except OSError as error:
        raise RunError(f"{path}: {error.strerror} (not a lune run folder?)") from None
    except tomllib.TOMLDecodeError as error:
        raise RunError(f"{path}: not TOML ({error})") from None
    try:
        return float(config["body"]["core_radius"])
    except (KeyError, TypeError, ValueError):
        raise RunError(f"{path}: no body.core_radius") from None


def speed_profile(run_dir, out_dir, save, curves=6):
    rows = _rows(os.path.join(run_dir, "speed_profile.csv"))
    if not rows:
        raise RunError(f"{run_dir}/speed_profile.csv has no profiles (did the run reach its run stage?)")
    times = sorted({float(r["run_time_s"]) for r in rows})
    picked = [times[int(round(k))] for k in np.linspace(0, len(times) - 1, min(curves, len(times)))]
    fig, ax = plt.subplots(figsize=(7, 4))
    colours = plt.cm.viridis(np.linspace(0, 0.9, len(picked)))
    for t, colour in zip(picked, colours):
        sel = [r for r in rows if float(r["run_time_s"]) == t and int(r["grains"]) > 0]
        lat = [0.5 * (float(r["latitude_lo_deg"]) + float(r["latitude_hi_deg"])) for r in sel]
        speed = [max(float(r["mean_horizontal_speed_m_s"]), 1e-12) for r in sel]
        spin = float(sel[0]["spin_over_critical"]) if sel else float("nan")
        ax.semilogy(lat, speed, "o-", ms=3, color=colour, label=f"t = {t:.4g} s ({spin:.2f} $\\Omega_c$)")
    ax.set_xlabel("latitude [deg]")
    ax.set_ylabel("mean horizontal speed [m/s]")
    ax.set_xlim(-90, 90)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    ax.set_title("speed profile (60 bins of 3 deg)")
    return save(fig, out_dir, "speed_profile")


def lune_views(run_dir, out_dir, save):
    grains = _rows(os.path.join(run_dir, "final_grains.csv"))
    if not grains:
        raise RunError(f"{run_dir}/final_grains.csv has no grains")
    core_radius = _resolved_core_radius(run_dir)
    x = np.array([float(g["x_m"]) for g in grains])
    y = np.array([float(g["y_m"]) for g in grains])
    z = np.array([float(g["z_m"]) for g in grains])
    tag = np.array([int(g["tag"]) for g in grains])
    lat = np.degrees(x / core_radius)
    fig, (top, side) = plt.subplots(2, 1, figsize=(10, 5), sharex=True)
    for value, (colour, label) in TAG_STYLE.items():
        sel = tag == value
        top.scatter(lat[sel], y[sel], s=2, color=colour, label=label)
        side.scatter(lat[sel], z[sel], s=2, color=colour, label=label)
    top.set_ylabel("y (across) [m]")
    side.set_ylabel("z (height) [m]")
    side.set_xlabel("latitude [deg]")
    top.set_title("final state, seen from above (top) and from the side (bottom)")
    top.legend(fontsize=7, markerscale=4, loc="upper right")
    return save(fig, out_dir, "lune_views")


def spin_history(run_dir, out_dir, save):
    rows = [r for r in _rows(os.path.join(run_dir, "energy.csv")) if r["stage"] == "run"]
    if not rows:
        raise RunError(f"{run_dir}/energy.csv has no run-stage rows")
    t0 = float(rows[0]["time_s"])
    t = [float(r["time_s"]) - t0 for r in rows]
    spin = [float(r["spin_over_critical"]) for r in rows]
    fig, ax = plt.subplots(figsize=(7, 3.5))
    ax.plot(t, spin, color="black", label="spin")
    try:
        failure = json.load(open(os.path.join(run_dir, "summary.json"))).get("failure") or {}
    except (OSError, ValueError):
        failure = {}
    onset, lofted = failure.get("onset"), failure.get("first_lofted")
    if onset:
        ax.axvline(onset["run_time_s"], color="#d7191c", ls="--",
                   label=f"onset at {onset['latitude_deg']:.1f} deg")
    if lofted:
        ax.axvline(lofted["run_time_s"], color="#2c7bb6", ls=":",
                   label=f"first lofted at {lofted['latitude_deg']:.1f} deg")
    ax.set_xlabel("time since the run started [s]")
    ax.set_ylabel(r"spin [$\Omega_c$]")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7)
    return save(fig, out_dir, "spin_history")


def make_all(run_dir, out_dir, save):
    os.makedirs(out_dir, exist_ok=True)
    return speed_profile(run_dir, out_dir, save) + lune_views(run_dir, out_dir, save) + \
        spin_history(run_dir, out_dir, save)
