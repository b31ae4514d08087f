// SPDX-License-Identifier: GPL-3.0-or-later
#include "solver/pipeline/seaway_statistics.h"

#include "solver/motions/frames.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numeric>
#include <stdexcept>

namespace driftstrip {
namespace {

/// Trapezoid weights of the headings on the circle: half the angular gap to each neighbour (rad).
std::vector<double> heading_widths(const std::vector<double>& heading_deg) {
  const std::size_t n = heading_deg.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return heading_deg[a] < heading_deg[b]; });
  std::vector<double> w(n, 0.0);
  if (n == 1) return w;
  for (std::size_t k = 0; k < n; ++k) {
    const double prev = heading_deg[order[(k + n - 1) % n]] - (k == 0 ? 360.0 : 0.0);
    const double next = heading_deg[order[(k + 1) % n]] + (k + 1 == n ? 360.0 : 0.0);
    w[order[k]] = 0.5 * (next - prev) * M_PI / 180.0;
  }
  return w;
}

}  // namespace

std::vector<double> seaway_heading_weights(const std::vector<double>& heading_deg, const Seaway& sea, double* weight_sum) {
  std::vector<double> weight(heading_deg.size(), 0.0);
  double sum = 0;
  if (!sea.spreading) {
    for (std::size_t h = 0; h < heading_deg.size(); ++h)
      if (std::abs(std::remainder(heading_deg[h] - sea.main_heading_deg, 360.0)) < 1e-9) weight[h] = 1.0, sum = 1.0;
    if (sum == 0)
      throw std::invalid_argument("seaway '" + sea.name + "': the main heading " + std::to_string(sea.main_heading_deg) +
                                  " deg is not one of the solved headings (a long-crested sea needs it)");
  } else {
    const std::vector<double> widths = heading_widths(heading_deg);
    for (std::size_t h = 0; h < heading_deg.size(); ++h) {
      weight[h] = sea.spreading->density((heading_deg[h] - sea.main_heading_deg) * M_PI / 180.0) * widths[h];
      sum += weight[h];
    }
  }
  if (weight_sum) *weight_sum = sum;
  return weight;
}

std::complex<double> point_transfer(const ConditionResult& c, const Eigen::Vector3d& g_t, double beta, const Eigen::Vector3d& p_h,
                                    PointQuantity q, double g) {
  using C = std::complex<double>;
  const double cb = std::cos(beta), sb = std::sin(beta);
  // the point in travel axes (travel = hull turned by +beta: docs/conventions.md)
  const Eigen::Vector3d p(cb * p_h.x() + sb * p_h.y(), -sb * p_h.x() + cb * p_h.y(), p_h.z());
  const Vector5cd& m = c.motion_travel;  // sway, heave at G; roll, pitch, yaw
  const C phi = m(2), theta = m(3), psi = m(4);
  // translations of the origin from those of G: xi_O = xi_G - theta_vec x r_G (surge of the origin: not solved, 0)
  const C sway_o = m(0) - (psi * g_t.x() - phi * g_t.z()), heave_o = m(1) - (phi * g_t.y() - theta * g_t.x());
  // at the point: xi_P = xi_O + theta_vec x r_P (written out: Eigen's cross conjugates complex operands)
  const C xt = theta * p.z() - psi * p.y(), yt = sway_o + psi * p.x() - phi * p.z(), zt = heave_o + phi * p.y() - theta * p.x();
  // hull components: v_h = R(beta) v_t
  const C xh = cb * xt - sb * yt, yh = sb * xt + cb * yt;
  const C roll_h = c.motion_hull(2), pitch_h = c.motion_hull(3);
  const double w2 = c.omega_e_rad_s * c.omega_e_rad_s;  // a = -omega_e^2 xi (the sign of omega_e does not matter)
  switch (q) {
    case PointQuantity::DisplacementX:
      return xh;
    case PointQuantity::DisplacementY:
      return yh;
    case PointQuantity::DisplacementZ:
      return zt;
    case PointQuantity::AccelerationX:
      return -w2 * xh - g * pitch_h;
    case PointQuantity::AccelerationY:
      return -w2 * yh + g * roll_h;
    case PointQuantity::AccelerationZ:
      return -w2 * zt;
    case PointQuantity::VelocityX:
      return C(0, c.omega_e_rad_s) * xh;
    case PointQuantity::VelocityY:
      return C(0, c.omega_e_rad_s) * yh;
    case PointQuantity::VelocityZ:
      return C(0, c.omega_e_rad_s) * zt;
    case PointQuantity::RelativeMotionZ: {
      // the incident wave at P, zeta = A e^{-i k (x cos chi + y sin chi)} in travel axes (docs/conventions.md),
      // conjugated like every amplitude of a wave the ship overtakes
      const double chi = c.heading_deg * M_PI / 180, k = c.wave_number_1_m;
      const C zeta = std::exp(C(0, -k * (p.x() * std::cos(chi) + p.y() * std::sin(chi))));
      return zt - (c.encounter_reversed ? std::conj(zeta) : zeta);
    }
  }
  return 0.0;
}

