"""[fields.*] in a scene: the lune's shell gravity and rotating frame (its mapped frame: x along
the meridian, latitude = x / R; z the height above the core), the full sphere's radial gravity,
body spin and core wall (Cartesian about the centre), and Stokes drag, each against its analytic
acceleration, and bad keys refused by name."""

import math

import numpy as np
import pytest

import regolith

G = 6.6743e-11
R1, R2, RHO, PHI = 1.6870424, 1.8070424, 3200.0, 0.55


def shell_g(r):
    """The paper's shell gravity: (4/3) pi G (R1^3 (rho1 - rho2) / r^2 + r rho2)."""
    rho2 = PHI * RHO
    return 4.0 / 3.0 * math.pi * G * (R1 ** 3 * (RHO - rho2) / r ** 2 + r * rho2)


def one_grain(folder, fields, velocity=(0.0, 0.0, 0.0), x=0.0, z=0.05, steps=2000, dt=1e-3):
    scene = regolith.write_scene(folder, positions=[[x, 0.0, z]], radii=[0.01],
                                 velocities=[velocity],
                                 run={"duration": steps * dt, "output_interval": steps * dt,
                                      "time_step": dt},
                                 contact={"youngs_modulus": 1e8}, fields=fields)
    sim = regolith.Simulation(scene)
    sim.run()
    return sim


BODY = {"core_radius": R1, "surface_radius": R2, "grain_density": RHO, "filling_fraction": PHI}


def test_shell_gravity_pulls_down_the_height_axis_with_the_papers_g(tmp_path):
    sim = one_grain(tmp_path, {"shell_gravity": BODY})
    # 2 s of fall at g ~ 1.7e-4 m/s^2 moves the grain 0.3 mm: g changes by 1e-5 relative.
    expected = shell_g(R1 + 0.05) * sim.time
    assert sim.velocities[0, 2] == pytest.approx(-expected, rel=2e-5)
    assert abs(sim.velocities[0, 0]) < 1e-18 and abs(sim.velocities[0, 1]) < 1e-18


def test_the_rotating_frame_adds_the_centrifugal_lift_at_the_equator(tmp_path):
    omega = 0.9 * math.sqrt(shell_g(R2) / R2)
    frame = {"reference_radius": R1, "spin": omega, "coriolis": False}
    sim = one_grain(tmp_path, {"shell_gravity": BODY, "rotating_frame": frame})
    r = R1 + 0.05
    expected = (r * omega ** 2 - shell_g(r)) * sim.time  # at latitude 0: cos^2 = 1, sin = 0
    # The net is a fifth of either term, so the grain's fall of ~0.1 mm (4e-5 of r) moves it by
    # some 4e-4 relative over the 2 s: hence 1e-3.
    assert sim.velocities[0, 2] == pytest.approx(expected, rel=1e-3)
    # At 30 deg the centrifugal term also pushes towards the equator: -r w^2 sin cos along x.
    north = one_grain(tmp_path / "n", {"rotating_frame": frame}, x=R1 * math.radians(30.0))
    lat = math.radians(30.0)
    assert north.velocities[0, 0] == pytest.approx(  # the same bound: the grain drifts as above
        -r * omega ** 2 * math.sin(lat) * math.cos(lat) * north.time, rel=1e-3)


def test_drag_relaxes_the_velocity_exponentially(tmp_path):
    sim = one_grain(tmp_path, {"drag": {"relaxation_time": 0.5}}, velocity=(0.01, 0.0, 0.0))
    # Drag is integrated at second order (docs/dem.md): (dt / tau)^2 = 4e-6 per relaxation time,
    # four of them here, so 1e-5.
    assert sim.velocities[0, 0] == pytest.approx(0.01 * math.exp(-sim.time / 0.5), rel=1e-5)


