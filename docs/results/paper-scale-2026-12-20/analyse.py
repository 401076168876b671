"""Numbers for paper-scale-2026-12-20.md from a lune run folder: the spin history, the failure
events, and the per-bin mean horizontal speeds at given spins (north and south peaks).

    /usr/bin/python3 analyse.py [--onset] RUN_DIR [RUN_DIR ...]

--onset also applies the sustained-motion onset criterion to the run's snapshots (for runs made
before the driver had it).
"""

import csv
import json
import sys
from collections import defaultdict


def profiles(run):
    by_time = defaultdict(dict)
    spin = {}
    for row in csv.DictReader(open(f"{run}/speed_profile.csv")):
        t = float(row["run_time_s"])
        lat = 0.5 * (float(row["latitude_lo_deg"]) + float(row["latitude_hi_deg"]))
        by_time[t][lat] = (float(row["mean_horizontal_speed_m_s"]), int(row["grains"]))
        spin[t] = float(row["spin_over_critical"])
    return by_time, spin


def describe(run):
    print(f"== {run}")
    events = [json.loads(l) for l in open(f"{run}/events.jsonl")]
    for e in events:
        if e["event"] in ("failure_onset", "spin_up_stopped", "stage_start", "diverged"):
            keep = {k: e[k] for k in ("event", "time_s", "spin_over_critical", "latitude_deg",
                                      "speed_m_s", "mean_displacement_m", "reason")
                    if k in e}
            print("  ", keep)
    lofted = [e for e in events if e["event"] == "grains_lofted"]
    if lofted:
        print(f"   first lofted at t = {lofted[0]['time_s']:.1f} s; lofting events {len(lofted)}")
    by_time, spin = profiles(run)
    times = sorted(by_time)
    seen = set()
    for t in times:
        level = round(spin[t], 2)
        # The last profile of each spin level, and every 500 s of the hold.
        key = (level, int(t // 500) if level == round(spin[times[-1]], 2) else 0)
        later = [u for u in times if u > t and (round(spin[u], 2), int(u // 500) if round(spin[u], 2) == round(spin[times[-1]], 2) else 0) == key]
        if later or key in seen:
            continue
        seen.add(key)
        bins = by_time[t]
        north = max((lat for lat in bins if lat > 0), key=lambda lat: bins[lat][0])
        south = max((lat for lat in bins if lat < 0), key=lambda lat: bins[lat][0])
        moving = [lat for lat in bins if bins[lat][0] > 1e-6]
        caps = [lat for lat in bins if bins[lat][1] > 0 and bins[lat][0] < 1e-8]
        print(f"   t = {t:7.0f} s, {level:.2f} Omega_c: peaks {north:+.1f} deg "
              f"({bins[north][0]:.2g} m/s), {south:+.1f} deg ({bins[south][0]:.2g} m/s); "
              f"{len(moving)} bins > 1e-6 m/s (|lat| {min(map(abs, moving), default=0):.1f}.."
              f"{max(map(abs, moving), default=0):.1f}); below 1e-8 m/s: "
              f"{', '.join(f'{lat:+.1f}' for lat in sorted(caps)) or 'none'}")
    try:
        summary = json.load(open(f"{run}/summary.json"))
        f = summary["failure"]
        print(f"   summary: mode {f['mode']}, lofted {f['lofted']} (escaping "
              f"{f['lofted_escaping']}), lost {summary['grains_lost']}, intact bins "
              f"{f['intact_bin_centres_deg']}")
        print(f"   wall {summary['wall_s']:.0f} s for {summary['simulated_s']:.0f} s simulated")
    except FileNotFoundError:
        print("   (not finished: no summary.json)")




def read_vtp(path):
    """Points, ids, fixed flags and latitudes of a snapshot (the ASCII .vtp the runs write)."""
    arrays, name, values = {}, None, []
    for line in open(path):
        line = line.strip()
        if line.startswith("<DataArray"):
            name = line.split('Name="')[1].split('"')[0] if 'Name="' in line else "points"
            values = []
        elif line.startswith("</DataArray"):
            arrays[name] = values
            name = None
        elif name is not None:
            values.append([float(v) for v in line.split()])
    return arrays


def sustained_onset(run, mark=0.1, intervals=3, rise=0.001, diameter=0.025):
    """The onset by the sustained-motion criterion (src/lune/onset_criterion.hpp), from the
    snapshots (every 10 s) of a run made before the criterion existed."""
    import math
    import xml.etree.ElementTree as ET
    series = [(float(d.get("timestep")), d.get("file"))
              for d in ET.parse(f"{run}/grains.pvd").getroot().iter("DataSet")]
    events = [json.loads(l) for l in open(f"{run}/events.jsonl")]
    run_start = next(e["time_s"] for e in events
                     if e["event"] == "stage_start" and e["stage"] == "run")
    spins = {}
    for row in csv.DictReader(open(f"{run}/energy.csv")):
        spins[float(row["time_s"])] = float(row["spin_over_critical"])
    spin_times = sorted(spins)
    start, history = None, []
    for t, file in series:
        if t < run_start - 1e-9:
            continue
        a = read_vtp(f"{run}/{file}")
        ids = [int(v[0]) for v in a["id"]]
        if start is None:
            start = {i: (p, lat[0]) for i, p, lat, fx in zip(ids, a["points"], a["latitude_deg"],
                                                            a["fixed"]) if not fx[0]}
            continue
        sums, counts = [0.0] * 60, [0] * 60
        for i, p in zip(ids, a["points"]):
            if i not in start:
                continue
            p0, lat = start[i]
            b = min(59, max(0, int((lat + 90.0) // 3)))
            sums[b] += math.dist(p, p0)
            counts[b] += 1
        mean = [s / c if c else -1.0 for s, c in zip(sums, counts)]
        history.append(mean)
        history = history[-(intervals + 1):]
        if len(history) < intervals + 1:
            continue
        best = None
        for b in range(60):
            if mean[b] < mark * diameter:
                continue
            column = [h[b] for h in history]
            if all(x >= 0 and y > x for x, y in zip(column, column[1:])) and \
                    column[-1] - column[0] >= rise * diameter:
                if best is None or mean[b] > mean[best]:
                    best = b
        if best is not None:
            near = min(spin_times, key=lambda u: abs(u - t))
            print(f"   sustained-motion onset (snapshots every 10 s): t = {t:.0f} s, "
                  f"{spins[near]:.2f} Omega_c, latitude {-90 + 3 * best + 1.5:+.1f} deg, mean "
                  f"displacement {mean[best] * 1e3:.2f} mm")
            return
    print("   sustained-motion onset: none in the snapshots")


if "--onset" in sys.argv:
    for run in [a for a in sys.argv[1:] if not a.startswith("--")]:
        sustained_onset(run)


for run in [a for a in sys.argv[1:] if not a.startswith("--")]:
    describe(run)