std::vector<SeawayResponse> seaway_statistics(const SeakeepingResults& r, const std::vector<Seaway>& seaways, const Fluid& fluid,
                                              std::vector<std::string>* warnings, const std::vector<ResponsePoint>& points) {
  std::vector<SeawayResponse> out;
  const double wmin = *std::min_element(r.omega_rad_s.begin(), r.omega_rad_s.end()),
               wmax = *std::max_element(r.omega_rad_s.begin(), r.omega_rad_s.end());
  for (std::size_t q = 0; q < seaways.size(); ++q) {
    const Seaway& sea = seaways[q];
    // the share of the sea's energy the computed frequencies miss (PDStrip warns likewise)
    const double total = spectral_moment(*sea.spectrum, 0, 0.02, 4.0, 40000) + spectral_moment(*sea.spectrum, 0, 4.0, 200.0, 20000);
    const double inside = spectral_moment(*sea.spectrum, 0, wmin, wmax, 20000);
    if (warnings && total > 0 && 1.0 - inside / total > 0.01) {
      char b[256];
      std::snprintf(b, sizeof b, "seaway '%s': %.1f %% of the spectrum's energy lies outside the computed frequencies %.3g-%.3g rad/s",
                    sea.name.c_str(), 100 * (1.0 - inside / total), wmin, wmax);
      warnings->push_back(b);
    }
    double sum = 0;
    const std::vector<double> weight = seaway_heading_weights(r.heading_deg, sea, &sum);
    if (warnings && sea.spreading && std::abs(sum - 1.0) > 0.05) {
      char b[256];
      std::snprintf(b, sizeof b, "seaway '%s': the solved headings carry %.3g of the spreading (1 wanted): add headings around %.4g deg",
                    sea.name.c_str(), sum, sea.main_heading_deg);
      warnings->push_back(b);
    }
    for (std::size_t d = 0; d < r.drift_deg.size(); ++d)
      for (std::size_t s = 0; s < r.speed_m_s.size(); ++s) {
        // per heading the solved waves and what the moments need of the sea there (once for all the responses)
        std::vector<std::vector<std::size_t>> solved(r.heading_deg.size());
        std::vector<LongCrestedGrid> grids(r.heading_deg.size());
        for (std::size_t h = 0; h < r.heading_deg.size(); ++h) {
          if (weight[h] == 0.0) continue;
          std::vector<double> w;
          for (std::size_t i = 0; i < r.omega_rad_s.size(); ++i)
            if (r.in_seaway(q, d, s, h, i).solved) solved[h].push_back(i), w.push_back(r.omega_rad_s[i]);  // |omega_e| too small: no response
          if (w.size() >= 2) grids[h] = long_crested_grid(w, r.speed_m_s[s], r.heading_deg[h] * M_PI / 180.0, *sea.spectrum, fluid);
        }
        // the responses: the ten motions at G (two frames), then the quantities of each point
        auto response = [&](SeawayResponse sr, const std::function<std::complex<double>(const ConditionResult&)>& transfer) {
          std::vector<std::complex<double>> tf;
          for (std::size_t h = 0; h < r.heading_deg.size(); ++h) {
            if (weight[h] == 0.0 || solved[h].size() < 2) continue;
            tf.clear();
            for (std::size_t i : solved[h]) tf.push_back(transfer(r.in_seaway(q, d, s, h, i)));
            const ResponseStatistics m = long_crested_statistics(grids[h], tf);
            sr.stats.m0 += weight[h] * m.m0;
            sr.stats.m1 += weight[h] * m.m1;
            sr.stats.m2 += weight[h] * m.m2;
            sr.stats.m4 += weight[h] * m.m4;
            if (m.largest_interval_share > sr.stats.largest_interval_share)
              sr.stats.largest_interval_share = m.largest_interval_share, sr.stats.largest_interval_omega = m.largest_interval_omega;
          }
          out.push_back(sr);
        };
        for (int frame = 0; frame < 2; ++frame)
          for (int j = 0; j < 5; ++j)
            response({d, s, q, frame == 1, j, -1, {}},
                     [&](const ConditionResult& c) { return frame ? c.motion_hull(j) : c.motion_travel(j); });
        const Eigen::Vector3d& g_t = r.drifts[d].mass_travel.cog_m;
        const double beta = r.drifts[d].drift_rad();
        for (std::size_t p = 0; p < points.size(); ++p)
          for (int k = 0; k < kPointQuantities; ++k)
            response({d, s, q, true, k, static_cast<int>(p), {}}, [&](const ConditionResult& c) {
              return point_transfer(c, g_t, beta, points[p].position_m, static_cast<PointQuantity>(k), fluid.g_m_s2);
            });
      }
  }
  return out;
}

