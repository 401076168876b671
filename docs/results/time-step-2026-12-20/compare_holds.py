"""The paper lune held 100 s at 1.2 Omega_c (B = 0, from the same settled bed) at several time
steps (run.steps_per_contact N): each hold's outcomes against the finest (N = 100), and the
spread that a 1 % change of the step alone makes (N = 50 against 50.5: the bed is chaotic, so
two steps never give the same trajectory; a difference below that spread is no difference).

    /usr/bin/python3 compare_holds.py DIR   (DIR holds the run folders nN, e.g. n25 ... n100)
"""

import csv
import json
import math
import pathlib
import sys


def outcome(run):
    rows = list(csv.DictReader(open(run / "energy.csv")))
    start, end = rows[0], rows[-1]
    f = lambda r, k: float(r[k])
    ke = f(end, "kinetic_translational_j") + f(end, "kinetic_rotational_j")
    dissipated = sum(f(end, k) - f(start, k) for k in (
        "dissipated_normal_damping_j", "dissipated_tangential_damping_j", "dissipated_sliding_j",
        "dissipated_rolling_j", "dissipated_wall_damping_j"))
    released = -(f(end, "field_potential_j") - f(start, "field_potential_j"))
    drift = f(end, "total_j") - f(start, "total_j")
    speeds = {}
    for r in csv.DictReader(open(run / "speed_profile.csv")):
        t = float(r["run_time_s"])
        if t >= 49.0 and int(r["grains"]) > 0:
            lat = 0.5 * (float(r["latitude_lo_deg"]) + float(r["latitude_hi_deg"]))
            speeds.setdefault(lat, []).append(float(r["mean_horizontal_speed_m_s"]))
    profile = {lat: sum(v) / len(v) for lat, v in speeds.items()}
    summary = json.loads((run / "summary.json").read_text())
    stage = [s for s in summary["stages"] if s["stage"] == "run"][0]
    return {"ke": ke, "dissipated": dissipated, "released": released, "drift": drift,
            "profile": profile, "dt": stage["time_step_s"], "steps": stage["steps"],
            "wall": stage["wall_s"]}


def profile_difference(a, b):
    """Median over the bins of |log10(a / b)|: how many decades the mean speeds differ."""
    d = sorted(abs(math.log10(a[k] / b[k])) for k in b if k in a and a[k] > 0 and b[k] > 0)
    return d[len(d) // 2]


def main():
    root = pathlib.Path(sys.argv[1])
    runs = {}
    for p in sorted(root.glob("n*")):
        if p.is_dir() and (p / "summary.json").exists():
            runs[float(p.name[1:])] = outcome(p)
    finest = runs[max(runs)]
    print("| N | dt [s] | steps | wall [s] | kinetic at 100 s [J] | dissipated [J] | ledger drift / dissipated "
          "| vs N = %g: kinetic | dissipated | speed profile (median decades) |" % max(runs))
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for n in sorted(runs):
        o = runs[n]
        print(f"| {n:g} | {o['dt']:.4g} | {o['steps']} | {o['wall']:.0f} | {o['ke']:.4g} | "
              f"{o['dissipated']:.4g} | {o['drift'] / o['dissipated']:.2e} | "
              f"{100 * (o['ke'] / finest['ke'] - 1):+.1f} % | "
              f"{100 * (o['dissipated'] / finest['dissipated'] - 1):+.1f} % | "
              f"{profile_difference(o['profile'], finest['profile']):.3f} |")
    if 50.0 in runs and 50.5 in runs:
        a, b = runs[50.0], runs[50.5]
        print(f"\nchaos alone (N = 50 against 50.5): kinetic {100 * (b['ke'] / a['ke'] - 1):+.1f} %, "
              f"dissipated {100 * (b['dissipated'] / a['dissipated'] - 1):+.1f} %, speed profile "
              f"{profile_difference(b['profile'], a['profile']):.3f} decades")


if __name__ == "__main__":
    main()
