#include "post/objective_rating.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace occsim::post {
namespace {

double correlation(const double* c, const double* t, std::size_t n) {
  double mc = 0, mt = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mc += c[i];
    mt += t[i];
  }
  mc /= static_cast<double>(n);
  mt /= static_cast<double>(n);
  double sct = 0, scc = 0, stt = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sct += (c[i] - mc) * (t[i] - mt);
    scc += (c[i] - mc) * (c[i] - mc);
    stt += (t[i] - mt) * (t[i] - mt);
  }
  if (scc == 0 || stt == 0) return scc == stt ? 1.0 : 0.0;
  return sct / std::sqrt(scc * stt);
}

// Returns ((limit - error) / limit)^exponent, 0 beyond the limit.
double score(double error, double limit, double exponent) {
  if (!(error < limit)) return 0;
  return std::pow((limit - error) / limit, exponent);
}

// Returns ||C_w - T_w|| / ||T_w|| along the dynamic-time-warping path of c and t within a band
// of `band` samples around the diagonal.
double warped_magnitude_error(const std::vector<double>& c, const std::vector<double>& t,
                              std::size_t band) {
  const std::size_t n = c.size();
  const std::size_t w = std::max<std::size_t>(band, 1);
  const std::size_t width = 2 * w + 1;
  constexpr double kFar = std::numeric_limits<double>::infinity();
  // cost[i][j - i + w]: least accumulated cost to (i, j); step[i][..]: how it was reached.
  std::vector<double> cost(n * width, kFar);
  std::vector<std::uint8_t> step(n * width, 0);
  const auto at = [&](std::size_t i, std::size_t j) { return i * width + (j + w - i); };
  const auto inside = [&](std::size_t i, std::size_t j) { return j + w >= i && j <= i + w; };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i > w ? i - w : 0; j < n && j <= i + w; ++j) {
      const double local = std::abs(c[i] - t[j]);
      if (i == 0 && j == 0) {
        cost[at(0, 0)] = local;
        continue;
      }
      double best = kFar;
      std::uint8_t from = 0;
      if (i > 0 && j > 0 && inside(i - 1, j - 1) && cost[at(i - 1, j - 1)] < best)
        best = cost[at(i - 1, j - 1)], from = 1;
      if (i > 0 && inside(i - 1, j) && cost[at(i - 1, j)] < best)
        best = cost[at(i - 1, j)], from = 2;
      if (j > 0 && inside(i, j - 1) && cost[at(i, j - 1)] < best)
        best = cost[at(i, j - 1)], from = 3;
      cost[at(i, j)] = best + local;
      step[at(i, j)] = from;
    }
  double diff = 0, ref = 0;
  std::size_t i = n - 1, j = n - 1;
  for (;;) {
    diff += (c[i] - t[j]) * (c[i] - t[j]);
    ref += t[j] * t[j];
    const std::uint8_t from = step[at(i, j)];
    if (from == 0) break;
    if (from == 1)
      --i, --j;
    else if (from == 2)
      --i;
    else
      --j;
  }
  if (ref == 0) return diff == 0 ? 0.0 : std::numeric_limits<double>::infinity();
  return std::sqrt(diff / ref);
}

}  // namespace

std::string grade_of(double overall) {
  if (overall > 0.94) return "excellent";
  if (overall > 0.80) return "good";
  if (overall > 0.58) return "fair";
  return "poor";
}

Rating objective_rating(const std::vector<double>& simulation, const std::vector<double>& reference,
                        const RatingConstants& k) {
  const std::vector<double>& c = simulation;
  const std::vector<double>& t = reference;
  if (c.size() != t.size() || c.size() < 3)
    throw std::invalid_argument("objective_rating: signals of unequal length or under 3 samples");
  const std::size_t n = c.size();
  Rating r;
  // Corridor score, on the unshifted signals.
  double t_max = 0;
  for (double v : t) t_max = std::max(t_max, std::abs(v));
  const double inner = k.inner_corridor * t_max, outer = k.outer_corridor * t_max;
  double z = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = std::abs(c[i] - t[i]);
    if (d <= inner)
      z += 1;
    else if (d < outer)
      z += std::pow((outer - d) / (outer - inner), k.corridor_exponent);
  }
  r.corridor = z / static_cast<double>(n);
  // Phase: the shift of best correlation, |shift| <= eps_P N (ties: the smaller shift).
  const int max_shift = static_cast<int>(std::floor(k.max_phase_shift * static_cast<double>(n)));
  double best = -2;
  for (int magnitude = 0; magnitude <= max_shift; ++magnitude)
    for (const int s : {magnitude, -magnitude}) {
      if (magnitude == 0 && s < 0) continue;
      const std::size_t overlap = n - static_cast<std::size_t>(magnitude);
      if (overlap < 2) continue;
      const double rho = s >= 0 ? correlation(c.data() + s, t.data(), overlap)
                                : correlation(c.data(), t.data() - s, overlap);
      if (rho > best + 1e-12) best = rho, r.shift_samples = s;
    }
  r.phase = score(std::abs(r.shift_samples) / static_cast<double>(n), k.max_phase_shift,
                  k.phase_exponent);
  // The overlapping parts after the shift.
  const std::size_t shift = static_cast<std::size_t>(std::abs(r.shift_samples));
  const std::size_t m = n - shift;
  const std::vector<double> cs(c.begin() + (r.shift_samples > 0 ? shift : 0),
                               c.begin() + (r.shift_samples > 0 ? n : m));
  const std::vector<double> ts(t.begin() + (r.shift_samples < 0 ? shift : 0),
                               t.begin() + (r.shift_samples < 0 ? n : m));
  r.magnitude = score(warped_magnitude_error(cs, ts, static_cast<std::size_t>(max_shift)),
                      k.max_magnitude_error, k.magnitude_exponent);
  double dd = 0, dt = 0;
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const double sc = cs[i + 1] - cs[i], st = ts[i + 1] - ts[i];
    dd += (sc - st) * (sc - st);
    dt += st * st;
  }
  const double slope_error =
      dt > 0 ? std::sqrt(dd / dt) : (dd == 0 ? 0.0 : std::numeric_limits<double>::infinity());
  r.slope = score(slope_error, k.max_slope_error, k.slope_exponent);
  r.overall = k.corridor_weight * r.corridor + k.phase_weight * r.phase +
              k.magnitude_weight * r.magnitude + k.slope_weight * r.slope;
  r.grade = grade_of(r.overall);
  return r;
}

std::vector<double> resampled(const std::vector<double>& t_s, const std::vector<double>& y,
                              const std::vector<double>& at_s) {
  std::vector<double> out;
  out.reserve(at_s.size());
  std::size_t j = 0;
  for (const double t : at_s) {
    if (t <= t_s.front()) {
      out.push_back(y.front());
      continue;
    }
    if (t >= t_s.back()) {
      out.push_back(y.back());
      continue;
    }
    while (t_s[j + 1] < t) ++j;
    while (j > 0 && t_s[j] > t) --j;
    const double f = (t - t_s[j]) / (t_s[j + 1] - t_s[j]);
    out.push_back(y[j] + f * (y[j + 1] - y[j]));
  }
  return out;
}

}  // namespace occsim::post
