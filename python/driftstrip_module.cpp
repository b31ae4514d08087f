// SPDX-License-Identifier: GPL-3.0-or-later
// The Python extension module driftstrip._driftstrip (pybind11): the library, not the command line. Meshes and
// hydrostatics, the drift cut, one section, a case from TOML, solve_case with progress, threads and Ctrl-C, and
// the results as numpy views into the C++ results table (no copies). docs/python.md.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <memory>
#include <thread>

#include "apps/case_file.h"
#include "apps/solve_setup.h"
#include "geometry/hull_loading.h"
#include "geometry/hydrostatics.h"
#include "geometry/mesh_check.h"
#include "geometry/slicing.h"
#include "solver/pipeline/seakeeping_case.h"
#include "solver/section/section_bem.h"
#include "solver/section/section_panels.h"

namespace py = pybind11;
using namespace driftstrip;

namespace {

/// A results table kept alive by the arrays that view it.
struct Results {
  SeakeepingResults r;
  std::vector<std::string> warnings;
  std::string drift_method = "asm";  ///< the drift method that solved it
};

/// A view of one Eigen member of every ConditionResult as an array (drift, speed, heading, omega, *inner).
/// @param[in] self the owner (kept alive by the array) @param[in] member pointer into the first ConditionResult
/// @param[in] inner shape of the member @param[in] inner_strides its strides in bytes
template <typename T>
py::array view(const std::shared_ptr<Results>& self, const T* member, std::vector<py::ssize_t> inner, std::vector<py::ssize_t> inner_strides) {
  const SeakeepingResults& r = self->r;
  const py::ssize_t S = sizeof(ConditionResult);
  const py::ssize_t nw = static_cast<py::ssize_t>(r.omega_rad_s.size()), nh = static_cast<py::ssize_t>(r.heading_deg.size()),
                    ns = static_cast<py::ssize_t>(r.speed_m_s.size()), nd = static_cast<py::ssize_t>(r.drift_deg.size());
  std::vector<py::ssize_t> shape{nd, ns, nh, nw}, strides{ns * nh * nw * S, nh * nw * S, nw * S, S};
  shape.insert(shape.end(), inner.begin(), inner.end());
  strides.insert(strides.end(), inner_strides.begin(), inner_strides.end());
  py::array a(py::dtype::of<T>(), shape, strides, member, py::cast(self));
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;  // read-only: the table is the solver's
  return a;
}

/// Per-wave scalars (omega_e, k, solved, ...) copied into an array of the four dimensions.
template <typename T, typename F>
py::array_t<T> scalars(const SeakeepingResults& r, F f) {
  std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(r.drift_deg.size()), static_cast<py::ssize_t>(r.speed_m_s.size()),
                                 static_cast<py::ssize_t>(r.heading_deg.size()), static_cast<py::ssize_t>(r.omega_rad_s.size())};
  py::array_t<T> a(shape);
  T* p = a.mutable_data();
  for (std::size_t i = 0; i < r.size(); ++i) p[i] = f(r.data()[i]);
  return a;
}

/// A dimension given from Python: not empty, finite, at least `lowest`, no value twice (as the case file requires).
void check_values(const std::vector<double>& v, const std::string& name, double lowest) {
  if (v.empty()) throw InputError(name + ": the list is empty");
  std::vector<double> s = v;
  for (double x : s)
    if (!std::isfinite(x) || x < lowest) throw InputError(name + ": " + std::to_string(x) + " is not an allowed value");
  std::sort(s.begin(), s.end());
  if (std::adjacent_find(s.begin(), s.end()) != s.end()) throw InputError(name + ": a value is repeated");
}

py::array_t<double> matrix(const Matrix5d& m) {
  py::array_t<double> a({5, 5});
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) a.mutable_at(i, j) = m(i, j);
  return a;
}

MeshFrame frame_of(const std::string& units, const std::string& up, const std::array<double, 3>& translate, bool keel_to_zero) {
  MeshFrame f;
  f.unit = parse_length_unit(units);
  if (up != "z" && up != "y") throw InputError("up must be 'z' or 'y', not '" + up + "'");
  f.up = up[0];
  f.translate_m = Eigen::Vector3d(translate[0], translate[1], translate[2]);
  f.keel_to_zero = keel_to_zero;
  return f;
}

