// The bracketed root of a non-increasing function (restraints/scalar_root.h), on closed forms:
// lines, the belt's kinked piecewise-linear laws, and the early end on a small |f|; and the
// safeguarded Newton's method on a webbing group's free length and where Newton alone diverges.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "restraints/scalar_root.h"

namespace occsim::restraints {
namespace {

TEST_CASE("the root of a falling line is found within the tolerance from a bracket found outward") {
  const auto f = [](double x) { return 3 - 2 * x; };  // root 1.5
  const DecreasingBracket b = bracket_decreasing(f, 0.2, f(0.2), 0.1, 0.0, 10.0);
  // Steps 0.1, 0.2, 0.4, 0.8 from 0.2: ends at 0.2 + 1.5 = 1.7, the first past the root.
  CHECK(b.lo == doctest::Approx(0.9));
  CHECK(b.hi == doctest::Approx(1.7));
  CHECK(b.f_lo > 0);
  CHECK(b.f_hi <= 0);
  const double x = decreasing_root(f, b.lo, b.hi, b.f_lo, b.f_hi, 1e-12);
  CHECK(std::abs(x - 1.5) <= 1e-12);
}

TEST_CASE("a kinked law's root is found within the tolerance without cycling at the kink") {
  // Two slopes meeting at x = 1 (a webbing or limiter table): f falls 1 per unit, then 100.
  const auto f = [](double x) { return x < 1 ? 1.5 - x : 0.5 - 100 * (x - 1); };  // root 1.005
  int calls = 0;
  const auto counted = [&](double x) {
    ++calls;
    return f(x);
  };
  const double x = decreasing_root(counted, 0.0, 10.0, 1e-12);
  CHECK(std::abs(x - 1.005) <= 1e-12);
  // Illinois converges superlinearly: far fewer than bisection's 44 halvings of 10 to 1e-12.
  CHECK(calls < 40);
}

TEST_CASE("the search ends where |f| is under its tolerance, which for a known slope bounds x") {
  // f falls 3e6 per unit (a sinking point's damping over a step): |f| <= 3e6 * tol at x puts
  // the root within tol of x.
  constexpr double kSlope = 3e6, kRoot = 0.0123456789, kTol = 1e-9;
  int with = 0, without = 0;
  const auto f = [](double x) { return kSlope * (kRoot - x) + 1e4 * (kRoot - x) * (kRoot - x); };
  const double lo = 0.012, hi = 0.013;
  const double early = decreasing_root([&](double x) { return ++with, f(x); }, lo, hi, f(lo), f(hi),
                                       kTol, kSlope * kTol);
  const double closed =
      decreasing_root([&](double x) { return ++without, f(x); }, lo, hi, f(lo), f(hi), kTol);
  CHECK(std::abs(early - kRoot) <= kTol);
  CHECK(std::abs(closed - kRoot) <= kTol);
  CHECK(with < without);
  // Without an f tolerance nothing ends it early: the result is the same as before.
  CHECK(decreasing_root(f, lo, hi, f(lo), f(hi), kTol, 0.0) == closed);
}

TEST_CASE("where f falls to zero and stays there, the root is where it first reaches zero") {
  // A pull that vanishes once its webbing goes slack at x = 0.3 and stays 0 beyond: every x past
  // 0.3 zeroes f, but what rides with the pull stops at the first, 0.3.
  const auto f = [](double x) { return std::max(0.0, 0.3 - x); };
  for (const double hi : {0.5, 1.0, 7.0}) {
    CAPTURE(hi);
    CHECK(std::abs(decreasing_root(f, 0.0, hi, 1e-9) - 0.3) <= 1e-9);
  }
  // The same with the flat marked -infinity (past the root, nothing to balance): bisection.
  const auto g = [](double x) {
    return x < 0.3 ? 0.3 - x : -std::numeric_limits<double>::infinity();
  };
  CHECK(std::abs(decreasing_root(g, 0.0, 1.0, g(0.0), g(1.0), 1e-9, 1e-3) - 0.3) <= 1e-3);
}

TEST_CASE("a bracket that reaches a limit without a sign change ends at the limit") {
  const auto f = [](double x) { return 5 - x; };  // root 5, beyond the limit 2
  const DecreasingBracket b = bracket_decreasing(f, 0.0, f(0.0), 0.5, 0.0, 2.0);
  CHECK(b.hi == 2.0);
  CHECK(b.f_hi > 0);
  // The root's search then returns the end where f >= 0: the limit.
  CHECK(decreasing_root(f, b.lo, b.hi, b.f_lo, b.f_hi, 1e-9) == 2.0);
}

TEST_CASE("Newton's method closes on a webbing group's tension from the last step's in 3 steps") {
  // Two spans of free lengths summing to U = 1.4 m, stretched to 0.9 and 0.6 m, of webbing with
  // 10 % strain at 10 kN (1e5 N per unit strain), the second carrying 1.2 times the first's
  // tension (a sliding ring's capstan ratio): the group's free length at tension T is
  // M(T) = 0.9 / (1 + T / 1e5) + 0.6 / (1 + 1.2 T / 1e5), its slope the derivative.
  const auto excess = [](double T) {
    const double a = 1 + T / 1e5, b = 1 + 1.2 * T / 1e5;
    return std::pair<double, double>{0.9 / a + 0.6 / b - 1.4,
                                     -0.9 / (1e5 * a * a) - 0.6 * 1.2 / (1e5 * b * b)};
  };
  // The root in closed form: the quadratic 1.4 a b = 0.9 b + 0.6 a in t = T / 1e5.
  const double A = 1.4 * 1.2, B = 1.4 * 2.2 - 0.9 * 1.2 - 0.6, C = 1.4 - 1.5;
  const double root_N = 1e5 * (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
  for (const double start_N : {root_N * 0.99, root_N * 1.01, 0.0}) {
    CAPTURE(start_N);
    int calls = 0;
    const double T = decreasing_root_newton(
        [&](double x) {
          ++calls;
          return excess(x);
        },
        start_N, 0.0, 1e9, 1e-6);
    CHECK(std::abs(T - root_N) <= 1e-6);
    // Quadratic convergence: 1 % off takes 3 evaluations (the last step under the tolerance is
    // not evaluated); from no tension at all (the first taut step), a few more.
    CHECK(calls <= (start_N > 0 ? 3 : 6));
  }
}

TEST_CASE("Newton's method kept in its bracket converges where Newton alone diverges") {
  // A falling piecewise-linear law, steep near its root at 0 and shallow beyond 0.1 (the shape
  // of a cube root): from x = 2 a Newton step lands at -9.9 and the next at 9.9, swinging ever
  // wider. The bracket rejects the steps that leave it and bisects until the steep piece holds
  // the root, which one step then hits.
  const auto f = [](double x) {
    const double u = std::abs(x);
    const double g = u < 0.1 ? 10 * u : 1 + 0.1 * (u - 0.1);
    return std::pair<double, double>{x > 0 ? -g : g, u < 0.1 ? -10.0 : -0.1};
  };
  double plain = 2;
  for (int i = 0; i < 3; ++i) plain -= f(plain).first / f(plain).second;
  CHECK(std::abs(plain) > 2);  // Newton alone: 2, -9.9, 9.9, ... away from the root
  CHECK(std::abs(decreasing_root_newton(f, 2.0, -10.0, 10.0, 1e-12)) <= 1e-12);
  // A flat (zero slope) bisects too: f = 0.5 - x on [0, 1], then 0 slope reported at the start.
  const auto flat = [](double x) {
    return std::pair<double, double>{0.5 - x, x == 0 ? 0.0 : -1.0};
  };
  CHECK(std::abs(decreasing_root_newton(flat, 0.0, 0.0, 1.0, 1e-12) - 0.5) <= 1e-12);
}

}  // namespace
}  // namespace occsim::restraints
