// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of the driftstrip program: exit status and messages as a user sees them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

namespace {

struct RunResult {
  int status;
  std::string out;
};

/// RunResult driftstrip with arguments; stdout and stderr together.
RunResult run(const std::string& args) {
  const std::string cmd = std::string(DRIFTSTRIP_EXE) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p.get())) > 0) out.append(buf.data(), n);
  const int st = pclose(p.release());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : 128, out};
}

const std::string kSr108 = std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/sr108.stl";

TEST(Cli, CheckSr108) {
  const RunResult r = run("check " + kSr108);
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("usable as a hull"), std::string::npos) << r.out;
}

TEST(Cli, HydrostaticsJsonHasTheDocumentedKeys) {
  const RunResult r = run("hydrostatics " + kSr108 + " --draft 9.5 --lpp 175 --json");
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* key : {"volume_m3", "center_of_buoyancy_m", "waterplane_area_m2", "center_of_flotation_m", "bm_transverse_m",
                          "bm_longitudinal_m", "block_coefficient", "waterline_length_m", "waterline_breadth_m",
                          "wetted_surface_m2"})
    EXPECT_NE(r.out.find(std::string("\"") + key + "\""), std::string::npos) << key;
}

TEST(Cli, BadInputExitsNonZeroWithAMessage) {
  RunResult r = run("hydrostatics /nonexistent/hull.stl --draft 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("/nonexistent/hull.stl"), std::string::npos) << r.out;
  r = run("hydrostatics " + kSr108 + " --draft 30");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("above the deck"), std::string::npos) << r.out;
  r = run("hydrostatics " + kSr108 + " --draft -1");
  EXPECT_EQ(r.status, 2) << r.out;
  r = run("check " + kSr108 + " --units parsecs");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("mm, cm, m, in, ft"), std::string::npos) << r.out;
  r = run("frobnicate");
  EXPECT_NE(r.status, 0);
}

}  // namespace
