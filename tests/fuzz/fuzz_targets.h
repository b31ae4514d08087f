// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// One entry point per text parser, shared by the libFuzzer programs (tests/fuzz/fuzz_*.cpp,
// built with -DDRIFTSTRIP_BUILD_FUZZERS=ON and clang) and by the corpus regression test that the
// README's test command runs (tests/fuzz/corpus_test.cpp). A parser may reject its input only
// with InputError; anything else (another exception, a crash, a sanitizer report, a broken
// round trip) is a defect.
#include <cstdint>
#include <algorithm>
#include <cstdlib>
#include <string>

#include "apps/case_file.h"
#include "geometry/loft.h"
#include "geometry/offset_table.h"

namespace driftstrip::fuzz {

[[noreturn]] inline void defect(const char* what) {
  std::fprintf(stderr, "fuzz defect: %s\n", what);
  std::abort();
}

inline void offsets(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  OffsetTable t;
  try {
    t = parse_offset_table(text, "fuzz.off");
  } catch (const InputError&) {
    return;
  }
  // A table that parses must survive write -> read -> write byte for byte.
  const std::string a = offset_table_to_text(t);
  const std::string b = offset_table_to_text(parse_offset_table(a, "fuzz-roundtrip.off"));
  if (a != b) defect("offset table write -> read -> write differs");
  (void)offset_table_to_csv(t);
  (void)offset_table_to_pdstrip(t);
  (void)offset_table_to_half_breadth_table(t, 4);
}

inline void contour(const std::uint8_t* data, std::size_t size) {
  try {
    const SectionPiece p = parse_contour_csv(std::string(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    if (!(p.area_m2() > 0)) defect("accepted contour without positive area");
  } catch (const InputError&) {
  }
}

inline void mgf(const std::uint8_t* data, std::size_t size) {
  try {
    const SectionOffsets o = parse_mgf(std::string(reinterpret_cast<const char*>(data), size), "fuzz.mgf");
    if (o.sections.size() < 2) defect("accepted .mgf with fewer than two sections");
    if (o.sections.size() <= 64) {
      // about 200 lofted stations whatever the length, so that one input stays cheap
      const double length = o.sections.back().x_m - o.sections.front().x_m;
      LoftOptions opt{6, std::max(1e-3, length / 200)};
      (void)loft(o, opt);
    }
  } catch (const InputError&) {
  }
}

inline void case_file(const std::uint8_t* data, std::size_t size) {
  try {
    (void)app::parse_case(std::string(reinterpret_cast<const char*>(data), size), "/nonexistent/fuzz/case.toml", false);
  } catch (const InputError&) {
  }
}

}  // namespace driftstrip::fuzz
