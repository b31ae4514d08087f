#!/usr/bin/env bash
# The main job on the bundled SR108 default: installs what is missing, builds, checks the mesh,
# prints its hydrostatics and solves examples/sr108_drift.toml into out/sr108 (README.md).
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh" driftstrip
exe="${DRIFTSTRIP_BUILD_DIR:-$root/build}/apps/driftstrip"
out="$root/out/sr108"
mkdir -p "$root/out"
rm -rf "$out"   # our own output folder from an earlier run
"$exe" check "$root/meshes/sr108.stl"
"$exe" hydrostatics "$root/meshes/sr108.stl" --draft 9.5 --lpp 175
"$exe" solve "$root/examples/sr108_drift.toml" -o "$out"
"$exe" check "$root/meshes/sr108.stl" > "$out/check.txt"
"$exe" hydrostatics "$root/meshes/sr108.stl" --draft 9.5 --lpp 175 --json > "$out/hydrostatics.json"
echo "driftstrip: results in $out (open $out/README.txt; the files are listed in README.md)"
