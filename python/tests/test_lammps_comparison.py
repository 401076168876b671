"""The DEM engine against LAMMPS (Debian's `lammps`, pair granular) on binary collisions.

Parameter mapping (LAMMPS 'units si'):
  hertz/material E eta nu      -> youngs_modulus E, poisson_ratio nu; LAMMPS writes Hertz as
                                  k a delta with a = sqrt(R* delta) and k = (4/3) E*, our
                                  k_n xi^(3/2) with k_n = (4/3) E* sqrt(R*): the same force.
  damping velocity (eta_n0)    -> damping = "linear_dashpot", normal_damping = eta_n0 [kg/s];
                                  LAMMPS never clamps the normal force: no_attraction = false.
  tangential linear_history k_t x_gamma_t mu
                               -> tangential_stiffness k_t, tangential_damping = x_gamma_t eta_n0,
                                  friction mu; LAMMPS' limit is mu |F_n| (limit_force "total").
  rolling sds k_roll gamma mu_roll
                               -> rolling_stiffness = k_roll R*^2 (LAMMPS' rolling displacement is
                                  R* times our angle, its torque R* times its pseudo-force),
                                  rolling_friction = mu_roll.
  dmt E eta nu gamma           -> surface_energy = gamma: the pull 4 pi gamma R* at any radii (the
                                  DMT cases of unequal radii below); or, for equal radii,
                                  tensile_strength sigma with pi r^2 sigma = 4 pi gamma R*, i.e.
                                  sigma = 2 gamma / r (the paper's law, the other cohesive cases).
  jkr E eta nu gamma           -> adhesion = "jkr", surface_energy = gamma, and
                                  jkr_rupture = "pull_off": this LAMMPS breaks a JKR contact at
                                  its greatest tension, where ours by default holds on to the end
                                  of its equilibrium branch (the loss of a collision then differs
                                  by a factor of about 2).
LAMMPS puts spins into the slip velocity with the full radius: slip_lever = "radius" here.
Facts of this LAMMPS build (29 Sep 2021 / 2022 Debian) that shape the comparison: it evaluates
the dashpot with half-step velocities, so its dissipative results converge at first order in dt
(ours at second), and the difference must shrink as dt does; with dmt its Coulomb limit differs
from the paper's reading, so cohesive collisions are compared head-on.
"""

import csv
import math
import os
import shutil
import subprocess

import pytest

LMP = shutil.which("lmp")
pytestmark = pytest.mark.skipif(LMP is None, reason="LAMMPS (Debian package lammps) not installed")

RADIUS = 0.01
DENSITY = 3200.0
E = 1e7
NU = 0.25
R_EFF = RADIUS / 2.0


def geometry(angle_deg, radius2=RADIUS, gap=5e-7):
    """Grain 2 lies at `angle_deg` from the x axis (in the x-z plane) as seen from grain 1."""
    d = RADIUS + radius2 + gap
    a = math.radians(angle_deg)
    return (-0.5 * d * math.cos(a), 0.0, -0.5 * d * math.sin(a)), \
           (0.5 * d * math.cos(a), 0.0, 0.5 * d * math.sin(a))


