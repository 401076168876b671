#!/usr/bin/env python3
"""A regolith shell on a whole spinning sphere: settle it, spin it up, see where it sheds.

    /usr/bin/python3 examples/sphere/spin_up_shell.py --out DIR [--bond 2] [--check]

The body is small (a 0.15 m core under 1 cm grains: some 2000 grains, a few minutes on two
cores); gravity, the spin and the core are the full sphere's scene tables ([fields.radial_gravity],
[fields.body_spin], [[walls.sphere]]; docs/sphere.md): exact in Cartesian coordinates, no mapped
box, no side walls. Two stages, each a scene run by regolith.Simulation:
  settle  a fixed layer on the core (its rough floor) and loose layers above it fall under the
          shell gravity, frictionless and cohesionless, a Stokes drag taking the energy;
  spin    friction, rolling resistance and cohesion for Bond number B (the DEM definition,
          B = 3 sigma / (4 r rho g(R2)), as the lune's) on; the spin rises linearly from
          --spin-start to --spin-end times the theory's first-failure spin Omega_c(B, 35 deg).
A loose grain that has risen one mean diameter above where the spin stage found it is shed, one
that has moved one mean diameter along the surface has slid; DIR gets settle/ and spin/ (the
scenes), shed.csv and slid.csv (each grain: time, spin, latitude, longitude; where it started,
for a slid one), speed_profile.csv (the loose grains' mean horizontal speed in 3 deg latitude
bins every --profile-interval, as the lune's), summary.json, and final_grains.csv. With --check the script exits 1 unless the
first grain to shed, and the median of the first 5 % (at least 5), lie within 10 deg of the
equator, as the theory says for B >= 1 (fission at the equator first).

The grains are soft (E = 1e5 Pa) so that the time step is long: under the body's gravity
(1e-7 m/s^2) their overlaps stay below 1e-5 of a radius, rigid for every purpose here.
"""

import argparse
import csv
import json
import os
import sys
import time

import numpy as np

import regolith
from regolith.sphere import latitude_speed_profile, shell_packing, sphere_coordinates

G = 6.674e-11
DENSITY = 3200.0
FILLING = 0.55


def shell_gravity(core_radius, r):
    """The shell model's g(r) [m/s^2] (docs/theory.md), as the radial_gravity field has it."""
    rho2 = FILLING * DENSITY
    return 4.0 / 3.0 * np.pi * G * (core_radius ** 3 * (DENSITY - rho2) / r ** 2 + r * rho2)


def parse():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", required=True, help="output folder (new or empty)")
    p.add_argument("--bond", type=float, default=2.0, help="Bond number B (DEM definition)")
    p.add_argument("--core-radius", type=float, default=0.15, help="[m]")
    p.add_argument("--grain-radius", type=float, default=0.01, help="mean radius [m]")
    p.add_argument("--loose-layers", type=int, default=2)
    p.add_argument("--seed", type=int, default=1)
    p.add_argument("--settle-time", type=float, default=1500.0, help="[s] simulated")
    p.add_argument("--spin-time", type=float, default=3000.0, help="[s] simulated, the ramp")
    p.add_argument("--spin-start", type=float, default=0.5, help="[Omega_c]")
    p.add_argument("--spin-end", type=float, default=1.3, help="[Omega_c]")
    p.add_argument("--profile-interval", type=float, default=50.0,
                   help="[s] simulated between speed profiles (speed_profile.csv)")
    p.add_argument("--euler", action="store_true",
                   help="include the Euler force of the ramp (off: a real spin-up, by YORP, is "
                        "many orders of magnitude slower, and its Euler force nil)")
    p.add_argument("--check", action="store_true",
                   help="exit 1 unless the first grains shed within 10 deg of the equator")
    a = p.parse_args()
    if a.bond < 0 or not np.isfinite(a.bond):
        p.error("--bond must be a finite number >= 0")
    for name in ("core_radius", "grain_radius", "settle_time", "spin_time", "spin_start",
                 "profile_interval"):
        if not getattr(a, name) > 0:
            p.error(f"--{name.replace('_', '-')} must be > 0")
    if not a.spin_end > a.spin_start:
        p.error("--spin-end must exceed --spin-start")
    return a


def claim(folder):
    if os.path.exists(folder) and (not os.path.isdir(folder) or os.listdir(folder)):
        sys.exit(f"error: --out {folder}: exists and is not an empty folder; nothing written")
    os.makedirs(folder, exist_ok=True)


