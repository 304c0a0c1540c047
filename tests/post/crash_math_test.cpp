// SAE J211 filters and injury criteria against closed forms.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "post/cfc_filter.h"
#include "post/injury_criteria.h"

namespace occsim::post {
namespace {

constexpr double kT = 1e-4;  // 10 kHz, the crash sample rate

TEST_CASE("each CFC filter meets the SAE J211 response at its class and its -3 dB point") {
  for (double cfc : {60.0, 180.0, 600.0, 1000.0}) {
    CAPTURE(cfc);
    const auto db = [&](double f) { return 20 * std::log10(cfc_gain(f, kT, cfc)); };
    // J211 corridor: flat within +0.5/-1 dB up to the class frequency, -3 dB near 1.65 CFC (the
    // bilinear transform shifts it by up to 0.7 dB for CFC 1000 at 10 kHz), falling beyond.
    CHECK(std::abs(db(0.1 * cfc)) < 0.01);
    CHECK(db(cfc) < 0.5);
    CHECK(db(cfc) > -1.0);
    CHECK(db(1.65 * cfc) == doctest::Approx(-3.0).epsilon(0.25));
    CHECK(db(4 * cfc) < -20);
  }
}

TEST_CASE("a CFC filter passes a slow signal unchanged and has no phase lag") {
  std::vector<double> x;
  for (int i = 0; i < 4000; ++i) x.push_back(std::sin(2 * M_PI * 5.0 * i * kT));
  const std::vector<double> y = cfc_filter(x, kT, 60);
  // 5 Hz is 0.05 CFC 60: gain 1 - 1e-6; forward-backward filtering has zero phase. Away from
  // the ends (start-up transients) the output equals the input to 1e-4.
  for (int i = 1000; i < 3000; ++i) CHECK(y[i] == doctest::Approx(x[i]).epsilon(1e-3).scale(1));
}

TEST_CASE("HIC of a 5 ms 100 g square pulse is 500 for HIC15 and HIC36") {
  std::vector<double> t, a;
  for (int i = 0; i <= 400; ++i) {
    t.push_back(i * kT);
    a.push_back(i >= 100 && i <= 150 ? 100.0 : 0.0);
  }
  // tau A^2.5 = 0.005 * 100^2.5; windows that take in the sampled edges average less.
  CHECK(hic(t, a, 0.015).value == doctest::Approx(500).epsilon(1e-9));
  CHECK(hic(t, a, 0.036).value == doctest::Approx(500).epsilon(1e-9));
  CHECK(hic(t, a, 0.015).t1_s == doctest::Approx(0.010));
  CHECK(hic(t, a, 0.015).t2_s == doctest::Approx(0.015));
}

TEST_CASE("HIC of a long half-sine head pulse matches its closed form") {
  // A half-sine of peak A and length T longer than the window: the best window is centred,
  // HIC = w (A (2 / (pi w / T)) sin(pi w / (2 T)))^2.5 maximised over w <= 15 ms.
  const double A = 80, T = 0.04;
  std::vector<double> t, a;
  for (int i = 0; i <= 600; ++i) {
    t.push_back(i * kT);
    a.push_back(i * kT <= T ? A * std::sin(M_PI * i * kT / T) : 0);
  }
  double expected = 0;
  for (double w = 1e-4; w <= 0.015 + 1e-12; w += 1e-4) {
    const double mean = A * std::sin(M_PI * w / (2 * T)) / (M_PI * w / (2 * T));
    expected = std::max(expected, w * std::pow(mean, 2.5));
  }
  // Trapezoidal integration of a sampled sine: relative error (pi dt / T)^2 / 12 ~ 5e-6.
  CHECK(hic(t, a, 0.015).value == doctest::Approx(expected).epsilon(1e-4));
}

// Returns HIC by the definition: every window, the first of the largest in order of t1, then t2,
// each window's integral the difference of two running integrals (as hic() takes it, so that
// windows tying but for rounding compare alike).
HicResult hic_by_every_window(const std::vector<double>& t, const std::vector<double>& a,
                              double max_window_s) {
  std::vector<double> integral(t.size(), 0.0);
  for (std::size_t i = 1; i < t.size(); ++i)
    integral[i] = integral[i - 1] + 0.5 * (a[i] + a[i - 1]) * (t[i] - t[i - 1]);
  HicResult best;
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i + 1; j < t.size() && t[j] - t[i] <= max_window_s + 1e-12; ++j) {
      const double S = integral[j] - integral[i];
      if (S <= 0) continue;
      const double dt = t[j] - t[i], mean = S / dt;
      const double value = dt * mean * mean * std::sqrt(mean);
      if (value > best.value) best = {value, t[i], t[j]};
    }
  }
  return best;
}