def test_the_full_spheres_fields_give_the_theorys_acceleration_at_a_latitude(tmp_path):
    # A free grain 5 cm above the core at latitude 30 deg, longitude 40 deg, spin about z: radial
    # -g(r) + w^2 r cos^2, toward the equator w^2 r cos sin, exact at this height (no mapped box).
    omega = 0.9 * math.sqrt(shell_g(R2) / R2)
    lat, lon, r = math.radians(30.0), math.radians(40.0), R1 + 0.05
    up = np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])
    north = np.array([-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon),
                      math.cos(lat)])
    scene = regolith.write_scene(
        tmp_path, positions=[r * up], radii=[0.01],
        run={"duration": 2.0, "output_interval": 2.0, "time_step": 1e-3},
        contact={"youngs_modulus": 1e8},
        fields={"radial_gravity": BODY, "body_spin": {"spin": omega, "coriolis": False}},
        spheres=[((0.0, 0.0, 0.0), R1, "outside")])
    sim = regolith.Simulation(scene)
    sim.run()
    v = sim.velocities[0]
    # The grain moves ~0.1 mm in the 2 s, 6e-5 of r: the forces change by about that much.
    assert v @ up == pytest.approx((-shell_g(r) + omega ** 2 * r * math.cos(lat) ** 2) * sim.time,
                                   rel=2e-4)
    assert v @ north == pytest.approx(-omega ** 2 * r * math.cos(lat) * math.sin(lat) * sim.time,
                                      rel=2e-4)
    assert sim.energy()["supplied"] == 0.0  # a constant spin supplies nothing


def test_a_grain_rests_on_the_sphere_wall_at_the_hertz_overlap(tmp_path):
    # A grain on the core's north pole under the radial gravity settles (the wall's dashpot) at
    # the overlap where the wall's Hertz force k xi^1.5 holds its weight; k from the wall's and
    # the grain's moduli as for a plane (docs/dem.md), the sphere taken as flat at the contact.
    E, nu, radius = 1e6, 0.25, 0.01
    scene = regolith.write_scene(
        tmp_path, positions=[[0.0, 0.0, R1 + radius]], radii=[radius],
        run={"duration": 60.0, "output_interval": 60.0, "time_step": 2e-3},
        contact={"youngs_modulus": E, "poisson_ratio": nu},
        walls={"normal_damping": 1e-2}, spheres=[((0.0, 0.0, 0.0), R1, "outside")],
        fields={"radial_gravity": BODY})
    sim = regolith.Simulation(scene)
    sim.run()
    e_star = 1.0 / (2.0 * (1.0 - nu ** 2) / E)
    k = 4.0 / 3.0 * e_star * math.sqrt(radius)
    weight = sim.masses[0] * shell_g(R1 + radius)
    overlap = R1 + radius - np.linalg.norm(sim.positions[0])
    # 60 s is 22 damping times (2 m / gamma = 2.7 s): what is left of the oscillation is far
    # below the 1e-3 allowed (the core's curvature is left out by the model, not by the test).
    assert overlap == pytest.approx((weight / k) ** (2.0 / 3.0), rel=1e-3)


@pytest.mark.parametrize("fields, needle", [
    ({"radial_gravity": {**BODY, "core_radius": -1.0}}, "core_radius"),
    ({"body_spin": {"spin": 1e-3, "spin_rate": 1e-6}}, "spin_max"),
    ({"body_spin": {"spin": 1e-3, "spin_max": 5e-4}}, "only a spin-up"),
    ({"body_spin": {"spin": 1e-3, "axis": [0.0, 0.0, 0.0]}}, "axis"),
    ({"body_spin": {"spin": -1e-3}}, "spin"),
    ({"body_spin": {"spin": 1e-3, "coriolos": False}}, "coriolos"),
    ({"drag": {"relaxation_time": -1.0}}, "fields.drag.relaxation_time"),
    ({"drag": {"relaxation_tim": 1.0}}, "relaxation_tim"),
    ({"magnetic": {"strength": 1.0}}, "magnetic"),
    ({"shell_gravity": {**BODY, "surface_radius": 1.0}}, "surface_radius"),
    ({"rotating_frame": {"reference_radius": 1.0}}, "spin"),
])
def test_bad_fields_are_refused_by_name(tmp_path, fields, needle):
    scene = regolith.write_scene(tmp_path, positions=[[0.0, 0.0, 0.05]], radii=[0.01],
                                 run={"duration": 0.01, "output_interval": 0.01},
                                 contact={"youngs_modulus": 1e8}, fields=fields)
    with pytest.raises(ValueError, match=needle):
        regolith.Simulation(scene)


@pytest.mark.parametrize("sphere, needle", [
    (((0.0, 0.0, 0.0), -1.0, "outside"), "radius"),
    (((0.0, 0.0, 0.0), 1.0, "above"), "side"),
])
def test_a_bad_sphere_wall_is_refused_by_name(tmp_path, sphere, needle):
    scene = regolith.write_scene(tmp_path, positions=[[0.0, 0.0, 2.0]], radii=[0.01],
                                 run={"duration": 0.01, "output_interval": 0.01},
                                 contact={"youngs_modulus": 1e8}, spheres=[sphere])
    with pytest.raises(ValueError, match=needle):
        regolith.Simulation(scene)
