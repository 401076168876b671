"""The theory's figures, as PNG and PDF: `python -m regolith.figures --out DIR` (or
`regolith figures --out DIR`).

  phase_diagram   latitude vs Bond number: complex line, escape line, first-failure trace
                  (the paper's "failure type phase diagram")
  failure_spin    failure spin vs latitude for several B, landslide and fission branches,
                  complex line, first-failure points and trace (the paper's "failure spin rate")
    lcdb_survey     LCDB asteroids on period vs diameter, coloured by what the theory predicts for
                  one grain size and cohesion, with the cohesionless limits and retention lines

With --lune RUN_DIR: the figures of a lune run instead (see regolith.lune_figures).
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import regolith  # noqa: E402

HOUR = 3600.0
LANDSLIDE_COLOR = "#7b3294"
FISSION_COLOR = "#1b9e77"
COMPLEX_COLOR = "#2c7bb6"
ESCAPE_COLOR = "#1a9641"
TRACE_COLOR = "black"
OUTCOME_STYLE = {
    "intact": ("#bdbdbd", "intact (no failure)"),
    "landslide": (LANDSLIDE_COLOR, "landslide only"),
    "fission": ("#fdae61", "fission, ejecta bound"),
    "escape": ("#d7191c", "fission, equatorial ejecta escape"),
}


def _save(fig, out_dir, name):
    paths = []
    for ext in ("png", "pdf"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        tmp = os.path.join(out_dir, f".{name}.tmp.{ext}")
        fig.savefig(tmp, dpi=200 if ext == "png" else None, bbox_inches="tight")
        os.replace(tmp, path)  # never leave a half-written figure under the real name
        paths.append(path)
    plt.close(fig)
    return paths


def first_failure_trace(friction_angle, bonds):
    """Latitude [deg] of first failure along B, with the vertical drop across the B = 1 band."""
    lat = np.degrees(regolith.first_failure_latitude(bonds, friction_angle))
    below = bonds < 1.0
    # At B = 1 the whole band 0..45 deg fails at once: draw it as a vertical segment.
    b = np.concatenate([bonds[below], [1.0, 1.0], bonds[~below]])
    y = np.concatenate([lat[below], [45.0, 0.0], lat[~below]])
    return b, y


def phase_diagram(out_dir, friction_angle):
    bonds = np.logspace(-3, 2, 800)
    fig, ax = plt.subplots(figsize=(6.4, 4.6))
    complex_lat = np.degrees(regolith.complex_line_latitude(bonds))
    esc_bonds = bonds[bonds >= 1.0]
    escape_lat = np.degrees(regolith.escape_latitude(esc_bonds))

    ax.fill_between(bonds, complex_lat, 90.0, color=LANDSLIDE_COLOR, alpha=0.08, lw=0)
    ax.fill_between(bonds, 0.0, complex_lat, color=FISSION_COLOR, alpha=0.10, lw=0)
    ax.fill_between(esc_bonds, 0.0, escape_lat, color="#d7191c", alpha=0.10, lw=0)
    ax.plot(bonds, complex_lat, color=COMPLEX_COLOR, lw=2, label=r"complex line $B=\tan\delta$")
    ax.plot(esc_bonds, escape_lat, color=ESCAPE_COLOR, lw=2,
            label=r"escape line $B=\sqrt{1+4\tan^2\delta}$")
    b, y = first_failure_trace(friction_angle, bonds)
    ax.plot(b, y, color=TRACE_COLOR, lw=3, clip_on=False,
            label=rf"first failure ($\theta={np.degrees(friction_angle):.0f}^\circ$)")

    d_star = 45.0 - np.degrees(friction_angle) / 2.0
    ax.text(1.5e-3, 62, "landslide", color=LANDSLIDE_COLOR, fontsize=11)
    # The bound-ejecta band is too narrow for a label: point into it from the landslide side.
    ax.annotate("fission, ejecta bound", xy=(2.2, 56), xytext=(0.06, 80), color=FISSION_COLOR,
                fontsize=10, arrowprops=dict(arrowstyle="->", color=FISSION_COLOR, lw=1))
    ax.text(20.0, 30, "fission,\nejecta\nescape", color="#d7191c", fontsize=10, ha="center")
    ax.annotate(rf"$\delta^*={d_star:.1f}^\circ$", xy=(1e-2, d_star), xytext=(1e-2, d_star + 9),
                arrowprops=dict(arrowstyle="->", lw=0.8), fontsize=9)
    ax.set_xscale("log")
    ax.set_xlim(bonds[0], bonds[-1])
    ax.set_ylim(0, 90)
    ax.set_yticks(range(0, 91, 15))
    ax.set_xlabel(r"Bond number $B$ (cohesive force / grain weight)")
    ax.set_ylabel(r"latitude $\delta$ [deg]")
    ax.set_title("Failure type phase diagram")
    ax.legend(loc="lower left", fontsize=8, framealpha=0.9)
    ax.grid(True, which="major", alpha=0.3)
    return _save(fig, out_dir, "phase_diagram")


def failure_spin(out_dir, friction_angle, bonds=(0.0, 0.1, 0.3, 0.6, 1.0, 2.0, 4.0)):
    lat_deg = np.linspace(0.0, 89.5, 1200)
    lat = np.radians(lat_deg)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for bond in bonds:
        spin = regolith.failure_spin(lat, bond, friction_angle)
        mode = regolith.failure_mode(lat, bond, friction_angle)
        landslide = np.where(mode != "fission", spin, np.nan)
        fission = np.where(mode != "landslide", spin, np.nan)
        ax.plot(lat_deg, landslide, color=LANDSLIDE_COLOR, lw=1.4)
        ax.plot(lat_deg, fission, color=FISSION_COLOR, lw=1.4)
        # Label each curve at 66 deg, where the curves are well apart, or near the equator when
        # it is off the plot there.
        i = np.searchsorted(lat_deg, 66.0)
        if spin[i] > 2.9:
            i = np.searchsorted(lat_deg, 8.0)
        ax.annotate(f"B={bond:g}", xy=(lat_deg[i], spin[i]), fontsize=7,
                    xytext=(-4, 3), textcoords="offset points", ha="right")
        first = regolith.first_failure(bond, friction_angle)
        ax.plot(np.degrees(first["latitude_lo"]), first["spin"], "o", color="gold", mec="black",
                ms=6, zorder=5)
        if first["latitude_hi"] > first["latitude_lo"]:
            ax.plot(np.degrees([first["latitude_lo"], first["latitude_hi"]]), [first["spin"]] * 2,
                    color="gold", lw=4, zorder=4, solid_capstyle="butt")

    ax.plot(lat_deg, regolith.transition_spin(lat), color=COMPLEX_COLOR, lw=2,
            label=r"complex line $\Omega_T=1/\cos\delta$")
    trace_bonds = np.concatenate([np.linspace(0.0, 0.999, 400), np.linspace(1.001, 8.0, 200)])
    ax.plot(np.degrees(regolith.first_failure_latitude(trace_bonds, friction_angle)),
            regolith.first_failure_spin(trace_bonds, friction_angle), color=TRACE_COLOR, lw=1.5,
            label="first-failure trace")
    ax.plot([], [], color=LANDSLIDE_COLOR, label="landslide")
    ax.plot([], [], color=FISSION_COLOR, label="fission")
    ax.plot([], [], "o", color="gold", mec="black", label="first failure")
    ax.set_xlim(0, 90)
    ax.set_ylim(0, 3)
    ax.set_xticks(range(0, 91, 15))
    ax.set_xlabel(r"latitude $\delta$ [deg]")
    ax.set_ylabel(r"failure spin $\Omega=\omega/\sqrt{\mu/R^3}$")
    ax.set_title(rf"Failure spin rate ($\theta={np.degrees(friction_angle):.0f}^\circ$)")
    ax.legend(loc="lower right", fontsize=8, framealpha=0.9)
    ax.grid(True, alpha=0.3)
    return _save(fig, out_dir, "failure_spin")


def lcdb_survey(out_dir, friction_angle, catalog, grain_size, cohesion, density, min_quality,
                retention_grain_sizes):
    cat = regolith.read_lcdb_catalog(catalog, min_quality=min_quality)
    diameter_km = cat["diameter_km"]
    period_h = cat["period_h"]
    result = regolith.assess_asteroids(diameter_km * 1e3, period_h * HOUR, cohesion, density,
                                       grain_size, friction_angle)
    outcome = np.asarray(result["outcome"])

    fig, ax = plt.subplots(figsize=(7.2, 5.4))
    for name, (color, label) in OUTCOME_STYLE.items():
        sel = outcome == name
        size = 3 if name == "intact" else 12
        ax.scatter(diameter_km[sel], period_h[sel], s=size, c=color, lw=0, alpha=0.8,
                   label=f"{label}: {sel.sum()}", zorder=3 if name != "intact" else 2)

    d_km = np.logspace(-3, 3, 400)
    cohesionless = regolith.first_failure_spin(0.0, friction_angle)
    p_landslide = regolith.period_from_spin(cohesionless, density) / HOUR
    p_orbit = regolith.period_from_spin(1.0, density) / HOUR
    ax.axhline(p_landslide, color="black", lw=1.5, ls="--",
               label=rf"cohesionless first failure $\Omega={cohesionless:.3f}$: {p_landslide:.2f} h")
    ax.axhline(p_orbit, color="black", lw=1, ls=":",
               label=rf"$\Omega=1$ (surface orbit): {p_orbit:.2f} h")
    for d in retention_grain_sizes:
        bond = regolith.bond_number(cohesion, density, d, d_km * 1e3 / 2.0)
        spin = regolith.first_failure_spin(bond, friction_angle)
        p = regolith.period_from_spin(spin, density) / HOUR
        ax.plot(d_km, p, color="#4d4d4d", lw=1)
        # Label on the line where it crosses 0.3 h, so the labels spread along a diagonal.
        j = min(int(np.searchsorted(p, 0.3)), len(d_km) - 1)
        ax.text(d_km[j], p[j], _length_label(d), fontsize=7, color="#4d4d4d", ha="center",
                va="center", bbox=dict(fc="white", ec="none", pad=0.6), zorder=4)
    ax.plot([], [], color="#4d4d4d", lw=1,
            label="first failure of grains of the labelled size\n(faster rotators, below it, shed them)")

    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(1e-3, 1e3)
    ax.set_ylim(3e-3, 1e3)
    ax.set_xlabel("diameter $D$ [km]")
    ax.set_ylabel("rotation period $P$ [h]")
    ax.set_title(
        f"LCDB asteroids (U $\\geq$ {min_quality}, n = {len(period_h)}): regolith of "
        f"{_length_label(grain_size)} grains, $\\sigma_c$ = {cohesion:g} Pa, "
        f"$\\rho$ = {density:g} kg/m$^3$",
        fontsize=9)
    ax.legend(loc="upper left", fontsize=7, markerscale=1.5, framealpha=0.9)
    ax.grid(True, which="major", alpha=0.3)
    paths = _save(fig, out_dir, "lcdb_survey")
    counts = {name: int((outcome == name).sum()) for name in OUTCOME_STYLE}
    return paths, counts


def _length_label(metres):
    if metres >= 1.0:
        return f"{metres:g} m"
    if metres >= 1e-2:
        return f"{metres * 100:g} cm"
    if metres >= 1e-3:
        return f"{metres * 1e3:g} mm"
    return f"{metres * 1e6:g} um"


def _shape_figures(args, fail, claim):
    from regolith import output_folder, shape_figures
    if args.period is not None and not args.period > 0.0:
        return fail(f"--period = {args.period:g}: must be positive [h]")
    if not 0.0 < args.friction_angle < 90.0:
        return fail(f"--friction-angle = {args.friction_angle:g}: must be in (0, 90) deg")
    is_model = args.shape.lower().endswith(".obj")
    title = os.path.basename(args.shape)
    try:
        if is_model:
            if args.density is None:
                return fail("--shape MODEL needs --density [kg/m^3] (the body's bulk density)")
            if (args.cohesion is None) != (args.grain_size is None):
                return fail("--cohesion and --grain-size go together (the Bond number needs both)")
            if args.bond is not None and args.cohesion is not None:
                return fail("--bond excludes --cohesion and --grain-size")
            shape = regolith.Shape(args.shape, args.density, args.units)
            bond = args.bond or 0.0
            if args.cohesion is not None:
                bond = shape.bond_number(args.cohesion, args.grain_size)
            facets = shape_figures.model_facets(shape, bond, np.radians(args.friction_angle),
                                                args.period)
            title += f", B = {bond:.3g}"
        else:
            facets = shape_figures.read_facets(args.shape)
        claim()  # after the input is read: a bad file is refused before the folder is claimed
        made = shape_figures.make_all(facets, args.out, _save, args.period, title)
    except (shape_figures.FacetsError, output_folder.FolderError, ValueError) as error:
        return fail(str(error))
    for path in made:
        print(path)
    return 0


def main(argv=None):
    parser = argparse.ArgumentParser(prog="regolith figures", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", required=True,
                        help="output folder: new, empty, or an earlier figures output "
                             "(with --overwrite)")
    parser.add_argument("--overwrite", action="store_true",
                        help="replace the figures of an earlier call in --out")
    parser.add_argument("--lune", default=None, metavar="RUN_DIR",
                        help="make the figures of this lune run folder (speed profile, views, "
                             "spin history) instead of the theory's")
    parser.add_argument("--shape", default=None, metavar="MODEL_OR_FACETS_CSV",
                        help="figures of a shape's regolith failure instead, from a shape model "
                             "(OBJ, with --density) or from `regolith shape failure MODEL "
                             "--facets --format csv` rows")
    parser.add_argument("--period", type=float, default=None,
                        help="with --shape: the body's rotation period [h], marked")
    parser.add_argument("--bond", type=float, default=None,
                        help="with --shape MODEL: Bond number (default 0; or give --cohesion "
                             "and --grain-size)")
    parser.add_argument("--units", default="km", choices=("km", "m"),
                        help="with --shape MODEL: the model's length unit (default km)")
    parser.add_argument("--friction-angle", type=float, default=35.0,
                        help="angle of friction [deg] (default 35, the paper's)")
    parser.add_argument("--catalog", default=None, help="LCDB-layout catalog (default: shipped)")
    parser.add_argument("--grain-size", type=float, default=None,
                        help="grain size for the survey colours [m] (default 0.01)")
    parser.add_argument("--cohesion", type=float, default=None,
                        help="cohesion sigma_c [Pa] (default 3, the paper's weak regolith)")
    parser.add_argument("--density", type=float, default=None,
                        help="grain and bulk density [kg/m^3] (default 3200, the paper's; "
                             "with --shape MODEL the body's, required)")
    parser.add_argument("--min-quality", default="2-", help="lowest LCDB quality U (default 2-)")
    parser.add_argument("--retention-grain-sizes", default="1e-4,1e-3,1e-2,1e-1,1",
                        help="grain sizes [m] of the retention lines, comma-separated")
    args = parser.parse_args(argv)

    def fail(message):
        print(f"regolith figures: error: {message}", file=sys.stderr)
        return 2

    def claim():
        from regolith import output_folder
        output_folder.claim(args.out, "figures", args.overwrite)

    if args.shape is not None:
        return _shape_figures(args, fail, claim)
    if args.lune is not None:
        from regolith import lune_figures, output_folder
        if not os.path.isfile(os.path.join(args.lune, "speed_profile.csv")):
            return fail(f"--lune {args.lune}: not a lune run folder (no speed_profile.csv)")
        try:
            claim()
        except output_folder.FolderError as error:
            return fail(str(error))
        try:
            made = lune_figures.make_all(args.lune, args.out, _save)
        except lune_figures.RunError as error:
            return fail(str(error))
        for path in made:
            print(path)
        return 0
    args.grain_size = 0.01 if args.grain_size is None else args.grain_size
    args.cohesion = 3.0 if args.cohesion is None else args.cohesion
    args.density = 3200.0 if args.density is None else args.density
    if not 0.0 < args.friction_angle < 90.0:
        return fail(f"--friction-angle = {args.friction_angle:g}: must be in (0, 90) deg")
    try:
        sizes = [float(s) for s in args.retention_grain_sizes.split(",")]
    except ValueError:
        return fail(f"--retention-grain-sizes = '{args.retention_grain_sizes}': not a list of numbers")
    for name, value in (("--grain-size", args.grain_size), ("--density", args.density)):
        if not value > 0.0:
            return fail(f"{name} = {value:g}: must be positive")
    if args.cohesion < 0.0:
        return fail(f"--cohesion = {args.cohesion:g}: must be non-negative [Pa]")
    catalog = args.catalog or regolith.shipped_catalog_path()
    from regolith import output_folder
    try:
        claim()
    except output_folder.FolderError as error:
        return fail(str(error))
    theta = np.radians(args.friction_angle)
    try:
        made = phase_diagram(args.out, theta)
        made += failure_spin(args.out, theta)
        survey_paths, counts = lcdb_survey(args.out, theta, catalog, args.grain_size,
                                           args.cohesion, args.density, args.min_quality, sizes)
    except regolith.InputError as error:
        return fail(str(error))
    made += survey_paths
    for path in made:
        print(path)
    print("survey outcomes: " + ", ".join(f"{k} {v}" for k, v in counts.items()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
