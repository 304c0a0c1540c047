#include "post/injury_criteria.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace occsim::post {

HicResult hic(const std::vector<double>& t, const std::vector<double>& a, double max_window_s) {
  HicResult best;
  const std::size_t n = t.size();
  std::vector<double> integral(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    integral[i] = integral[i - 1] + 0.5 * (a[i] + a[i - 1]) * (t[i] - t[i - 1]);
  // A window of integral S over dt beats the best HIC B only if dt (S / dt)^2.5 > B, that is
  // S^5 > B^2 dt^3 (both sides positive): judged so, without a division or root, before its
  // value is computed.
  double best_squared = 0;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n && t[j] - t[i] <= max_window_s + 1e-12; ++j) {
      const double S = integral[j] - integral[i];
      if (S <= 0) continue;
      const double dt = t[j] - t[i];
      const double S2 = S * S;
      if (S2 * S2 * S <= best_squared * dt * dt * dt) continue;
      const double mean = S / dt;
      const double value = dt * mean * mean * std::sqrt(mean);  // dt mean^2.5
      if (value > best.value) {
        best = {value, t[i], t[j]};
        best_squared = value * value;
      }
    }
  }
  return best;
}

double cumulative_exceedance_g(const std::vector<double>& a, double sample_period_s,
                               double duration_s) {
  const std::size_t k = static_cast<std::size_t>(std::lround(duration_s / sample_period_s));
  if (a.empty() || k == 0) return 0;
  std::vector<double> sorted = a;
  if (k > sorted.size()) return *std::min_element(sorted.begin(), sorted.end());
  std::nth_element(sorted.begin(), sorted.begin() + (k - 1), sorted.end(), std::greater<>());
  return sorted[k - 1];
}

double continuous_exceedance_g(const std::vector<double>& a, double sample_period_s,
                               double duration_s) {
  const std::size_t k = static_cast<std::size_t>(std::lround(duration_s / sample_period_s));
  if (a.empty() || k == 0) return 0;
  if (k > a.size()) return *std::min_element(a.begin(), a.end());
  double best = -INFINITY;
  for (std::size_t i = 0; i + k <= a.size(); ++i)
    best = std::max(best, *std::min_element(a.begin() + i, a.begin() + i + k));
  return best;
}

double nij(const std::vector<double>& fz, const std::vector<double>& my, const NijIntercepts& c) {
  double best = 0;
  for (std::size_t i = 0; i < fz.size(); ++i) {
    const double f = fz[i] >= 0 ? fz[i] / c.tension_N : -fz[i] / c.compression_N;
    const double m = my[i] >= 0 ? my[i] / c.flexion_Nm : -my[i] / c.extension_Nm;
    best = std::max(best, f + m);
  }
  return best;
}

double viscous_criterion_mps(const std::vector<double>& d, const std::vector<double>& c, double T) {
  double vc = 0;
  for (std::size_t i = 1; i + 1 < d.size() && i < c.size(); ++i)
    vc = std::max(vc, (d[i + 1] - d[i - 1]) / (2 * T) * c[i]);
  return vc;
}

}  // namespace occsim::post