CASES = {
    # name: impact speed [m/s], angle [deg], spin of grain 1 about y [rad/s], friction on,
    #       tensile strength [Pa] (dmt), duration [s]
    "head_on": dict(speed=0.1, angle=0.0, spin=0.0, friction=False, sigma=0.0, duration=0.006),
    "oblique_30": dict(speed=0.1, angle=30.0, spin=0.0, friction=True, sigma=0.0, duration=0.008),
    "oblique_60": dict(speed=0.1, angle=60.0, spin=0.0, friction=True, sigma=0.0, duration=0.008),
    "pre_spun": dict(speed=0.1, angle=0.0, spin=20.0, friction=True, sigma=0.0, duration=0.006),
    "cohesive_separates": dict(speed=0.5, angle=0.0, spin=0.0, friction=False, sigma=1000.0,
                               duration=0.006),
    "cohesive_sticks": dict(speed=0.02, angle=0.0, spin=0.0, friction=False, sigma=1000.0,
                            duration=0.02),
    # DMT adhesion (surface_energy) between a 1 cm and a 5 mm grain: 4 pi gamma R*, where the
    # paper's law would pull with 2 pi r1^2 r2^2 / (r1^2 + r2^2) sigma, 2.4 times as hard for
    # the same pull between equal grains.
    "dmt_unequal_separates": dict(speed=0.5, angle=0.0, spin=0.0, friction=False, sigma=0.0,
                                  gamma=5.0, radius2=0.005, duration=0.006),
    "dmt_unequal_sticks": dict(speed=0.02, angle=0.0, spin=0.0, friction=False, sigma=0.0,
                               gamma=5.0, radius2=0.005, duration=0.02),
    # JKR adhesion: the contact holds into tension, down to -delta_c = -4.2e-5 m here, and its
    # forming and breaking cost 5.4e-6 J, which captures an impact below about 0.04 m/s.
    "jkr_separates": dict(speed=0.1, angle=0.0, spin=0.0, friction=False, sigma=0.0,
                          gamma=5.0, adhesion="jkr", duration=0.01),
    "jkr_sticks": dict(speed=0.02, angle=0.0, spin=0.0, friction=False, sigma=0.0, gamma=5.0,
                       adhesion="jkr", duration=0.02),
    "jkr_unequal_separates": dict(speed=0.1, angle=0.0, spin=0.0, friction=False, sigma=0.0,
                                  gamma=5.0, adhesion="jkr", radius2=0.005, duration=0.01),
    # Without the dashpot (whose half-step evaluation in LAMMPS differs at first order) the two
    # codes integrate the same force with the same leapfrog: the rebound agrees to round-off.
    "jkr_undamped_separates": dict(speed=0.1, angle=0.0, spin=0.0, friction=False, sigma=0.0,
                                   gamma=5.0, adhesion="jkr", eta=0.0, duration=0.01),
}
ETA = 0.3      # [kg/s] normal dashpot
K_T = 2e4      # [N/m]
MU = 0.5
K_ROLL = 10.0  # [N/m] LAMMPS' rolling pseudo-spring
MU_ROLL = 0.1


def lammps(case, dt, workdir):
    radius2 = case.get("radius2", RADIUS)
    (x1, y1, z1), (x2, y2, z2) = geometry(case["angle"], radius2)
    v = case["speed"]
    if case.get("gamma"):
        normal = f"{case.get('adhesion', 'dmt')} {E} {case.get('eta', ETA)} {NU} {case['gamma']}"
    elif case["sigma"] > 0.0:
        gamma = case["sigma"] * RADIUS / 2.0
        normal = f"dmt {E} {ETA} {NU} {gamma}"
    else:
        normal = f"hertz/material {E} {ETA} {NU}"
    if case["friction"]:
        tangential = f"tangential linear_history {K_T} 0.0 {MU} rolling sds {K_ROLL} 0.0 {MU_ROLL}"
    elif case.get("adhesion") == "jkr":
        # This LAMMPS sizes the history JKR keeps to know a persistent contact from the tangential
        # model's and overflows with a model that keeps none (fixed upstream in 2023, LAMMPS
        # pull request 3728): a history model with no stiffness and no friction is the same force.
        tangential = "tangential linear_history 0.0 0.0 0.0"
    else:
        tangential = "tangential linear_nohistory 0.0 0.0"
    steps = round(case["duration"] / dt)
    script = f"""units si
atom_style sphere
boundary f f f
region box block -0.1 0.1 -0.1 0.1 -0.1 0.1
create_box 1 box
create_atoms 1 single {x1!r} {y1!r} {z1!r}
create_atoms 1 single {x2!r} {y2!r} {z2!r}
set group all diameter {2 * RADIUS} density {DENSITY}
set atom 2 diameter {2 * radius2} density {DENSITY}
velocity all set 0 0 0
set atom 1 vx {0.5 * v}
set atom 2 vx {-0.5 * v}
set atom 1 omega 0 {case['spin']} 0
pair_style granular
pair_coeff * * {normal} damping velocity {tangential}
comm_modify vel yes
neighbor 0.002 bin
fix 1 all nve/sphere
timestep {dt!r}
run {steps}
write_dump all custom final.txt id x y z vx vy vz omegax omegay omegaz modify sort id format float %.17g
"""
    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, "in.lmp"), "w") as f:
        f.write(script)
    subprocess.run([LMP, "-in", "in.lmp", "-log", "none", "-screen", "none"], cwd=workdir,
                   check=True, timeout=120)
    with open(os.path.join(workdir, "final.txt")) as f:
        lines = f.read().splitlines()
    start = lines.index(next(l for l in lines if l.startswith("ITEM: ATOMS"))) + 1
    return [[float(v) for v in line.split()[1:]] for line in lines[start:start + 2]]


