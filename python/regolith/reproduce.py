"""The report of `regolith reproduce`: `python -m regolith.reproduce OUT CASE...` reads each case's
run folder (OUT/CASE: summary.json, config.resolved.toml, speed_profile.csv), puts the measured
failure onset (latitude, spin, mode), the first lofted grain and the latitudes that stayed beside
the theory's first failure for the case's Bond number, draws each case's figures and a
theory-vs-simulation figure, and writes OUT/report.md."""

import json
import math
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import regolith  # noqa: E402
from regolith import ensemble, figures, lune_figures  # noqa: E402

PAPER = {
    "cohesionless": "speed peaks between 24 and 33 deg in both hemispheres (theory 27.5 deg); "
                    "grains beyond about 50 deg stay at omega_c",
    "small": "fails near 27.5 deg, by landslide, as the cohesionless case",
    "transition": "grains start to flow and are lofted at once: landslide turning into fission",
    "strong": "first failure at the equator (|latitude| < 10 deg); a high-latitude rind stays",
}


def regime(bond, friction_angle):
    if bond == 0.0:
        return "cohesionless"
    if bond < math.tan(math.pi / 4 - friction_angle / 2):
        return "small"
    if bond <= 1.0:
        return "transition"
    return "strong"


def resolved_config(run_dir):
    """The run's config.resolved.toml as a dict (tomllib: comments, quoting and tables as TOML
    says)."""
    with open(os.path.join(run_dir, "config.resolved.toml"), "rb") as f:
        return tomllib.load(f)


def intact_ranges(centres):
    """Contiguous 3-deg bins as (lo, hi) latitude ranges."""
    ranges = []
    for c in sorted(centres):
        if ranges and abs(c - 1.5 - ranges[-1][1]) < 1e-6:
            ranges[-1][1] = c + 1.5
        else:
            ranges.append([c - 1.5, c + 1.5])
    return ranges


def case_row(out_dir, name):
    run_dir = os.path.join(out_dir, name)
    summary = json.load(open(os.path.join(run_dir, "summary.json")))
    config = resolved_config(run_dir)
    bond = float(config["run"]["bond"])
    theta = math.radians(float(config["run"]["friction_angle_deg"]))
    theory = regolith.first_failure(bond, theta)
    failure = summary.get("failure") or {}
    stage = [s for s in summary["stages"] if s["stage"] == "run"]
    return {
        "peaks": speed_peaks(run_dir),
        "name": name,
        "bond": bond,
        "theta": theta,
        "regime": regime(bond, theta),
        "theory": theory,
        "onset": failure.get("onset"),
        "first_lofted": failure.get("first_lofted"),
        "mode": failure.get("mode", "none"),
        "lofted": failure.get("lofted", 0),
        "intact": intact_ranges(failure.get("intact_bin_centres_deg", [])),
        "intact_centres": [round(c, 6) for c in failure.get("intact_bin_centres_deg", [])],
        "wall_s": stage[0]["wall_s"] if stage else float("nan"),
        "simulated_s": stage[0]["simulated_s"] if stage else float("nan"),
        "grains": summary["grains"],
        "lost": summary["grains_lost"],
        "critical_spin": summary["critical_spin"],
    }


def speed_peaks(run_dir):
    """The fastest 3-deg bin in each hemisphere in the run's last speed profile:
    (latitude_deg, speed) south, then north (the paper's 'speed peaks')."""
    rows = lune_figures._rows(os.path.join(run_dir, "speed_profile.csv"))
    if not rows:
        return None
    last = max(float(r["run_time_s"]) for r in rows)
    sel = [r for r in rows if float(r["run_time_s"]) == last and int(r["grains"]) > 0]
    peaks = []
    for hemisphere in (lambda lat: lat < 0, lambda lat: lat >= 0):
        bins = [r for r in sel if hemisphere(float(r["latitude_lo_deg"]) + 1.5)]
        best = max(bins, key=lambda r: float(r["mean_horizontal_speed_m_s"]))
        peaks.append((float(best["latitude_lo_deg"]) + 1.5, float(best["mean_horizontal_speed_m_s"])))
    return peaks


def verdict(row):
    """What the measurement says against the theory, plainly."""
    onset = row["onset"]
    theory = row["theory"]
    if not onset:
        return ("no onset within the run: no bin's grains moved a tenth of a diameter on "
                "average and kept moving")
    lat = abs(onset["latitude_deg"])
    lo, hi = math.degrees(theory["latitude_lo"]), math.degrees(theory["latitude_hi"])
    band = 6.0  # two bins: the onset bin is 3 deg wide and noisy at this scale
    agrees = lo - band <= lat <= hi + band
    words = "agrees with" if agrees else "differs from"
    return (f"onset at {onset['latitude_deg']:.1f} deg {words} the theory's {lo:.1f}"
            + (f"-{hi:.1f}" if hi > lo else "") + " deg")


