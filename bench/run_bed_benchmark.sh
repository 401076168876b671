#!/usr/bin/env bash
# Issue 4's four measurements in one invocation, regolith and (where installed) LAMMPS on the same
# settled beds, model and step count:
#   1-2. grain-steps/s on 1 and 2 threads (regolith) and 1 and 2 MPI ranks (LAMMPS), both beds,
#        with the ratios, from rounds that alternate the two codes;
#   3.   the 0.3 m bed made 10, 100 and 200 times wider (5e4, 5e5, 1e6 grains): rate per core
#        and memory per grain; and the 0.3 m bed set sliding, its list rebuilt every few steps;
#   4.   the step's breakdown and its ratio to the bare contact kernel in two readings (the law
#        alone on gathered columns; the contact-force pass over the contact list), and both
#        under Google Benchmark.
#   5.   issue 30's: the first bed in three orders (as settled, layered, shuffled) on 1 and 2
#        threads, sorted by the engine and not; the bed beside a busy loop on one core (one
#        thread, two, the default team); collision outcomes against the time step
#        (regolith_time_step_study); and the paper's lune on 1 and 2 threads with the paper
#        run's projected wall time (bench/paper_lune_benchmark.py).
# Usage: bench/run_bed_benchmark.sh [STEPS] [REPEATS]  (default 20000 steps, 3 repeats; about
# 25-35 minutes on a 2-core machine; `bench/run_bed_benchmark.sh 2000 3` takes about 12)
# Every one-thread and one-rank run of both codes is pinned to one CPU, REGOLITH_BENCH_CPU
# (default: the last CPU this shell may use), so that a ratio of one-thread figures compares
# the codes on one core (bench/cpu_pinning.hpp); each CPU's speed is probed before and after.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
steps="${1:-20000}"
repeats="${2:-3}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
out="$root/build/bench-out"
mkdir -p "$out"
cpu="${REGOLITH_BENCH_CPU:-$(/usr/bin/python3 -c 'import os; print(max(os.sched_getaffinity(0)))')}"
"$root/build/bench/regolith_bed_benchmark" --out "$out" --steps "$steps" --repeats "$repeats" \
  --threads 1 2 --widths 0.3 0.1 --moving --scaling --orders --busy-core 10 \
  --json "$out/regolith.json" --cpu "$cpu" --probe-cpus
# The ratios to LAMMPS from rounds that alternate the two codes on the beds settled above.
for width in 0.3 0.1; do
  for ranks in 1 2; do
    /usr/bin/python3 "$root/bench/compare_lammps.py" "$out/bed_$width.csv" --width "$width" \
      --steps "$steps" --repeats "$repeats" --ranks "$ranks" \
      --regolith "$root/build/bench/regolith_bed_benchmark" --cpu "$cpu"
  done
done
# The same on the shuffled bed (written by --orders): the engine sorts it when it loads it, LAMMPS
# by its atom_modify sort default.
for ranks in 1 2; do
  /usr/bin/python3 "$root/bench/compare_lammps.py" "$out/shuffled/bed_0.3.csv" --width 0.3 \
    --steps "$steps" --repeats "$repeats" --ranks "$ranks" \
    --regolith "$root/build/bench/regolith_bed_benchmark" --cpu "$cpu"
done
taskset -c "$cpu" "$root/build/bench/regolith_kernel_benchmark" --benchmark_repetitions="$repeats" \
  --benchmark_report_aggregates_only=true
# Issue 30: collisions against the time step, and the paper's lune with its projection.
"$root/build/bench/regolith_time_step_study" --config "$root/examples/lune/paper_lune.toml"
/usr/bin/python3 "$root/bench/paper_lune_benchmark.py" --regolith "$root/build/app/regolith" \
  --hold 10 --repeats "$repeats" --steps-per-contact 50
# Issue 26: the shapes' surface pass (every centroid against every edge and facet), per model.
"$root/build/bench/regolith_shape_benchmark" --models "$root/data/shapes" --threads 1 2 --repeats 1