py::dict hydrostatics_dict(const Hydrostatics& h) {
  py::dict d;
  d["waterline_z_m"] = h.waterline_z_m;
  d["draft_m"] = h.draft_m;
  d["volume_m3"] = h.volume_m3;
  d["displacement_t"] = h.displacement_t;
  d["center_of_buoyancy_m"] = std::array<double, 3>{h.center_of_buoyancy_m.x(), h.center_of_buoyancy_m.y(), h.center_of_buoyancy_m.z()};
  d["kb_m"] = h.kb_m;
  d["waterplane_area_m2"] = h.waterplane_area_m2;
  d["bm_transverse_m"] = h.bm_transverse_m;
  d["km_transverse_m"] = h.km_transverse_m;
  d["km_longitudinal_m"] = h.km_longitudinal_m;
  d["waterline_length_m"] = h.waterline_length_m;
  d["waterline_breadth_m"] = h.waterline_breadth_m;
  d["wetted_surface_m2"] = h.wetted_surface_m2;
  d["block_coefficient"] = h.block_coefficient;
  d["midship_coefficient"] = h.midship_coefficient;
  d["waterplane_coefficient"] = h.waterplane_coefficient;
  d["prismatic_coefficient"] = h.prismatic_coefficient;
  return d;
}

/// Solve a prepared case with the GIL released; Ctrl-C (SIGINT, seen by the main thread) stops it.
std::shared_ptr<Results> solve_prepared(const app::PreparedCase& pc, int threads, const py::object& progress,
                                        const std::optional<std::string>& drift_method) {
  SeakeepingCase sc = pc.sc;
  sc.threads = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (drift_method) {
    if (*drift_method != "asm" && *drift_method != "tau")
      throw InputError("drift_method: expected \"asm\" or \"tau\", got \"" + *drift_method + "\"");
    sc.drift_method = *drift_method == "tau" ? DriftMethod::Tau : DriftMethod::Asm;
    if (sc.drift_method == DriftMethod::Tau && !sc.mesh) throw InputError("drift_method: the tau method needs the hull as a mesh");
  }
  auto out = std::make_shared<Results>();
  out->drift_method = drift_method_name(sc.drift_method);
  std::atomic<bool> stop{false};
  const std::thread::id main_thread = std::this_thread::get_id();
  PipelineHooks hooks;
  hooks.cancel = [&] {
    if (std::this_thread::get_id() == main_thread && !stop) {
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) stop = true;  // the KeyboardInterrupt stays set and is raised on return
    }
    return stop.load();
  };
  if (!progress.is_none())
    hooks.progress = [&](long done, long total) {
      py::gil_scoped_acquire gil;
      progress(done, total);
    };
  hooks.cut = [&](const DriftResult& d) {
    for (const auto& w : d.warnings) out->warnings.push_back("drift " + std::to_string(d.drift_deg) + " deg: " + w);
  };
  try {
    py::gil_scoped_release release;
    out->r = solve_case(sc, hooks);
  } catch (const Cancelled&) {
    if (!PyErr_Occurred()) PyErr_SetInterrupt();
    throw py::error_already_set();
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_driftstrip, m) {
  m.doc() = "driftstrip: ship motions in waves at a drift angle (Alternative Strip Method). Conventions: docs/conventions.md";
  // The library's input errors arrive as driftstrip.InputError (a ValueError) with the message the command line prints;
  // an unusable input (a defective mesh, an unstable ship) as its subclass UnusableInputError.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<UnusableInputError> unusable_error(m, "UnusableInputError", input_error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const UnusableInputError& e) {
      unusable_error(e.what());
    } catch (const InputError& e) {
      input_error(e.what());
    }
  });

  py::class_<TriangleMesh, std::shared_ptr<TriangleMesh>>(m, "Mesh", "a checked hull mesh in the design frame (metres, z up from the baseline)")
      .def_property_readonly("vertices",
                             [](const std::shared_ptr<TriangleMesh>& self) {
                               return py::array(py::dtype::of<double>(), {static_cast<py::ssize_t>(self->vertices.size()), py::ssize_t(3)},
                                                {static_cast<py::ssize_t>(sizeof(Eigen::Vector3d)), py::ssize_t(sizeof(double))},
                                                self->vertices.front().data(), py::cast(self));
                             })
      .def_property_readonly("faces", [](const std::shared_ptr<TriangleMesh>& self) {
        return py::array(py::dtype::of<int>(), {static_cast<py::ssize_t>(self->faces.size()), py::ssize_t(3)},
                         {static_cast<py::ssize_t>(sizeof(std::array<int, 3>)), py::ssize_t(sizeof(int))}, self->faces.front().data(),
                         py::cast(self));
      });

  m.def(
      "load_mesh",
      [](const std::string& path, const std::string& units, const std::string& up, std::array<double, 3> translate, bool keel_to_zero,
         std::vector<std::string> accept_defects, std::optional<double> waterline_z) {
        std::vector<std::string> warnings;
        auto mesh = std::make_shared<TriangleMesh>(
            load_checked_hull(path, frame_of(units, up, translate, keel_to_zero), accept_defects, waterline_z, &warnings));
        for (const auto& w : warnings) PyErr_WarnEx(PyExc_UserWarning, (path + ": " + w).c_str(), 1);
        return mesh;
      },
      py::arg("path"), py::arg("units") = "m", py::arg("up") = "z", py::arg("translate") = std::array<double, 3>{0, 0, 0},
      py::arg("keel_to_zero") = false, py::arg("accept_defects") = std::vector<std::string>{}, py::arg("waterline_z") = py::none(),
      "Read a mesh file, bring it into the design frame and run the check of `driftstrip check` (raises UnusableInputError).");

  m.def(
      "hydrostatics",
      [](const TriangleMesh& mesh, double waterline_z, double rho, std::optional<double> lpp) {
        HydrostaticsOptions o;
        o.rho_kg_m3 = rho;
        o.lpp_m = lpp;
        return hydrostatics_dict(compute_hydrostatics(mesh, waterline_z, o));
      },
      py::arg("mesh"), py::arg("waterline_z"), py::arg("rho") = 1025.0, py::arg("lpp") = py::none(),
      "Hydrostatics at the waterline z (= the draft above the baseline z = 0).");

  py::class_<OffsetTable>(m, "OffsetTable", "the New Offset Table: wetted sections cut across the direction of travel (travel frame)")
      .def_readonly("drift_deg", &OffsetTable::drift_deg)
      .def_readonly("draft_m", &OffsetTable::draft_m)
      .def_property_readonly("x_m", [](const OffsetTable& t) {
        std::vector<double> x;
        for (const auto& s : t.stations) x.push_back(s.x_m);
        return x;
      })
      .def("pieces", [](const OffsetTable& t, std::size_t station) {
        if (station >= t.stations.size()) throw py::index_error("no such station");
        std::vector<py::array_t<double>> out;
        for (const auto& p : t.stations[station].pieces) {
          py::array_t<double> a({static_cast<py::ssize_t>(p.points.size()), py::ssize_t(2)});
          for (std::size_t i = 0; i < p.points.size(); ++i) {
            a.mutable_at(i, 0) = p.points[i].x();
            a.mutable_at(i, 1) = p.points[i].y();
          }
          out.push_back(a);
        }
        return out;
      }, py::arg("station"), "the (y, z) contours of one station, starboard waterline round the keel to port")
      .def("__len__", [](const OffsetTable& t) { return t.stations.size(); });

  m.def(
      "cut",
      [](const TriangleMesh& mesh, double waterline_z, double drift_deg, int stations, const std::string& spacing) {
        SlicingOptions o;
        o.waterline_z_m = waterline_z;
        o.drift_deg = drift_deg;
        o.stations = stations;
        if (spacing != "uniform" && spacing != "cosine") throw InputError("spacing must be 'uniform' or 'cosine'");
        o.spacing = spacing == "cosine" ? StationSpacing::Cosine : StationSpacing::Uniform;
        py::gil_scoped_release release;
        return slice_hull(mesh, o);
      },
      py::arg("mesh"), py::arg("waterline_z"), py::arg("drift_deg"), py::arg("stations") = 24, py::arg("spacing") = "uniform",
      "Cut the hull at a drift angle across its direction of travel.");

  m.def(
      "solve_section",
      [](py::array_t<double, py::array::c_style | py::array::forcecast> contour, std::vector<double> omega, double rho, double g,
         int panels) {
        if (contour.ndim() != 2 || contour.shape(1) != 2) throw InputError("contour: expected an (n, 2) array of (y, z)");
        SectionPiece piece;
        for (py::ssize_t i = 0; i < contour.shape(0); ++i) piece.points.emplace_back(contour.at(i, 0), contour.at(i, 1));
        validate_piece(piece, "contour");
        Station st;
        st.pieces = {piece};
        const SectionGeometry geom = station_geometry(st, panels);
        BemOptions o;
        o.rho_kg_m3 = rho;
        o.g_m_s2 = g;
        const py::ssize_t n = static_cast<py::ssize_t>(omega.size());
        py::array_t<double> a({n, py::ssize_t(3), py::ssize_t(3)}), b({n, py::ssize_t(3), py::ssize_t(3)});
        {
          py::gil_scoped_release release;
          SectionSolver solver(geom, o);
          for (py::ssize_t k = 0; k < n; ++k) {
            const RadiationSolution r = solver.radiation(omega[k]);
            for (int i = 0; i < 3; ++i)
              for (int j = 0; j < 3; ++j) {
                a.mutable_at(k, i, j) = r.added_mass(i, j);
                b.mutable_at(k, i, j) = r.damping(i, j);
              }
          }
        }
        py::dict d;
        d["omega"] = omega;
        d["added_mass"] = a;
        d["radiation_damping"] = b;
        d["dofs"] = std::vector<std::string>{"Sway", "Heave", "Roll"};
        return d;
      },
      py::arg("contour"), py::arg("omega"), py::arg("rho") = 1025.0, py::arg("g") = 9.81, py::arg("panels") = 60,
      "2D added mass and damping per metre of one section (roll about the origin on the waterline).");

  py::class_<app::PreparedCase, std::shared_ptr<app::PreparedCase>>(m, "Case", "a seakeeping case: the ship, the water and the conditions")
      .def_static(
          "from_toml",
          [](const std::string& path) {
            const app::SolveCase c = app::read_case(path);
            return std::make_shared<app::PreparedCase>(app::prepare_case(c, 1));
          },
          py::arg("path"), "read and check a TOML case file (docs/formats.md#case-file)")
      .def_static(
          "build",
          [](const std::string& mesh, double draft_m, double lpp_m, double kg_m, std::array<double, 3> radius_of_gyration_m,
             std::vector<double> froude, std::vector<double> drift_deg, std::vector<double> heading_deg, std::vector<double> omega,
             std::optional<double> mass_kg, std::optional<double> lcg_m, double rho_kg_m3, double g_m_s2, int stations, int panels,
             double roll_critical_fraction, std::string units, std::string up, std::array<double, 3> translate_m,
             std::vector<std::string> accept_defects, std::string damping_model, double roll_amplitude_deg, double wave_amplitude_m,
             std::vector<std::array<double, 3>> bilge_keels) {
            // the same fields and checks as a case file (docs/formats.md#case-file), given in code
            app::SolveCase c;
            c.case_path = "<Case.build>";
            c.mesh_path = mesh;
            c.draft_m = draft_m;
            c.lpp_m = lpp_m;
            c.kg_m = kg_m;
            c.radius_of_gyration_m = Eigen::Vector3d(radius_of_gyration_m[0], radius_of_gyration_m[1], radius_of_gyration_m[2]);
            c.mass_kg = mass_kg;
            c.lcg_m = lcg_m;
            c.fluid = Fluid{rho_kg_m3, g_m_s2};
            c.stations = stations;
            c.panels = panels;
            c.roll_critical_fraction = roll_critical_fraction;
            c.damping_model = damping_model;
            c.roll_amplitude_deg = roll_amplitude_deg;
            c.wave_amplitude_m = wave_amplitude_m;
            for (const auto& k : bilge_keels) c.bilge_keels.push_back({k[0], k[1], k[2]});
            c.units = units;
            c.up = up;
            c.translate_m = Eigen::Vector3d(translate_m[0], translate_m[1], translate_m[2]);
            c.accept_defects = std::move(accept_defects);
            c.froude = std::move(froude);
            c.drift_deg = std::move(drift_deg);
            c.heading_deg = std::move(heading_deg);
            c.omega_rad_s = std::move(omega);
            auto positive = [](double v, const char* what) {
              if (!(v > 0) || !std::isfinite(v)) throw InputError(std::string(what) + " must be positive");
            };
            positive(draft_m, "draft_m");
            positive(lpp_m, "lpp_m");
            positive(kg_m, "kg_m");
            for (double k : radius_of_gyration_m) positive(k, "radius_of_gyration_m");
            positive(rho_kg_m3, "rho_kg_m3");
            positive(g_m_s2, "g_m_s2");
            if (c.froude.empty() || c.heading_deg.empty() || c.omega_rad_s.empty() || c.drift_deg.empty())
              throw InputError("froude, drift_deg, heading_deg and omega need at least one value each");
            for (double f : c.froude)
              if (!(f >= 0 && f <= 1)) throw InputError("froude: Froude numbers must lie from 0 to 1");
            for (double b : c.drift_deg)
              if (!(std::abs(b) < 90)) throw InputError("drift_deg: drift angles must lie strictly between -90 and 90 degrees");
            for (double w : c.omega_rad_s)
              if (!(w > 0)) throw InputError("omega: wave frequencies must be positive");
            if (stations < 4 || stations > 400) throw InputError("stations must be from 4 to 400");
            if (panels < 8 || panels > 400) throw InputError("panels must be from 8 to 400");
            if (!(roll_critical_fraction >= 0 && roll_critical_fraction < 1)) throw InputError("roll_critical_fraction must be from 0 to 1");
            // [damping] as the case file checks it (docs/formats.md#case-file)
            if (damping_model != "fraction" && damping_model != "ikeda" && damping_model != "simplified-ikeda")
              throw InputError("damping_model must be \"fraction\", \"ikeda\" or \"simplified-ikeda\"");
            if (!(roll_amplitude_deg >= 0 && roll_amplitude_deg <= 45)) throw InputError("roll_amplitude_deg must be from 0 to 45");
            if (!(wave_amplitude_m >= 0 && wave_amplitude_m <= 30)) throw InputError("wave_amplitude_m must be from 0 to 30 m");
            if (roll_amplitude_deg > 0 && wave_amplitude_m > 0) throw InputError("give roll_amplitude_deg or wave_amplitude_m, not both");
            if (damping_model != "fraction" && !(roll_amplitude_deg > 0 || wave_amplitude_m > 0))
              throw InputError("the " + damping_model + " damping depends on the roll amplitude: give roll_amplitude_deg or wave_amplitude_m");
            if (damping_model == "fraction" && (roll_amplitude_deg > 0 || wave_amplitude_m > 0 || !bilge_keels.empty()))
              throw InputError("roll_amplitude_deg, wave_amplitude_m and bilge_keels need damping_model = \"ikeda\" or \"simplified-ikeda\"");
            for (const auto& k : bilge_keels)
              if (!(k[1] > k[0]) || !(k[2] > 0)) throw InputError("bilge_keels: (x_aft_m, x_fore_m, breadth_m) with x_fore_m > x_aft_m and breadth_m > 0");
            return std::make_shared<app::PreparedCase>(app::prepare_case(c, 1));
          },
          py::arg("mesh"), py::arg("draft_m"), py::arg("lpp_m"), py::arg("kg_m"), py::arg("radius_of_gyration_m"), py::arg("froude"),
          py::arg("drift_deg") = std::vector<double>{0.0}, py::arg("heading_deg") = std::vector<double>{180.0}, py::arg("omega"),
          py::arg("mass_kg") = py::none(), py::arg("lcg_m") = py::none(), py::arg("rho_kg_m3") = 1025.0, py::arg("g_m_s2") = 9.81,
          py::arg("stations") = 24, py::arg("panels") = 60, py::arg("roll_critical_fraction") = 0.05, py::arg("units") = "m",
          py::arg("up") = "z", py::arg("translate_m") = std::array<double, 3>{0, 0, 0}, py::arg("accept_defects") = std::vector<std::string>{},
          py::arg("damping_model") = "fraction", py::arg("roll_amplitude_deg") = 0.0, py::arg("wave_amplitude_m") = 0.0,
          py::arg("bilge_keels") = std::vector<std::array<double, 3>>{},
          "a case given in code: the fields of a case file's [hull], [mass], [environment], [sections], [damping], [conditions]")
      .def_property(
          "drift_deg", [](const app::PreparedCase& c) { return c.sc.drift_deg; },
          [](app::PreparedCase& c, std::vector<double> v) {
            if (c.sc.table) throw InputError("a case from an offset table has only its own drift angle");
            check_values(v, "drift_deg", -90.0);
            for (double b : v)
              if (!(std::abs(b) < 90)) throw InputError("drift_deg: drift angles must lie strictly between -90 and 90 degrees");
            c.sc.drift_deg = std::move(v);
          })
      .def_property(
          "heading_deg", [](const app::PreparedCase& c) { return c.sc.heading_deg; },
          [](app::PreparedCase& c, std::vector<double> v) {
            check_values(v, "heading_deg", -1e300);
            c.sc.heading_deg = std::move(v);
          })
      .def_property(
          "speed_m_s", [](const app::PreparedCase& c) { return c.sc.speed_m_s; },
          [](app::PreparedCase& c, std::vector<double> v) {
            check_values(v, "speed_m_s", 0.0);
            c.sc.speed_m_s = std::move(v);
          })
      .def_property(
          "omega", [](const app::PreparedCase& c) { return c.sc.omega_rad_s; },
          [](app::PreparedCase& c, std::vector<double> v) {
            check_values(v, "omega", 1e-300);
            c.sc.omega_rad_s = std::move(v);
          })
      .def_property_readonly("lpp_m", [](const app::PreparedCase& c) { return c.sc.lpp_m; })
      .def_property_readonly("breadth_m", [](const app::PreparedCase& c) { return c.breadth_m; })
      .def_property_readonly("gm_m", [](const app::PreparedCase& c) { return c.gm_m; })
      .def_property_readonly("rho_kg_m3", [](const app::PreparedCase& c) { return c.sc.fluid.rho_kg_m3; })
      .def_property_readonly("g_m_s2", [](const app::PreparedCase& c) { return c.sc.fluid.g_m_s2; });

  py::class_<Results, std::shared_ptr<Results>>(m, "Results",
                                                 "every wave of a case: arrays of (drift, speed, heading, omega, ...), views without copies")
      .def_property_readonly("drift_deg", [](const Results& s) { return s.r.drift_deg; })
      .def_property_readonly("speed_m_s", [](const Results& s) { return s.r.speed_m_s; })
      .def_property_readonly("heading_deg", [](const Results& s) { return s.r.heading_deg; })
      .def_property_readonly("omega", [](const Results& s) { return s.r.omega_rad_s; })
      .def_property_readonly("warnings", [](const Results& s) { return s.warnings; })
      .def_property_readonly("drift_method", [](const Results& s) { return s.drift_method; },
                             "the drift method that solved it: \"asm\" or \"tau\" (docs/theory.md section 11)")
      .def_property_readonly("solved", [](const Results& s) { return scalars<bool>(s.r, [](const ConditionResult& c) { return c.solved; }); })
      .def_property_readonly("encounter_reversed",
                             [](const Results& s) { return scalars<bool>(s.r, [](const ConditionResult& c) { return c.encounter_reversed; }); })
      .def_property_readonly("omega_e",
                             [](const Results& s) { return scalars<double>(s.r, [](const ConditionResult& c) { return c.omega_e_rad_s; }); })
      .def_property_readonly("wave_number",
                             [](const Results& s) { return scalars<double>(s.r, [](const ConditionResult& c) { return c.wave_number_1_m; }); })
      .def_property_readonly("froude", [](const Results& s) { return scalars<double>(s.r, [](const ConditionResult& c) { return c.froude; }); })
      .def_property_readonly("wavelength_over_lpp",
                             [](const Results& s) { return scalars<double>(s.r, [](const ConditionResult& c) { return c.wavelength_over_lpp; }); })
      // the roll damping the motions used (hull frame, N m s) and the amplitude it was evaluated at (rad)
      .def_property_readonly("roll_damping_added",
                             [](const Results& s) { return scalars<double>(s.r, [](const ConditionResult& c) { return c.added_roll_damping; }); })
      .def_property_readonly("roll_amplitude",
                             [](const Results& s) { return scalars<double>(s.r, [](const ConditionResult& c) { return c.roll_amplitude_rad; }); })
      // mean wave forces per A^2, travel frame (NaN where the method does not apply: docs/python.md)
      .def_property_readonly("added_resistance",
                             [](const Results& s) {
                               return scalars<double>(s.r, [](const ConditionResult& c) {
                                 return c.mean_forces.added_resistance ? c.mean_forces.added_resistance_n_m2 : NAN;
                               });
                             })
      .def_property_readonly("drift_force_sway",
                             [](const Results& s) {
                               return scalars<double>(s.r, [](const ConditionResult& c) { return c.mean_forces.lateral ? c.mean_forces.sway_n_m2 : NAN; });
                             })
      .def_property_readonly("drift_moment_yaw",
                             [](const Results& s) {
                               return scalars<double>(s.r, [](const ConditionResult& c) { return c.mean_forces.lateral ? c.mean_forces.yaw_n_m_m2 : NAN; });
                             })
      // the far field of the strips at zero speed, every heading (F_x, F_y, M_z per A^2, travel frame)
      .def_property_readonly("far_field_surge",
                             [](const Results& s) {
                               return scalars<double>(s.r, [](const ConditionResult& c) { return c.mean_forces.far_field ? c.mean_forces.far_field_force.x() : NAN; });
                             })
      .def_property_readonly("far_field_sway",
                             [](const Results& s) {
                               return scalars<double>(s.r, [](const ConditionResult& c) { return c.mean_forces.far_field ? c.mean_forces.far_field_force.y() : NAN; });
                             })
      .def_property_readonly("far_field_yaw",
                             [](const Results& s) {
                               return scalars<double>(s.r, [](const ConditionResult& c) { return c.mean_forces.far_field ? c.mean_forces.far_field_force.z() : NAN; });
                             })
