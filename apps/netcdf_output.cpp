// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/netcdf_output.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <vector>

namespace driftstrip::app {
namespace {

// NetCDF classic format tags and types (The NetCDF Classic Format Specification, Unidata).
constexpr std::uint32_t kDimension = 0x0A, kVariable = 0x0B, kAttribute = 0x0C;
constexpr std::uint32_t kByte = 1, kChar = 2, kDouble = 6;

/// A minimal writer of the classic format, version 2 (64-bit offsets): fixed-size variables only.
class ClassicWriter {
 public:
  struct Attribute {
    std::string name, text;
  };
  int dim(const std::string& name, std::size_t length) {
    dims_.push_back({name, length});
    return static_cast<int>(dims_.size()) - 1;
  }
  /// A variable of doubles (or bytes, or chars) over `dims`, its values filled by `values(i)` for the flat index i.
  void var(const std::string& name, std::vector<int> dims, std::uint32_t type, std::function<double(std::size_t)> values,
           std::vector<Attribute> attrs = {}) {
    vars_.push_back({name, std::move(dims), type, std::move(values), std::move(attrs), {}});
  }
  void chars(const std::string& name, std::vector<int> dims, std::vector<std::string> strings, std::vector<Attribute> attrs = {}) {
    const std::size_t width = dims_[dims.back()].length;
    Var v{name, std::move(dims), kChar, {}, std::move(attrs), {}};
    for (const auto& s : strings) {
      std::string padded = s.substr(0, width);
      padded.resize(width, '\0');
      v.text += padded;
    }
    vars_.push_back(std::move(v));
  }
  void global(const std::string& name, const std::string& text) { globals_.push_back({name, text}); }

  std::string bytes() const {
    // header first with placeholder offsets, then the data; the offsets are known once the header's size is
    std::vector<std::size_t> vsize;
    for (const auto& v : vars_) vsize.push_back(pad4(count(v) * (v.type == kDouble ? 8 : 1)));
    std::string head = header(vsize, std::vector<std::uint64_t>(vars_.size(), 0));
    std::vector<std::uint64_t> begin;
    std::uint64_t at = head.size();
    for (std::size_t k = 0; k < vars_.size(); ++k) begin.push_back(at), at += vsize[k];
    std::string out = header(vsize, begin);
    for (std::size_t k = 0; k < vars_.size(); ++k) {
      const Var& v = vars_[k];
      const std::size_t n = count(v);
      if (v.type == kChar) {
        out += v.text;
      } else {
        for (std::size_t i = 0; i < n; ++i) {
          const double x = v.values(i);
          if (!std::isfinite(x) && v.type == kDouble) throw std::runtime_error("netcdf: non-finite value in " + v.name);
          if (v.type == kDouble) be64(out, x);
          else out.push_back(static_cast<char>(static_cast<std::int8_t>(x)));
        }
      }
      out.resize(out.size() + (vsize[k] - n * (v.type == kDouble ? 8 : 1)), '\0');
    }
    return out;
  }

