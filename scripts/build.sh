#!/usr/bin/env bash
# Configures and builds regolith (Release) into BUILD_DIR (default: build/).
# Extra arguments go to CMake's configure step, e.g. -DREGOLITH_SANITIZE=ON.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build_dir="${BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build_dir" -DCMAKE_BUILD_TYPE="${BUILD_TYPE:-Release}" "$@" >/dev/null
cmake --build "$build_dir" --parallel "$(nproc)"
