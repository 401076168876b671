"""Figures of a shape model's regolith failure, from the model itself
(`regolith figures --shape MODEL.obj --density RHO [--period H] [--bond B]`) or from the facet rows
of `regolith shape failure MODEL --density RHO --facets --format csv > facets.csv`:

- `shape_failure_map`: every facet at its longitude and latitude (the model's spin frame),
  coloured by the rotation period at which it fails; facets failing at rest and facets that do
  not fail within the scan marked apart;
- `shape_slope_map` (from a model): the same map coloured by the slope at the body's period;
- `shape_failed_area`: the failed fraction of the surface area against the rotation period
  (the area of the facets whose failure period is at least it), with the body's own period;
- `shape_failure_mesh` (from a model): the mesh coloured by the failure period, seen from two
  opposite sides along the equator.
"""

import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402


class FacetsError(Exception):
    """The facets file cannot be read as `regolith shape failure --facets --format csv` rows."""


NEEDED = ("latitude_deg", "longitude_deg", "area_m2", "failure_period_h", "failure_spin_rad_s",
          "mode")


def read_facets(path):
    """The facet rows of a CSV file as arrays: lat, lon [deg], area [m^2], spin [rad/s]."""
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


def model_facets(shape, bond, friction_angle, body_period_h=None):
    """The same arrays from a regolith.Shape, plus the mesh and, at a period, the slope [deg]."""
    failure = shape.failure(bond, friction_angle)
    facets = {"lat": np.degrees(shape.latitudes), "lon": np.degrees(shape.longitudes),
              "area": shape.areas, "spin": failure["spin"], "vertices": shape.vertices,
              "triangles": shape.triangles}
    spin = 2 * np.pi / (body_period_h * 3600.0) if body_period_h else 0.0
    facets["slope"] = np.degrees(shape.surface(spin)["slope"])
    return facets


def period_h(spin):
    with np.errstate(divide="ignore"):
        return np.where(spin > 0, 2 * np.pi / spin / 3600.0, np.inf)


def _lon_lat_axes(ax, title):
    ax.set_xlabel("longitude [deg]")
    ax.set_ylabel("latitude [deg]")
    ax.set_xlim(-180, 180)
    ax.set_ylim(-90, 90)
    ax.set_title(title)


def failure_map(facets, out_dir, save, title):
    p = period_h(facets["spin"])
    at_rest = facets["spin"] == 0
    never = ~np.isfinite(facets["spin"])
    spun = ~at_rest & ~never
    fig, ax = plt.subplots(figsize=(9, 4.5))
    if spun.any():
        sc = ax.scatter(facets["lon"][spun], facets["lat"][spun], c=p[spun], s=4, cmap="viridis",
                        norm=matplotlib.colors.LogNorm())
        fig.colorbar(sc, ax=ax, label="rotation period at failure [h]")
    ax.scatter(facets["lon"][at_rest], facets["lat"][at_rest], s=4, c="red",
               label="fails at rest (steeper than the friction angle)")
    ax.scatter(facets["lon"][never], facets["lat"][never], s=4, c="lightgrey",
               label="does not fail within the scan")
    _lon_lat_axes(ax, title)
    ax.legend(loc="lower left", fontsize=7, markerscale=3)
    return save(fig, out_dir, "shape_failure_map")


def slope_map(facets, out_dir, save, title, body_period_h):
    fig, ax = plt.subplots(figsize=(9, 4.5))
    sc = ax.scatter(facets["lon"], facets["lat"], c=facets["slope"], s=4, cmap="magma",
                    vmin=0, vmax=max(45.0, float(np.max(facets["slope"]))))
    at = f"at its period, {body_period_h:g} h" if body_period_h else "at rest"
    fig.colorbar(sc, ax=ax, label=f"slope {at} [deg]")
    _lon_lat_axes(ax, title)
    return save(fig, out_dir, "shape_slope_map")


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


def failure_mesh(facets, out_dir, save, title):
    """The mesh from +x and from -x (spin axis up), facets coloured by failure period."""
    triangles = facets["vertices"][facets["triangles"]] / 1000.0  # km
    p = period_h(facets["spin"])
    finite = p[np.isfinite(p) & (p > 0)]
    norm = matplotlib.colors.LogNorm(*(np.percentile(finite, [1, 99]) if finite.size
                                       else (1.0, 10.0)))
    cmap = matplotlib.colormaps["viridis"]
    colours = cmap(norm(np.clip(np.where(np.isfinite(p) & (p > 0), p, 1.0), norm.vmin, norm.vmax)))
    colours[facets["spin"] == 0] = (0.85, 0.1, 0.1, 1.0)
    colours[~np.isfinite(facets["spin"])] = (0.8, 0.8, 0.8, 1.0)
    # Light from the viewer's side, so the relief shows.
    fig = plt.figure(figsize=(11, 5))
    span = np.abs(facets["vertices"]).max() / 1000.0
    for k, azimuth in enumerate((0.0, 180.0)):
        ax = fig.add_subplot(1, 2, k + 1, projection="3d")
        view = np.array([np.cos(np.radians(azimuth)), np.sin(np.radians(azimuth)), 0.0])
        e1 = triangles[:, 1] - triangles[:, 0]
        e2 = triangles[:, 2] - triangles[:, 0]
        n = np.cross(e1, e2)
        n /= np.linalg.norm(n, axis=1)[:, None]
        shade = 0.45 + 0.55 * np.clip(n @ view, 0.0, 1.0)
        shaded = colours.copy()
        shaded[:, :3] *= shade[:, None]
        ax.add_collection3d(Poly3DCollection(triangles, facecolors=shaded, edgecolor="none"))
        ax.set_xlim(-span, span)
        ax.set_ylim(-span, span)
        ax.set_zlim(-span, span)
        ax.set_box_aspect((1, 1, 1), zoom=1.35)
        ax.view_init(elev=15.0, azim=azimuth)
        ax.set_axis_off()
        ax.set_title(f"seen from {'+' if azimuth == 0 else '-'}x (spin axis up)", fontsize=9)
    mappable = matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap)
    fig.colorbar(mappable, ax=fig.axes, shrink=0.7, label="rotation period at failure [h]")
    fig.suptitle(f"{title}\nred: fails at rest; grey: does not fail within the scan", fontsize=10)
    return save(fig, out_dir, "shape_failure_mesh")


def make_all(facets, out_dir, save, body_period_h=None, title=""):
    """Every figure the arrays allow (the mesh and slope ones need a model's arrays)."""
    made = failure_map(facets, out_dir, save, title)
    if "slope" in facets:
        made += slope_map(facets, out_dir, save, title, body_period_h)
    made += failed_area(facets, out_dir, save, title, body_period_h)
    if "vertices" in facets:
        made += failure_mesh(facets, out_dir, save, title)
    return made
