// SPDX-License-Identifier: GPL-3.0-or-later
// End-to-end tests of the driftstrip program: exit status and messages as a user sees them.
#include <gtest/gtest.h>

#include "solver/pipeline/seaway_statistics.h"
#include "apps/operability_output.h"
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/atomic_file.h"
#include "geometry/mesh_io.h"
#include "tests/geometry/test_meshes.h"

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
  for (const char* key :
       {"volume_m3", "center_of_buoyancy_m", "waterplane_area_m2", "center_of_flotation_m", "bm_transverse_m",
        "bm_longitudinal_m", "block_coefficient", "waterline_length_m", "waterline_breadth_m", "wetted_surface_m2"})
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

/// A small valid case around meshes/wigley3.stl; `edit` replaces one line.
std::string write_case(const std::string& name, const std::string& from, const std::string& to) {
  std::string text =
      std::string("[hull]\nmesh = \"") + DRIFTSTRIP_SOURCE_DIR +
      "/meshes/wigley3.stl\"\ndraft_m = 0.1875\nlpp_m = 3.0\n"
      "[mass]\nkg_m = 0.12\nradius_of_gyration_m = { roll = 0.1, pitch = 0.75, yaw = 0.75 }\n"
      "[environment]\nrho_kg_m3 = 1000\n[sections]\nstations = 8\npanels = 20\n"
      "[conditions]\nfroude = [0.2]\nheading_deg = [180, 135]\nwavelength_over_lpp = { from = 0.8, to = 2.0, count = 4 }\n";
  if (!from.empty()) {
    const auto p = text.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    text.replace(p, from.size(), to);
  }
  const std::string path = ::testing::TempDir() + "/" + name;
  FILE* f = fopen(path.c_str(), "w");
  fputs(text.c_str(), f);
  fclose(f);
  return path;
}

/// Replace the first `from` in a file by `to`.
void edit_file(const std::string& path, const std::string& from, const std::string& to) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string t = ss.str();
  const auto p = t.find(from);
  ASSERT_NE(p, std::string::npos) << from;
  t.replace(p, from.size(), to);
  std::ofstream(path) << t;
}

TEST(Cli, SolveWritesTheDocumentedOutputs) {
  const std::string out = ::testing::TempDir() + "/driftstrip_solve_ok";
  std::filesystem::remove_all(out);
  const RunResult r = run("solve " + write_case("ok.toml", "", "") + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  for (const char* f : {"raos.csv", "excitation.csv", "coefficients.csv", "summary.json", "offsets/beta_0.off",
                        "offsets/body_plan.svg", "plots/rao_heave_heading180_fn0.200_travel.svg"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  EXPECT_TRUE(std::filesystem::exists(out + "/README.txt"));
  for (const char* f : {"raos.csv", "excitation.csv", "coefficients.csv"}) {
    std::ifstream csv(out + "/" + f);
    EXPECT_NE(csv.get(), '#') << f << " must start with its header row (pandas.read_csv)";
  }
  std::ifstream in(out + "/raos.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line,
            "drift_deg,heading_deg,froude,speed_m_s,omega_rad_s,omega_e_rad_s,wavelength_over_lpp,frame,mode,amplitude,phase_deg,"
            "amplitude_nondim");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(line.find("nan"), std::string::npos) << line;
    // beta = 0, head seas: sway, roll and yaw are round-off, their phase is written as 0, not noise
    if (line.rfind("0,180,", 0) == 0 && (line.find(",sway,") != std::string::npos || line.find(",yaw,") != std::string::npos)) {
      EXPECT_NE(line.find(",0,"), std::string::npos) << line;
    }
  }
  EXPECT_EQ(rows, 2 * 4 * 2 * 5);  // headings x waves x frames x modes
  // identical results with one and two threads
  const RunResult r1 = run("solve " + write_case("ok.toml", "", "") + " -o " + out + "_t1 --threads 1");
  const RunResult r2 = run("solve " + write_case("ok.toml", "", "") + " -o " + out + "_t2 --threads 2");
  ASSERT_EQ(r1.status, 0);
  ASSERT_EQ(r2.status, 0);
  for (const char* f : {"raos.csv", "excitation.csv", "coefficients.csv"}) {
    std::ifstream a(out + "_t1/" + f), b(out + "_t2/" + f);
    std::stringstream sa, sb;
    sa << a.rdbuf();
    sb << b.rdbuf();
    EXPECT_EQ(sa.str(), sb.str()) << f;
  }
}

TEST(Cli, SolveFromAnOffsetTableMatchesTheMeshSolve) {
  // The user's path mesh -> offsets -> solve: the hydrostatics then come from the stations
  // (midpoint rule), so the results agree with the mesh solve to the station discretisation
  // (24 stations on this pointed Wigley hull: about 1 %; with 8 stations it is 3-6 %).
  const std::string dir = ::testing::TempDir();
  const std::string off = dir + "/w3_beta5.off";
  ASSERT_EQ(run("offsets " + std::string(DRIFTSTRIP_SOURCE_DIR) +
                "/meshes/wigley3.stl --draft 0.1875 --drift 5 --stations 24 -o " + off)
                .status,
            0);
  const std::string from_mesh = write_case("m5.toml", "froude = [0.2]", "froude = [0.2]\ndrift_deg = [5]");
  edit_file(from_mesh, "stations = 8", "stations = 24");
  const std::string mesh_line = "mesh = \"" + std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/wigley3.stl\"";
  const std::string from_off = write_case("o5.toml", mesh_line, "offsets = \"" + off + "\"");
  edit_file(from_off, "froude = [0.2]", "froude = [0.2]\ndrift_deg = [5]");
  ASSERT_EQ(run("solve " + from_mesh + " -o " + dir + "/sm").status, 0);
  const RunResult r = run("solve " + from_off + " -o " + dir + "/so");
  ASSERT_EQ(r.status, 0) << r.out;
  auto heave = [](const std::string& path) {
    std::ifstream in(path);
    std::string line;
    std::vector<double> v;
    while (std::getline(in, line))
      if (line.find(",hull,heave,") != std::string::npos) v.push_back(std::stod(line.substr(line.rfind(',') + 1)));
    return v;
  };
  const auto a = heave(dir + "/sm/raos.csv"), b = heave(dir + "/so/raos.csv");
  ASSERT_EQ(a.size(), b.size());
  ASSERT_FALSE(a.empty());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i], a[i], 0.01 * std::max(a[i], 0.1)) << i;
  // a case asking for another drift angle than the table's is refused
  const std::string other = write_case("o10.toml", mesh_line, "offsets = \"" + off + "\"");
  edit_file(other, "froude = [0.2]", "froude = [0.2]\ndrift_deg = [10]");
  const RunResult bad = run("solve " + other + " -o " + dir + "/sx");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("cut at 5 deg"), std::string::npos) << bad.out;
}