def theory_vs_simulation(rows, out_dir, summaries=None):
    theta = rows[0]["theta"]
    bonds = np.logspace(-4, 1, 400)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.semilogx(bonds, np.degrees(regolith.first_failure_latitude(bonds, theta)), color="black",
                label="theory: first-failure latitude")
    for row in rows:
        b = max(row["bond"], 1e-4)  # B = 0 drawn at the left edge
        if row["onset"]:
            ax.plot(b, abs(row["onset"]["latitude_deg"]), "o", color="#d7191c")
        if row["first_lofted"]:
            ax.plot(b, abs(row["first_lofted"]["latitude_deg"]), "^", color="#2c7bb6")
    for summary in (summaries or {}).values():
        mean, sd = summary["onset_abs_latitude_deg"]
        if summary["with_onset"]:
            ax.errorbar(max(summary["bond"], 1e-4), mean, yerr=0.0 if math.isnan(sd) else sd,
                        fmt="s", color="black", mfc="none", capsize=3)
    if summaries:
        ax.plot([], [], "s", color="black", mfc="none",
                label="ensemble: mean onset |latitude| +- sd")
    ax.plot([], [], "o", color="#d7191c", label="simulation: onset |latitude|")
    ax.plot([], [], "^", color="#2c7bb6", label="simulation: first lofted |latitude|")
    ax.set_xlabel("Bond number B (B = 0 at 1e-4)")
    ax.set_ylabel("latitude [deg]")
    ax.set_ylim(0, 90)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    return figures._save(fig, out_dir, "theory_vs_simulation")


def _pm(pair, digits):
    mean, sd = pair
    if math.isnan(mean):
        return "-"
    return f"{mean:.{digits}f}" + ("" if math.isnan(sd) else f" +- {sd:.{digits}f}")


def ensembles(out_dir, rows, fig_dir):
    """Each case run with several seeds: its mean profile (CSV, figure) and failure summary."""
    by_name = {r["name"]: r for r in rows}
    summaries, made = {}, []
    for case, names in ensemble.seed_groups([r["name"] for r in rows]):
        if len(names) < 2:
            continue
        stats = ensemble.profile_statistics([os.path.join(out_dir, n) for n in names])
        ensemble.write_profile_csv(os.path.join(out_dir, f"ensemble_{case}_profile.csv"), stats)
        os.makedirs(os.path.join(fig_dir, case), exist_ok=True)
        made += ensemble.profile_figure(stats, os.path.join(fig_dir, case), case, figures._save)
        summary = ensemble.summarize([by_name[n] for n in names])
        first = by_name[names[0]]
        summary.update(case=case, runs=names, bond=first["bond"], theory=first["theory"],
                       regime=first["regime"], mean_profile_peaks=ensemble.mean_peaks(stats))
        summaries[case] = summary
    return summaries, made


