// SPDX-License-Identifier: GPL-3.0-or-later
#include "apps/case_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <set>
#include <toml++/toml.h>

#include "geometry/atomic_file.h"
#include "geometry/triangle_mesh.h"

namespace driftstrip::app {
namespace {

/// Reads one table, remembering which keys were used so that unknown ones are reported.
/// Levenshtein distance of two keys, case-insensitive (a typo of "kg_m" as "kg_M" or "kgm" is near).
std::size_t key_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1]));
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}

/// The candidate nearest to `key` if it is near enough to be a typo (at most a third of its letters differ).
std::optional<std::string> nearest_key(const std::string& key, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_d = std::max<std::size_t>(1, key.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = key_distance(key, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

class Section {
 public:
  Section(const toml::table* t, std::string name, std::string file, std::map<std::string, int>* lines = nullptr)
      : t_(t), name_(std::move(name)), file_(std::move(file)), lines_(lines) {}
  bool present() const { return t_ != nullptr; }

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    std::string where = file_;
    if (t_) {
      if (const toml::node* n = t_->get(key))
        where += ":" + std::to_string(n->source().begin.line);
      else
        where += ":" + std::to_string(t_->source().begin.line);
    }
    throw InputError(where + ": [" + name_ + "] " + key + ": " + what + typo_of(key));
  }

  const toml::node* node(const std::string& key) {
    used_.insert(key);
    const toml::node* n = t_ ? t_->get(key) : nullptr;
    if (n && lines_) (*lines_)[name_ + "." + key] = static_cast<int>(n->source().begin.line);
    return n;
  }

  std::optional<double> number(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    double v;
    if (auto i = n->as_integer())
      v = static_cast<double>(i->get());
    else if (auto f = n->as_floating_point())
      v = f->get();
    else
      fail(key, "expected a number");
    if (!std::isfinite(v)) fail(key, "expected a finite number");
    return v;
  }
  double required_number(const std::string& key, const std::string& meaning) {
    auto v = number(key);
    if (!v) fail(key, "missing: " + meaning);
    return *v;
  }
  double positive(const std::string& key, const std::string& meaning) {
    const double v = required_number(key, meaning);
    if (!(v > 0)) fail(key, "must be positive, found " + std::to_string(v));
    return v;
  }
  std::optional<std::string> string(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto s = n->as_string()) return s->get();
    fail(key, "expected a string");
  }
  std::optional<bool> boolean(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto b = n->as_boolean()) return b->get();
    fail(key, "expected true or false");
  }
  std::optional<int> integer(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    if (auto i = n->as_integer()) {
      if (i->get() < -1000000 || i->get() > 1000000) fail(key, "out of range");
      return static_cast<int>(i->get());
    }
    fail(key, "expected a whole number");
  }
  /// A number or an array of numbers.
  std::optional<std::vector<double>> numbers(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return std::nullopt;
    std::vector<double> out;
    auto take = [&](const toml::node& e) {
      if (auto i = e.as_integer())
        out.push_back(static_cast<double>(i->get()));
      else if (auto f = e.as_floating_point())
        out.push_back(f->get());
      else
        fail(key, "expected numbers");
      if (!std::isfinite(out.back())) fail(key, "expected finite numbers");
    };
    if (auto a = n->as_array()) {
      for (const auto& e : *a) take(e);
      if (out.empty()) fail(key, "the list is empty");
    } else {
      take(*n);
    }
    return out;
  }
  const toml::table* table(const std::string& key) {
    const toml::node* n = node(key);
    if (!n) return nullptr;
    if (auto t = n->as_table()) return t;
    fail(key, "expected an inline table { ... }");
  }
  void no_unknown_keys() const {
    if (!t_) return;
    for (const auto& [k, v] : *t_)
      if (!used_.count(std::string(k.str()))) {
        const auto near = nearest_key(std::string(k.str()), known_);
        throw InputError(file_ + ":" + std::to_string(v.source().begin.line) + ": [" + name_ + "] unknown key '" +
                         std::string(k.str()) + "'" + (near ? ": did you mean '" + *near + "'?" : "") + hint());
      }
  }
  /// The keys this table knows, ", "-separated: listed with an unknown key, and searched for typos.
  void set_hint(std::string h) {
    hint_ = std::move(h);
    known_.clear();
    std::size_t a = 0;
    while (a < hint_.size()) {
      const std::size_t b = std::min(hint_.find(", ", a), hint_.size());
      known_.push_back(hint_.substr(a, b - a));
      a = b + 2;
    }
  }

 private:
  std::string hint() const { return hint_.empty() ? "" : " (known keys: " + hint_ + ")"; }
  /// For a missing key: an unknown key of the table that looks like a typo of it.
  std::string typo_of(const std::string& key) const {
    if (!t_ || t_->get(key)) return "";
    for (const auto& [k, v] : *t_) {
      const std::string name(k.str());
      if (used_.count(name) || std::find(known_.begin(), known_.end(), name) != known_.end()) continue;
      if (nearest_key(name, {key}))
        return " (line " + std::to_string(v.source().begin.line) + " has the unknown key '" + name + "': did you mean '" + key +
               "'?)";
    }
    return "";
  }
  const toml::table* t_;
  std::string name_, file_, hint_;
  std::map<std::string, int>* lines_;
  std::vector<std::string> known_;
  std::set<std::string> used_;
};

}  // namespace