TEST(Cli, OutputFolderWithATrailingSlashIsReplacedSafely) {
  // Review finding: "-o res/" put res/.partial inside res and deleted it on replacement.
  const std::string out = ::testing::TempDir() + "/driftstrip_slash";
  std::filesystem::remove_all(out);
  const std::string c = write_case("slash.toml", "", "");
  ASSERT_EQ(run("solve " + c + " -o " + out + "/").status, 0);
  const RunResult again = run("solve " + c + " -o " + out + "/");  // replaces the earlier result
  EXPECT_EQ(again.status, 0) << again.out;
  EXPECT_TRUE(std::filesystem::exists(out + "/summary.json"));
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
  EXPECT_FALSE(std::filesystem::exists(out + ".old"));
  const RunResult dot = run("solve " + c + " -o .");
  EXPECT_EQ(dot.status, 2) << dot.out;
}

/// Write a mesh made in the test to TempDir()/name and return its path.
std::string write_mesh(const std::string& name, const driftstrip::TriangleMesh& m) {
  const std::string path = ::testing::TempDir() + "/" + name;
  driftstrip::write_file_atomic(path, driftstrip::mesh_to_string(m, driftstrip::mesh_format_from_path(path)));
  return path;
}

TEST(Cli, HullBelowTheBaselineKeepsTheDraftAndSaysSo) {
  // A 100 x 10 m box whose bottom lies 0.5 m below the baseline (a skeg or dome would do the same): at
  // --draft 4 the waterline is z = 4 (not 3.5 m above the lowest point), V = 100 * 10 * 4.5 = 4500 m^3.
  driftstrip::TriangleMesh m = driftstrip::testing::box_mesh(100, 10, 8, 2, -50);
  for (auto& v : m.vertices) v.z() -= 0.5;
  const std::string path = write_mesh("driftstrip_below_baseline.stl", m);
  const RunResult r = run("hydrostatics " + path + " --draft 4 --lpp 100");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("volume                       4500 m^3"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("KB 1.75 m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("reaches 0.5 m below the baseline z = 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--keel-to-zero"), std::string::npos) << r.out;
  // with the keel moved to the baseline the same draft is 4 m of box
  const RunResult k = run("hydrostatics " + path + " --draft 4 --lpp 100 --keel-to-zero");
  EXPECT_NE(k.out.find("volume                       4000 m^3"), std::string::npos) << k.out;
  EXPECT_EQ(k.out.find("below the baseline"), std::string::npos) << k.out;
}

TEST(Cli, OriginAtTheSternIsNamedWithTheFix) {
  const std::string path = write_mesh("driftstrip_stern_origin.stl", driftstrip::testing::box_mesh(120, 12, 8, 2, 0.0));
  const RunResult r = run("hydrostatics " + path + " --draft 4 --lpp 120");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--translate -60,0,0"), std::string::npos) << r.out;
  const RunResult o = run("offsets " + path + " --draft 4 --drift 5 --stations 8 -o " + ::testing::TempDir() + "/stern.off");
  EXPECT_NE(o.out.find("--translate -60,0,0"), std::string::npos) << o.out;
}

TEST(Cli, EveryCommandRunsTheSameCheck) {
  // Two boxes overlapping below the waterline: check refuses the mesh, and so do hydrostatics, offsets
  // and solve (exit 1), naming faces and coordinates, unless the defect is accepted by name.
  driftstrip::TriangleMesh m = driftstrip::testing::box_mesh(10, 2, 2, 1, -5);
  const driftstrip::TriangleMesh b = driftstrip::testing::box_mesh(2, 1, 1, 1, -1);
  const int n = static_cast<int>(m.vertices.size());
  for (auto v : b.vertices) m.vertices.push_back(v + Eigen::Vector3d(0, 0.9, 0.5));
  for (const auto& f : b.faces) m.faces.push_back({f[0] + n, f[1] + n, f[2] + n});
  const std::string path = write_mesh("driftstrip_crossing.stl", m);
  const RunResult c = run("check " + path);
  EXPECT_EQ(c.status, 1) << c.out;
  EXPECT_NE(c.out.find("pairs of intersecting faces"), std::string::npos) << c.out;
  EXPECT_NE(c.out.find(" at ("), std::string::npos) << c.out;
  const RunResult j = run("check " + path + " --json");
  EXPECT_NE(j.out.find("\"kind\": \"self-intersections\""), std::string::npos) << j.out;
  EXPECT_NE(j.out.find("\"centroids_m\""), std::string::npos) << j.out;
  for (const std::string& cmd : {"hydrostatics " + path + " --draft 1", "offsets " + path + " --draft 1 --stations 6"}) {
    const RunResult r = run(cmd);
    EXPECT_EQ(r.status, 1) << cmd << ": " << r.out;
    EXPECT_NE(r.out.find("--accept-defects self-intersections"), std::string::npos) << r.out;
  }
  // solve, on one thread and on two: the hull is refused by name before any solve, and no output is left
  const std::string case_path = ::testing::TempDir() + "/driftstrip_crossing.toml";
  {
    std::ofstream f(case_path);
    f << "[hull]\nmesh = \"" << path << "\"\ndraft_m = 1.0\nlpp_m = 10.0\n[mass]\nkg_m = 0.6\n"
      << "radius_of_gyration_m = { roll = 0.7, pitch = 2.5, yaw = 2.5 }\n[sections]\nstations = 6\npanels = 20\n"
      << "[conditions]\nfroude = [0.1]\nheading_deg = [180, 90]\nwavelength_over_lpp = { from = 0.5, to = 2.0, count = 4 }\n";
  }
  for (const char* threads : {"1", "2"}) {
    const std::string out = ::testing::TempDir() + "/driftstrip_crossing_out" + threads;
    std::filesystem::remove_all(out);
    const RunResult r = run("solve " + case_path + " -o " + out + " --threads " + threads);
    EXPECT_EQ(r.status, 1) << threads << ": " << r.out;
    EXPECT_NE(r.out.find("pairs of intersecting faces"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--accept-defects self-intersections"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << threads;
  }
  const RunResult ok = run("hydrostatics " + path + " --draft 1 --accept-defects self-intersections");
  EXPECT_EQ(ok.status, 0) << ok.out;
  EXPECT_NE(ok.out.find("[accepted: --accept-defects self-intersections]"), std::string::npos) << ok.out;
  const RunResult unknown = run("hydrostatics " + path + " --draft 1 --accept-defects holes");
  EXPECT_EQ(unknown.status, 2) << unknown.out;
  EXPECT_NE(unknown.out.find("unknown defect 'holes'"), std::string::npos) << unknown.out;
}

TEST(Cli, Dtmb5415AtItsDesignDraft) {
  // SOURCES.md of the optional hull collection (section 3), at T = 6.15 m above the baseline: V 8,386 m^3,
  // KB 3.66 m, BMt 5.82 m; the sonar dome reaches z = -3.02 m, and the 8 crossing face pairs lie above z = 15.9 m,
  // so at this draft they are not tested.
  const std::string path = std::string(DRIFTSTRIP_SHARED_DIR) + "/hulls/dtmb5415_fullscale_navaltoolbox.stl";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "optional external hull not present: " << path;
  const RunResult r = run("hydrostatics " + path + " --draft 6.15 --json");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("\"volume_m3\": 8386.4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"kb_m\": 3.66"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("3.023 m below the baseline"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("intersecting"), std::string::npos) << r.out;
  const RunResult c = run("check " + path);  // without a waterline every face counts
  EXPECT_EQ(c.status, 1) << c.out;
  EXPECT_NE(c.out.find("8 pairs of intersecting faces"), std::string::npos) << c.out;
}

/// The JSON of a file.
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(Cli, OvertakenWavesAreSolvedAndNaturalPeriodsAreTheShips) {
  // Following and quartering seas at Fn 0.3: the short waves are overtaken (omega_e < 0) and solved, not
  // skipped; at zero speed the natural periods are the ship's own whatever the drift angles of the case.
  const std::string out = ::testing::TempDir() + "/driftstrip_following";
  const std::string c = write_case("following.toml", "heading_deg = [180, 135]\nwavelength_over_lpp = { from = 0.8, to = 2.0, count = 4 }",
                                   "heading_deg = [0, 45]\nwavelength_over_lpp = { from = 0.3, to = 2.0, count = 6 }\nfroude = [0.3]");
  edit_file(c, "froude = [0.2]\n", "");
  const RunResult r = run("solve " + c + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string summary = slurp(out + "/summary.json");
  EXPECT_NE(summary.find("\"skipped_waves\": 0"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("\"overtaken_waves\": 0"), std::string::npos) << summary;
  const std::string raos = slurp(out + "/raos.csv");
  EXPECT_EQ(raos.find("nan"), std::string::npos);
  EXPECT_EQ(std::count(raos.begin(), raos.end(), '\n'), 1 + 2 * 6 * 2 * 5) << "every wave of the case has an answer";

  auto periods = [&](const std::string& drift) {
    const std::string cz = write_case("zero.toml", "froude = [0.2]", "froude = [0.0]\ndrift_deg = " + drift);
    const std::string o = ::testing::TempDir() + "/driftstrip_zero";
    std::filesystem::remove_all(o);
    const RunResult z = run("solve " + cz + " -o " + o);
    EXPECT_EQ(z.status, 0) << z.out;
    const std::string s = slurp(o + "/summary.json");
    const auto a = s.find("\"natural_period_s\""), b = s.find('}', a);
    return s.substr(a, b - a);
  };
  const std::string p0 = periods("[0]");
  EXPECT_NE(p0.find("roll"), std::string::npos) << p0;
  EXPECT_EQ(periods("[30, 60]"), p0);
}

TEST(Cli, PdstripExportWithItsInputFile) {
  // --format pdstrip --pdstrip-case: the geometry and a pdstrip.inp beside it whose records are those
  // pdstrip.f90 reads (docs/formats.md#offset-table-pdstrip---format-pdstrip).
  const std::string dir = ::testing::TempDir() + "/driftstrip_pdstrip";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string c = write_case("pd.toml", "", "");
  const RunResult r = run("offsets " + std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/wigley3.stl --draft 0.1875 --drift 5 --stations 10 "
                          "--format pdstrip --points 30 -o " + dir + "/hull.pdstrip --pdstrip-case " + c);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 12 stations"), std::string::npos) << r.out;
  const std::string geo = slurp(dir + "/hull.pdstrip");
  EXPECT_EQ(geo.rfind("12 F 0.1875\n", 0), 0u) << geo.substr(0, 40);
  std::istringstream inp(slurp(dir + "/pdstrip.inp"));
  std::vector<std::string> lines;
  for (std::string l; std::getline(inp, l);) lines.push_back(l);
  ASSERT_EQ(lines.size(), 16u) << "records 1-9 and 11-17 of pdstrip.f90 (no drag coefficients with steepness 0, no seaways with lsign = f)";
  EXPECT_EQ(lines[0], "0 t t f");
  EXPECT_EQ(lines[4], "'hull.pdstrip'");
  EXPECT_EQ(lines[7].rfind("0 0 0 0 0 0 0 0 0 0 0 0 ", 0), 0u) << "one flow-separation flag per section";
  std::istringstream mass(lines[6]);
  double m, xg, yg, zg;
  mass >> m >> xg >> yg >> zg;
  EXPECT_NEAR(zg, 0.12 - 0.1875, 1e-9) << "KG - T: z from the waterline";
  EXPECT_EQ(lines[14].rfind("4 ", 0), 0u) << "the case's four wave lengths";
  EXPECT_EQ(lines[15].rfind("1 1.08", 0), 0u) << "one speed, Fn 0.2 of L = 3 m";
  const RunResult bad = run("offsets " + std::string(DRIFTSTRIP_SOURCE_DIR) + "/meshes/wigley3.stl --draft 0.1875 --stations 10 "
                            "--format pdstrip --points 200 -o " + dir + "/x.pdstrip");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("--points must be from 5 to 100"), std::string::npos) << bad.out;
}

/// Whitespace-separated numbers of every line of a file.
std::vector<std::vector<double>> numeric_rows(const std::string& path) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(slurp(path));
  for (std::string l; std::getline(in, l);) {
    std::istringstream ls(l);
    std::vector<double> r;
    for (double v; ls >> v;) r.push_back(v);
    rows.push_back(r);
  }
  return rows;
}

TEST(Cli, WamitFilesReadBackByTheFormatsDefinition) {
  // WAMIT v7 numeric output (docs/formats.md#wamit-files), read as OpenFAST's HydroDyn reads it: no header;
  // .1 "PER I J Abar [Bbar]" with the blocks PER = -1 and 0 first, Abar = A / rho, Bbar = B / (rho omega) with
  // ULEN = 1; .3 "PER BETA I Mod Pha Re Im" with Xbar = X / (rho g A); .hst "I J Cbar", Cbar = C / (rho g).
  const std::string out = ::testing::TempDir() + "/driftstrip_wamit";
  std::filesystem::remove_all(out);
  const std::string c = write_case("wamit.toml", "froude = [0.2]", "froude = [0.0]");
  edit_file(c, "[sections]", "[output]\nwamit = true\n[sections]");
  const RunResult r = run("solve " + c + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  const std::string root = out + "/wamit/beta0_fn0.000";
  const double rho = 1000;
  const auto one = numeric_rows(root + ".1");
  ASSERT_EQ(one.size(), 25u * (2 + 4)) << "blocks -1, 0 and the four frequencies, 25 mode pairs each";
  EXPECT_EQ(one[0][0], -1.0);
  EXPECT_EQ(one[0].size(), 4u);
  EXPECT_EQ(one[25][0], 0.0);
  EXPECT_EQ(one[50].size(), 5u);
  std::set<double> periods1;
  for (std::size_t k = 50; k < one.size(); ++k) periods1.insert(one[k][0]);
  const auto three = numeric_rows(root + ".3");
  ASSERT_EQ(three.size(), 4u * 2 * 5) << "waves x headings x modes";
  std::set<double> periods3;
  for (const auto& row : three) {
    ASSERT_EQ(row.size(), 7u);
    periods3.insert(row[0]);
    EXPECT_NEAR(row[3], std::hypot(row[5], row[6]), 2e-6 * row[3] + 1e-12) << "Mod and Re, Im agree";
  }
  EXPECT_EQ(periods1, periods3) << "OpenFAST matches the periods of .3 to those of .1 exactly";
  // against the CSV files: heave-heave added mass, and the heave force of the first row
  std::istringstream coef(slurp(out + "/coefficients.csv"));
  std::string line;
  std::getline(coef, line);
  double a33 = NAN, w33 = NAN;
  while (std::getline(coef, line))
    if (line.find(",heave,heave,") != std::string::npos) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
      w33 = std::stod(cells[3]);
      a33 = std::stod(cells[6]);
      break;
    }
  bool found = false;
  for (std::size_t k = 50; k < one.size(); ++k)
    if (std::abs(one[k][0] - 2 * M_PI / w33) < 1e-5 * one[k][0] && one[k][1] == 3 && one[k][2] == 3) {
      EXPECT_NEAR(one[k][3], a33 / rho, 1e-6 * std::abs(a33 / rho));
      found = true;
    }
  EXPECT_TRUE(found);
  const auto hst = numeric_rows(root + ".hst");
  ASSERT_EQ(hst.size(), 25u);
  EXPECT_EQ(hst[6][0], 3.0);
  EXPECT_EQ(hst[6][1], 3.0);
  // C33 = rho g Awp: the Wigley III waterplane, Cw 0.693 (Journee 1992), L 3 m, B 0.3 m
  EXPECT_NEAR(hst[6][2], 0.693 * 3.0 * 0.3, 0.01 * 0.693 * 3.0 * 0.3);
  EXPECT_TRUE(std::filesystem::exists(root + ".4"));
  EXPECT_TRUE(std::filesystem::exists(root + ".frc"));
}

TEST(Cli, SeawayStatistics) {
  // [[seaway]]: statistics.csv with every motion of every drift angle and speed per sea state; a long-crested sea at a
  // heading the case does not solve is refused with its line; energy outside the computed frequencies is warned.
  const std::string out = ::testing::TempDir() + "/driftstrip_seaways";
  std::filesystem::remove_all(out);
  // (the case's own frequencies: with auto_frequencies the spectra's range would be added and nothing left outside)
  const std::string c = write_case("seaways.toml", "froude = [0.2]", "froude = [0.2]\nauto_frequencies = false");
  edit_file(c, "[sections]", "[[points]]\nname = \"bow\"\nx_m = 1.4\ny_m = 0\nz_m = 0.25\n"
                             "[[seaway]]\nname = \"head\"\nhs_m = 0.05\ntp_s = 1.6\nmain_heading_deg = 180\n"
                             "[[seaway]]\nname = \"spread\"\nspectrum = \"ittc\"\nhs_m = 0.05\ntz_s = 1.2\nmain_heading_deg = 160\n"
                             "spreading = \"cos-2s\"\ns = 10\n[sections]");
  const RunResult r = run("solve " + c + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("lies outside the computed frequencies"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the solved headings carry"), std::string::npos) << r.out;  // two headings cannot hold cos-2s
  const std::string csv = slurp(out + "/statistics.csv");
  EXPECT_EQ(csv.rfind("seaway,spectrum,hs_m,main_heading_deg,drift_deg,froude,speed_m_s,point,frame,quantity,unit,rms,significant,", 0), 0u);
  // seaways x drift x speed x (motions in two frames + the point's 7 quantities)
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 1 * 1 * (2 * 5 + driftstrip::kPointQuantities));
  EXPECT_NE(csv.find(",bow,hull,relative_motion_z,m,"), std::string::npos) << csv;
  EXPECT_EQ(csv.find("nan"), std::string::npos);
  EXPECT_NE(csv.find("head,jonswap,0.05,180,0,0.2,"), std::string::npos) << csv.substr(0, 400);
  EXPECT_NE(csv.find(",bow,hull,acceleration_z,m/s^2,"), std::string::npos) << csv;
  const std::string bad = write_case("seaways_bad.toml", "", "");
  edit_file(bad, "[sections]", "[[seaway]]\nhs_m = 1\ntp_s = 8\nmain_heading_deg = 90\n[sections]");
  const RunResult b = run("solve " + bad + " -o " + out + "_bad");
  EXPECT_EQ(b.status, 2) << b.out;
  EXPECT_NE(b.out.find("[seaway] main_heading_deg: a long-crested sea travels at one of [conditions] heading_deg"), std::string::npos)
      << b.out;
  // two sea states of one name could not be told apart in the outputs (and [equilibrium] would sum both)
  const std::string twice = write_case("seaways_twice.toml", "", "");
  edit_file(twice, "[sections]",
            "[[seaway]]\nname = \"head\"\nhs_m = 1\ntp_s = 8\nmain_heading_deg = 180\n"
            "[[seaway]]\nname = \"head\"\nhs_m = 2\ntp_s = 9\nmain_heading_deg = 180\n[sections]");
  const RunResult t = run("solve " + twice + " -o " + out + "_twice");
  EXPECT_EQ(t.status, 2) << t.out;
  EXPECT_NE(t.out.find("[seaway] name: 'head' names an earlier [[seaway]] too"), std::string::npos) << t.out;
}

TEST(Cli, RollDampingTableShowsTheDampingUsed) {
  // roll_damping.csv: with the fraction model (0.05 of critical, the default) the added part is exactly 0.05 of
  // the critical damping 2 sqrt(C44 (M44 + A44)) that the table's own total / fraction implies
  const std::string out = ::testing::TempDir() + "/driftstrip_roll_damping";
  std::filesystem::remove_all(out);
  const RunResult r = run("solve " + write_case("rd.toml", "", "") + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(out + "/roll_damping.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "drift_deg,froude,speed_m_s,heading_deg,omega_rad_s,omega_e_rad_s,model,roll_amplitude_deg,iterations,converged,"
                  "b44_potential_n_m_s,b44_friction_n_m_s,b44_eddy_n_m_s,b44_lift_n_m_s,b44_bilge_keel_n_m_s,b44_other_n_m_s,"
                  "b44_added_n_m_s,b44_total_n_m_s,b44_hat_total,fraction_of_critical_total");
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    ASSERT_EQ(cells.size(), 20u) << line;
    EXPECT_EQ(cells[6], "fraction");
    const double other = std::stod(cells[15]), added = std::stod(cells[16]), total = std::stod(cells[17]), fraction = std::stod(cells[19]);
    EXPECT_EQ(other, added);
    EXPECT_NEAR(added / (total / fraction), 0.05, 1e-8) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2 * 4);  // headings x waves
}

TEST(Cli, IkedaRollDampingWithBilgeKeelsIteratedPerWave) {
  // [damping] model = "ikeda" with bilge keels and wave_amplitude_m: every wave converges, the components add up to
  // the added damping, the roll amplitude is the roll the RAO gives in waves of 2 cm, and the keels add damping.
  const std::string out = ::testing::TempDir() + "/driftstrip_ikeda";
  auto solve = [&](const std::string& damping) {
    std::filesystem::remove_all(out);
    const RunResult r = run("solve " + write_case("ik.toml", "[conditions]", damping + "\n[conditions]") + " -o " + out);
    EXPECT_EQ(r.status, 0) << r.out;
    std::istringstream in(slurp(out + "/roll_damping.csv"));
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) {
      std::vector<std::string> cells;
      std::stringstream ss(line);
      for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
      rows.push_back(cells);
    }
    return rows;
  };
  const auto naked = solve("[damping]\nmodel = \"ikeda\"\nwave_amplitude_m = 0.02");
  const auto keels = solve("[damping]\nmodel = \"ikeda\"\nwave_amplitude_m = 0.02\n"
                           "[[damping.bilge_keel]]\nx_aft_m = -0.4\nx_fore_m = 0.4\nbreadth_m = 0.01");
  ASSERT_EQ(naked.size(), 8u);
  ASSERT_EQ(keels.size(), 8u);
  for (std::size_t i = 0; i < naked.size(); ++i) {
    const auto& k = keels[i];
    EXPECT_EQ(k[6], "ikeda");
    EXPECT_EQ(k[9], "true");
    const double parts = std::stod(k[11]) + std::stod(k[12]) + std::stod(k[13]) + std::stod(k[14]) + std::stod(k[15]);
    EXPECT_NEAR(parts, std::stod(k[16]), 1e-8 * std::stod(k[16]));
    EXPECT_EQ(std::stod(naked[i][14]), 0.0);
    EXPECT_GT(std::stod(k[14]), 0.0);
    EXPECT_GT(std::stod(k[16]), std::stod(naked[i][16]));
  }
}

TEST(Cli, BadCaseFilesNameTheKeyAndLeaveNoOutput) {
  struct Bad {
    std::string from, to, expect;
    int status = 2;  // 2 bad input; 1 understood but unusable (docs/conventions.md)
  };
  const std::vector<Bad> cases = {
      {"draft_m = 0.1875", "", "draft_m: missing"},
      {"kg_m = 0.12", "kg_M = 0.12", "kg_m: missing: the height of the centre of gravity above the baseline (m) (line 6 has the "
                                     "unknown key 'kg_M': did you mean 'kg_m'?)"},
      {"froude = [0.2]", "frode = [0.2]", "did you mean 'froude'?"},
      {"stations = 8", "stations = 8\npanel = 30", "unknown key 'panel': did you mean 'panels'?"},
      {"draft_m = 0.1875", "draft_m = 0.5", "bad.toml:3: [hull] draft_m: the waterline z = 0.500000 m is at or above the top"},
      {"draft_m = 0.1875", "waterline_z_m = 0.1875\ndraft_m = 0.1875", "give draft_m or waterline_z_m, not both"},
      {"draft_m = 0.1875", "draft_m = -1", "draft_m: must be positive"},
      {"draft_m = 0.1875", "draft_m = \"deep\"", "expected a number"},
      {"kg_m = 0.12", "kg_m = 0.5", "bad.toml:6: [mass] kg_m = 0.5 m is at or above the transverse metacentre", 1},
      {"froude = [0.2]", "froude = []", "the list is empty"},
      {"stations = 8", "stations = 8\nstatoins = 9", "unknown key 'statoins'"},
      {"[environment]", "[enviroment]", "unknown table or key 'enviroment'"},
      {"lpp_m = 3.0", "lpp_m = = 3.0", "not valid TOML"},
      {"heading_deg = [180, 135]", "heading_deg = [180, 135]\ndrift_deg = [95]", "between -90 and 90"},
      {"heading_deg = [180, 135]", "heading_deg = [180, 180]", "a value is repeated"},
      {"[conditions]", "[damping]\nmodel = \"ikeda\"\n[conditions]", "depends on the roll amplitude: give roll_amplitude_deg"},
      {"[conditions]", "[damping]\nmodel = \"ikda\"\n[conditions]", "must be \"fraction\", \"ikeda\" or \"simplified-ikeda\""},
      {"[conditions]", "[damping]\nmodel = \"ikeda\"\nroll_critical_fraction = 0.1\nroll_amplitude_deg = 5\n[conditions]",
       "belongs to model = \"fraction\""},
      {"[conditions]", "[damping]\nmodel = \"ikeda\"\nroll_amplitude_deg = 5\nwave_amplitude_m = 1\n[conditions]", "give one of"},
      {"[conditions]", "[damping]\nmodel = \"ikeda\"\nroll_amplitude_deg = 5\n[[damping.bilge_keel]]\nx_aft_m = 1\nx_fore_m = 0\nbreadth_m = 0.01\n[conditions]",
       "x_fore_m: must be forward of x_aft_m"},
  };
  const std::string out = ::testing::TempDir() + "/driftstrip_solve_bad";
  for (const auto& c : cases) {
    std::filesystem::remove_all(out);
    const std::string path = write_case("bad.toml", c.from, c.to);
    const RunResult r = run("solve " + path + " -o " + out);
    EXPECT_EQ(r.status, c.status) << c.to << ": " << r.out;
    EXPECT_NE(r.out.find(c.expect), std::string::npos) << c.to << ": " << r.out;
    EXPECT_NE(r.out.find("bad.toml"), std::string::npos) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.to;
    EXPECT_FALSE(std::filesystem::exists(out + ".partial")) << c.to;
  }
}

TEST(Cli, InterruptLeavesNoOutput) {
  const std::string out = ::testing::TempDir() + "/driftstrip_solve_int";
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(DRIFTSTRIP_EXE) + " solve " + DRIFTSTRIP_SOURCE_DIR + "/examples/sr108_drift.toml -o " +
                          out + " --threads 1 >/dev/null 2>&1 & pid=$!; sleep 0.5; kill -INT $pid; wait $pid; echo $?";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  char buf[64] = {};
  ASSERT_NE(fgets(buf, sizeof buf, p.get()), nullptr);
  EXPECT_EQ(std::string(buf), "130\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out + ".partial"));
}

TEST(Cli, SectionSemicircleAndBadInput) {
  RunResult r = run("section --semicircle 1 --omega 0.99,1.98 --rho 1000 --g 9.81");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("omega_rad_s,mode_i,mode_j,added_mass,damping"), std::string::npos);
  r = run("section --semicircle 1 --omega -1");
  EXPECT_EQ(r.status, 2) << r.out;
  r = run("section --semicircle 1 --omega nan");
  EXPECT_EQ(r.status, 2) << r.out;
  // oblique seas through STF's sectional f + h; at 90 deg both ways must agree (strip.cpp's
  // diffraction matches the direct 2D solve to 2e-4, tests/solver/strip/strip_test.cpp)
  r = run("section --rectangle 2 1 --omega 2 --excitation-heading 45,90,89.999");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("2,45,heave,"), std::string::npos) << r.out;
  auto amplitude = [&](const std::string& key) {
    const auto p = r.out.find(key);
    EXPECT_NE(p, std::string::npos) << key;
    const std::string line = r.out.substr(p, r.out.find('\n', p) - p);
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    return std::stod(cells.at(7));
  };
  EXPECT_NEAR(amplitude("2,89.999,heave,"), amplitude("2,90,heave,"), 2e-3 * amplitude("2,90,heave,"));
  EXPECT_NEAR(amplitude("2,89.999,sway,"), amplitude("2,90,sway,"), 2e-3 * amplitude("2,90,sway,"));
  // with -o each table is a file of its own, starting with its header row
  const std::string f = ::testing::TempDir() + "/driftstrip_section.csv";
  r = run("section --rectangle 2 1 --omega 2 --excitation-heading 90 -o " + f);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(slurp(f).rfind("omega_rad_s,mode_i,mode_j,added_mass,damping\n", 0), 0u) << slurp(f);
  const std::string x = slurp(::testing::TempDir() + "/driftstrip_section_excitation.csv");
  EXPECT_EQ(x.rfind("omega_rad_s,heading_deg,mode,", 0), 0u) << x;
  EXPECT_EQ(std::count(x.begin(), x.end(), '\n'), 4);
}

}  // namespace

namespace driftstrip::app {
namespace {

TEST(Cli, DampingSubcommandTablesTheComponentsAndPlotsThem) {
  const std::string csv = ::testing::TempDir() + "/driftstrip_damping.csv";
  std::filesystem::remove(csv);
  const std::string ikeda = write_case("dmp.toml", "[conditions]", "[damping]\nmodel = \"ikeda\"\nwave_amplitude_m = 0.02\n[conditions]");
  // the amplitude: the case's wave amplitude is for solve; damping wants one roll amplitude
  RunResult r = run("damping " + ikeda + " -o " + csv);
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("give --roll-amplitude-deg"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(csv));
  r = run("damping " + ikeda + " --roll-amplitude-deg 8 -o " + csv);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(csv));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("drift_deg,froude,speed_m_s,omega_rad_s,omega_hat,roll_amplitude_deg,model,b44_potential_n_m_s,", 0), 0u);
  int rows = 0;
  while (std::getline(in, line)) {
    std::vector<std::string> c;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
    ASSERT_EQ(c.size(), 22u) << line;
    EXPECT_EQ(c[5], "8");
    EXPECT_EQ(c[6], "ikeda");
    double sum = 0;
    for (int k = 7; k <= 12; ++k) sum += std::stod(c[static_cast<std::size_t>(k)]);
    EXPECT_NEAR(sum, std::stod(c[13]), 1e-8 * std::stod(c[13])) << line;
    EXPECT_GT(std::stod(c[9]), 0.0);  // eddy making at 8 deg
    ++rows;
  }
  EXPECT_EQ(rows, 4);  // one drift angle x one speed x four frequencies
  const std::string svg = ::testing::TempDir() + "/driftstrip_damping_beta0_fn0.200.svg";
  ASSERT_TRUE(std::filesystem::exists(svg));
  EXPECT_NE(slurp(svg).find("+ eddy making"), std::string::npos);
}

}  // namespace
}  // namespace driftstrip::app

namespace driftstrip::app {
namespace {

TEST(Cli, OperabilityWithNordforskCriteriaAndAScatterDiagram) {
  // [operability] with the NORDFORSK preset and a scatter diagram: operability.csv has one limiting Hs per drift,
  // speed, heading and period with the governing criterion; operability_scatter.csv the share below it; polar plots
  const std::string dir = ::testing::TempDir();
  const std::string scatter = dir + "/driftstrip_scatter.csv";
  std::ofstream(scatter) << "hs_m,period_s,weight\n0.02,1.2,3\n0.5,1.2,1\n0.03,1.6,4\n";
  const std::string ops = "[[points]]\nname = \"bridge\"\nx_m = -1.0\ny_m = 0.0\nz_m = 0.3\n[operability]\ncriteria = \"nordforsk-merchant\"\n"
                          "bow_freeboard_m = 0.06\nscatter = \"" + scatter + "\"\n";
  const std::string out = dir + "/driftstrip_operability";
  std::filesystem::remove_all(out);
  const std::string good = write_case("op.toml", "[conditions]", "[conditions]");
  edit_file(good, "count = 4 }\n", "count = 4 }\n" + ops);
  const RunResult r = run("solve " + good + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(out + "/operability.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "drift_deg,froude,speed_m_s,heading_deg,spectrum,period_s,hs_limit_m,governing");
  int rows = 0;
  while (std::getline(in, line)) {
    EXPECT_NE(line.find(",jonswap,"), std::string::npos) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 2 * 2);  // headings x periods (one drift, one speed)
  const std::string share = slurp(out + "/operability_scatter.csv");
  EXPECT_EQ(share.rfind("drift_deg,froude,speed_m_s,heading_deg,operability_percent\n", 0), 0u) << share;
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/limiting_hs_beta0_T1.2.svg"));
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/operability_beta0.svg"));
  EXPECT_NE(slurp(out + "/index.html").find("plots/operability_beta0.svg"), std::string::npos);
  // a bad scatter line names the file and the line, and nothing is written
  std::ofstream(scatter) << "hs_m,period_s,weight\n0.02,1.2,3\n0.5;1.2;1\n";
  std::filesystem::remove_all(out);
  const RunResult bad = run("solve " + good + " -o " + out);
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("driftstrip_scatter.csv:3: expected three numbers"), std::string::npos) << bad.out;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace driftstrip::app

namespace driftstrip::app {
namespace {

/// The comma-separated cells of one CSV line.
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
  return cells;
}

TEST(Cli, SolveByBothDriftMethods) {
  // drift_method = ["asm", "tau"]: the ASM's outputs in the folder, the tau method's in tau/, both side by side in
  // drift_methods.csv; at beta = 0 the two are the same strip method, wave for wave
  const std::string out = ::testing::TempDir() + "/driftstrip_both_methods";
  std::filesystem::remove_all(out);
  const std::string path = write_case("both.toml", "froude = [0.2]", "froude = [0.2]\ndrift_deg = [0, 5]\ndrift_method = [\"asm\", \"tau\"]");
  const RunResult r = run("solve " + path + " -o " + out + " --netcdf " + out + "_both.nc");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(out + "_both.nc"));
  EXPECT_TRUE(std::filesystem::exists(out + "_both_tau.nc"));
  for (const char* f : {"raos.csv", "drift_methods.csv", "tau/raos.csv", "tau/summary.json", "tau/coefficients.csv",
                        "plots/drift_methods_roll_heading135_fn0.200.svg"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  std::ifstream in(out + "/drift_methods.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("method,drift_deg,heading_deg,", 0), 0u) << line;
  // the tau method's rows at beta = 5 are its own (not the ASM's), as many as the ASM's
  std::set<std::string> asm_rows;
  std::vector<std::string> tau_rows;
  while (std::getline(in, line)) {
    const auto c = csv_cells(line);
    ASSERT_EQ(c.size(), 13u) << line;
    if (c[1] != "5") continue;
    if (c[0] == "asm") {
      asm_rows.insert(line.substr(4));
    } else {
      tau_rows.push_back(line.substr(4));
    }
  }
  EXPECT_EQ(asm_rows.size(), tau_rows.size());
  int same = 0;
  for (const std::string& r : tau_rows) same += asm_rows.count(r) > 0;
  EXPECT_LT(same, static_cast<int>(tau_rows.size()) / 2) << "the tau method's beta = 5 rows look like the ASM's";
  // no mean wave forces by the tau method: its folder's drift_forces.csv has no beta = 5 rows, the ASM's has
  auto rows_at_5 = [](const std::string& file) {
    std::ifstream f(file);
    std::string l;
    int n = 0;
    std::getline(f, l);
    while (std::getline(f, l)) n += l.rfind("5,", 0) == 0;
    return n;
  };
  EXPECT_GT(rows_at_5(out + "/drift_forces.csv"), 0);
  EXPECT_EQ(rows_at_5(out + "/tau/drift_forces.csv"), 0);
  EXPECT_TRUE(std::filesystem::exists(out + "/tau/README.txt"));
  std::ifstream summary(out + "/tau/summary.json");
  std::stringstream ss;
  ss << summary.rdbuf();
  EXPECT_NE(ss.str().find("\"drift_method\": \"tau\""), std::string::npos);
  // a bad method, a repeated one, and the tau method from an offset file are input errors naming the key
  RunResult bad = run("solve " + write_case("bad_method.toml", "froude = [0.2]", "froude = [0.2]\ndrift_method = \"strip\"") + " -o " + out + "_bad");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("drift_method"), std::string::npos) << bad.out;
  bad = run("solve " + write_case("rep_method.toml", "froude = [0.2]", "froude = [0.2]\ndrift_method = [\"tau\", \"tau\"]") + " -o " + out + "_bad");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("repeated"), std::string::npos) << bad.out;
  bad = run("equilibrium " + write_case("eq_tau.toml", "froude = [0.2]", "froude = [0.2]\ndrift_method = \"tau\"") + " -o " + out + "_eq");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("drift_method"), std::string::npos) << bad.out;
}

TEST(Cli, SectionInACrossFlow) {
  // all nine pairs; the sway-heave coupling the stream makes on a symmetric section changes sign with the stream
  // (mirror symmetry, tests/solver/section/cross_flow_section_test.cpp)
  auto coupling = [](const std::string& out) {
    for (std::stringstream ss(out); !ss.eof();) {
      std::string line;
      std::getline(ss, line);
      const auto c = csv_cells(line);
      if (c.size() == 5 && c[1] == "sway" && c[2] == "heave") return std::stod(c[3]);
    }
    ADD_FAILURE() << out;
    return 0.0;
  };
  const RunResult f = run("section --semicircle 1 --omega 2 --cross-flow-m-s 0.3");
  ASSERT_EQ(f.status, 0) << f.out;
  const RunResult b = run("section --semicircle 1 --omega 2 --cross-flow-m-s -0.3");
  ASSERT_EQ(b.status, 0) << b.out;
  EXPECT_GT(std::abs(coupling(f.out)), 10.0);
  EXPECT_NEAR(coupling(f.out), -coupling(b.out), 1e-6 * std::abs(coupling(f.out)));
  EXPECT_NEAR(coupling(run("section --semicircle 1 --omega 2").out), 0.0, 1e-6);
  // tau = omega W / g = 1/4 exactly: the critical frequency, a clear input error
  const RunResult c = run("section --semicircle 1 --omega 2 --cross-flow-m-s 1.22625");
  EXPECT_EQ(c.status, 2) << c.out;
  EXPECT_NE(c.out.find("critical"), std::string::npos) << c.out;
  // the exciting forces in the stream: as the stream vanishes, the beam-sea rows tend to the exact still-water
  // diffraction's (the interior points 2 % of the beam below the waterline make the rest, measured 4e-7 here)
  auto amplitudes = [](const std::string& out) {
    std::vector<double> v;
    bool table = false;
    for (std::stringstream ss(out); !ss.eof();) {
      std::string line;
      std::getline(ss, line);
      if (line.rfind("omega_rad_s,heading_deg", 0) == 0) table = true;
      const auto c = csv_cells(line);
      if (table && c.size() == 9 && c[1] == "90") v.push_back(std::stod(c[7]));
    }
    return v;
  };
  const RunResult still = run("section --rectangle 2 1 --omega 2 --excitation-heading 90,135");
  const RunResult faint = run("section --rectangle 2 1 --omega 2 --excitation-heading 90,135 --cross-flow-m-s 1e-6");
  ASSERT_EQ(faint.status, 0) << faint.out;
  const std::vector<double> a0 = amplitudes(still.out), a1 = amplitudes(faint.out);
  ASSERT_EQ(a0.size(), 3u);
  ASSERT_EQ(a1.size(), 3u);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(a1[j], a0[j], 1e-5 * a0[j]) << "mode " << j;
}

/// `driftstrip equilibrium` on write_case(name, from, to) with `tables` added after the wave lengths, into a fresh
/// folder under TempDir. @return the run and the output folder
std::pair<RunResult, std::string> run_equilibrium_case(const std::string& name, const std::string& from, const std::string& to,
                                                       const std::string& tables) {
  const std::string out = ::testing::TempDir() + "/driftstrip_" + name + "_out";
  std::filesystem::remove_all(out);
  const std::string path = write_case(name + ".toml", from, to);
  edit_file(path, "count = 4 }\n", "count = 4 }\n" + tables);
  return {run("equilibrium " + path + " -o " + out), out};
}

TEST(Cli, EquilibriumReSolvesTheWaveDriftForceAtItsAngle) {
  // a given force and a beam sea's drift force, which depends on beta: the ship is solved at the balance's angle until
  // it moves by less than 0.001 deg; the wave force in equilibrium.csv is then the one solved there (hull axes: the
  // travel-frame force of seaway_drift_forces.csv turned by beta), and the balance holds
  const auto [r, out] = run_equilibrium_case("eqsea", "heading_deg = [180, 135]", "heading_deg = [90]\ndrift_deg = [0, 1]",
                                             "[[seaway]]\nname = \"beam\"\nhs_m = 0.05\ntp_s = 1.2\nmain_heading_deg = 90\n"
                                             "[equilibrium]\nlateral_force_n = 2\nseaway = \"beam\"\n");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("the angle within 0.001 deg"), std::string::npos) << r.out;
  std::istringstream in(slurp(out + "/equilibrium.csv"));
  std::string line;
  std::getline(in, line);
  ASSERT_TRUE(std::getline(in, line));
  const std::vector<std::string> cells = csv_cells(line);
  ASSERT_EQ(cells.size(), 12u) << line;
  ASSERT_EQ(cells[2], "true");
  const double beta = std::stod(cells[3]), wave_y = std::stod(cells[7]);
  EXPECT_GT(beta, 1.0) << "outside the case's angles, where the table alone would hold the force at 1 deg";
  EXPECT_NEAR(std::stod(cells[4]) + std::stod(cells[8]), 0.0, 1e-6 * std::stod(cells[4]));
  EXPECT_GT(wave_y, 0.0);  // waves from starboard push to port
  // the solve at the equilibrium: its angle within 0.001 deg, its beam-sea drift force the balance's
  std::istringstream sf(slurp(out + "/at_equilibrium_fn0.200/seaway_drift_forces.csv"));
  std::getline(sf, line);
  bool seen = false;
  while (std::getline(sf, line)) {
    if (line.find(",beam-sea-far-field,travel,sway,") == std::string::npos) continue;
    const std::vector<std::string> c = csv_cells(line);
    const double solved_beta = std::stod(c[1]);
    EXPECT_NEAR(solved_beta, beta, 1e-3);
    EXPECT_NEAR(std::cos(solved_beta * M_PI / 180) * std::stod(c.back()), wave_y, 2e-3 * wave_y);
    seen = true;
  }
  EXPECT_TRUE(seen);
}

TEST(Cli, EquilibriumDriftUnderAGivenLoad) {
  // a given lateral load to port: at each speed the drift angle of the Kijima balance (the quadratic's root, tested in
  // the library), the motions there, a plot; without [equilibrium] a clear error
  const auto [r, out] = run_equilibrium_case("eq", "froude = [0.2]", "froude = [0.2, 0.3]",
                                             "[equilibrium]\nlateral_force_n = 20\nyaw_moment_n_m = 1\n"
                                             "[[seaway]]\nname = \"head\"\nhs_m = 0.05\ntp_s = 1.6\nmain_heading_deg = 180\n");
  ASSERT_EQ(r.status, 0) << r.out;
  std::istringstream in(slurp(out + "/equilibrium.csv"));
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line.rfind("froude,speed_m_s,found,drift_deg,load_y_n,", 0), 0u) << line;
  std::vector<double> drift;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    ASSERT_EQ(cells.size(), 12u) << line;
    EXPECT_EQ(cells[2], "true");
    EXPECT_NEAR(std::stod(cells[4]) + std::stod(cells[8]), 0.0, 1e-6 * std::stod(cells[4]));  // the balance
    drift.push_back(std::stod(cells[3]));
  }
  ASSERT_EQ(drift.size(), 2u);
  EXPECT_GT(drift[0], drift[1]);  // faster: a smaller angle for the same load
  EXPECT_GT(drift[1], 0.0);       // a load to port drifts the ship to port
  EXPECT_TRUE(std::filesystem::exists(out + "/at_equilibrium_fn0.200/raos.csv"));
  // how the ship moves at its equilibrium, in the case's sea state
  EXPECT_NE(slurp(out + "/at_equilibrium_fn0.200/statistics.csv").find("head,jonswap,0.05,180,"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/plots/equilibrium_fn0.300.svg"));
  const RunResult none = run("equilibrium " + write_case("noeq.toml", "", "") + " -o " + out + "_none");
  EXPECT_EQ(none.status, 2);
  EXPECT_NE(none.out.find("missing table [equilibrium]"), std::string::npos) << none.out;
}

}  // namespace
}  // namespace driftstrip::app

namespace driftstrip::app {
namespace {

TEST(Cli, StatisticsOfAFinishedSolveEqualTheSolvesOwn) {
  // statistics from raos.csv (10 digits) and summary.json give the statistics.csv the solve wrote, to 1e-7
  const std::string dir = ::testing::TempDir();
  const std::string out = dir + "/driftstrip_stat_solve", again = dir + "/driftstrip_stat_again";
  std::filesystem::remove_all(out);
  std::filesystem::remove_all(again);
  const std::string c = write_case("stat.toml", "", "");
  edit_file(c, "[sections]", "[[points]]\nname = \"bow\"\nx_m = 1.4\ny_m = 0.1\nz_m = 0.25\n"
                             "[[seaway]]\nname = \"head\"\nhs_m = 0.05\ntp_s = 1.6\nmain_heading_deg = 180\n[sections]");
  ASSERT_EQ(run("solve " + c + " -o " + out).status, 0);
  const RunResult r = run("statistics " + c + " --results " + out + " -o " + again);
  ASSERT_EQ(r.status, 0) << r.out;
  auto rows = [](const std::string& text) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(text);
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) out.push_back(csv_cells(line));
    return out;
  };
  const auto a = rows(slurp(out + "/statistics.csv")), b = rows(slurp(again + "/statistics.csv"));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 10u);
  // responses that are round-off (the lateral motion of a symmetric hull in head seas, 1e-14) have no meaningful
  // period: the phases below 1e-9 of a wave's largest response are written as 0 (docs/formats.md), so they are skipped
  double largest = 0;
  for (const auto& row : a) largest = std::max(largest, std::stod(row[11]));
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size());
    for (std::size_t k = 0; k < 11; ++k) EXPECT_EQ(a[i][k], b[i][k]) << i;  // the labels
    if (std::stod(a[i][11]) < 1e-9 * largest) continue;
    for (std::size_t k = 11; k < a[i].size(); ++k) {
      const double x = std::stod(a[i][k]), y = std::stod(b[i][k]);
      EXPECT_NEAR(y, x, 1e-7 * std::abs(x) + 1e-15) << a[i][9] << " column " << k;
    }
  }
  // not a result folder: a clear error
  const RunResult bad = run("statistics " + c + " --results " + dir + "/no_such_folder -o " + again + "_bad");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.out.find("raos.csv: cannot open"), std::string::npos) << bad.out;
}

}  // namespace
}  // namespace driftstrip::app

