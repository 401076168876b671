#!/usr/bin/env bash
# The bed benchmark: regolith and, where installed, LAMMPS on the same settled bed, model and
# step count, in one invocation; prints both rates and their ratio (medians of the repeats).
# Usage: bench/run_bed_benchmark.sh [STEPS] [REPEATS]   (default 2000 steps, 3 repeats)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
steps="${1:-2000}"
repeats="${2:-3}"
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
out="$root/build/bench-out"
ours=$("$root/build/bench/regolith_bed_benchmark" --out "$out" --steps "$steps" --repeats "$repeats" --scaling)
echo "$ours"
theirs=$(/usr/bin/python3 "$root/bench/compare_lammps.py" "$out/bed_5000.csv" --steps "$steps" --repeats "$repeats")
echo "$theirs"
ours_rate=$(echo "$ours" | sed -n 's/^regolith grain-steps\/s: median \([^ ]*\).*/\1/p')
lammps_rate=$(echo "$theirs" | sed -n 's/^lammps grain-steps\/s.*median \([^ ]*\).*/\1/p')
if [ -n "$lammps_rate" ]; then
  /usr/bin/python3 -c "print(f'ratio regolith / lammps (1 thread vs 1 rank): {float(\"$ours_rate\") / float(\"$lammps_rate\"):.2f}')"
fi
