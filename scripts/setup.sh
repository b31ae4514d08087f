#!/usr/bin/env bash
# Install the Debian 12 packages driftstrip needs (only those missing), then configure and build.
# Used by scripts/run.sh and scripts/test.sh. SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
packages=(build-essential cmake ninja-build ccache pkg-config libcgal-dev libassimp-dev libeigen3-dev
          libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev libfmt-dev zlib1g-dev gzip
          python3 python3-dev pybind11-dev python3-numpy python3-xarray python3-netcdf4 python3-pytest python3-matplotlib)
# scripts/test.sh also needs Debian's chromium (headless) to look at the HTML output as a browser shows it.
[ "${DRIFTSTRIP_TEST_TOOLS:-0}" = 1 ] && packages+=(chromium)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "driftstrip: installing ${missing[*]}" >&2
  sudo_cmd=""
  [ "$(id -u)" -ne 0 ] && sudo_cmd="sudo"
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get update -qq
  $sudo_cmd env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# ccache keyed on paths relative to the source tree, so that a clone elsewhere reuses the cache.
export CCACHE_BASEDIR="$root"
export CCACHE_NOHASHDIR=1
build="${DRIFTSTRIP_BUILD_DIR:-$root/build}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
# With arguments: only those targets (scripts/run.sh builds the program alone).
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build "$build" --parallel "$(nproc)" "${targets[@]}"
# `import driftstrip` for Debian's python3: a .pth file in its site folder names the built package. Only as root and
# only on Debian's own python3 (a virtual environment or another interpreter is left alone).
if [ -f "$build/python/driftstrip/__init__.py" ] && [ "$(id -u)" -eq 0 ] && [ -x /usr/bin/python3 ]; then
  site=$(/usr/bin/python3 -c 'import sysconfig; print(sysconfig.get_path("purelib", "posix_local") if "posix_local" in sysconfig.get_scheme_names() else "")' 2>/dev/null || true)
  [ -n "$site" ] || site=/usr/local/lib/python3/dist-packages
  mkdir -p "$site" && echo "$build/python" > "$site/driftstrip.pth"
fi