namespace driftstrip::app {
namespace {

TEST(Cli, TheExampleScatterDiagramReads) {
  const auto cells = read_scatter_diagram(std::string(DRIFTSTRIP_SOURCE_DIR) + "/examples/scatter_example.csv");
  ASSERT_EQ(cells.size(), 15u);
  double total = 0;
  for (const auto& c : cells) total += c.weight;
  EXPECT_EQ(total, 959.0);
  EXPECT_EQ(cells.front().hs_m, 0.5);
  EXPECT_EQ(cells.back().period_s, 14.0);
}

}  // namespace
}  // namespace driftstrip::app

namespace driftstrip::app {
namespace {

TEST(Cli, TheShortWaveLimitIsWrittenWhenTheFirstWaveIsSkipped) {
  // following seas at the speed where the first wave keeps pace with the ship (omega_e = omega - omega^2 U / g = 0 at
  // omega = g / U = 9.04 rad/s): that wave is skipped, and the condition's short-wave rows still appear
  const std::string out = ::testing::TempDir() + "/driftstrip_sw_skip";
  std::filesystem::remove_all(out);
  const std::string c = write_case("swskip.toml", "heading_deg = [180, 135]\nwavelength_over_lpp = { from = 0.8, to = 2.0, count = 4 }",
                                   "heading_deg = [0]\nomega_rad_s = [9.0445, 5.0, 3.0]");
  const RunResult r = run("solve " + c + " -o " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("is near zero"), std::string::npos) << r.out;
  const std::string csv = slurp(out + "/drift_forces.csv");
  EXPECT_NE(csv.find(",0,,0,short-wave-asymptote,travel,surge,"), std::string::npos) << csv;
}

}  // namespace
}  // namespace driftstrip::app