def ensemble_lines(summaries):
    lines = ["## Ensembles: mean and spread over the seeds", "",
             "Each seed settles its own bed (its own grain sizes and settling velocities) and runs "
             "the case; mean +- sample standard deviation over the seeds in which it happened "
             "(how many in brackets). The mean speed profile, with min-max over the seeds, is "
             "`ensemble_CASE_profile.csv` and `figures/CASE/ensemble_speed_profile`.", "",
             "| case | B | seeds | theory: first failure | onset \\|latitude\\| [deg] | "
             "onset spin [Omega_c] | onset time [s] | modes | first lofted \\|latitude\\| [deg] | "
             "peaks of the mean profile (S, N) | intact in every seed | wall, all seeds |",
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for case, s in summaries.items():
        t = s["theory"]
        lo, hi = math.degrees(t["latitude_lo"]), math.degrees(t["latitude_hi"])
        theory = f"{lo:.1f}" + (f"-{hi:.1f}" if hi > lo else "") + f" deg, {t['mode']}"
        n = s["seeds"]
        modes = ", ".join(f"{m} {c}" for m, c in sorted(s["modes"].items()))
        peaks = ", ".join(f"{lat:.1f} deg ({v:.2g} m/s)" for lat, v in s["mean_profile_peaks"])
        intact = ", ".join(f"{a:.0f}..{b:.0f}" for a, b in
                           intact_ranges(s["intact_in_every_seed"])) or "none"
        lines.append(
            f"| {case} | {s['bond']:g} | {n} | {theory} | "
            f"{_pm(s['onset_abs_latitude_deg'], 1)} ({s['with_onset']}/{n}) | "
            f"{_pm(s['onset_spin_over_critical'], 2)} | {_pm(s['onset_time_s'], 0)} | {modes} | "
            f"{_pm(s['lofted_abs_latitude_deg'], 1)} ({s['with_lofted']}/{n}) | {peaks} | "
            f"{intact} | {s['wall_s']:.0f} s |")
    return lines + [""]


def report(out_dir, names):
    rows = [case_row(out_dir, n) for n in names]
    fig_dir = os.path.join(out_dir, "figures")
    os.makedirs(fig_dir, exist_ok=True)
    summaries, made = ensembles(out_dir, rows, fig_dir)
    made += theory_vs_simulation(rows, fig_dir, summaries)
    for row in rows:
        made += lune_figures.make_all(os.path.join(out_dir, row["name"]),
                                      os.path.join(fig_dir, row["name"]), figures._save)
    lines = ["# regolith reproduce: the paper's regimes against the theory", ""]
    first = rows[0]
    lines += [f"Scale: {first['grains']} grains, each run {first['simulated_s']:.0f} s simulated "
              "after its seed's settled bed (settled/, settled_seedK/). The paper's scale: "
              "`regolith reproduce --config examples/lune/paper_lune.toml --out DIR` (5000 grains; "
              "about 6.4 s of wall clock per simulated second on one core here).", "",
              "| case | B | theory: first failure (latitude, Omega_c, mode) | onset: latitude, spin | "
              "mode | speed peaks at the end (S, N) | first lofted | intact latitudes | "
              "against the theory | the paper found | wall |",
              "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"]
    for row in rows:
        t = row["theory"]
        lo, hi = math.degrees(t["latitude_lo"]), math.degrees(t["latitude_hi"])
        theory = (f"{lo:.1f}" + (f"-{hi:.1f}" if hi > lo else "") +
                  f" deg, {t['spin']:.3f}, {t['mode']}")
        onset = row["onset"]
        onset_text = (f"{onset['latitude_deg']:.1f} deg, {onset['spin_over_critical']:.2f} Omega_c "
                      f"at t = {onset['run_time_s']:.0f} s" if onset else "none")
        lofted = row["first_lofted"]
        lofted_text = (f"{lofted['latitude_deg']:.1f} deg at {lofted['spin_over_critical']:.2f} "
                       f"Omega_c ({row['lofted']} in all)" if lofted else "none")
        intact = ", ".join(f"{a:.0f}..{b:.0f}" for a, b in row["intact"]) or "none"
        peaks = row["peaks"]
        peaks_text = ", ".join(f"{lat:.1f} deg ({v:.2g} m/s)" for lat, v in peaks) if peaks else "-"
        lines.append(f"| {row['name']} | {row['bond']:g} | {theory} | {onset_text} | {row['mode']} | "
                     f"{peaks_text} | {lofted_text} | {intact} | {verdict(row)} | {PAPER[row['regime']]} | "
                     f"{row['wall_s']:.0f} s |")
    lines += ["", "Onset: the first 3-deg bin whose free grains have moved on average a tenth of "
              "a mean diameter from their start and kept moving over three speed profiles "
              "(sustained motion, docs/lune.md). Mode: fission when a grain was lofted by one profile "
              "interval after the onset, landslide otherwise. Intact: bins where no free grain moved "
              "a tenth of a diameter. At this reduced scale a bin holds a few grains, so single "
              "bins are noisy; where the simulation and the theory disagree this table says so "
              "rather than tuning it away.", ""]
    if summaries:
        lines += ensemble_lines(summaries)
        path = os.path.join(out_dir, "ensemble.json")
        with open(path + ".partial", "w") as f:
            json.dump(summaries, f, indent=1, allow_nan=True)
        os.replace(path + ".partial", path)
    lines += ["## Why they can differ", "",
              "- The theory's theta is the aggregate's friction angle; Omega_c above uses "
              f"{math.degrees(first['theta']):.1f} deg. `regolith calibrate` measures the grains' "
              "own (34.5 +- 2.0 deg over six heaps for the shipped contact law, mu 0.5 and mu_r 1, "
              "tuned to it as the paper tuned its rolling resistance): a weaker bed "
              "fails below this Omega_c and, without cohesion, nearer 45 - theta/2 deg.",
              "- Failure without cohesion is a creep: at Omega_c the theory's margin is zero, and a "
              "little above it the excess force is a fraction of a gravity of ~3e-7 m/s^2 (the reduced body), so the "
              "failing bins speed up by a few nm/s each second; a few hundred seconds move a "
              "grain a fraction of the 5 %-of-a-diameter onset threshold. The paper held its "
              "runs up to 30000 s: `--hold-spins 1.05 1.1 --duration 30000`.",
              "- A thin continuum layer in the theory; here a few grains deep, with a rough fixed "
              "floor, so the first bin to move can be a single grain.",
              "- The mapped box: the centrifugal force is exact only at r = R1, the lune's walls "
              "are frictionless, and the spin rises the paper's way, far faster than YORP.",
              "", "## Figures", "",
              "![theory vs simulation](figures/theory_vs_simulation.png)", ""]
    for row in rows:
        lines += [f"### {row['name']}", "",
                  f"![speed profile](figures/{row['name']}/speed_profile.png)",
                  f"![views](figures/{row['name']}/lune_views.png)",
                  f"![spin](figures/{row['name']}/spin_history.png)", ""]
    path = os.path.join(out_dir, "report.md")
    tmp = path + ".partial"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)
    return path, made


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) < 2:
        print("usage: python -m regolith.reproduce OUT CASE...", file=sys.stderr)
        return 2
    try:
        path, _ = report(argv[0], argv[1:])
    except (OSError, KeyError, ValueError) as error:
        print(f"regolith reproduce: error: {error}", file=sys.stderr)
        return 2
    print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