TEST_CASE("HIC's search skips only windows that cannot win: it finds every window's maximum") {
  // Head pulses with noise, a noisy rebound below zero, plateaus whose windows tie, and noise
  // alone: the pruned search (starts whose largest sample ahead bounds them below the best)
  // against every window, value and window exactly.
  std::mt19937 random(12345);
  std::normal_distribution<double> noise(0, 1);
  for (int kind = 0; kind < 4; ++kind) {
    for (int trial = 0; trial < 5; ++trial) {
      CAPTURE(kind);
      CAPTURE(trial);
      std::vector<double> t, a;
      const double peak = 40 + 15 * trial, length = 0.006 + 0.004 * trial;
      for (int i = 0; i <= 1500; ++i) {
        const double ti = i * kT, phase = (ti - 0.05) / length;
        t.push_back(ti);
        double x = 0;
        if (kind == 0) x = phase > 0 && phase < 1 ? peak * std::sin(M_PI * phase) : 0;
        if (kind == 1) x = phase > 0 && phase < 2 ? peak * std::sin(M_PI * phase) : 0;
        if (kind == 2) x = (i / 100) % 3 == 1 ? peak : 0.0;
        a.push_back(x + (kind == 2 ? 0.0 : (1 + trial) * noise(random)));
      }
      for (double window : {0.015, 0.036}) {
        const HicResult fast = hic(t, a, window), full = hic_by_every_window(t, a, window);
        CHECK(fast.value == full.value);
        CHECK(fast.t1_s == full.t1_s);
        CHECK(fast.t2_s == full.t2_s);
      }
    }
  }
}

TEST_CASE("the 3 ms criteria of a half-sine are the level 1.5 ms either side of its peak") {
  const double A = 60, T = 0.05;
  std::vector<double> a;
  for (int i = 0; i <= 600; ++i) a.push_back(i * kT <= T ? A * std::sin(M_PI * i * kT / T) : 0);
  // Exceeded for exactly 3 ms (30 samples) at A cos(pi 1.5 ms / T); one sample of 0.1 ms shifts
  // the level by A sin(...) pi dt / T ~ 0.04 g.
  const double level = A * std::cos(M_PI * 0.0015 / T);
  CHECK(cumulative_exceedance_g(a, kT, 0.003) == doctest::Approx(level).epsilon(1e-3));
  CHECK(continuous_exceedance_g(a, kT, 0.003) == doctest::Approx(level).epsilon(1e-3));
}

TEST_CASE("the cumulative 3 ms value counts separate spikes together") {
  // Two 2 ms plateaus at 70 g: continuously only 2 ms, cumulatively 4 ms above 60 g.
  std::vector<double> a(1000, 40.0);
  for (int i = 100; i < 120; ++i) a[i] = 70;
  for (int i = 500; i < 520; ++i) a[i] = 70;
  CHECK(cumulative_exceedance_g(a, kT, 0.003) == 70);
  CHECK(continuous_exceedance_g(a, kT, 0.003) == 40);
}

TEST_CASE("Nij adds the neck force and moment over their Hybrid III intercepts per quadrant") {
  const NijIntercepts c = kHybridIII50thMale;
  CHECK(nij({c.tension_N / 2}, {c.flexion_Nm / 2}, c) == doctest::Approx(1.0));
  CHECK(nij({-c.compression_N / 4}, {-c.extension_Nm / 2}, c) == doctest::Approx(0.75));
}

TEST_CASE("the viscous criterion of a sinusoidal chest deflection matches its closed form") {
  // D = D0 sin(w t) over a half period: V C = D0^2 w sin(w t) cos(w t) / depth, largest at
  // w t = pi / 4 with D0^2 w / (2 depth). Central differences at 10 kHz over a 40 ms period
  // err by (w T)^2 / 6 = 4e-5 relative.
  const double T = 1e-4, D0 = 0.05, depth = 0.23, w = 2 * M_PI / 0.04;
  std::vector<double> d, c;
  for (int i = 0; i * T <= 0.02; ++i) {
    d.push_back(D0 * std::sin(w * i * T));
    c.push_back(d.back() / depth);
  }
  CHECK(viscous_criterion_mps(d, c, T) == doctest::Approx(D0 * D0 * w / (2 * depth)).epsilon(1e-3));
}

TEST_CASE("BrIC is 1 at the critical angular velocity about one axis and adds axes in quadrature") {
  const double* wc = kBricCritical_rad_s;
  CHECK(bric({wc[0]}, {0}, {0}) == doctest::Approx(1.0));
  CHECK(bric({0}, {-wc[1]}, {0}) == doctest::Approx(1.0));  // a negative peak counts by its size
  CHECK(bric({0}, {0}, {wc[2]}) == doctest::Approx(1.0));
  // 0.6 and 0.8 of the critical values, at different instants: each axis's own peak counts,
  // sqrt(0.6^2 + 0.8^2) = 1.
  CHECK(bric({0.6 * wc[0], 0.1}, {0.2, 0.8 * wc[1]}, {0, 0}) == doctest::Approx(1.0));
  CHECK(bric({}, {}, {}) == 0);
}

}  // namespace
}  // namespace occsim::post