std::string SolveCase::where(const std::string& table, const std::string& key) const {
  const auto it = key_lines.find(table + "." + key);
  return case_path + (it == key_lines.end() ? "" : ":" + std::to_string(it->second)) + ": [" + table + "] " + key;
}

SolveCase read_case(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path + ": no such case file");
  return parse_case(read_file(path), path, true);
}

SolveCase parse_case(const std::string& text, const std::string& path, bool check_files) {
  namespace fs = std::filesystem;
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    throw InputError(path + ":" + std::to_string(e.source().begin.line) + ": not valid TOML: " + std::string(e.description()));
  }
  SolveCase c;
  c.case_path = fs::absolute(path).string();
  const fs::path dir = fs::absolute(path).parent_path();
  auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (dir / p).lexically_normal().string(); };

  const std::set<std::string> known_tables{"hull",   "mass",   "environment", "sections",   "damping",
                                           "conditions", "output", "seaway",      "points", "operability", "equilibrium"};
  for (const auto& [k, v] : root)
    if (!known_tables.count(std::string(k.str())))
      throw InputError(path + ":" + std::to_string(v.source().begin.line) + ": unknown table or key '" + std::string(k.str()) +
                       "' (known: [hull], [mass], [environment], [sections], [damping], [conditions], [output], [[seaway]], [[points]], "
                       "[operability], [equilibrium])");
  auto table_of = [&](const char* name) -> const toml::table* {
    const toml::node* n = root.get(name);
    if (!n) return nullptr;
    if (auto t = n->as_table()) return t;
    throw InputError(path + ":" + std::to_string(n->source().begin.line) + ": '" + name + "' must be a table [" + name + "]");
  };

  {
    Section s(table_of("hull"), "hull", path, &c.key_lines);
    if (!s.present()) throw InputError(path + ": missing table [hull] with mesh (or offsets), draft_m and lpp_m");
    s.set_hint("mesh, offsets, draft_m, waterline_z_m, lpp_m, units, up, translate_m, accept_defects");
    const auto mesh = s.string("mesh"), off = s.string("offsets");
    if (mesh.has_value() == off.has_value()) s.fail("mesh", "give exactly one of mesh = \"path\" and offsets = \"path\"");
    if (mesh) c.mesh_path = resolve(*mesh);
    if (off) c.offsets_path = resolve(*off);
    const std::string& file = mesh ? c.mesh_path : c.offsets_path;
    if (check_files && !fs::exists(file)) s.fail(mesh ? "mesh" : "offsets", "no such file: " + file);
    // The draft is measured from the baseline z = 0 of the design frame, so it is the waterline z
    // (docs/conventions.md); either name may be given.
    const toml::node* wz = s.node("waterline_z_m");
    if (wz && s.node("draft_m")) s.fail("waterline_z_m", "give draft_m or waterline_z_m, not both (they are the same height)");
    c.draft_m = wz ? s.positive("waterline_z_m", "the waterline height (m) above the baseline z = 0")
                   : s.positive("draft_m", "the draft (m) above the baseline z = 0 (or waterline_z_m)");
    if (const toml::node* n = s.node("accept_defects")) {
      const toml::array* arr = n->as_array();
      if (!arr) s.fail("accept_defects", "expected a list of defect names, e.g. [\"self-intersections\"]");
      for (const auto& e : *arr) {
        const auto v = e.value<std::string>();
        if (!v) s.fail("accept_defects", "expected a list of defect names (strings)");
        c.accept_defects.push_back(*v);
      }
    }
    c.lpp_m = s.positive("lpp_m", "the length between perpendiculars (m)");
    if (auto u = s.string("units")) c.units = *u;
    if (auto u = s.string("up")) c.up = *u;
    if (auto t = s.numbers("translate_m")) {
      if (t->size() != 3) s.fail("translate_m", "expected [dx, dy, dz]");
      c.translate_m = Eigen::Vector3d((*t)[0], (*t)[1], (*t)[2]);
    }
    s.no_unknown_keys();
  }
  {
    Section s(table_of("mass"), "mass", path, &c.key_lines);
    if (!s.present()) throw InputError(path + ": missing table [mass] with kg_m and radius_of_gyration_m = { roll, pitch, yaw }");
    s.set_hint("kg_m, lcg_m, mass_kg, radius_of_gyration_m, products_of_inertia_kg_m2");
    c.kg_m = s.positive("kg_m", "the height of the centre of gravity above the baseline (m)");
    c.lcg_m = s.number("lcg_m");
    if (auto m = s.number("mass_kg")) {
      if (!(*m > 0)) s.fail("mass_kg", "must be positive");
      c.mass_kg = m;
    }
    const toml::table* r = s.table("radius_of_gyration_m");
    if (!r) s.fail("radius_of_gyration_m", "missing: { roll = kxx, pitch = kyy, yaw = kzz } in metres");
    Section rs(r, "mass.radius_of_gyration_m", path);
    rs.set_hint("roll, pitch, yaw");
    c.radius_of_gyration_m =
        Eigen::Vector3d(rs.positive("roll", "kxx (m)"), rs.positive("pitch", "kyy (m)"), rs.positive("yaw", "kzz (m)"));
    rs.no_unknown_keys();
    if (const toml::table* p = s.table("products_of_inertia_kg_m2")) {
      Section ps(p, "mass.products_of_inertia_kg_m2", path);
      ps.set_hint("xy, xz, yz");
      c.products_of_inertia_kg_m2 =
          Eigen::Vector3d(ps.number("xy").value_or(0), ps.number("xz").value_or(0), ps.number("yz").value_or(0));
      ps.no_unknown_keys();
    }
    s.no_unknown_keys();
  }
  {
    Section s(table_of("environment"), "environment", path);
    s.set_hint("rho_kg_m3, g_m_s2");
    if (auto v = s.number("rho_kg_m3")) c.fluid.rho_kg_m3 = *v;
    if (auto v = s.number("g_m_s2")) c.fluid.g_m_s2 = *v;
    if (!(c.fluid.rho_kg_m3 > 0)) s.fail("rho_kg_m3", "must be positive");
    if (!(c.fluid.g_m_s2 > 0)) s.fail("g_m_s2", "must be positive");
    s.no_unknown_keys();
  }
  {
    Section s(table_of("sections"), "sections", path);
    s.set_hint("stations, panels, spacing, irregular_frequency_removal");
    if (auto v = s.integer("stations")) c.stations = *v;
    if (c.stations < 4 || c.stations > 400) s.fail("stations", "must be from 4 to 400");
    if (auto v = s.integer("panels")) c.panels = *v;
    if (c.panels < 8 || c.panels > 400) s.fail("panels", "must be from 8 to 400");
    if (auto v = s.string("spacing")) c.spacing = *v;
    if (c.spacing != "uniform" && c.spacing != "cosine") s.fail("spacing", "must be \"uniform\" or \"cosine\"");
    if (auto v = s.boolean("irregular_frequency_removal")) c.irregular_frequency_removal = *v;
    s.no_unknown_keys();
  }
  {
    Section s(table_of("damping"), "damping", path, &c.key_lines);
    s.set_hint("model, roll_critical_fraction, roll_amplitude_deg, wave_amplitude_m, wave_steepness, kinematic_viscosity_m2_s, "
               "[[damping.bilge_keel]]");
    if (auto v = s.string("model")) c.damping_model = *v;
    if (c.damping_model != "fraction" && c.damping_model != "ikeda" && c.damping_model != "simplified-ikeda")
      s.fail("model", "must be \"fraction\", \"ikeda\" or \"simplified-ikeda\"");
    const auto fraction = s.number("roll_critical_fraction");
    if (fraction) c.roll_critical_fraction = *fraction;
    if (!(c.roll_critical_fraction >= 0 && c.roll_critical_fraction < 1)) s.fail("roll_critical_fraction", "must be from 0 to 1");
    if (fraction && c.damping_model != "fraction")
      s.fail("roll_critical_fraction", "belongs to model = \"fraction\"; the " + c.damping_model + " model computes the damping");
    const auto amp = s.number("roll_amplitude_deg"), wave = s.number("wave_amplitude_m"), steep = s.number("wave_steepness");
    if (amp && !(*amp > 0 && *amp <= 45)) s.fail("roll_amplitude_deg", "must be above 0 and at most 45 deg");
    if (wave && !(*wave > 0 && *wave <= 30)) s.fail("wave_amplitude_m", "must be above 0 and at most 30 m");
    if (steep && !(*steep > 0 && *steep <= 1.0 / 7)) s.fail("wave_steepness", "must be above 0 and at most 1/7 (breaking)");
    if ((amp.has_value() + wave.has_value() + steep.has_value()) > 1)
      s.fail(amp ? "roll_amplitude_deg" : "wave_amplitude_m",
             "give one of roll_amplitude_deg (fixed), wave_amplitude_m or wave_steepness (iterated per wave)");
    if (c.damping_model == "fraction" && (amp || wave || steep))
      s.fail(amp ? "roll_amplitude_deg" : wave ? "wave_amplitude_m" : "wave_steepness",
             "the fraction model does not depend on the roll amplitude; set model = \"ikeda\" to use it");
    if (c.damping_model != "fraction" && !(amp || wave || steep))
      s.fail("model", "the " + c.damping_model + " damping depends on the roll amplitude: give roll_amplitude_deg (fixed), or "
             "wave_amplitude_m or wave_steepness (the amplitude iterated per wave)");
    c.roll_amplitude_deg = amp.value_or(0);
    c.wave_amplitude_m = wave.value_or(0);
    c.wave_steepness = steep.value_or(0);
    c.kinematic_viscosity_m2_s = s.number("kinematic_viscosity_m2_s");
    if (c.kinematic_viscosity_m2_s && !(*c.kinematic_viscosity_m2_s > 1e-7 && *c.kinematic_viscosity_m2_s < 1e-4))
      s.fail("kinematic_viscosity_m2_s", "must be from 1e-7 to 1e-4 m^2/s (water: about 1.19e-6)");
    if (const toml::node* n = s.node("bilge_keel")) {
      const toml::array* list = n->as_array();
      if (!list || !list->is_array_of_tables()) s.fail("bilge_keel", "must be a list of tables [[damping.bilge_keel]]");
      if (c.damping_model == "fraction") s.fail("bilge_keel", "bilge keels need model = \"ikeda\" or \"simplified-ikeda\"");
      for (std::size_t i = 0; i < list->size(); ++i) {
        Section k((*list)[i].as_table(), "damping.bilge_keel", path);
        k.set_hint("x_aft_m, x_fore_m, breadth_m");
        SolveCase::BilgeKeelSpec b;
        b.x_aft_m = k.required_number("x_aft_m", "the aft end of the bilge keel (m, design frame x from midship)");
        b.x_fore_m = k.required_number("x_fore_m", "the fore end of the bilge keel (m)");
        if (!(b.x_fore_m > b.x_aft_m)) k.fail("x_fore_m", "must be forward of x_aft_m");
        b.breadth_m = k.positive("breadth_m", "the bilge keel's breadth (height off the hull, m)");
        k.no_unknown_keys();
        c.bilge_keels.push_back(b);
      }
    }
    s.no_unknown_keys();
  }
  {
    Section s(table_of("conditions"), "conditions", path, &c.key_lines);
    if (!s.present())
      throw InputError(path + ": missing table [conditions] with froude (or speed_kn), heading_deg and wave lengths");
    s.set_hint("froude, speed_kn, drift_deg, drift_method, tau_pressure, heading_deg, wavelength_over_lpp, omega_rad_s, auto_frequencies");
    if (auto v = s.boolean("auto_frequencies")) c.auto_frequencies = *v;
    const auto fr = s.numbers("froude"), kn = s.numbers("speed_kn");
    if (fr.has_value() == kn.has_value()) s.fail("froude", "give exactly one of froude = [...] and speed_kn = [...]");
    if (fr) c.froude = *fr;
    if (kn) c.speed_kn = *kn;
    for (double v : c.froude)
      if (v < 0 || v > 1) s.fail("froude", "Froude numbers must lie from 0 to 1");
    for (double v : c.speed_kn)
      if (v < 0 || v > 100) s.fail("speed_kn", "speeds must lie from 0 to 100 kn");
    if (auto v = s.numbers("drift_deg")) c.drift_deg = *v;
    if (auto v = s.string("tau_pressure")) {
      if (*v != "tuck" && *v != "direct")
        s.fail("tau_pressure", "expected \"tuck\" (the stream's convective pressure by Tuck's theorem, as STF's speed terms) or "
                               "\"direct\" (integrated on the body; docs/theory.md section 11)");
      c.tau_pressure = *v;
    }
    if (const toml::node* m = s.node("drift_method")) {
      // "asm" | "tau" | ["asm", "tau"]
      std::vector<std::string> methods;
      auto take = [&](const toml::node& e) {
        const auto* str = e.as_string();
        if (!str || (str->get() != "asm" && str->get() != "tau"))
          s.fail("drift_method", "expected \"asm\" (the Alternative Strip Method), \"tau\" (the hull's own sections in the "
                                 "cross-flow) or a list of both");
        if (std::find(methods.begin(), methods.end(), str->get()) != methods.end()) s.fail("drift_method", "a method is repeated");
        methods.push_back(str->get());
      };
      if (const toml::array* a = m->as_array()) {
        for (const auto& e : *a) take(e);
        if (methods.empty()) s.fail("drift_method", "the list is empty");
      } else {
        take(*m);
      }
      c.drift_method = methods;
      if (!c.offsets_path.empty() && std::find(methods.begin(), methods.end(), "tau") != methods.end())
        s.fail("drift_method", "the tau method needs the hull as a mesh ([hull] mesh): it solves the hull's own sections at "
                               "every drift angle, and an offset file holds one cut");
    }
    for (double b : c.drift_deg)
      if (!(std::abs(b) < 90)) s.fail("drift_deg", "drift angles must lie strictly between -90 and 90 degrees");
    if (auto v = s.numbers("heading_deg")) c.heading_deg = *v;
    const toml::node* wl = s.node("wavelength_over_lpp");
    const auto om = s.numbers("omega_rad_s");
    if ((wl != nullptr) == om.has_value())
      s.fail("wavelength_over_lpp", "give exactly one of wavelength_over_lpp = { from, to, count } and omega_rad_s = [...]");
    if (wl) {
      if (const toml::table* t = wl->as_table()) {
        Section ws(t, "conditions.wavelength_over_lpp", path);
        ws.set_hint("from, to, count");
        const double from = ws.positive("from", "shortest wave length / Lpp"),
                     to = ws.positive("to", "longest wave length / Lpp");
        const auto n = ws.integer("count");
        if (!n || *n < 1 || *n > 10000) ws.fail("count", "a whole number from 1 to 10000");
        if (*n > 1 && !(to > from)) ws.fail("to", "must be larger than from");
        for (int i = 0; i < *n; ++i) c.wavelength_over_lpp.push_back(*n == 1 ? from : from + (to - from) * i / (*n - 1));
        ws.no_unknown_keys();
      } else {
        c.wavelength_over_lpp = *s.numbers("wavelength_over_lpp");
      }
      for (double v : c.wavelength_over_lpp)
        if (!(v > 0)) s.fail("wavelength_over_lpp", "wave lengths must be positive");
    } else {
      c.omega_rad_s = *om;
      for (double v : c.omega_rad_s)
        if (!(v > 0)) s.fail("omega_rad_s", "wave frequencies must be positive");
    }
    // a repeated value would merge two sets of results in the CSV files and the plots
    auto unique = [&](const std::vector<double>& v, const char* key) {
      std::vector<double> w = v;
      std::sort(w.begin(), w.end());
      if (std::adjacent_find(w.begin(), w.end()) != w.end()) s.fail(key, "a value is repeated");
    };
    unique(c.froude, "froude");
    unique(c.speed_kn, "speed_kn");
    unique(c.drift_deg, "drift_deg");
    unique(c.heading_deg, "heading_deg");
    s.no_unknown_keys();
  }
  {
    Section s(table_of("output"), "output", path);
    s.set_hint("plots, offsets, wamit");
    if (auto v = s.boolean("plots")) c.plots = *v;
    if (auto v = s.boolean("offsets")) c.offsets = *v;
    if (auto v = s.boolean("wamit")) c.wamit = *v;
    s.no_unknown_keys();
  }
  if (const toml::node* n = root.get("seaway")) {
    const toml::array* list = n->as_array();
    if (!list || !list->is_array_of_tables())
      throw InputError(path + ":" + std::to_string(n->source().begin.line) + ": 'seaway' must be a list of tables [[seaway]]");
    for (std::size_t i = 0; i < list->size(); ++i) {
      Section s((*list)[i].as_table(), "seaway", path);
      s.set_hint("name, spectrum, hs_m, tp_s, tz_s, t1_s, gamma, main_heading_deg, spreading, s, n");
      SeawaySpec w;
      w.name = s.string("name").value_or("seaway " + std::to_string(i + 1));
      if (auto v = s.string("spectrum")) w.spectrum = *v;
      if (w.spectrum != "jonswap" && w.spectrum != "pierson-moskowitz" && w.spectrum != "ittc")
        s.fail("spectrum", "must be \"jonswap\", \"pierson-moskowitz\" or \"ittc\"");
      w.hs_m = s.positive("hs_m", "the significant wave height (m)");
      w.tp_s = s.number("tp_s");
      w.tz_s = s.number("tz_s");
      w.t1_s = s.number("t1_s");
      for (const auto& [key, v] : {std::pair<const char*, std::optional<double>>{"tp_s", w.tp_s}, {"tz_s", w.tz_s}, {"t1_s", w.t1_s}})
        if (v && !(*v > 0)) s.fail(key, "periods must be positive");
      if (w.spectrum == "ittc") {
        if (w.tz_s.has_value() == w.t1_s.has_value()) s.fail("tz_s", "the ITTC spectrum takes exactly one of tz_s and t1_s");
      } else if (!w.tp_s) {
        s.fail("tp_s", "missing: the peak period (s) of the " + w.spectrum + " spectrum");
      }
      w.gamma = s.number("gamma");
      if (w.gamma && !(*w.gamma >= 1 && *w.gamma <= 20)) s.fail("gamma", "must be from 1 to 20");
      if (auto v = s.number("main_heading_deg")) w.main_heading_deg = *v;
      if (auto v = s.string("spreading")) w.spreading = *v;
      if (w.spreading == "cos-2s") {
        w.spreading_exponent = s.positive("s", "the exponent s of cos-2s spreading");
      } else if (w.spreading == "cos-n") {
        w.spreading_exponent = s.positive("n", "the exponent n of cos^n spreading");
      } else if (w.spreading != "long-crested") {
        s.fail("spreading", "must be \"long-crested\", \"cos-2s\" (with s) or \"cos-n\" (with n)");
      } else if (std::none_of(c.heading_deg.begin(), c.heading_deg.end(),
                              [&](double h) { return std::abs(std::remainder(h - w.main_heading_deg, 360.0)) < 1e-9; })) {
        s.fail("main_heading_deg", "a long-crested sea travels at one of [conditions] heading_deg; add it there");
      }
      s.no_unknown_keys();
      // the name is how statistics.csv, operability and [equilibrium] tell the sea states apart
      if (std::any_of(c.seaways.begin(), c.seaways.end(), [&](const SeawaySpec& o) { return o.name == w.name; }))
        s.fail("name", "'" + w.name + "' names an earlier [[seaway]] too: give each sea state its own name");
      c.seaways.push_back(w);
    }
  }
  if (const toml::node* n = root.get("points")) {
    const toml::array* list = n->as_array();
    if (!list || !list->is_array_of_tables())
      throw InputError(path + ":" + std::to_string(n->source().begin.line) + ": 'points' must be a list of tables [[points]]");
    for (std::size_t i = 0; i < list->size(); ++i) {
      Section s((*list)[i].as_table(), "points", path);
      s.set_hint("name, x_m, y_m, z_m");
      SolveCase::Point p;
      p.name = s.string("name").value_or("point " + std::to_string(i + 1));
      if (p.name.find(',') != std::string::npos) s.fail("name", "a point's name may not hold a comma (it is a CSV value)");
      p.design_m = Eigen::Vector3d(s.required_number("x_m", "x from midship (m)"), s.required_number("y_m", "y to port (m)"),
                                   s.required_number("z_m", "z above the baseline (m)"));
      s.no_unknown_keys();
      c.points.push_back(p);
    }
  }
  if (const toml::table* t = table_of("operability")) {
    Section s(t, "operability", path);
    s.set_hint("criteria, bridge, bow_freeboard_m, spectrum, gamma, periods_s, scatter, [[operability.criterion]]");
    OperabilitySpec op;
    if (auto v = s.string("criteria")) op.criteria = *v;
    if (!op.criteria.empty() && op.criteria != "nordforsk-merchant") s.fail("criteria", "must be \"nordforsk-merchant\" (or left out)");
    if (auto v = s.string("bridge")) op.bridge = *v;
    const bool has_bridge = std::any_of(c.points.begin(), c.points.end(), [&](const SolveCase::Point& p) { return p.name == op.bridge; });
    if (!op.criteria.empty() && !has_bridge && s.node("bridge"))
      s.fail("bridge", "no [[points]] entry is named '" + op.bridge + "'");
    op.bow_freeboard_m = s.number("bow_freeboard_m");
    if (op.bow_freeboard_m && !(*op.bow_freeboard_m > 0)) s.fail("bow_freeboard_m", "must be positive (the deck's height above the waterline at the FP, m)");
    if (auto v = s.string("spectrum")) op.spectrum = *v;
    if (op.spectrum != "jonswap" && op.spectrum != "pierson-moskowitz" && op.spectrum != "ittc")
      s.fail("spectrum", "must be \"jonswap\" or \"pierson-moskowitz\" (periods are Tp) or \"ittc\" (periods are Tz)");
    op.gamma = s.number("gamma");
    if (op.gamma && (op.spectrum != "jonswap" || !(*op.gamma >= 1 && *op.gamma <= 20))) s.fail("gamma", "a JONSWAP gamma from 1 to 20");
    if (auto v = s.numbers("periods_s")) op.periods_s = *v;
    for (double tp : op.periods_s)
      if (!(tp > 0 && tp < 40)) s.fail("periods_s", "periods must lie between 0 and 40 s");
    if (auto v = s.string("scatter")) op.scatter_path = resolve(*v);
    if (op.periods_s.empty() && op.scatter_path.empty())
      s.fail("periods_s", "missing: the wave periods (s) of the limiting wave heights, or a scatter diagram (scatter = \"FILE.csv\")");
    if (const toml::node* n = s.node("criterion")) {
      const toml::array* list = n->as_array();
      if (!list || !list->is_array_of_tables()) s.fail("criterion", "must be a list of tables [[operability.criterion]]");
      for (std::size_t i = 0; i < list->size(); ++i) {
        Section k((*list)[i].as_table(), "operability.criterion", path);
        k.set_hint("name, quantity, point, rms_limit, probability_limit, level_m, velocity_m_s");
        CriterionSpec cs;
        cs.quantity = k.string("quantity").value_or("");
        static const std::set<std::string> modes{"sway", "heave", "roll", "pitch", "yaw"};
        static const std::set<std::string> point_quantities{"displacement_x", "displacement_y", "displacement_z", "acceleration_x",
                                                            "acceleration_y", "acceleration_z", "relative_motion_z", "velocity_x",
                                                            "velocity_y",     "velocity_z"};
        if (!modes.count(cs.quantity) && !point_quantities.count(cs.quantity))
          k.fail("quantity", "must be a motion at G (sway, heave, roll, pitch, yaw) or a point quantity (displacement_x/y/z, "
                             "acceleration_x/y/z, velocity_x/y/z, relative_motion_z)");
        cs.name = k.string("name").value_or(cs.quantity);
        if (cs.name.find(',') != std::string::npos) k.fail("name", "a criterion's name may not hold a comma (it is a CSV value)");
        if (point_quantities.count(cs.quantity)) {
          const auto pt = k.string("point");
          if (!pt) k.fail("point", "missing: the [[points]] name where " + cs.quantity + " is taken");
          if (std::none_of(c.points.begin(), c.points.end(), [&](const SolveCase::Point& p) { return p.name == *pt; }))
            k.fail("point", "no [[points]] entry is named '" + *pt + "'");
          cs.point = *pt;
        }
        cs.rms_limit = k.number("rms_limit");
        cs.probability_limit = k.number("probability_limit");
        if (cs.rms_limit.has_value() == cs.probability_limit.has_value())
          k.fail("rms_limit", "give one of rms_limit (SI units: m, rad, m/s^2) and probability_limit (per cycle)");
        if (cs.rms_limit && !(*cs.rms_limit > 0)) k.fail("rms_limit", "must be positive");
        if (cs.probability_limit) {
          if (!(*cs.probability_limit > 0 && *cs.probability_limit < 1)) k.fail("probability_limit", "must lie between 0 and 1");
          cs.level_m = k.positive("level_m", "the level the response exceeds (m): the depth for keel emergence, the freeboard for deck wetness");
          if (auto v = k.number("velocity_m_s")) cs.velocity_m_s = *v;
          if (!(cs.velocity_m_s >= 0)) k.fail("velocity_m_s", "must not be negative");
        } else if (k.node("level_m") || k.node("velocity_m_s")) {
          k.fail("level_m", "belongs to a probability_limit criterion");
        }
        k.no_unknown_keys();
        op.criterion.push_back(cs);
      }
    }
    if (op.criteria.empty() && op.criterion.empty())
      s.fail("criteria", "missing: criteria = \"nordforsk-merchant\" or [[operability.criterion]] tables");
    s.no_unknown_keys();
    c.operability = op;
  }
  if (const toml::table* t = table_of("equilibrium")) {
    Section s(t, "equilibrium", path);
    s.set_hint("lateral_force_n, yaw_moment_n_m, wind_speed_m_s, wind_from_deg, wind_lateral_area_m2, wind_length_m, wind_c_y, wind_c_n, "
               "seaway, max_drift_deg");
    EquilibriumSpec e;
    if (auto v = s.number("lateral_force_n")) e.lateral_force_n = *v;
    if (auto v = s.number("yaw_moment_n_m")) e.yaw_moment_n_m = *v;
    if (s.node("wind_speed_m_s")) {
      e.wind = true;
      e.wind_speed_m_s = s.positive("wind_speed_m_s", "the relative wind speed (m/s)");
      if (auto v = s.number("wind_from_deg")) e.wind_from_deg = *v;
      e.wind_lateral_area_m2 = s.positive("wind_lateral_area_m2", "the lateral area above water (m^2)");
      e.wind_length_m = s.number("wind_length_m").value_or(c.lpp_m);
      if (!(e.wind_length_m > 0)) s.fail("wind_length_m", "must be positive");
      e.wind_c_y = s.required_number("wind_c_y", "the side-force coefficient c_y of Y = q A_L c_y sin(gamma) (Fossen 2021, 10.1)");
      e.wind_c_n = s.required_number("wind_c_n", "the yaw-moment coefficient c_n of N = q A_L L c_n sin(2 gamma)");
    } else {
      for (const char* k : {"wind_from_deg", "wind_lateral_area_m2", "wind_length_m", "wind_c_y", "wind_c_n"})
        if (s.node(k)) s.fail(k, "belongs to a wind: give wind_speed_m_s too");
    }
    if (auto v = s.string("seaway")) {
      e.seaway = *v;
      if (std::none_of(c.seaways.begin(), c.seaways.end(), [&](const SeawaySpec& w) { return w.name == e.seaway; }))
        s.fail("seaway", "no [[seaway]] is named '" + e.seaway + "'");
    }
    if (auto v = s.number("max_drift_deg")) e.max_drift_deg = *v;
    if (!(e.max_drift_deg > 0 && e.max_drift_deg < 60)) s.fail("max_drift_deg", "must lie between 0 and 60 deg");
    s.no_unknown_keys();
    c.equilibrium = e;
  }
  return c;
}

}  // namespace driftstrip::app
