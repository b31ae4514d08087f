#!/usr/bin/env bash
# The main job on the bundled SR108 default: installs what is missing, builds, and writes the
# results into out/sr108 (see README.md). SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
"$root/scripts/setup.sh"
exe="${DRIFTSTRIP_BUILD_DIR:-$root/build}/apps/driftstrip"
out="$root/out/sr108"
mkdir -p "$out"
"$exe" check "$root/meshes/sr108.stl" | tee "$out/check.txt"
"$exe" hydrostatics "$root/meshes/sr108.stl" --draft 9.5 --lpp 175 | tee "$out/hydrostatics.txt"
"$exe" hydrostatics "$root/meshes/sr108.stl" --draft 9.5 --lpp 175 --json > "$out/hydrostatics.json"
echo "driftstrip: results in $out"