#define DRIFTSTRIP_VECTOR_VIEW(name, member)                                                                                        \
  .def_property_readonly(name, [](const std::shared_ptr<Results>& s) {                                                             \
    if (s->r.size() == 0) throw InputError("the results hold no wave: nothing to view");                                      \
    return view<std::complex<double>>(s, s->r.data()[0].member.data(), {5}, {static_cast<py::ssize_t>(sizeof(std::complex<double>))}); \
  })
      DRIFTSTRIP_VECTOR_VIEW("motion_travel", motion_travel) DRIFTSTRIP_VECTOR_VIEW("motion_hull", motion_hull)
          DRIFTSTRIP_VECTOR_VIEW("force_travel", force_travel) DRIFTSTRIP_VECTOR_VIEW("force_hull", force_hull)
#undef DRIFTSTRIP_VECTOR_VIEW
#define DRIFTSTRIP_MATRIX_VIEW(name, member)                                                                         \
  .def_property_readonly(name, [](const std::shared_ptr<Results>& s) {                                              \
    /* Eigen's fixed 5 x 5 is column-major: element (i, j) at (i + 5 j) doubles */                                     \
    if (s->r.size() == 0) throw InputError("the results hold no wave: nothing to view");                          \
    return view<double>(s, s->r.data()[0].member.data(), {5, 5}, {py::ssize_t(sizeof(double)), py::ssize_t(5 * sizeof(double))}); \
  })
              DRIFTSTRIP_MATRIX_VIEW("added_mass", added_mass) DRIFTSTRIP_MATRIX_VIEW("damping", damping)
