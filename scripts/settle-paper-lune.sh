#!/usr/bin/env bash
# Install, build, and settle the paper's 5000-grain lune (examples/lune/paper_lune.toml) into
# OUT (default out/lune-settled). Interrupted (Ctrl-C)? Run it again: it resumes from the last
# checkpoint. Pass further `regolith settle` options after OUT.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$root/out/lune-settled}"
shift || true
"$root/scripts/setup.sh"
"$root/scripts/build.sh"
regolith="${BUILD_DIR:-$root/build}/app/regolith"
if [[ -f "$out/config.resolved.toml" && ! -f "$out/summary.json" ]]; then
  exec "$regolith" settle --resume "$out" "$@"
fi
if [[ -f "$out/summary.json" ]]; then
  echo "$out holds a finished settle; remove it to settle again" >&2
  exit 0
fi
exec "$regolith" settle "$root/examples/lune/paper_lune.toml" --out "$out" "$@"
