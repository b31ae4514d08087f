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

TEST(Cli, OffsetsRefuseBadArgumentsAndLeaveNoFile) {
  const std::string out = ::testing::TempDir() + "/driftstrip_cli_offsets.off";
  std::filesystem::remove(out);
  for (const std::string bad : {"--drift 90", "--stations 1", "--draft 12", "--drift 5 --format xml", "--draft -1"}) {
    const std::string args = bad.find("--draft") == std::string::npos ? " --draft 9.5 " + bad : " " + bad;
    const RunResult r = run("offsets " + kSr108 + args + " -o " + out);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out;
    EXPECT_NE(r.out.find("error:"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << bad;
  }
  const RunResult ok = run("offsets " + kSr108 + " --draft 9.5 --drift 5 --stations 12 -o " + out);
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_TRUE(std::filesystem::exists(out));
  const std::string svg = ::testing::TempDir() + "/driftstrip_cli.svg";
  const RunResult s = run("svg " + out + " -o " + svg);
  EXPECT_EQ(s.status, 0) << s.out;
  EXPECT_TRUE(std::filesystem::exists(svg));
  const RunResult bad = run("svg " + kSr108 + " -o " + svg + ".2");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("not a driftstrip offset file"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(svg + ".2"));
}

}  // namespace