 private:
  struct Dim {
    std::string name;
    std::size_t length;
  };
  struct Var {
    std::string name;
    std::vector<int> dims;
    std::uint32_t type;
    std::function<double(std::size_t)> values;
    std::vector<Attribute> attrs;
    std::string text;  ///< chars
  };
  static std::size_t pad4(std::size_t n) { return (n + 3) / 4 * 4; }
  std::size_t count(const Var& v) const {
    std::size_t n = 1;
    for (int d : v.dims) n *= dims_[d].length;
    return n;
  }
  static void be32(std::string& o, std::uint32_t x) {
    for (int s = 24; s >= 0; s -= 8) o.push_back(static_cast<char>((x >> s) & 0xFF));
  }
  static void be64u(std::string& o, std::uint64_t x) {
    for (int s = 56; s >= 0; s -= 8) o.push_back(static_cast<char>((x >> s) & 0xFF));
  }
  static void be64(std::string& o, double d) {
    std::uint64_t x;
    std::memcpy(&x, &d, 8);
    be64u(o, x);
  }
  static void name(std::string& o, const std::string& s) {
    be32(o, static_cast<std::uint32_t>(s.size()));
    o += s;
    o.resize(o.size() + (pad4(s.size()) - s.size()), '\0');
  }
  static void attributes(std::string& o, const std::vector<Attribute>& a) {
    if (a.empty()) {
      be32(o, 0), be32(o, 0);  // ABSENT
      return;
    }
    be32(o, kAttribute);
    be32(o, static_cast<std::uint32_t>(a.size()));
    for (const auto& at : a) {
      name(o, at.name);
      be32(o, kChar);
      be32(o, static_cast<std::uint32_t>(at.text.size()));
      o += at.text;
      o.resize(o.size() + (pad4(at.text.size()) - at.text.size()), '\0');
    }
  }
  std::string header(const std::vector<std::size_t>& vsize, const std::vector<std::uint64_t>& begin) const {
    std::string o = "CDF";
    o.push_back('\x02');
    be32(o, 0);  // numrecs: no record dimension
    be32(o, kDimension);
    be32(o, static_cast<std::uint32_t>(dims_.size()));
    for (const auto& d : dims_) name(o, d.name), be32(o, static_cast<std::uint32_t>(d.length));
    attributes(o, globals_);
    be32(o, kVariable);
    be32(o, static_cast<std::uint32_t>(vars_.size()));
    for (std::size_t k = 0; k < vars_.size(); ++k) {
      const Var& v = vars_[k];
      name(o, v.name);
      be32(o, static_cast<std::uint32_t>(v.dims.size()));
      for (int d : v.dims) be32(o, static_cast<std::uint32_t>(d));
      attributes(o, v.attrs);
      be32(o, v.type);
      be32(o, static_cast<std::uint32_t>(vsize[k]));
      be64u(o, begin[k]);
    }
    return o;
  }
  std::vector<Dim> dims_;
  std::vector<Var> vars_;
  std::vector<Attribute> globals_;
};

const char* kDofs[5] = {"Sway", "Heave", "Roll", "Pitch", "Yaw"};

}  // namespace

std::string results_netcdf(const SeakeepingResults& r, const Fluid& fluid, double lpp_m) {
  ClassicWriter w;
  const std::size_t nd = r.drift_deg.size(), ns = r.speed_m_s.size(), nh = r.heading_deg.size(), nw = r.omega_rad_s.size();
  const int dd = w.dim("drift_angle", nd), ds = w.dim("forward_speed", ns), dh = w.dim("wave_direction", nh), dw = w.dim("omega", nw);
  const int drad = w.dim("radiating_dof", 5), dinf = w.dim("influenced_dof", 5), dfr = w.dim("frame", 2), dc = w.dim("complex", 2);
  const int s5 = w.dim("string5", 5), s6 = w.dim("string6", 6), s2 = w.dim("string2", 2);
  (void)nd, (void)ns, (void)nh, (void)nw;
  using A = ClassicWriter::Attribute;
  const A utf8{"_Encoding", "utf-8"};
  w.var("drift_angle", {dd}, kDouble, [&](std::size_t i) { return r.drift_deg[i]; }, {{"units", "deg"}, {"long_name", "drift angle beta (MMG sign)"}});
  w.var("forward_speed", {ds}, kDouble, [&](std::size_t i) { return r.speed_m_s[i]; }, {{"units", "m/s"}});
  w.var("wave_direction", {dh}, kDouble, [&](std::size_t i) { return r.heading_deg[i] * M_PI / 180.0; }, {{"units", "rad"}});
  w.var("omega", {dw}, kDouble, [&](std::size_t i) { return r.omega_rad_s[i]; }, {{"units", "rad/s"}, {"long_name", "wave frequency"}});
  const std::vector<std::string> dofs(kDofs, kDofs + 5);
  w.chars("radiating_dof", {drad, s5}, dofs, {utf8});
  w.chars("influenced_dof", {dinf, s5}, dofs, {utf8});
  w.chars("frame", {dfr, s6}, {"travel", "hull"}, {utf8});
  w.chars("complex", {dc, s2}, {"re", "im"}, {utf8});
  auto wave_of = [&](std::size_t i, std::size_t inner) -> const ConditionResult& { return r.data()[i / inner]; };
  // the solver's (i, j) is the force on i by the motion j: dims (radiating j, influenced i) as in to_xarray
  auto matrix = [&](const char* name, Matrix5d ConditionResult::*m, const char* units) {
    w.var(name, {dd, ds, dh, dw, drad, dinf}, kDouble,
          [&, m](std::size_t i) {
            const std::size_t k = i % 25, j = k / 5, f = k % 5;
            return (wave_of(i, 25).*m)(static_cast<Eigen::Index>(f), static_cast<Eigen::Index>(j));
          },
          {{"units", units}, {"frame", "travel"}});
  };
  matrix("added_mass", &ConditionResult::added_mass, "SI (kg, kg m, kg m^2)");
  matrix("radiation_damping", &ConditionResult::damping, "SI (kg/s, ...)");
  auto complex_var = [&](const char* name, Vector5cd ConditionResult::*travel, Vector5cd ConditionResult::*hull, int dof_dim,
                         const char* units, std::vector<A> attrs) {
    attrs.push_back({"units", units});
    w.var(name, {dd, ds, dh, dw, dfr, dof_dim, dc}, kDouble,
          [&, travel, hull](std::size_t i) {
            const std::size_t k = i % 20, frame = k / 10, mode = (k % 10) / 2, part = k % 2;
            const Vector5cd& v = wave_of(i, 20).*(frame == 0 ? travel : hull);
            return part == 0 ? v(static_cast<Eigen::Index>(mode)).real() : v(static_cast<Eigen::Index>(mode)).imag();
          },
          attrs);
  };
  complex_var("excitation_force", &ConditionResult::force_travel, &ConditionResult::force_hull, dinf, "N/m, N m/m per wave amplitude",
              {});
  complex_var("RAO", &ConditionResult::motion_travel, &ConditionResult::motion_hull, drad, "m/m, rad/m", {{"point", "centre of gravity"}});
  w.var("omega_e", {dd, ds, dh, dw}, kDouble, [&](std::size_t i) { return r.data()[i].omega_e_rad_s; },
        {{"units", "rad/s"}, {"long_name", "|encounter frequency|"}});
  w.var("encounter_reversed", {dd, ds, dh, dw}, kByte, [&](std::size_t i) { return r.data()[i].encounter_reversed ? 1.0 : 0.0; });
  w.var("solved", {dd, ds, dh, dw}, kByte, [&](std::size_t i) { return r.data()[i].solved ? 1.0 : 0.0; });
  w.var("hydrostatic_stiffness", {dinf, drad}, kDouble, [&](std::size_t i) { return r.restoring_matrix_hull(i / 5, i % 5); },
        {{"units", "SI"}, {"frame", "hull"}});
  w.var("inertia_matrix", {dinf, drad}, kDouble, [&](std::size_t i) { return r.mass_matrix_hull(i / 5, i % 5); },
        {{"units", "SI"}, {"frame", "hull"}});
  w.global("conventions",
           "driftstrip docs/conventions.md: SI units; x forward, y to port, z up; travel frame along the track, hull frame the "
           "ship's own axes; origin at midship on the calm waterline; complex amplitudes Re(x exp(i omega_e t)), phase a lead on "
           "the wave crest at the origin; wave_direction the direction the waves travel from the direction of travel (pi: head "
           "seas); overtaken waves (omega_e < 0) at |omega_e| with conjugated amplitudes");
  w.global("source", "driftstrip");
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", lpp_m);
  w.global("lpp_m", b);
  std::snprintf(b, sizeof b, "%.17g", fluid.rho_kg_m3);
  w.global("rho_kg_m3", b);
  std::snprintf(b, sizeof b, "%.17g", fluid.g_m_s2);
  w.global("g_m_s2", b);
  return w.bytes();
}

}  // namespace driftstrip::app
