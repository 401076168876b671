#!/usr/bin/env bash
# The main job: install dependencies, build, and write the theory's figures and tables for the
# paper's parameters plus the survey of every LCDB asteroid into OUT (default: out/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="$(realpath -m "${1:-$root/out}")"

"$root/scripts/setup.sh"
"$root/scripts/build.sh"
regolith="$root/build/app/regolith"
mkdir -p "$out/tables"

echo "== figures (paper: theta = 35 deg; survey: 1 cm grains, sigma_c = 3 Pa, rho = 3200 kg/m^3)"
"$regolith" figures --overwrite --out "$out/figures" --grain-size 0.01 --cohesion 3 --density 3200

echo "== tables"
for bond in 0 0.001 0.3 0.8 1 2; do
  "$regolith" theory failure-spin --bond "$bond" --latitudes 0:90:1 --format csv \
    --output "$out/tables/failure_spin_B$bond.csv"
done
"$regolith" theory phase-diagram --bond-min 1e-4 --bond-max 1e3 --points 141 --format csv \
  --output "$out/tables/phase_diagram.csv"
"$regolith" theory first-failure --bond 0
"$regolith" theory survey --grain-size 0.01 --cohesion 3 --density 3200 --format csv \
  --output "$out/tables/lcdb_survey.csv"

echo
echo "figures: $out/figures"
echo "tables:  $out/tables"
