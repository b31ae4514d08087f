#!/usr/bin/env bash
# All tests: installs what is missing, builds (Release, ccache), runs ctest.
# SPDX-License-Identifier: GPL-3.0-or-later
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DRIFTSTRIP_TEST_TOOLS=1 "$root/scripts/setup.sh"
cd "${DRIFTSTRIP_BUILD_DIR:-$root/build}"
ctest --output-on-failure --parallel "$(nproc)" --timeout 600
