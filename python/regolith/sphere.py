"""The full sphere: a regolith shell on a spherical core, for scenes with the
[fields.radial_gravity], [fields.body_spin] and [[walls.sphere]] tables (docs/sphere.md).

shell_packing() lays grains on Fibonacci lattices of concentric spheres (a fixed layer resting on
the core, the rough floor, and loose layers above it to settle); sphere_coordinates() gives each
grain's latitude, longitude and distance from the centre about a spin axis.
"""

import numpy as np

_GOLDEN_ANGLE = np.pi * (3.0 - np.sqrt(5.0))


def fibonacci_sphere(count, radius):
    """(count, 3) points [m] spread evenly over a sphere of `radius` about the origin."""
    k = np.arange(count) + 0.5
    z = 1.0 - 2.0 * k / count
    rho = np.sqrt(1.0 - z * z)
    phi = _GOLDEN_ANGLE * k
    return radius * np.column_stack((rho * np.cos(phi), rho * np.sin(phi), z))


def _nearest_spacing(points):
    best = np.inf
    for start in range(0, len(points), 512):
        block = points[start:start + 512]
        d2 = ((block[:, None, :] - points[None, :, :]) ** 2).sum(axis=2)
        d2[np.arange(len(block)), np.arange(start, start + len(block))] = np.inf
        best = min(best, d2.min())
    return np.sqrt(best)


def _layer(radius, spacing):
    """The most Fibonacci points on a sphere of `radius` no two closer than `spacing`."""
    count = max(1, int(4.0 * np.pi * radius ** 2 / (spacing ** 2 * np.sqrt(3.0) / 2.0)))
    while count > 1:
        points = fibonacci_sphere(count, radius)
        if _nearest_spacing(points) >= spacing:
            return points
        count = int(count * 0.97)
    return fibonacci_sphere(1, radius)


def shell_packing(core_radius, grain_radius, loose_layers=2, size_spread=0.1, seed=1):
    """Grains for a shell on a core of `core_radius` [m] (the core centred at the origin).

    Returns (positions (N, 3) [m], radii (N,) [m], fixed (N,) bool): a fixed layer of grains of
    `grain_radius` touching the core (its rough surface), then `loose_layers` layers of grains
    with radii uniform in grain_radius * [1 - size_spread, 1 + size_spread], each on a sphere
    2.2 largest radii above the last and no two closer than 2.05 largest radii, so nothing
    overlaps at the start; they fall onto the fixed layer when the scene runs with gravity.
    """
    if not (core_radius > 0 and grain_radius > 0 and grain_radius < core_radius):
        raise ValueError("need 0 < grain_radius < core_radius [m]")
    if not (0 <= size_spread < 1):
        raise ValueError("size_spread must be in [0, 1)")
    if int(loose_layers) != loose_layers or loose_layers < 0:
        raise ValueError("loose_layers must be a whole number >= 0")
    rng = np.random.default_rng(seed)
    largest = grain_radius * (1.0 + size_spread)
    floor_radius = core_radius + grain_radius * (1.0 + 1e-6)
    positions = [_layer(floor_radius, 2.0 * grain_radius * 1.0001)]
    radii = [np.full(len(positions[0]), grain_radius)]
    fixed = [np.ones(len(positions[0]), dtype=bool)]
    shell = floor_radius + grain_radius + largest * 1.2
    for _ in range(int(loose_layers)):
        layer = _layer(shell, 2.05 * largest)
        # Each layer turned at random about the axis, so the lattices do not stack in columns.
        turn = rng.uniform(0.0, 2.0 * np.pi)
        c, s = np.cos(turn), np.sin(turn)
        layer = layer @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]).T
        positions.append(layer)
        radii.append(grain_radius * rng.uniform(1.0 - size_spread, 1.0 + size_spread, len(layer)))
        fixed.append(np.zeros(len(layer), dtype=bool))
        shell += 2.2 * largest
    return np.concatenate(positions), np.concatenate(radii), np.concatenate(fixed)


def sphere_coordinates(positions, centre=(0.0, 0.0, 0.0), axis=(0.0, 0.0, 1.0)):
    """Latitude and longitude [rad] about `axis`, and distance [m] from `centre`, of each point.

    Longitude is measured from the plane of the axis and the x axis (or y, if the axis is x).
    """
    x = np.asarray(positions, dtype=float) - np.asarray(centre, dtype=float)
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    ref = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    e1 = ref - a * (ref @ a)
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(a, e1)
    r = np.linalg.norm(x, axis=-1)
    latitude = np.arcsin(np.clip((x @ a) / np.where(r > 0, r, 1.0), -1.0, 1.0))
    longitude = np.arctan2(x @ e2, x @ e1)
    return latitude, longitude, r


def latitude_speed_profile(positions, velocities, centre=(0.0, 0.0, 0.0), axis=(0.0, 0.0, 1.0),
                           bin_deg=3.0, select=None):
    """Mean horizontal speed [m/s] of the grains in latitude bins, as the lune's speed profile.

    Horizontal: the velocity less its component along the grain's own radial direction (from
    `centre`). Bins of `bin_deg` from -90 deg. `select`, a boolean (N,) mask, picks the grains
    (e.g. the loose ones). Returns (latitude_lo_deg, grains, mean_speed), one entry per bin; a
    bin without grains has mean speed 0.
    """
    x = np.asarray(positions, dtype=float)
    v = np.asarray(velocities, dtype=float)
    if x.shape != v.shape or x.ndim != 2 or x.shape[1] != 3:
        raise ValueError(f"positions and velocities must both have shape (N, 3) "
                         f"(got {x.shape} and {v.shape})")
    if not (0.0 < bin_deg <= 180.0) or abs(180.0 / bin_deg - round(180.0 / bin_deg)) > 1e-9:
        raise ValueError("bin_deg must divide 180")
    keep = np.ones(len(x), dtype=bool) if select is None else np.asarray(select, dtype=bool)
    latitude, _, r = sphere_coordinates(x, centre, axis)
    up = (x - np.asarray(centre, dtype=float)) / np.where(r > 0, r, 1.0)[:, None]
    horizontal = v - (v * up).sum(axis=1)[:, None] * up
    speed = np.linalg.norm(horizontal, axis=1)
    bins = int(round(180.0 / bin_deg))
    index = np.clip(((np.degrees(latitude) + 90.0) // bin_deg).astype(int), 0, bins - 1)
    grains = np.bincount(index[keep], minlength=bins)
    total = np.bincount(index[keep], weights=speed[keep], minlength=bins)
    mean = np.divide(total, grains, out=np.zeros(bins), where=grains > 0)
    return -90.0 + bin_deg * np.arange(bins), grains, mean