#undef DRIFTSTRIP_MATRIX_VIEW
      .def_property_readonly("natural_period_s",
                             [](const Results& s) {
                               py::dict d;
                               d["heave"] = s.r.natural_periods.heave_s;
                               d["roll"] = s.r.natural_periods.roll_s;
                               d["pitch"] = s.r.natural_periods.pitch_s;
                               return d;
                             })
      .def_property_readonly("mass_matrix_hull", [](const Results& s) { return matrix(s.r.mass_matrix_hull); })
      .def_property_readonly("restoring_matrix_hull", [](const Results& s) { return matrix(s.r.restoring_matrix_hull); })
      .def("mass_matrix_travel", [](const Results& s, std::size_t d) { return matrix(s.r.drifts.at(d).mass_matrix_travel); })
      .def("restoring_matrix_travel", [](const Results& s, std::size_t d) { return matrix(s.r.drifts.at(d).restoring_matrix_travel); })
      .def_property_readonly("overtaken", [](const Results& s) { return s.r.overtaken; })
      .def_property_readonly("skipped", [](const Results& s) { return s.r.skipped; });

  m.def(
      "solve",
      [](const std::shared_ptr<app::PreparedCase>& c, int threads, const py::object& progress, const std::optional<std::string>& method) {
        return solve_prepared(*c, threads, progress, method);
      },
      py::arg("case"), py::arg("threads") = 0, py::arg("progress") = py::none(), py::arg("drift_method") = py::none(),
      "Solve every wave of a case (threads 0: one per core; results identical for any number). progress(done, total) is called "
      "after each wave. Ctrl-C stops it (KeyboardInterrupt). drift_method: \"asm\" or \"tau\" (docs/theory.md section 11); "
      "None: the case's first.");
}
