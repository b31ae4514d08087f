// SPDX-License-Identifier: GPL-3.0-or-later
// Runs every file of the fuzzing corpus (seeds and every input a fuzzer ever found) through its
// parser: the regression half of the fuzzing of docs/robustness.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/fuzz/fuzz_targets.h"

namespace {

namespace fs = std::filesystem;

void run_corpus(const std::string& name, void (*target)(const std::uint8_t*, std::size_t)) {
  const fs::path dir = fs::path(DRIFTSTRIP_SOURCE_DIR) / "tests/fuzz/corpus" / name;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    SCOPED_TRACE(e.path().string());
    target(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(FuzzCorpus, Offsets) { run_corpus("offsets", driftstrip::fuzz::offsets); }
TEST(FuzzCorpus, Contour) { run_corpus("contour", driftstrip::fuzz::contour); }
TEST(FuzzCorpus, Mgf) { run_corpus("mgf", driftstrip::fuzz::mgf); }
TEST(FuzzCorpus, CaseFile) { run_corpus("case", driftstrip::fuzz::case_file); }

}  // namespace
