// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/pipeline/operability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "solver/motions/frames.h"

namespace driftstrip {

double event_probability(const ResponseStatistics& s, double level, double velocity) {
  if (!(s.m0 > 0)) return 0.0;
  double e = level * level / (2 * s.m0);
  if (velocity > 0) e += s.m2 > 0 ? velocity * velocity / (2 * s.m2) : INFINITY;
  return std::exp(-e);
}

double events_per_hour(const ResponseStatistics& s, double level, double velocity) {
  if (!(s.m0 > 0 && s.m2 > 0)) return 0.0;
  return 3600.0 / s.zero_crossing_period_s() * event_probability(s, level, velocity);
}

std::vector<Criterion> nordforsk_merchant_criteria(double lpp, double draft, int bridge, double bow_freeboard, double g,
                                                   std::vector<ResponsePoint>& points) {
  // linear in L between the table's two lengths
  auto between = [lpp](double l0, double v0, double l1, double v1) {
    return lpp <= l0 ? v0 : lpp >= l1 ? v1 : v0 + (v1 - v0) * (lpp - l0) / (l1 - l0);
  };
  std::vector<Criterion> c;
  const int fp = static_cast<int>(points.size());
  points.push_back({"forward perpendicular", Eigen::Vector3d(0.5 * lpp, 0, 0)});
  const int slam = static_cast<int>(points.size());
  points.push_back({"keel at 0.1 L aft of the FP", Eigen::Vector3d(0.4 * lpp, 0, -draft)});
  const int acc_z = static_cast<int>(PointQuantity::AccelerationZ), acc_y = static_cast<int>(PointQuantity::AccelerationY);
  const int rel = static_cast<int>(PointQuantity::RelativeMotionZ);
  c.push_back({"vertical acceleration at the FP", fp, acc_z, Criterion::Kind::Rms, between(100, 0.275, 330, 0.05) * g});
  if (bridge >= 0) {
    c.push_back({"vertical acceleration at the bridge", bridge, acc_z, Criterion::Kind::Rms, 0.15 * g});
    c.push_back({"lateral acceleration at the bridge", bridge, acc_y, Criterion::Kind::Rms, 0.12 * g});
  }
  c.push_back({"roll", -1, 2, Criterion::Kind::Rms, 6.0 * M_PI / 180});
  c.push_back({"slamming", slam, rel, Criterion::Kind::Probability, between(100, 0.03, 300, 0.01), draft, 0.093 * std::sqrt(g * lpp)});
  if (bow_freeboard > 0) c.push_back({"deck wetness at the FP", fp, rel, Criterion::Kind::Probability, 0.05, bow_freeboard, 0.0});
  return c;
}

std::vector<LimitingWaveHeight> limiting_wave_heights(const SeakeepingResults& r, const std::vector<Criterion>& criteria,
                                                      const std::vector<ResponsePoint>& points,
                                                      const std::function<std::shared_ptr<const WaveSpectrum>(double)>& unit_spectrum,
                                                      const std::vector<double>& periods, const Fluid& fluid) {
  std::vector<LimitingWaveHeight> out;
  std::vector<std::shared_ptr<const WaveSpectrum>> spectra;
  for (double t : periods) spectra.push_back(unit_spectrum(t));
  for (std::size_t d = 0; d < r.drift_deg.size(); ++d) {
    const Eigen::Vector3d& g_t = r.drifts[d].mass_travel.cog_m;
    const double beta = r.drifts[d].drift_rad();
    for (std::size_t s = 0; s < r.speed_m_s.size(); ++s)
      for (std::size_t h = 0; h < r.heading_deg.size(); ++h) {
        // the transfer functions of the criteria's responses at this condition, once for every period
        std::vector<double> w;
        std::vector<std::vector<std::complex<double>>> tf(criteria.size());
        for (std::size_t i = 0; i < r.omega_rad_s.size(); ++i) {
          const ConditionResult& c = r.at(d, s, h, i);
          if (!c.solved) continue;
          w.push_back(r.omega_rad_s[i]);
          for (std::size_t k = 0; k < criteria.size(); ++k) {
            const Criterion& cr = criteria[k];
            tf[k].push_back(cr.point < 0 ? c.motion_hull(cr.mode)
                                         : point_transfer(c, g_t, beta, points[static_cast<std::size_t>(cr.point)].position_m,
                                                          static_cast<PointQuantity>(cr.mode), fluid.g_m_s2));
          }
        }
        for (std::size_t t = 0; t < periods.size(); ++t) {
          LimitingWaveHeight lim{d, s, h, t, std::numeric_limits<double>::infinity(), -1};
          if (w.size() >= 2)
            for (std::size_t k = 0; k < criteria.size(); ++k) {
              const Criterion& cr = criteria[k];
              const ResponseStatistics st = long_crested_statistics(w, tf[k], r.speed_m_s[s], r.heading_deg[h] * M_PI / 180, *spectra[t], fluid);
              double hs = std::numeric_limits<double>::infinity();
              if (cr.kind == Criterion::Kind::Rms) {
                if (st.m0 > 0) hs = cr.limit / std::sqrt(st.m0);
              } else if (st.m0 > 0) {
                // exp(-(a^2 / m0 + v^2 / m2) / (2 Hs^2)) = P with the moments of Hs = 1
                const double q = cr.level_m * cr.level_m / st.m0 + (cr.velocity_m_s > 0 ? cr.velocity_m_s * cr.velocity_m_s / st.m2 : 0.0);
                hs = std::sqrt(q / (-2 * std::log(cr.limit)));
              }
              if (hs < lim.hs_m) lim.hs_m = hs, lim.governing = static_cast<int>(k);
            }
          out.push_back(lim);
        }
      }
  }
  return out;
}

std::vector<double> operability(const SeakeepingResults& r, const std::vector<LimitingWaveHeight>& limits, const std::vector<double>& periods,
                                const std::vector<ScatterCell>& cells) {
  std::vector<std::size_t> cell_period(cells.size());
  double total = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto it = std::find_if(periods.begin(), periods.end(), [&](double t) { return std::abs(t - cells[i].period_s) < 1e-9; });
    if (it == periods.end()) throw std::invalid_argument("scatter diagram: period " + std::to_string(cells[i].period_s) + " s was not computed");
    cell_period[i] = static_cast<std::size_t>(it - periods.begin());
    total += cells[i].weight;
  }
  const std::size_t nh = r.heading_deg.size(), ns = r.speed_m_s.size();
  std::vector<double> out(r.drift_deg.size() * ns * nh, 0.0);
  for (const LimitingWaveHeight& l : limits) {
    const std::size_t k = (l.drift * ns + l.speed) * nh + l.heading;
    for (std::size_t i = 0; i < cells.size(); ++i)
      if (cell_period[i] == l.period && cells[i].hs_m <= l.hs_m) out[k] += cells[i].weight;
  }
  for (double& v : out) v = total > 0 ? v / total : 0.0;
  return out;
}

}  // namespace driftstrip
