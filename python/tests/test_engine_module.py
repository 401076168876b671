"""regolith.Simulation: a scene built from numpy arrays runs in Python with the CLI's bits,
conserves energy in an elastic collision, snapshots and checkpoints continue bit for bit, and
bad input raises ValueError naming it."""

import csv
import json
import pathlib
import subprocess

import numpy as np
import pytest

import regolith

ROOT = pathlib.Path(__file__).resolve().parents[2]
TINY = ROOT / "examples" / "lune" / "tiny_lune.toml"


def head_on(folder, damping=None, gravity=None, duration=0.02):
    """Three 2 cm grains: a head-on pair at 0.2 m/s and a third drifting towards them."""
    contact = {"youngs_modulus": 1e8, "poisson_ratio": 0.25}
    if damping:
        contact.update(damping)
    return regolith.write_scene(
        folder, positions=[[-0.0105, 0.0, 0.0], [0.0105, 0.0, 0.0], [0.0, 0.0215, 0.0]],
        radii=[0.01, 0.01, 0.01], density=3200.0,
        velocities=[[0.1, 0.0, 0.0], [-0.1, 0.0, 0.0], [0.0, -0.05, 0.0]],
        run={"duration": duration, "output_interval": duration / 4, "max_impact_speed": 0.2},
        contact=contact, gravity=gravity)


def last_grains(out):
    rows = list(csv.DictReader(open(sorted(out.glob("grains_*.csv"))[-1])))
    rows.sort(key=lambda r: int(r["id"]))
    return (np.array([[float(r[k]) for k in ("x_m", "y_m", "z_m")] for r in rows]),
            np.array([[float(r[k]) for k in ("vx_m_s", "vy_m_s", "vz_m_s")] for r in rows]))


