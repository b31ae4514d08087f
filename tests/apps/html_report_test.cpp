// SPDX-License-Identifier: GPL-3.0-or-later
// The solve's index.html as a browser shows it: headless Chromium (Debian's chromium, installed by
// scripts/test.sh) takes a screenshot, and the picture must show the plots, not a blank page.
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

/// An 8-bit RGB(A) PNG decoded to RGB rows (PNG specification, ISO/IEC 15948:2003, sections 5-9:
/// chunks, zlib-compressed IDAT, per-row filters None, Sub, Up, Average, Paeth).
struct Image {
  int width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> rgb;
};

std::uint32_t be32(const std::string& s, std::size_t i) {
  return (std::uint32_t(std::uint8_t(s[i])) << 24) | (std::uint32_t(std::uint8_t(s[i + 1])) << 16) |
         (std::uint32_t(std::uint8_t(s[i + 2])) << 8) | std::uint32_t(std::uint8_t(s[i + 3]));
}

Image decode_png(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  Image img;
  if (s.size() < 8 || s.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return img;
  std::string idat;
  int depth = 0, type = 0;
  for (std::size_t p = 8; p + 8 <= s.size();) {
    const std::uint32_t n = be32(s, p);
    const std::string tag = s.substr(p + 4, 4);
    if (tag == "IHDR") {
      img.width = static_cast<int>(be32(s, p + 8));
      img.height = static_cast<int>(be32(s, p + 12));
      depth = std::uint8_t(s[p + 16]);
      type = std::uint8_t(s[p + 17]);
    } else if (tag == "IDAT") {
      idat += s.substr(p + 8, n);
    }
    p += 12 + n;
  }
  if (depth != 8 || (type != 2 && type != 6)) return Image{};
  const int bpp = type == 6 ? 4 : 3;
  const std::size_t stride = static_cast<std::size_t>(img.width) * bpp;
  std::vector<std::uint8_t> raw((stride + 1) * img.height);
  uLongf len = raw.size();
  if (uncompress(raw.data(), &len, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) != Z_OK) return Image{};
  std::vector<std::uint8_t> prev(stride, 0), cur(stride);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t f = raw[y * (stride + 1)];
    const std::uint8_t* r = &raw[y * (stride + 1) + 1];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= std::size_t(bpp) ? cur[i - bpp] : 0, b = prev[i], c = i >= std::size_t(bpp) ? prev[i - bpp] : 0;
      int pred = 0;
      if (f == 1) pred = a;
      if (f == 2) pred = b;
      if (f == 3) pred = (a + b) / 2;
      if (f == 4) {
        const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
        pred = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      }
      cur[i] = static_cast<std::uint8_t>(r[i] + pred);
    }
    for (int x = 0; x < img.width; ++x) img.rgb.push_back({cur[x * bpp], cur[x * bpp + 1], cur[x * bpp + 2]});
    prev = cur;
  }
  return img;
}

std::string chromium() {
  for (const char* c : {"/usr/bin/chromium", "/usr/bin/chromium-browser"})
    if (fs::exists(c)) return c;
  return "";
}

TEST(HtmlReport, IndexShowsThePlotsInABrowser) {
  const std::string browser = chromium();
  if (browser.empty()) GTEST_SKIP() << "Debian's chromium is not installed (scripts/test.sh installs it)";
  const std::string dir = ::testing::TempDir() + "/driftstrip_html";
  fs::remove_all(dir);
  const std::string case_file = ::testing::TempDir() + "/driftstrip_html.toml";
  {
    std::ofstream c(case_file);
    c << "[hull]\nmesh = \"" << DRIFTSTRIP_SOURCE_DIR
      << "/meshes/wigley3.stl\"\ndraft_m = 0.1875\nlpp_m = 3.0\n[mass]\nkg_m = 0.12\n"
         "radius_of_gyration_m = { roll = 0.1, pitch = 0.75, yaw = 0.75 }\n[environment]\nrho_kg_m3 = 1000\n"
         "[sections]\nstations = 8\npanels = 20\n[conditions]\nfroude = [0.2]\ndrift_deg = [0, 5]\nheading_deg = [180]\n"
         "wavelength_over_lpp = { from = 0.5, to = 2.0, count = 6 }\n";
  }
  ASSERT_EQ(std::system((std::string(DRIFTSTRIP_EXE) + " solve " + case_file + " -o " + dir + " > /dev/null 2>&1").c_str()), 0);
  ASSERT_TRUE(fs::exists(dir + "/index.html"));
  const std::string png = ::testing::TempDir() + "/driftstrip_index.png";
  fs::remove(png);
  // A profile of its own, no shared memory, a virtual-time budget that ends the page load: headless Chromium then
  // neither waits for a desktop session nor for another instance. A browser that still hangs under a loaded
  // machine is killed after 60 s and started once more (the page is checked the same either way).
  const std::string profile = ::testing::TempDir() + "/driftstrip_chromium_profile";
  const std::string cmd = "timeout -k 5 60 " + browser + " --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --no-first-run " +
                          "--user-data-dir=" + profile + " --virtual-time-budget=5000 --hide-scrollbars --window-size=1200,1600 " +
                          "--screenshot=" + png + " file://" + dir + "/index.html > /dev/null 2>&1";
  int rc = std::system(cmd.c_str());
  if (rc != 0) rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << cmd;
  const Image img = decode_png(png);
  ASSERT_EQ(img.width, 1200);
  ASSERT_EQ(img.height, 1600);
  long ink = 0, curve = 0;
  for (const auto& p : img.rgb) {
    if (p[0] < 235 || p[1] < 235 || p[2] < 235) ++ink;
    // the first curve's colour, Okabe & Ito blue (0, 114, 178): the SVG plots were loaded and drawn
    if (std::abs(p[0] - 0) < 40 && std::abs(p[1] - 114) < 40 && std::abs(p[2] - 178) < 40) ++curve;
  }
  const double n = static_cast<double>(img.rgb.size());
  EXPECT_GT(ink / n, 0.02) << "the page looks blank";
  EXPECT_GT(curve, 200) << "no plotted curve is visible";
}

}  // namespace
