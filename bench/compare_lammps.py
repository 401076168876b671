"""Runs LAMMPS (Debian's `lmp`, pair granular) on the settled bed written by
regolith_bed_benchmark, with the same contact model, step and step count, and prints its
grain-steps per second (median of the repeats).

Mapping as in python/tests/test_lammps_comparison.py: hertz/material E = 1e7 Pa, nu = 0.25,
damping velocity eta = 0.5 kg/s, tangential linear_history k_t = 5e3 N/m (no tangential
damping), mu = 0.5, rolling sds k_roll = 5e3 N/m, mu_roll = 0.1. The box is periodic in x and y
(5.3 m x WIDTH, as bench/bed_workload.hpp) with a floor: fix wall/gran zplane with the same normal
model, frictionless as ours (LAMMPS' wall stiffness differs from ours by its own mixing; a floor
contact is a small part of a step's work in both codes).

Usage: python3 bench/compare_lammps.py BED.csv --width W --steps N --repeats R [--ranks K]
       [--regolith build/bench/regolith_bed_benchmark] [--cpu C]

With --regolith the two codes run in alternating rounds (regolith on K threads, then LAMMPS on K
ranks, REPEATS times) on the same bed, and each round's ratio is taken from the two figures of
that round: a slow stretch of a shared machine then weighs on both codes, not on one of them.
With --cpu, one-rank and one-thread runs of both codes run on CPU C only: the VM's two vCPUs do
not always run at the same speed (bench/cpu_pinning.hpp), and a round whose two runs the
scheduler put on different ones compared the cores as much as the codes.
"""

import argparse
import csv
import json
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile


def write_inputs(bed, workdir, steps, width):
    rows = list(csv.DictReader(open(bed)))
    with open(os.path.join(workdir, "bed.data"), "w") as f:
        f.write("regolith settled bed\n\n")
        f.write(f"{len(rows)} atoms\n1 atom types\n\n")
        f.write(f"0.0 5.3 xlo xhi\n0.0 {width!r} ylo yhi\n-0.01 1.0 zlo zhi\n\nAtoms # sphere\n\n")
        for k, r in enumerate(rows, start=1):
            f.write(f"{k} 1 {2 * float(r['radius_m'])!r} {float(r['density_kg_m3'])!r} "
                    f"{r['x_m']} {r['y_m']} {r['z_m']}\n")
    model = "hertz/material 1e7 0.5 0.25 damping velocity"
    script = f"""units si
atom_style sphere
boundary p p f
read_data bed.data
pair_style granular
pair_coeff * * {model} tangential linear_history 5e3 0.0 0.5 rolling sds 5e3 0.0 0.1
comm_modify vel yes
neighbor 0.002 bin
neigh_modify every 1 delay 0 check yes
fix 1 all nve/sphere
fix g all gravity 9.81 vector 0 0 -1
fix wz all wall/gran granular {model} tangential linear_nohistory 0.0 0.0 zplane 0.0 NULL
timestep 5e-5
thermo 0
run 10
run {steps}
"""
    with open(os.path.join(workdir, "in.bed"), "w") as f:
        f.write(script)
    return len(rows)


def on_cpu(cpu):
    """A preexec_fn that runs the child on CPU `cpu` only (None: wherever it is put)."""
    if cpu is None:
        return None
    return lambda: os.sched_setaffinity(0, {cpu})


def run_once(lmp, workdir, ranks, cpu):
    command = [lmp, "-in", "in.bed", "-log", "log.lammps", "-screen", "none"]
    if ranks > 1:
        command = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + command
    subprocess.run(command, cwd=workdir, check=True, preexec_fn=on_cpu(cpu))
    log = open(os.path.join(workdir, "log.lammps")).read()
    loops = re.findall(r"Loop time of ([0-9.eE+-]+) on", log)
    return float(loops[-1])  # the timed run, after the warm-up


def regolith_rate(binary, bed, width, steps, threads, cpu):
    """One timing of regolith_bed_benchmark on the bed in BED's folder [grain-steps/s]."""
    with tempfile.TemporaryDirectory() as scratch:
        summary = os.path.join(scratch, "rate.json")
        subprocess.run([binary, "--out", os.path.dirname(os.path.abspath(bed)), "--reuse-beds",
                        "--rates-only", "--steps", str(steps), "--repeats", "1", "--threads",
                        str(threads), "--widths", f"{width:g}", "--json", summary],
                       check=True, stdout=subprocess.DEVNULL, preexec_fn=on_cpu(cpu))
        return json.load(open(summary))[f"{width:g}"][str(threads)]


def spread(values, form=".4g"):
    values = sorted(values)
    return (f"median {statistics.median(values):{form}} (min {values[0]:{form}}, "
            f"max {values[-1]:{form}})")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("bed")
    parser.add_argument("--width", type=float, default=0.3, help="periodic width along y [m]")
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--ranks", type=int, default=1)
    parser.add_argument("--regolith", help="regolith_bed_benchmark: time it in rounds "
                        "alternating with LAMMPS and print the ratio of each round's pair")
    parser.add_argument("--cpu", type=int, help="run one-rank and one-thread runs on this CPU "
                        "only (ignored with --ranks above 1)")
    args = parser.parse_args()
    if args.cpu is not None and args.cpu not in os.sched_getaffinity(0):
        parser.error(f"--cpu {args.cpu}: this process may run on CPUs "
                     f"{sorted(os.sched_getaffinity(0))} only")
    cpu = args.cpu if args.ranks == 1 else None
    lmp = shutil.which("lmp")
    if lmp is None:
        print("lammps: not installed (apt-get install lammps); skipped")
        return 0
    ranks = f"{args.ranks} rank{'s' if args.ranks > 1 else ''}"
    threads = f"{args.ranks} thread{'s' if args.ranks > 1 else ''}"
    ours_rates = []
    with tempfile.TemporaryDirectory() as workdir:
        n = write_inputs(args.bed, workdir, args.steps, args.width)
        rates = []
        for _ in range(args.repeats):
            if args.regolith:
                ours_rates.append(regolith_rate(args.regolith, args.bed, args.width, args.steps,
                                                args.ranks, cpu))
            rates.append(n * args.steps / run_once(lmp, workdir, args.ranks, cpu))
    where = f" on CPU {cpu}" if cpu is not None else ""
    if ours_rates:
        ratios = [a / b for a, b in zip(ours_rates, rates)]
        print(f"alternating rounds{where}, {args.width:g} m bed, {args.steps} steps x "
              f"{args.repeats}: "
              f"regolith {threads} {spread(ours_rates)}; lammps {ranks} {spread(rates)}; "
              f"regolith / lammps per round {spread(ratios, '.2f')}")
        return 0
    print(f"lammps {ranks}{where}: grain-steps/s {spread(rates)}")
    return 0

if __name__ == "__main__":
    sys.exit(main())