std::vector<double> seaway_frequencies(const std::vector<Seaway>& seaways, const std::vector<double>& speeds,
                                       const std::vector<double>& headings, double roll_dry, const Fluid& fluid) {
  std::vector<double> out;
  for (const Seaway& sea : seaways) {
    // the energy's cumulative share on a fine grid, and the peak
    // the peak on a logarithmic scan (model and full scale alike), then the energy on [omega_p / 10, 8 omega_p]
    double scan_peak = 0.02, scan_s = 0;
    for (int i = 0; i <= 400; ++i) {
      const double w = 0.02 * std::pow(5000.0, i / 400.0);  // 0.02 .. 100 rad/s
      if (sea.spectrum->density(w) > scan_s) scan_s = sea.spectrum->density(w), scan_peak = w;
    }
    const int n = 4000;
    const double a = 0.1 * scan_peak, b = 8 * scan_peak, dw = (b - a) / n;
    std::vector<double> cum(n + 1, 0.0);
    double peak_w = a, peak_s = 0;
    for (int i = 1; i <= n; ++i) {
      const double w0 = a + (i - 1) * dw, w1 = a + i * dw, s0 = sea.spectrum->density(w0), s1 = sea.spectrum->density(w1);
      cum[i] = cum[i - 1] + 0.5 * dw * (s0 + s1);
      if (s1 > peak_s) peak_s = s1, peak_w = w1;
    }
    if (!(cum[n] > 0)) continue;
    double lo = a, hi = b;
    for (int i = 0; i <= n; ++i)
      if (cum[i] < 0.001 * cum[n]) lo = a + i * dw;
    for (int i = n; i >= 0; --i)
      if (cum[i] > 0.999 * cum[n]) hi = a + i * dw;
    const int steps = std::max(2, static_cast<int>(std::ceil((hi - lo) / (0.99 * peak_w / 15))));  // the grid's peak may lie above the true one
    for (int i = 0; i <= steps; ++i) out.push_back(lo + (hi - lo) * i / steps);
  }
  // the roll band at the headings a sea weighs that excite roll (|sin chi| > 0.25)
  std::vector<bool> weighed(headings.size(), false);
  for (const Seaway& sea : seaways) {
    const std::vector<double> wt = seaway_heading_weights(headings, sea);
    for (std::size_t h = 0; h < headings.size(); ++h) weighed[h] = weighed[h] || wt[h] > 0;
  }
  if (roll_dry > 0 && !seaways.empty())
    for (double u : speeds)
      for (std::size_t h = 0; h < headings.size(); ++h) {
        const double chi_deg = headings[h];
        if (!weighed[h] || std::abs(std::sin(chi_deg * M_PI / 180)) <= 0.25) continue;
        const double c = u * std::cos(chi_deg * M_PI / 180) / fluid.g_m_s2;  // omega_e = omega - c omega^2
        for (double f = 0.8; f <= 1.05 + 1e-12; f += 0.01) {
          const double we = f * roll_dry;
          double w = we;
          if (std::abs(c) > 1e-12) {
            const double disc = 1 - 4 * c * we;
            if (disc < 0) continue;  // following seas: no wave meets the ship at this omega_e from ahead of the turning point
            w = (1 - std::sqrt(disc)) / (2 * c);  // the root on the branch through omega = omega_e at U = 0
          }
          if (w > 0.02) out.push_back(w);
        }
      }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end(), [](double x, double y) { return std::abs(x - y) < 1e-9; }), out.end());
  return out;
}