def test_a_scene_built_in_python_runs_with_the_bits_of_regolith_run(cli, tmp_path):
    scene = head_on(tmp_path / "scene", {"damping": "linear_dashpot", "normal_damping": 0.3},
                    gravity=[0.0, -0.5, 0.0])
    sim = regolith.Simulation(scene)
    taken = sim.run()
    assert taken == sim.steps > 100
    proc = subprocess.run([cli, "run", scene, "--out", tmp_path / "cli", "--quiet"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    x, v = last_grains(tmp_path / "cli")
    # Grain CSVs carry 17 significant digits: equal floats, not close ones.
    assert np.array_equal(sim.positions, x) and np.array_equal(sim.velocities, v)
    assert list(sim.ids) == [0, 1, 2]


def test_an_elastic_collision_keeps_its_energy_to_second_order_in_the_step(tmp_path):
    # Two equal grains head on, no damping, no friction: the collision is elastic, so the
    # velocities swap and the energy after it equals the energy before. Leapfrog's error after
    # the contact is second order in dt / t_c (t_c the Hertz contact time, 1.252 ms at 0.2 m/s):
    # below (dt / t_c)^2 at each step, and falling as the step is refined.
    t_c = 1.252e-3
    errors = []
    for fraction in (50, 100, 200):
        scene = regolith.write_scene(
            tmp_path / f"pair{fraction}", positions=[[-0.0105, 0, 0], [0.0105, 0, 0]],
            radii=[0.01, 0.01], velocities=[[0.1, 0, 0], [-0.1, 0, 0]],
            run={"duration": 0.02, "output_interval": 0.005, "time_step": t_c / fraction},
            contact={"youngs_modulus": 1e8, "poisson_ratio": 0.25})
        sim = regolith.Simulation(scene)
        m = sim.masses
        p0 = (m[:, None] * sim.velocities).sum(axis=0)
        e0 = sim.energy()["total"]
        sim.run()
        errors.append(abs(sim.energy()["total"] / e0 - 1))
        assert errors[-1] < fraction ** -2.0
        # Equal and opposite pair forces: momentum (0 here; each grain's m v is 1.3e-3) kept to
        # rounding.
        assert np.allclose((m[:, None] * sim.velocities).sum(axis=0), p0, atol=1e-18)
        assert sim.velocities[0, 0] < 0 < sim.velocities[1, 0]  # swapped
    assert errors[-1] < errors[0] / 10


def test_snapshots_and_checkpoints_continue_bit_for_bit(tmp_path):
    sim = regolith.Simulation(head_on(tmp_path / "s", {"damping": "linear_dashpot",
                                                        "normal_damping": 0.3}))
    sim.step(150)
    snap = sim.snapshot()
    sim.save_checkpoint(str(tmp_path / "c.ckpt"))
    sim.step(300)
    a = sim.positions
    sim.restore(snap)
    sim.step(300)
    assert np.array_equal(sim.positions, a)
    other = regolith.Simulation(head_on(tmp_path / "s2", {"damping": "linear_dashpot",
                                                          "normal_damping": 0.3}))
    other.load_checkpoint(str(tmp_path / "c.ckpt"))
    other.step(300)
    assert np.array_equal(other.positions, a) and other.steps == 450
    # A callback sees the run and may stop it.
    seen = []
    sim.run(until=sim.time + 50 * sim.time_step, callback=lambda s: seen.append(s.steps) or len(seen) < 2,
            every=10)
    assert seen == [460, 470]
    # Velocities can be set (in id order); fixed grains would keep theirs.
    sim.velocities = np.zeros((3, 3))
    assert not sim.velocities.any()


def test_bad_input_raises_value_error_naming_it(tmp_path):
    with pytest.raises(ValueError, match="positions must have shape"):
        regolith.write_scene(tmp_path / "a", positions=[0.0, 0.0, 0.0], radii=[0.01])
    with pytest.raises(ValueError, match="radii must have shape"):
        regolith.write_scene(tmp_path / "b", positions=[[0, 0, 0], [1, 0, 0]], radii=[0.01] * 3)
    with pytest.raises(ValueError, match="finite"):
        regolith.write_scene(tmp_path / "c", positions=[[np.nan, 0, 0]], radii=[0.01])
    bad = regolith.write_scene(tmp_path / "d", positions=[[0, 0, 0]], radii=[0.01],
                               run={"duration": 0.01, "output_interval": 0.01, "speling": 1})
    with pytest.raises(ValueError, match="speling"):
        regolith.Simulation(bad)
    sim = regolith.Simulation(head_on(tmp_path / "e"))
    with pytest.raises(ValueError, match=r"velocities must have shape \(3, 3\)"):
        sim.velocities = np.zeros((2, 3))
    with pytest.raises(ValueError):
        sim.step(-1)


def test_a_lune_runs_and_resumes_from_python(tmp_path):
    out = tmp_path / "lune"
    assert regolith.run_lune(str(TINY), out=str(out)) == "finished"
    assert (out / "summary.json").is_file() and (out / "final_grains.csv").is_file()
    with pytest.raises(ValueError, match="has finished"):
        regolith.run_lune(str(out), resume=True)


def test_a_progress_callback_sees_the_run_and_can_stop_it(tmp_path):
    seen = []

    def until_the_run_stage(p):
        seen.append(p)
        return p["stage"] != "run"  # False: checkpoint and stop

    out = tmp_path / "lune"
    assert regolith.run_lune(str(TINY), out=str(out), progress=until_the_run_stage,
                             progress_interval=0.02) == "stopped"
    assert seen and seen[-1]["stage"] == "run" and seen[0]["stages"] == seen[-1]["stages"]
    assert all(a["time_s"] <= b["time_s"] for a, b in zip(seen, seen[1:]))
    assert not (out / "summary.json").exists()
    # An exception in the callback stops the run the same way and is raised to the caller.
    def fails(p):
        raise KeyError("from the callback")

    with pytest.raises(KeyError, match="from the callback"):
        regolith.run_lune(str(out), resume=True, progress=fails, progress_interval=0.001)
    assert regolith.run_lune(str(out), resume=True) == "finished"
    assert (out / "summary.json").is_file()


def test_a_python_checkpoint_is_continued_by_regolith_run_to_the_same_bits(cli, tmp_path):
    scene = head_on(tmp_path / "scene", {"damping": "linear_dashpot", "normal_damping": 0.3},
                    gravity=[0.0, -0.5, 0.0])
    whole = subprocess.run([cli, "run", scene, "--out", tmp_path / "whole", "--quiet"],
                           capture_output=True, text=True)
    assert whole.returncode == 0, whole.stderr
    sim = regolith.Simulation(scene)
    sim.step(333)  # mid-collision: the contact history must travel in the checkpoint
    ckpt = tmp_path / "py.ckpt"
    sim.save_checkpoint(str(ckpt))
    cont = subprocess.run([cli, "run", scene, "--from", ckpt, "--out", tmp_path / "cont",
                           "--quiet"], capture_output=True, text=True)
    assert cont.returncode == 0, cont.stderr
    # The continued run ends where the uninterrupted one does, to the last bit (17 digits).
    x0, v0 = last_grains(tmp_path / "whole")
    x1, v1 = last_grains(tmp_path / "cont")
    assert np.array_equal(x0, x1) and np.array_equal(v0, v1)
    first = sorted((tmp_path / "cont").glob("grains_*.csv"))[0]
    assert float(next(csv.DictReader(open(first)))["time_s"]) == sim.time
    record = json.loads((tmp_path / "cont" / "run.json").read_text())
    assert record["sessions"][0]["started_from"]["steps"] == 333


def test_regolith_run_refuses_a_checkpoint_of_another_scene(cli, tmp_path):
    scene = head_on(tmp_path / "a")
    other = head_on(tmp_path / "b", duration=0.03)  # another run.duration: another scene
    sim = regolith.Simulation(other)
    sim.step(10)
    sim.save_checkpoint(str(tmp_path / "b.ckpt"))
    proc = subprocess.run([cli, "run", scene, "--from", tmp_path / "b.ckpt", "--out",
                           tmp_path / "out"], capture_output=True, text=True)
    assert proc.returncode == 2 and "written from another scene" in proc.stderr
    assert not (tmp_path / "out").exists()
    done = regolith.Simulation(scene)
    done.run()
    done.save_checkpoint(str(tmp_path / "done.ckpt"))
    proc = subprocess.run([cli, "run", scene, "--from", tmp_path / "done.ckpt", "--out",
                           tmp_path / "out"], capture_output=True, text=True)
    assert proc.returncode == 2 and "nothing is left to run" in proc.stderr


def test_views_read_the_engine_memory_and_keep_it_from_moving(tmp_path):
    sim = regolith.Simulation(head_on(tmp_path / "s"))
    sim.step(50)
    v = sim.views()
    order = np.argsort(v["ids"])
    assert np.array_equal(v["positions"][order], sim.positions)
    assert np.array_equal(v["velocities"][order], sim.velocities)
    assert np.array_equal(v["masses"][order], sim.masses)
    with pytest.raises(ValueError, match="read-only"):
        v["positions"][0, 0] = 1.0
    # A setter writes in place: the view sees it at once.
    sim.velocities = np.zeros((3, 3))
    assert not v["velocities"].any()
    with pytest.raises(RuntimeError, match="still alive"):
        sim.step()
    x = v["positions"].copy()
    del v
    sim.step()  # no view left: the engine may move again
    assert sim.steps == 51 and x.shape == (3, 3)


def test_write_scene_replaces_no_file_unless_asked(tmp_path):
    mine = tmp_path / "scene.toml"
    mine.write_text("# the user's own scene\n")
    with pytest.raises(FileExistsError, match="nothing written"):
        regolith.write_scene(tmp_path, positions=[[0.0, 0.0, 0.0]], radii=[0.01])
    assert mine.read_text() == "# the user's own scene\n"
    assert not (tmp_path / "grains.csv").exists()
    scene = regolith.write_scene(tmp_path, positions=[[0.0, 0.0, 0.0]], radii=[0.01],
                                 run={"duration": 0.01}, overwrite=True)
    assert regolith.Simulation(scene).grain_count == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["grains.csv", "scene.toml"]
