"""Scenes from numpy arrays, for regolith.Simulation.

`write_scene(folder, positions, radii, ...)` writes `scene.toml` and `grains.csv` in the layout
`regolith run` reads (docs/dem.md lists every key), so a scene built here runs the same, to the
bit, in `regolith.Simulation(path)` and in `regolith run path --out DIR`. Numbers are written
with 17 significant digits: they read back exactly.
"""

import os

import numpy as np

GRAIN_COLUMNS = ("id,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,wz_rad_s,radius_m,"
                 "density_kg_m3,fixed")


def _toml_value(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        if not np.isfinite(value):
            raise ValueError(f"{value!r} is not a finite number")
        return repr(float(value))
    if isinstance(value, str):
        return '"' + value.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise ValueError(f"{value!r}: not a TOML number, string, bool or list")


def _table(name, keys):
    lines = [f"[{name}]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in keys.items()]
    return "\n".join(lines) + "\n"


def _column(name, value, n, width=None):
    a = np.asarray(value, dtype=float)
    shape = (n,) if width is None else (n, width)
    if a.shape != shape:
        a = np.broadcast_to(a, shape) if a.size in (1, width or 1) else a
    if a.shape != shape:
        raise ValueError(f"{name} must have shape {shape} (got {np.asarray(value).shape})")
    if not np.all(np.isfinite(a)):
        raise ValueError(f"{name}: every entry must be finite")
    return a


def write_scene(folder, positions, radii, density=3200.0, velocities=None,
                angular_velocities=None, fixed=None, *, run=None, contact=None, walls=None,
                planes=(), spheres=(), gravity=None, fields=None, overwrite=False):
    """Write FOLDER/scene.toml and FOLDER/grains.csv; return the scene's path.

    positions (N, 3) [m]; radii (N,) [m]; density [kg/m^3], one value or (N,); velocities and
    angular_velocities (N, 3) [m/s, rad/s], default 0; fixed (N,) bool. run, contact, walls:
    dicts of the scene's [run], [contact] and [walls] keys (e.g. run={"duration": 0.01,
    "output_interval": 0.001, "max_impact_speed": 0.2}); planes: (point, normal) pairs [m] of
    [[walls.plane]]; spheres: (centre, radius, side) triples [m] of [[walls.sphere]] (side
    "outside": a core, "inside": a container); gravity: (3,) [m/s^2]; fields: {name: keys} of [fields.NAME] tables
    (shell_gravity, rotating_frame, radial_gravity, body_spin, drag: docs/dem.md). Grain ids are 0..N-1 in the rows' order.
    ValueError names a wrong shape or a non-finite number; the engine checks the rest when the
    scene is loaded (unknown keys, ranges), naming the key. FileExistsError, nothing written, if
    FOLDER already holds a scene.toml or grains.csv, unless overwrite=True (which replaces those
    two, each whole or not at all).
    """
    x = np.asarray(positions, dtype=float)
    if x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"positions must have shape (N, 3) (got {x.shape})")
    n = x.shape[0]
    x = _column("positions", x, n, 3)
    r = _column("radii", radii, n)
    rho = _column("density", density, n)
    v = _column("velocities", 0.0 if velocities is None else velocities, n, 3)
    w = _column("angular_velocities", 0.0 if angular_velocities is None else angular_velocities,
                n, 3)
    held = np.zeros(n, dtype=bool) if fixed is None else np.asarray(fixed, dtype=bool)
    if held.shape != (n,):
        raise ValueError(f"fixed must have shape ({n},) (got {held.shape})")
    rows = [GRAIN_COLUMNS]
    for k in range(n):
        numbers = [*x[k], *v[k], *w[k], r[k], rho[k]]
        rows.append(f"{k}," + ",".join(repr(float(q)) for q in numbers) + f",{int(held[k])}")
    parts = [_table("run", run or {})]
    if gravity is not None:
        parts.append(_table("gravity", {"acceleration": list(_column("gravity", gravity, 1, 3)[0])}))
    if contact:
        parts.append(_table("contact", contact))
    for name, keys in (fields or {}).items():
        parts.append(_table(f"fields.{name}", keys))
    if walls or planes or spheres:
        parts.append(_table("walls", walls or {}))
    for point, normal in planes:
        parts.append("[[walls.plane]]\n" f"point = {_toml_value(list(map(float, point)))}\n"
                     f"normal = {_toml_value(list(map(float, normal)))}\n")
    for centre, radius, side in spheres:
        parts.append("[[walls.sphere]]\n" f"centre = {_toml_value(list(map(float, centre)))}\n"
                     f"radius = {_toml_value(float(radius))}\nside = {_toml_value(str(side))}\n")
    parts.append(_table("grains", {"file": "grains.csv"}))
    # Everything is formed before the folder is touched; files already there are the user's
    # unless they ask for them to be replaced.
    scene = os.path.join(folder, "scene.toml")
    grains = os.path.join(folder, "grains.csv")
    if not overwrite:
        for path in (scene, grains):
            if os.path.lexists(path):
                raise FileExistsError(f"{path} exists; nothing written (overwrite=True replaces "
                                      "scene.toml and grains.csv)")
    os.makedirs(folder, exist_ok=True)
    _write_atomically(grains, "\n".join(rows) + "\n")
    _write_atomically(scene, "\n".join(parts))
    return scene


def _write_atomically(path, text):
    """The whole file or, if anything fails, the old one (a temporary file, then a rename)."""
    temporary = f"{path}.tmp-{os.getpid()}"
    try:
        with open(temporary, "w") as f:
            f.write(text)
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)