std::vector<SeawayMeanForce> seaway_mean_forces(const SeakeepingResults& r, const std::vector<Seaway>& seaways) {
  std::vector<SeawayMeanForce> out;
  std::vector<std::size_t> order(r.omega_rad_s.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r.omega_rad_s[a] < r.omega_rad_s[b]; });
  for (std::size_t q = 0; q < seaways.size(); ++q) {
    const Seaway& sea = seaways[q];
    const std::vector<double> weight = seaway_heading_weights(r.heading_deg, sea);
    for (std::size_t d = 0; d < r.drift_deg.size(); ++d)
      for (std::size_t s = 0; s < r.speed_m_s.size(); ++s) {
        // with fewer than two frequencies there is no integral over the spectrum: no method covers the sea
        const bool integrable = order.size() >= 2;
        SeawayMeanForce f{d, s, q, integrable, 0.0, integrable, 0.0, 0.0};
        f.far_field = integrable;
        for (std::size_t h = 0; h < r.heading_deg.size(); ++h) {
          if (weight[h] == 0.0) continue;
          const double chi = r.heading_deg[h] * M_PI / 180;
          const bool across = std::abs(std::cos(chi)) < 1e-9;
          double sx = 0, sy = 0, sz = 0;
          Eigen::Vector3d sf = Eigen::Vector3d::Zero();
          // trapezoid over omega of 2 S(omega) F(omega) (F per A^2)
          for (std::size_t k = 0; k + 1 < order.size(); ++k) {
            const ConditionResult &a = r.in_seaway(q, d, s, h, order[k]), &b = r.in_seaway(q, d, s, h, order[k + 1]);
            const double wa = r.omega_rad_s[order[k]], wb = r.omega_rad_s[order[k + 1]];
            const double ga = 2 * sea.spectrum->density(wa), gb = 2 * sea.spectrum->density(wb), dw = 0.5 * (wb - wa);
            if (!a.solved || !b.solved) continue;
            if (f.surge && (a.mean_forces.added_resistance || across) && (b.mean_forces.added_resistance || across))
              sx += dw * (ga * -a.mean_forces.added_resistance_n_m2 + gb * -b.mean_forces.added_resistance_n_m2);
            else
              f.surge = false;
            if (f.lateral && a.mean_forces.lateral && b.mean_forces.lateral) {
              sy += dw * (ga * a.mean_forces.sway_n_m2 + gb * b.mean_forces.sway_n_m2);
              sz += dw * (ga * a.mean_forces.yaw_n_m_m2 + gb * b.mean_forces.yaw_n_m_m2);
            } else {
              f.lateral = false;
            }
            if (f.far_field && a.mean_forces.far_field && b.mean_forces.far_field)
              sf += dw * (ga * a.mean_forces.far_field_force + gb * b.mean_forces.far_field_force);
            else
              f.far_field = false;
          }
          f.far_surge_n += weight[h] * sf.x();
          f.far_sway_n += weight[h] * sf.y();
          f.far_yaw_n_m += weight[h] * sf.z();
          f.surge_n += weight[h] * sx;
          f.sway_n += weight[h] * sy;
          f.yaw_n_m += weight[h] * sz;
        }
        out.push_back(f);
      }
  }
  return out;
}

}  // namespace driftstrip