def progress(stage, sim, end, started, extra=""):
    rate = sim.steps / max(time.monotonic() - started, 1e-9)
    eta = max(0.0, end - sim.time) / sim.time_step / max(rate, 1e-9)
    print(f"{stage}: t = {sim.time:.0f} / {end:.0f} s{extra}, {rate:.0f} steps/s, "
          f"ETA {eta:.0f} s", file=sys.stderr, flush=True)


def events_summary(name, events):
    """How many grains did it, the first, and the first 5 % (at least 5): their latitudes."""
    first = events[:max(5, len(events) // 20)]
    latitudes = [abs(q[3]) for q in first]
    return {
        f"{name}_grains": len(events),
        f"first_{name}": None if not events else {
            "time_s": events[0][0], "spin_over_critical": events[0][1],
            "latitude_deg": events[0][3]},
        f"first_{name}_count": len(first),
        f"first_{name}_abs_latitude_deg_median": float(np.median(latitudes)) if first else None,
        f"first_{name}_abs_latitude_deg_max": max(latitudes) if first else None,
    }


def main():
    a = parse()
    claim(a.out)
    R1, r = a.core_radius, a.grain_radius
    R2 = R1 + 2.0 * r * (1 + a.loose_layers)  # the shell's top, for g(R2) and the spin unit
    g2 = shell_gravity(R1, R2)
    unit = np.sqrt(g2 / R2)  # Omega = omega / sqrt(g(R2) / R2)
    omega_c = regolith.first_failure(a.bond, regolith.PAPER_FRICTION_ANGLE)["spin"]
    escape = np.sqrt(2.0 * g2 * R2)
    x, radii, fixed = shell_packing(R1, r, a.loose_layers, seed=a.seed)
    body = {"core_radius": R1, "surface_radius": R2, "grain_density": DENSITY,
            "filling_fraction": FILLING}
    core = {"youngs_modulus": 1e5, "normal_damping": 0.0}
    run = {"max_impact_speed": escape, "output_interval": 100.0}
    elastic = {"youngs_modulus": 1e5, "poisson_ratio": 0.25,
               "damping": "constant_restitution", "restitution": 0.5}

    settle = regolith.write_scene(
        os.path.join(a.out, "settle"), x, radii, DENSITY, fixed=fixed,
        run={**run, "duration": a.settle_time}, contact=elastic, walls=core,
        spheres=[((0, 0, 0), R1, "outside")],
        fields={"radial_gravity": body, "drag": {"relaxation_time": 100.0}})
    sim = regolith.Simulation(settle)
    print(f"{sim.grain_count} grains ({int(fixed.sum())} fixed), g(R2) = {g2:.3g} m/s^2, "
          f"time step {sim.time_step:.3g} s", file=sys.stderr)
    started = time.monotonic()
    sim.run(callback=lambda s: progress("settle", s, a.settle_time, started), every=20000)
    kinetic = sim.energy()["kinetic"]

    # The spin stage starts from the settled grains, at rest.
    tensile = 4.0 * a.bond * r * DENSITY * g2 / 3.0
    rough = {**elastic, "friction": 0.5, "tangential_stiffness": 10.0,
             "rolling_friction": 1.0, "rolling_stiffness": 10.0 * (r / 2) ** 2,
             "tensile_strength": tensile}
    w0, w1 = a.spin_start * omega_c * unit, a.spin_end * omega_c * unit
    spin_scene = regolith.write_scene(
        os.path.join(a.out, "spin"), sim.positions, sim.radii, DENSITY, fixed=sim.fixed,
        run={**run, "duration": a.spin_time}, contact=rough, walls=core,
        fields={"radial_gravity": body,
                "body_spin": {"spin": w0, "spin_rate": (w1 - w0) / a.spin_time,
                              "spin_max": w1, "euler": a.euler}},
        spheres=[((0, 0, 0), R1, "outside")])
    sim = regolith.Simulation(spin_scene)
    loose = ~sim.fixed
    start_x = sim.positions
    start_r = np.linalg.norm(start_x, axis=1)
    start_up = start_x / start_r[:, None]
    start_lat, start_lon, _ = sphere_coordinates(start_x)
    shed_at = np.full(sim.grain_count, np.nan)
    moved_at = np.full(sim.grain_count, np.nan)
    rows, moved, profile = [], [], []
    next_profile = [0.0]
    started = time.monotonic()

    def watch(s):
        x = s.positions
        lat, lon, rr = sphere_coordinates(x)
        new = loose & np.isnan(shed_at) & (rr - start_r > 2.0 * r)
        spin = (w0 + (w1 - w0) * min(s.time / a.spin_time, 1.0)) / unit / omega_c
        for i in np.flatnonzero(new):
            shed_at[i] = s.time
            rows.append((s.time, spin, int(s.ids[i]), np.degrees(lat[i]), np.degrees(lon[i])))
        # Slid: moved one mean diameter along the surface (a landslide's grains do before any
        # rises); latitude where it started.
        d = x - start_x
        along = d - (d * start_up).sum(axis=1)[:, None] * start_up
        slid = loose & np.isnan(moved_at) & (np.linalg.norm(along, axis=1) > 2.0 * r)
        for i in np.flatnonzero(slid):
            moved_at[i] = s.time
            moved.append((s.time, spin, int(s.ids[i]), np.degrees(start_lat[i]),
                          np.degrees(start_lon[i])))
        if s.time >= next_profile[0]:
            next_profile[0] += a.profile_interval
            lo, grains, mean = latitude_speed_profile(x, s.velocities, select=loose)
            profile.extend((s.time, spin, b, b + 3.0, n, m) for b, n, m in zip(lo, grains, mean))
        if s.steps % 20000 < 200:
            progress("spin", s, a.spin_time, started,
                     f", Omega = {spin:.3f} Omega_c, {len(moved)} slid, {len(rows)} shed")
        return True

    sim.run(callback=watch, every=200)
    for name, events in (("shed.csv", rows), ("slid.csv", moved)):
        with open(os.path.join(a.out, name), "w", newline="") as f:
            out = csv.writer(f)
            out.writerow(["time_s", "spin_over_critical", "id", "latitude_deg", "longitude_deg"])
            out.writerows(events)
    with open(os.path.join(a.out, "speed_profile.csv"), "w", newline="") as f:
        out = csv.writer(f)
        out.writerow(["time_s", "spin_over_critical", "latitude_lo_deg", "latitude_hi_deg",
                      "grains", "mean_horizontal_speed_m_s"])
        out.writerows(profile)
    regolith_columns = "id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,radius_m,fixed"
    final = np.column_stack((sim.ids, sim.positions, sim.velocities, sim.radii, sim.fixed))
    np.savetxt(os.path.join(a.out, "final_grains.csv"), final, delimiter=",",
               header=regolith_columns, comments="", fmt="%.17g")

    summary = {
        "bond": a.bond, "omega_c": omega_c, "spin_unit_rad_s": unit, "grains": sim.grain_count,
        "loose_grains": int(loose.sum()), "settled_kinetic_energy_j": kinetic,
        **events_summary("shed", rows), **events_summary("slid", moved),
        "theory_first_failure": {k: (v if isinstance(v, str) else float(np.degrees(v)))
                                 for k, v in regolith.first_failure(
                                     a.bond, regolith.PAPER_FRICTION_ANGLE).items()
                                 if k != "spin"},
    }
    with open(os.path.join(a.out, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)
    if rows:
        print(f"first shed at Omega = {rows[0][1]:.3f} Omega_c, latitude {rows[0][3]:+.1f} deg; "
              f"the first {summary['first_shed_count']}: median {summary['first_shed_abs_latitude_deg_median']:.1f}"
              f" deg from the equator, all within {summary['first_shed_abs_latitude_deg_max']:.1f}"
              f" deg; {len(rows)} shed in all", file=sys.stderr)
    else:
        print("nothing shed", file=sys.stderr)
    if moved:
        print(f"first slid at Omega = {moved[0][1]:.3f} Omega_c from latitude "
              f"{moved[0][3]:+.1f} deg; the first {summary['first_slid_count']}: median "
              f"{summary['first_slid_abs_latitude_deg_median']:.1f} deg from the equator; "
              f"{len(moved)} slid in all", file=sys.stderr)
    if a.check and not (rows and abs(rows[0][3]) <= 10.0 and
                        summary["first_shed_abs_latitude_deg_median"] <= 10.0):
        print("check failed: the first grains did not shed within 10 deg of the equator",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
