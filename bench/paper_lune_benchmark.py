#!/usr/bin/python3
"""The paper's run as the headline figure: the paper's lune (examples/lune/paper_lune.toml, 5000
grains on the 1.7 m body, at the body's own gravity) timed on each thread count, and the wall time
of the paper's cohesionless run projected from it.

It settles the bed once (kept in --out and reused), then holds it at Omega_c for --hold simulated
seconds with `regolith simulate` on 1 and 2 threads (OMP_NUM_THREADS), in rounds that alternate
the thread counts, and reads each hold's wall and simulated time from its summary.json. The
projection: the settling's wall time plus, at the measured wall seconds per simulated second,
the paper's protocol for B = 0 (100 s at 0.9 Omega_c, the raise to Omega_c, a 30000 s hold).

Usage: bench/paper_lune_benchmark.py [--hold 10] [--repeats 3] [--threads 1 2]
"""

import argparse
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
PAPER_LUNE = ROOT / "examples" / "lune" / "paper_lune.toml"
# The paper's cohesionless protocol [simulated s]: 100 s at 0.9 Omega_c, then Omega_c held 30000 s.
PAPER_RUN_SECONDS = 100.0 + 30000.0


def processor():
    for line in open("/proc/cpuinfo"):
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown"


def stage(summary, name):
    for s in summary["stages"]:
        if s["stage"] == name:
            return s
    raise SystemExit(f"no stage {name!r} in the summary")


def regolith(binary, args, threads=None):
    env = dict(os.environ)
    if threads is not None:
        env["OMP_NUM_THREADS"] = str(threads)
    proc = subprocess.run([binary, *map(str, args), "--quiet"], env=env, capture_output=True,
                          text=True)
    if proc.returncode != 0:
        raise SystemExit(f"regolith {' '.join(map(str, args))} failed ({proc.returncode}):\n"
                         f"{proc.stderr}")


def settled_bed(binary, out):
    """The paper's settled bed in out/settled (settled here once, then reused): its folder and the
    settling's wall time [s] from its summary."""
    folder = out / "settled"
    summary = folder / "summary.json"
    if not summary.exists():
        print(f"settling the paper's lune into {folder} (about 2.5 min on two cores)...",
              flush=True)
        regolith(binary, ["settle", PAPER_LUNE, "--out", folder, "--overwrite"])
    stages = json.loads(summary.read_text())["stages"]
    return folder, sum(s["wall_s"] for s in stages)


def hold(binary, out, settled, seconds, threads, steps_per_contact=None):
    """Wall seconds per simulated second of a hold at Omega_c on `threads` threads (at the
    run's default time step, or at `steps_per_contact` steps per contact period)."""
    config = out / "hold.toml"
    base = PAPER_LUNE.read_text()
    base = base[:base.index("\n[run]")]  # the paper's body, grains and settling; our own run
    config.write_text(base + f'\n[run]\nsettled = "{settled}"\nspin_over_critical = 1.0\n'
                      f"duration = {seconds}\n" +
                      (f"steps_per_contact = {steps_per_contact}\n" if steps_per_contact else "") +
                      f"\n[output]\nsnapshot_interval = {seconds}\n")
    folder = out / f"hold-{threads}"
    regolith(binary, ["simulate", config, "--out", folder, "--overwrite"], threads)
    run = stage(json.loads((folder / "summary.json").read_text()), "run")
    return run["wall_s"] / run["simulated_s"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--regolith", default=str(ROOT / "build" / "app" / "regolith"))
    parser.add_argument("--out", default=str(ROOT / "build" / "bench-out" / "paper-lune"))
    parser.add_argument("--hold", type=float, default=10.0, help="simulated seconds per hold")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--steps-per-contact", type=float, nargs="*", default=[],
                        help="also time these run.steps_per_contact (e.g. 50, the old default)")
    args = parser.parse_args()
    out = pathlib.Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    settled, settle_wall = settled_bed(args.regolith, out)
    print(f"paper lune: {PAPER_LUNE.relative_to(ROOT)}, settled in {settle_wall:.0f} s wall; "
          f"holds of {args.hold:g} s at Omega_c, {args.repeats} rounds alternating "
          f"{', '.join(map(str, args.threads))} threads; {processor()}, {os.cpu_count()} CPUs",
          flush=True)
    cases = [(t, None) for t in args.threads] + [(t, n) for n in args.steps_per_contact
                                                   for t in args.threads]
    per = {c: [] for c in cases}
    for _ in range(args.repeats):
        for t, n in cases:
            per[(t, n)].append(hold(args.regolith, out, settled, args.hold, t, n))
    base = args.threads[0]
    for t, n in cases:
        v = per[(t, n)]
        median = statistics.median(v)
        ratio = "" if t == base else (
            "; speed-up per round over {} thread{}: {:.2f} ({:.2f}-{:.2f})".format(
                base, "s" if base > 1 else "",
                *(lambda r: (statistics.median(r), min(r), max(r)))(
                    [a / b for a, b in zip(per[(base, n)], v)])))
        hours = (settle_wall + median * PAPER_RUN_SECONDS) / 3600.0
        step = "the default step" if n is None else f"steps_per_contact = {n:g}"
        print(f"  {t} thread{'s' if t > 1 else ' '}, {step}: {median:.3f} wall s per simulated s "
              f"(min {min(v):.3f}, max {max(v):.3f}){ratio}; the paper's cohesionless run "
              f"(settle, 100 s at 0.9 Omega_c, 30000 s at Omega_c) projected at "
              f"{hours:.1f} h", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
