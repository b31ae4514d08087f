// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: build with -DDRIFTSTRIP_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++ (docs/robustness.md).
#include "tests/fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  driftstrip::fuzz::contour(data, size);
  return 0;
}