def ours(cli, case, dt, workdir):
    radius2 = case.get("radius2", RADIUS)
    (x1, y1, z1), (x2, y2, z2) = geometry(case["angle"], radius2)
    v = case["speed"]
    friction = case["friction"]
    scene = f"""[run]
duration = {case['duration']!r}
output_interval = {case['duration']!r}
time_step = {dt!r}
[contact]
youngs_modulus = {E}
poisson_ratio = {NU}
normal_damping = {case.get('eta', ETA)}
no_attraction = false
slip_lever = "radius"
tensile_strength = {case['sigma']}
surface_energy = {case.get('gamma', 0.0)}
adhesion = "{case.get('adhesion', 'dmt')}"
jkr_rupture = "{'pull_off' if case.get('adhesion') == 'jkr' else 'turning_point'}"
tangential_stiffness = {K_T if friction else 0.0}
friction = {MU if friction else 0.0}
rolling_stiffness = {K_ROLL * R_EFF ** 2 if friction else 0.0}
rolling_friction = {MU_ROLL if friction else 0.0}
[[grains.grain]]
position = [{x1!r}, {y1!r}, {z1!r}]
velocity = [{0.5 * v}, 0.0, 0.0]
angular_velocity = [0.0, {case['spin']}, 0.0]
radius = {RADIUS}
density = {DENSITY}
[[grains.grain]]
position = [{x2!r}, {y2!r}, {z2!r}]
velocity = [{-0.5 * v}, 0.0, 0.0]
radius = {radius2}
density = {DENSITY}
"""
    os.makedirs(workdir, exist_ok=True)
    path = os.path.join(workdir, "scene.toml")
    with open(path, "w") as f:
        f.write(scene)
    out = os.path.join(workdir, "out")
    subprocess.run([cli, "run", path, "--out", out, "--quiet"], check=True, capture_output=True)
    rows = list(csv.DictReader(open(os.path.join(out, "grains_000001.csv"))))
    keys = ["x_m", "y_m", "z_m", "vx_m_s", "vy_m_s", "vz_m_s", "wx_rad_s", "wy_rad_s", "wz_rad_s"]
    return [[float(r[k]) for k in keys] for r in rows]


def separated(state, radius2=RADIUS):
    d = math.dist(state[0][:3], state[1][:3])
    return d > RADIUS + radius2


def difference(a, b, speed):
    """Largest difference of the velocities (over the impact speed) and spins (over speed / r)."""
    worst = 0.0
    for ga, gb in zip(a, b):
        for k in range(3, 6):
            worst = max(worst, abs(ga[k] - gb[k]) / speed)
        for k in range(6, 9):
            worst = max(worst, abs(ga[k] - gb[k]) * RADIUS / speed)
    return worst


@pytest.mark.parametrize("name", list(CASES))
def test_same_outcome_as_lammps_and_converging_with_the_step(cli, tmp_path, name):
    case = CASES[name]
    diffs = []
    for dt in (1e-6, 5e-7):
        ref = lammps(case, dt, tmp_path / f"lmp_{dt}")
        mine = ours(cli, case, dt, tmp_path / f"ours_{dt}")
        r2 = case.get("radius2", RADIUS)
        assert separated(mine, r2) == separated(ref, r2), \
            f"{name}: stick/separate differ at dt={dt}"
        diffs.append(difference(mine, ref, case["speed"]))
    if name.endswith("_sticks"):
        assert not separated(mine, case.get("radius2", RADIUS))
        return  # a stuck pair rings on; its phase at the end is not an outcome to compare
    assert diffs[0] < 1e-3, f"{name}: difference {diffs[0]:.2e} at dt = 1e-6 s"
    if case.get("eta") == 0.0:
        assert max(diffs) < 1e-10, f"{name}: {diffs}"
    # LAMMPS' half-step dashpot makes it first order: the gap must close as dt halves (unless
    # it is already at round-off).
    assert diffs[1] < diffs[0] or diffs[0] < 1e-7, f"{name}: {diffs}"
