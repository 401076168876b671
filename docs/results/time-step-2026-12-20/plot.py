"""Figure for docs/dem.md's time-step study: each collision outcome's error against the reference
step (N = 2048) over the steps per contact period N, from collisions.csv
(regolith_time_step_study --csv), with first- and second-order slopes for scale.

    MPLBACKEND=Agg /usr/bin/python3 plot.py collisions.csv convergence.png
"""

import csv
import sys
from collections import defaultdict

import matplotlib.pyplot as plt


def main(path, out):
    rows = defaultdict(list)
    for r in csv.DictReader(open(path)):
        rows[r["case"]].append(r)
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharex=True)
    for case, rs in rows.items():
        if "B = 0" not in case:
            continue  # the cohesive cases coincide with the dry ones (cohesion ~ weight, tiny at impact)
        ref = max(rs, key=lambda r: float(r["steps_per_period"]))
        rs = [r for r in rs if r is not ref]
        n = [float(r["steps_per_period"]) for r in rs]
        for ax, key, label in zip(axes, ("restitution", "peak_overlap_m", "spin_rad_s"),
                                  ("restitution", "peak overlap", "rebound spin (oblique)")):
            r0 = float(ref[key])
            if r0 == 0.0:
                continue
            err = [abs(float(r[key]) / r0 - 1.0) for r in rs]
            ax.loglog(n, err, "o-", label=case)
            ax.set_title(label)
    for ax in axes:
        ax.loglog([8, 128], [0.05, 0.05 / 16], "k--", lw=0.8, label="first order")
        ax.loglog([8, 128], [0.05, 0.05 / 256], "k:", lw=0.8, label="second order")
        ax.axhline(0.01, color="grey", lw=0.5)
        ax.axvline(50, color="red", lw=0.5)
        ax.set_xlabel("time steps per contact period N")
    axes[0].set_ylabel("relative error against N = 2048")
    axes[0].legend(fontsize=7)
    fig.suptitle("Two 2 cm grains of the paper lune meeting at the escape speed (2.3 mm/s)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
