// ISO/TS 18571 rating (post/objective_rating.h) from its definitions: a signal against itself,
// a pure scale, a pure time shift and an added high-frequency disturbance score as the formulas
// give in closed form; the phase is symmetric and the rest is not; linear signals resample
// exactly.
#include <doctest/doctest.h>

#include <cmath>
#include <functional>

#include "post/objective_rating.h"

namespace occsim::post {
namespace {

constexpr int kSamples = 1001;  // 0 .. 1 s every 1 ms
constexpr double kDt = 1e-3;

std::vector<double> sampled(const std::function<double(double)>& f) {
  std::vector<double> v;
  for (int i = 0; i < kSamples; ++i) v.push_back(f(i * kDt));
  return v;
}

// Two full periods of a 2 Hz sine.
double wave(double t) { return std::sin(2 * M_PI * 2 * t); }
// A pulse at 0.4 s, 50 ms wide, zero to round-off at both ends.
double pulse(double t) { return std::exp(-0.5 * std::pow((t - 0.4) / 0.05, 2)); }

TEST_CASE("a signal rated against itself scores 1 in every part") {
  for (const auto& f :
       {std::function<double(double)>(wave), std::function<double(double)>(pulse)}) {
    const std::vector<double> t = sampled(f);
    const Rating r = objective_rating(t, t);
    CHECK(r.corridor == 1);
    CHECK(r.phase == 1);
    CHECK(r.magnitude == 1);
    CHECK(r.slope == 1);
    CHECK(r.overall == doctest::Approx(1));
    CHECK(r.grade == "excellent");
  }
}

TEST_CASE("a signal scaled by 1.2 scores the closed-form corridor, phase and slope") {
  const std::vector<double> t = sampled(wave);
  const Rating r = objective_rating(sampled([](double x) { return 1.2 * wave(x); }), t);
  // Corridor: |C - T| = 0.2 |sin|, inner 0.05, outer 0.5 of max |T| = 1; the mean over two full
  // periods is the mean over one half period of the sine, by quadrature (1e5 points).
  double z = 0;
  constexpr int kPoints = 100000;
  for (int i = 0; i < kPoints; ++i) {
    const double d = 0.2 * std::sin(M_PI * (i + 0.5) / kPoints);
    z += d <= 0.05 ? 1.0 : std::pow((0.5 - d) / 0.45, 2);
  }
  z /= kPoints;
  // 1e-3: 1001 samples against the continuous mean.
  CHECK(r.corridor == doctest::Approx(z).epsilon(1e-3));
  CHECK(r.shift_samples == 0);
  CHECK(r.phase == 1);
  // Slope: every difference scales by 1.2, e = 0.2 exactly, ES = (2 - 0.2) / 2.
  CHECK(r.slope == doctest::Approx(0.9).epsilon(1e-12));
  // Magnitude: e = 0.2 on the unwarped path, EM = 0.6; warping pairs C's samples with T's of
  // nearer value (on the sine's flanks, earlier or later ones: 0.81 here), but cannot undo a
  // scale at the peaks.
  CHECK(r.magnitude >= 0.6 - 1e-12);
  CHECK(r.magnitude < 0.9);
}

TEST_CASE("a pulse 50 ms late scores the closed-form phase and is whole again after the shift") {
  const std::vector<double> t = sampled(pulse);
  const std::vector<double> c = sampled([](double x) { return pulse(x - 0.05); });
  const Rating r = objective_rating(c, t);
  // C(t + n dt) = T(t) at n = 50; EP = (0.2 - 50/1001) / 0.2.
  CHECK(r.shift_samples == 50);
  CHECK(r.phase == doctest::Approx((0.2 - 50.0 / kSamples) / 0.2).epsilon(1e-12));
  // After the shift the overlapping parts are one pulse: magnitude and slope errors are
  // round-off (the pulse is 1e-28 at the ends).
  CHECK(r.magnitude == doctest::Approx(1).epsilon(1e-9));
  CHECK(r.slope == doctest::Approx(1).epsilon(1e-9));
  // Corridor, on the unshifted signals, by its definition sample by sample.
  double z = 0;
  for (int i = 0; i < kSamples; ++i) {
    const double d = std::abs(c[i] - t[i]);
    z += d <= 0.05 ? 1.0 : d >= 0.5 ? 0.0 : std::pow((0.5 - d) / 0.45, 2);
  }
  CHECK(r.corridor == doctest::Approx(z / kSamples).epsilon(1e-12));
  CHECK(r.overall ==
        doctest::Approx(0.4 * r.corridor + 0.2 * (r.phase + r.magnitude + r.slope)).epsilon(1e-12));
}

TEST_CASE("an added 97 Hz ripple scores the closed-form slope error") {
  const double ripple = 0.01;
  const std::vector<double> t = sampled(wave);
  const Rating r = objective_rating(
      sampled([&](double x) { return wave(x) + ripple * std::sin(2 * M_PI * 97 * x); }), t);
  CHECK(r.shift_samples == 0);
  // Forward differences of sin(w t) have the amplitude 2 sin(w dt / 2); over full periods the
  // two sinusoids' differences are orthogonal, so e = ripple sin(97 pi dt) / sin(2 pi dt).
  const double e = ripple * std::sin(97 * M_PI * kDt) / std::sin(2 * M_PI * kDt);
  CHECK(r.slope == doctest::Approx((2 - e) / 2).epsilon(1e-9));
  // The ripple is inside the inner corridor everywhere.
  CHECK(r.corridor == 1);
  // Magnitude: e = 0.01 / sqrt(2) / (1 / sqrt(2)) = 0.01 unwarped, EM = 0.98 or better.
  CHECK(r.magnitude >= 0.98 - 1e-9);
}

TEST_CASE("the phase score is symmetric, the corridor and magnitude scores are not") {
  const std::vector<double> t = sampled(pulse);
  const std::vector<double> c = sampled([](double x) { return 1.3 * pulse(x - 0.03); });
  const Rating forward = objective_rating(c, t), backward = objective_rating(t, c);
  CHECK(forward.shift_samples == -backward.shift_samples);
  CHECK(forward.phase == backward.phase);
  // Relative to the reference's peak and norm: 1.3 against 1 is not 1 against 1.3.
  CHECK(forward.corridor != doctest::Approx(backward.corridor));
  CHECK(forward.magnitude != doctest::Approx(backward.magnitude));
}

TEST_CASE("a linear reference resampled at another rate is exact") {
  std::vector<double> t_s, y;
  for (int i = 0; i <= 300; ++i) {
    t_s.push_back(i * 1e-3);
    y.push_back(3.0 - 2.0 * t_s.back());
  }
  std::vector<double> at;
  for (int i = 0; i <= 3000; ++i) at.push_back(i * 1e-4);
  const std::vector<double> r = resampled(t_s, y, at);
  for (std::size_t i = 0; i < at.size(); ++i)
    CHECK(r[i] == doctest::Approx(3.0 - 2.0 * at[i]).epsilon(1e-12));
}

}  // namespace
}  // namespace occsim::post
