"""Figures of a shape model's regolith failure, from the facet rows of
`regolith shape failure MODEL --density RHO --facets --format csv > facets.csv`:

- `shape_failure_map`: every facet at its longitude and latitude (the model's principal frame),
  coloured by the rotation period at which it fails; facets failing at rest and facets that do
  not fail within the scan marked apart;
- `shape_failed_area`: the failed fraction of the surface area against the rotation period
  (the area of the facets whose failure period is at least it), with the body's own period.
"""

import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


class FacetsError(Exception):
    """The facets file cannot be read as `regolith shape failure --facets --format csv` rows."""


NEEDED = ("latitude_deg", "longitude_deg", "area_m2", "failure_period_h", "failure_spin_rad_s",
          "mode")


def read_facets(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as error:
        raise FacetsError(f"{path}: {error.strerror}") from None
    if not rows:
        raise FacetsError(f"{path}: no facet rows")
    missing = [k for k in NEEDED if k not in rows[0]]
    if missing:
        raise FacetsError(f"{path}: not `regolith shape failure --facets --format csv` rows "
                          f"(no {', '.join(missing)} column)")

    def number(row, key, line):
        text = row[key]
        if text in ("", "inf", "-", "null"):
            return math.inf
        try:
            return float(text)
        except ValueError:
            raise FacetsError(f"{path}:{line}: {key} = '{text}' is not a number") from None

    cols = {k: [] for k in ("lat", "lon", "area", "spin")}
    for line, row in enumerate(rows, start=2):
        cols["lat"].append(number(row, "latitude_deg", line))
        cols["lon"].append(number(row, "longitude_deg", line))
        cols["area"].append(number(row, "area_m2", line))
        cols["spin"].append(number(row, "failure_spin_rad_s", line))
    return {k: np.array(v) for k, v in cols.items()}


def period_h(spin):
    with np.errstate(divide="ignore"):
        return np.where(spin > 0, 2 * np.pi / spin / 3600.0, np.inf)


def failure_map(facets, out_dir, save, title):
    p = period_h(facets["spin"])
    at_rest = facets["spin"] == 0
    never = ~np.isfinite(facets["spin"])
    spun = ~at_rest & ~never
    fig, ax = plt.subplots(figsize=(9, 4.5))
    sc = ax.scatter(facets["lon"][spun], facets["lat"][spun], c=p[spun], s=4, cmap="viridis",
                    norm=matplotlib.colors.LogNorm())
    ax.scatter(facets["lon"][at_rest], facets["lat"][at_rest], s=4, c="red",
               label="fails at rest (steeper than the friction angle)")
    ax.scatter(facets["lon"][never], facets["lat"][never], s=4, c="lightgrey",
               label="does not fail within the scan")
    fig.colorbar(sc, ax=ax, label="rotation period at failure [h]")
    ax.set_xlabel("longitude [deg]")
    ax.set_ylabel("latitude [deg]")
    ax.set_xlim(-180, 180)
    ax.set_ylim(-90, 90)
    ax.set_title(title)
    ax.legend(loc="lower left", fontsize=7, markerscale=3)
    return save(fig, out_dir, "shape_failure_map")


def failed_area(facets, out_dir, save, title, body_period_h=None):
    p = period_h(facets["spin"])
    finite = p[np.isfinite(p) & (p > 0)]  # facets that fail at some spin above rest
    lo = max(min(finite.min() if finite.size else 1.0, body_period_h or np.inf) / 2, 1e-3)
    hi = max(finite.max() if finite.size else 10.0, body_period_h or 0) * 2
    periods = np.geomspace(lo, hi, 300)
    total = facets["area"].sum()
    fraction = [(facets["area"][p >= q].sum()) / total for q in periods]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(periods, fraction)
    if body_period_h:
        ax.axvline(body_period_h, color="k", ls="--", lw=0.8, label=f"its period, {body_period_h:g} h")
        ax.legend()
    ax.invert_xaxis()
    ax.set_xlabel("rotation period [h] (spinning faster to the right)")
    ax.set_ylabel("failed fraction of the surface area")
    ax.set_ylim(0, 1.02)
    ax.set_title(title)
    return save(fig, out_dir, "shape_failed_area")


def make_all(facets_csv, out_dir, save, body_period_h=None, title=""):
    facets = read_facets(facets_csv)
    return failure_map(facets, out_dir, save, title) + \
        failed_area(facets, out_dir, save, title, body_period_h)
