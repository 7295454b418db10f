#!/usr/bin/env bash
# Prints the layer-to-layer include matrix of src/ahtsim (row: including layer, column:
# included layer; the order is cmake/layers.cmake) and exits non-zero if any include points
# up. Needs only cmake, like the build, which runs the same check before compiling.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
exec cmake -DROOT="$root/src/ahtsim" -DMODE=matrix -P "$root/cmake/check_layers.cmake"
