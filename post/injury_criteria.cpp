#include "post/injury_criteria.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace occsim::post {

namespace {

// The windows that start at sample i: raises `best` (and best_squared = best.value^2) with any
// that beats it, the first in order of t2 on a tie, as the full search takes them.
void search_windows_from(std::size_t i, const std::vector<double>& t,
                         const std::vector<double>& integral, double window_s, HicResult& best,
                         double& best_squared) {
  const std::size_t n = t.size();
  for (std::size_t j = i + 1; j < n && t[j] - t[i] <= window_s; ++j) {
    const double S = integral[j] - integral[i];
    if (S <= 0) continue;
    const double dt = t[j] - t[i];
    // A window of integral S over dt beats the best HIC B only if dt (S / dt)^2.5 > B, that is
    // S^5 > B^2 dt^3 (both sides positive): judged so, without a division or root, before its
    // value is computed.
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

// Returns, for each sample k, the largest x[j] of the samples j >= k with t[j] - t[k] <= window_s
// (a running maximum from the end, its candidates a decreasing run).
std::vector<double> largest_ahead(const std::vector<double>& t, const std::vector<double>& x,
                                  double window_s) {
  const std::size_t n = t.size();
  std::vector<double> out(n);
  std::vector<std::size_t> run;  // candidates, the front at run[front]
  std::size_t front = 0;
  for (std::size_t k = n; k-- > 0;) {
    while (run.size() > front && x[run.back()] <= x[k]) run.pop_back();
    run.push_back(k);
    while (t[run[front]] - t[k] > window_s) ++front;
    out[k] = x[run[front]];
  }
  return out;
}

}  // namespace

HicResult hic(const std::vector<double>& t, const std::vector<double>& a, double max_window_s) {
  const std::size_t n = t.size();
  if (n < 2) return {};
  const double window_s = max_window_s + 1e-12;
  std::vector<double> integral(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
    integral[i] = integral[i - 1] + 0.5 * (a[i] + a[i - 1]) * (t[i] - t[i - 1]);
  // No window from sample i exceeds bound[i] = S+ M^1.5, S+ the largest integral of a window
  // from i and M its largest sample within W: dt mean^2.5 = S mean^1.5, and a trapezoidal mean
  // is a weighted mean of the window's samples. (Widened by 1e-9 for the roundings of S / dt.)
  const std::vector<double> integral_ahead = largest_ahead(t, integral, window_s);
  const std::vector<double> sample_ahead = largest_ahead(t, a, window_s);
  std::vector<double> bound(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double S = integral_ahead[i] - integral[i], M = sample_ahead[i];
    bound[i] = S > 0 && M > 0 ? S * M * std::sqrt(M) * (1 + 1e-9) : 0;
  }
  // The windows from the sample of the highest bound give a HIC that the rest must beat: every
  // start whose bound is below it is skipped, and the others are searched in order, so the
  // result is the full search's, window and all. A head pulse leaves a few starts around its
  // peak.
  HicResult first;
  double first_squared = 0;
  search_windows_from(
      static_cast<std::size_t>(std::max_element(bound.begin(), bound.end()) - bound.begin()), t,
      integral, window_s, first, first_squared);
  HicResult best;
  double best_squared = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (!(bound[i] < first.value))
      search_windows_from(i, t, integral, window_s, best, best_squared);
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

double bric(const std::vector<double>& wx, const std::vector<double>& wy,
            const std::vector<double>& wz) {
  double sum = 0;
  const std::vector<double>* axes[] = {&wx, &wy, &wz};
  for (int i = 0; i < 3; ++i) {
    double most = 0;
    for (double w : *axes[i]) most = std::max(most, std::abs(w));
    sum += (most / kBricCritical_rad_s[i]) * (most / kBricCritical_rad_s[i]);
  }
  return std::sqrt(sum);
}

}  // namespace occsim::post
