#include "restraints/belt.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "restraints/scalar_root.h"

namespace occsim::restraints {

void Belts::Geometry::update_span(std::size_t i) {
  const Eigen::Vector3d d = p_W[i + 1] - p_W[i];
  l_m[i] = d.norm();
  e_W[i] = d / l_m[i];
}

void Belts::Geometry::deflect(std::size_t j, std::size_t k, double d) {
  r_W[k] = r0_W[j] + d * sink_W[j];
  p_W[k] = cm_W[j] + r_W[k];
  update_span(k - 1);
  update_span(k);
}

namespace {

// Tolerances of the balance: tension (N) of a span group, and a capstan ratio's relative slack
// before a sticking point counts as broken (far below what any channel resolves).
constexpr double kTensionTolerance_N = 1e-6;
constexpr double kRatioTolerance = 1e-9;
// Free length (m) below which a slide counts as none (a run backward makes a point stick).
constexpr double kSlideTolerance_m = 1e-12;
// A sinking point goes at most this fraction of its segment's depth into it.
constexpr double kDeepest = 0.8;
// The rise (m) above the ASIS over which the pelvis lets a lap-belt point sink into the abdomen,
// from not at all to kDeepest: about the rim of the iliac crest the webbing slides over.
constexpr double kAbdomenBand_m = 0.02;
// Deflection change (m) at which the Gauss-Seidel sweeps over several sinking points stop, and
// their most (a sweep converges by an order or more: the points couple only through tension).
constexpr double kSinkTolerance_m = 1e-9;
constexpr int kSinkSweeps = 8;
// A sinking point's balance: its deflection (m) within this of the root.
constexpr double kSinkRootTolerance_m = 1e-9;
// A tracked point's ride: its place (m) within this of its balance, or the excess of its pull
// over its friction (N) under this (the pull changes by 1e4-1e5 N/m as a point rides: 0.1 N is
// within 10 um, a thousandth of the webbing's width), and the Gauss-Seidel sweeps over a belt's
// tracked points (they couple through the tensions, as the sinking points do).
constexpr double kRideTolerance_m = 1e-7;
constexpr double kRideTolerance_N = 0.1;
constexpr int kRideSweeps = 8;

// Returns the tension T (N) at which a span group's free length material(T) (m, falling with T;
// `material_and_slope` returns it with its slope, m/N) is U (m) < material(0): by
// Newton's method from the last step's tension (`last_N`, 0 for none), which the step has changed
// little (2.5 evaluations a group, where a bracket from it closed by regula falsi took 7.7 in
// frontal_belted), within (0, 1e9 N), to kTensionTolerance_N.
template <class MaterialAndSlope>
double group_tension_N(const MaterialAndSlope& material_and_slope, double U, double last_N) {
  const auto excess = [&](double T) {  // falls with T
    const std::pair<double, double> m = material_and_slope(T);
    return std::pair<double, double>{m.first - U, m.second};
  };
  return decreasing_root_newton(excess, std::max(last_N, 0.0), 0.0, 1e9, kTensionTolerance_N);
}

// Returns a body point's place in its segment frame after riding `along_m` along its track.
Eigen::Vector3d track_point_m(const BeltPoint& p, double along_m) {
  if (!p.tracked) return p.p_m;
  const Eigen::Vector3d d = p.track_end_m - p.p_m;
  return p.p_m + along_m / d.norm() * d;
}

}  // namespace

Belts::Belts(std::vector<BeltSpec> belts, const engine::Pulse* pulse, SoftTissueSpec chest,
             SoftTissueSpec abdomen)
    : pulse_(pulse) {
  for (BeltSpec& b : belts) {
    Live live;
    const std::size_t points = b.points.size();
    live.tension_N.assign(points - 1, 0.0);
    live.slid_m.assign(points, 0.0);
    live.at.slip.assign(points, Slip::stick);
    live.ratio.assign(points, 1.0);
    live.wrap.assign(points, {NAN, NAN});
    live.scale.assign(points - 1, 1.0);
    live.track_m.assign(points, 0.0);
    live.angle_deg.assign(points, 90.0);
    for (std::size_t k = 1; k + 1 < points; ++k) {
      const BeltPoint& p = b.points[k];
      if (p.chest && chest.enabled) live.sinks.push_back({k, SoftTissue(chest)});
      if (p.abdomen && p.tracked && abdomen.enabled) live.sinks.push_back({k, SoftTissue(abdomen)});
    }
    if (b.retractor.enabled) live.retractor.emplace(b.retractor, b.pretensioner, b.load_limiter);
    Geometry& g = live.g;
    for (auto* v : {&g.p_W, &g.v_W, &g.r_W}) v->resize(points);
    g.l_m.resize(points - 1);
    g.e_W.resize(points - 1);
    for (auto* v : {&g.cm_W, &g.r0_W, &g.sink_W}) v->resize(live.sinks.size());
    live.spec = std::move(b);
    belts_.push_back(std::move(live));
  }
}

double Belts::payout_m(std::size_t b) const { return belts_[b].at.spool.payout_m(); }

double Belts::deflection_m(std::size_t b, std::size_t k) const {
  return deflection_m_of(belts_[b], k);
}

double Belts::deflection_m_of(const Live& belt, std::size_t k) {
  for (const Sink& s : belt.sinks)
    if (s.point == k) return s.tissue.deflection_m();
  return 0;
}

double Belts::free_length_m(std::size_t b) const {
  double sum = 0;
  for (double u : belts_[b].at.free_m) sum += u;
  return sum;
}

void Belts::solve(Live& belt, double t_s) {
  const BeltSpec& b = belt.spec;
  const WebbingMaterial& m = b.material;
  const Geometry& g = belt.g;
  const Solution& at = belt.at;
  Solution& s = belt.trial;
  const std::size_t spans = g.l_m.size();
  std::vector<double>& ratio = belt.ratio;
  std::vector<double>& scale = belt.scale;  // tension of each span over its group's first
  // Capstan ratio at each point: dynamic friction where it slid in the last step (computed again
  // only where the wrap or the friction changed since the last solve: a sinking point turns the
  // webbing at itself and its neighbours only).
  for (std::size_t k = 1; k < spans; ++k) {
    const BeltPoint& p = b.points[k];
    const double cos_beta = std::clamp(g.e_W[k - 1].dot(g.e_W[k]), -1.0, 1.0);
    const double mu = at.slip[k] != Slip::stick ? p.friction_dynamic : p.friction_static;
    std::pair<double, double>& wrap = belt.wrap[k];
    if (wrap.first != cos_beta || wrap.second != mu) {
      wrap = {cos_beta, mu};
      ratio[k] = std::exp(mu * std::acos(cos_beta));
    }
  }
  s.slip = at.slip;
  s.elastic_N.assign(spans, 0.0);
  s.through_m.assign(spans + 1, 0.0);
  for (std::size_t pass = 0; pass < 2 * spans + 4; ++pass) {
    s.free_m = at.free_m;
    s.spool = at.spool;
    for (std::size_t first = 0; first < spans;) {
      std::size_t last = first;
      while (last + 1 < spans && s.slip[last + 1] != Slip::stick) ++last;
      scale[first] = 1;
      for (std::size_t i = first + 1; i <= last; ++i)
        scale[i] = scale[i - 1] * (s.slip[i] == Slip::forward ? ratio[i] : 1 / ratio[i]);
      if (const GroupBalance* solved = solved_balance(belt, first, last)) {
        for (std::size_t i = first; i <= last; ++i) {
          s.free_m[i] = solved->free_m[i - first];
          s.elastic_N[i] = solved->elastic_N[i - first];
        }
        if (first == 0) s.spool = solved->spool;
        first = last + 1;
        continue;
      }
      // The group's free length when its first span carries tension T.
      const auto material = [&](double T) {
        if (std::isinf(T)) return 0.0;
        double sum = 0;
        for (std::size_t i = first; i <= last; ++i)
          sum += g.l_m[i] / (1 + m.strain_at(scale[i] * T));
        return sum;
      };
      // The same with its slope, -sum l_i s_i e'(s_i T) / (1 + e_i)^2 (m/N).
      const auto material_and_slope = [&](double T) {
        double sum = 0, slope = 0;
        for (std::size_t i = first; i <= last; ++i) {
          const OriginCurvePoint e = m.strain_and_compliance_at(scale[i] * T);
          const double free_m = g.l_m[i] / (1 + e.y);
          sum += free_m;
          slope -= free_m * scale[i] * e.slope / (1 + e.y);
        }
        return std::pair<double, double>{sum, slope};
      };
      double U = 0;
      for (std::size_t i = first; i <= last; ++i) U += s.free_m[i];
      if (first == 0 && belt.retractor) U = belt.retractor->take_up(s.spool, material, U, t_s);
      const double slack_length = material(0);
      double T = 0;
      if (U < slack_length) {
        const double last_N = first < at.elastic_N.size() ? at.elastic_N[first] : 0.0;
        T = group_tension_N(material_and_slope, U, last_N);
      }
      if (T > 0) {
        // Free lengths at that tension, scaled to hold U exactly (webbing is conserved).
        double sum = 0;
        for (std::size_t i = first; i <= last; ++i) {
          s.free_m[i] = g.l_m[i] / (1 + m.strain_at(scale[i] * T));
          s.elastic_N[i] = scale[i] * T;
          sum += s.free_m[i];
        }
        for (std::size_t i = first; i <= last; ++i) s.free_m[i] *= U / sum;
      } else {
        // Slack: the webbing moves only as far as no span is taut, from the slack spans in
        // proportion to their slack (evenly by length if none is slack).
        double slack = 0;
        for (std::size_t i = first; i <= last; ++i) slack += std::max(0.0, s.free_m[i] - g.l_m[i]);
        const double spare = U - slack_length;  // >= 0
        for (std::size_t i = first; i <= last; ++i) {
          const double l = g.l_m[i];
          s.free_m[i] =
              slack > 0 ? l + std::max(0.0, s.free_m[i] - l) * spare / slack : l * U / slack_length;
          s.elastic_N[i] = 0;
        }
      }
      keep_balance(belt, first, last);
      first = last + 1;
    }
    // Free length through each point toward the last end: what the spool gave, less what the
    // spans before the point took.
    double through = s.spool.payout_m() - at.spool.payout_m();
    for (std::size_t k = 1; k < spans; ++k) {
      through -= s.free_m[k - 1] - at.free_m[k - 1];
      s.through_m[k] = through;
    }
    bool changed = false;
    for (std::size_t k = 1; k < spans; ++k) {
      if (!b.points[k].slides) continue;
      const double ta = s.elastic_N[k - 1], tb = s.elastic_N[k];
      Slip& slip = s.slip[k];
      const Slip was = slip;
      if (slip == Slip::forward && s.through_m[k] < -kSlideTolerance_m) slip = Slip::stick;
      if (slip == Slip::backward && s.through_m[k] > kSlideTolerance_m) slip = Slip::stick;
      if (was == Slip::stick) {
        if (tb > ratio[k] * ta * (1 + kRatioTolerance) + kTensionTolerance_N) slip = Slip::forward;
        if (ta > ratio[k] * tb * (1 + kRatioTolerance) + kTensionTolerance_N) slip = Slip::backward;
      }
      changed = changed || slip != was;
    }
    if (!changed) break;
  }
}

// Bound on the balances kept a step: a few per evaluation of a sinking point, many evaluations.
constexpr std::size_t kMostBalances = 64;

const Belts::GroupBalance* Belts::solved_balance(const Live& belt, std::size_t first,
                                                 std::size_t last) {
  const auto same = [&](const std::vector<double>& kept, const std::vector<double>& now) {
    return std::equal(kept.begin(), kept.end(), now.begin() + static_cast<std::ptrdiff_t>(first));
  };
  for (std::size_t n = 0; n < belt.balances_used; ++n) {
    const GroupBalance& b = belt.balances[n];
    if (b.first == first && b.last == last && same(b.l_m, belt.g.l_m) && same(b.scale, belt.scale))
      return &b;
  }
  return nullptr;
}

void Belts::keep_balance(Live& belt, std::size_t first, std::size_t last) {
  if (belt.balances_used == kMostBalances) return;
  if (belt.balances.size() == belt.balances_used) belt.balances.emplace_back();
  GroupBalance& b = belt.balances[belt.balances_used++];
  const auto span = [&](const std::vector<double>& v, std::vector<double>& out) {
    out.assign(v.begin() + static_cast<std::ptrdiff_t>(first),
               v.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  };
  b.first = first;
  b.last = last;
  span(belt.g.l_m, b.l_m);
  span(belt.scale, b.scale);
  span(belt.trial.free_m, b.free_m);
  span(belt.trial.elastic_N, b.elastic_N);
  b.spool = belt.trial.spool;
}

void Belts::ride(Live& belt, const engine::BodyState& state, double t_s, double dt_s) {
  const BeltSpec& b = belt.spec;
  for (int sweep = 0; sweep < kRideSweeps; ++sweep) {
    double change_m = 0;
    for (std::size_t k = 1; k + 1 < b.points.size(); ++k) {
      const BeltPoint& p = b.points[k];
      if (!p.tracked) continue;
      const engine::LinkState& ls = state.links[p.link];
      const Eigen::Vector3d track_S = p.track_end_m - p.p_m;
      const double length = track_S.norm();
      const Eigen::Vector3d tau_W = ls.R_WS * (track_S / length);
      const auto neighbour_W = [&](std::size_t j) {
        const BeltPoint& q = b.points[j];
        if (q.link < 0) return Eigen::Vector3d(q.p_m);
        const engine::LinkState& lq = state.links[q.link];
        return Eigen::Vector3d(lq.p_WScm_m + lq.R_WS * track_point_m(q, belt.track_m[j]));
      };
      double& s = belt.track_m[k];
      const double from_m = s;
      // The webbing's pull on the point at `along` on the track under the tensions last solved,
      // along the track (sign: 1 forward, -1 backward) less the friction its part across the
      // track can hold.
      const auto excess = [&](double along, double sign) {
        const Eigen::Vector3d x_W = ls.p_WScm_m + ls.R_WS * track_point_m(p, along);
        const Eigen::Vector3d f_W =
            belt.tension_N[k - 1] * (neighbour_W(k - 1) - x_W).normalized() +
            belt.tension_N[k] * (neighbour_W(k + 1) - x_W).normalized();
        const double along_N = f_W.dot(tau_W);
        return sign * along_N - p.track_friction * (f_W - along_N * tau_W).norm();
      };
      for (const double sign : {1.0, -1.0}) {
        const double f0 = excess(from_m, sign);
        if (f0 <= kRideTolerance_N) continue;
        const double room_m = sign > 0 ? length - from_m : from_m;
        // Riding with the pull turns the spans toward the track's normal and slackens the span
        // it pulls along: the excess falls. The first trial is the ride under the tensions held
        // (they fall as it rides: mostly beyond the balance); then a root between, each distance
        // x ridden balanced once, and again at the root only if the search did not end there.
        const double held_m =
            decreasing_root([&](double x) { return excess(from_m + sign * x, sign); }, 0.0, room_m,
                            f0, excess(from_m + sign * room_m, sign), kRideTolerance_m);
        // Where the webbing has gone slack on both sides it pulls nothing: the point has ridden
        // past where its pull ran out, and the search closes on that place from before it.
        double solved_at = 0;
        const auto unbalance = [&](double x) {
          s = from_m + sign * x;
          balance(belt, state, t_s, dt_s);
          solved_at = x;
          const bool slack = belt.tension_N[k - 1] <= 0 && belt.tension_N[k] <= 0;
          return slack ? -std::numeric_limits<double>::infinity() : excess(s, sign);
        };
        const double f_held = unbalance(held_m);
        const DecreasingBracket r =
            f_held > 0 ? bracket_decreasing(unbalance, held_m, f_held, held_m, 0.0, room_m)
                       : DecreasingBracket{0.0, held_m, f0, f_held};
        const double x = decreasing_root(unbalance, r.lo, r.hi, r.f_lo, r.f_hi, kRideTolerance_m,
                                         kRideTolerance_N);
        if (x != solved_at) unbalance(x);
        break;
      }
      change_m = std::max(change_m, std::abs(s - from_m));
    }
    if (change_m < kRideTolerance_m) break;
  }
}

void Belts::span_tensions(const Live& belt, double dt_s, std::vector<double>& out) const {
  // Damping on the rate at which a span's ends part (not on the webbing sliding through them),
  // in tension only; none on the spool's span while the limiter holds it at its force.
  const Geometry& g = belt.g;
  const Solution& s = belt.trial;
  out.assign(g.l_m.size(), 0.0);
  for (std::size_t i = 0; i < g.l_m.size(); ++i) {
    if (s.elastic_N[i] <= 0) continue;
    const double rate = dt_s > 0 ? g.e_W[i].dot(g.v_W[i + 1] - g.v_W[i]) : 0;
    const bool limited = i == 0 && s.spool.limiting;
    out[i] = limited ? s.elastic_N[i]
                     : std::max(0.0, s.elastic_N[i] + belt.spec.damping_Ns_per_m * rate);
  }
}

void Belts::sink(Live& belt, double t_s, double dt_s) {
  Geometry& g = belt.g;
  for (std::size_t j = 0; j < belt.sinks.size(); ++j)
    g.deflect(j, belt.sinks[j].point, belt.sinks[j].trial_m);
  std::size_t active = 0;
  for (const Sink& sink : belt.sinks) active += sink.most_m > 0 ? 1 : 0;
  if (active == 0) {
    solve(belt, t_s);
    span_tensions(belt, dt_s, belt.tension_N);
  }
  for (int sweep = 0; active > 0 && sweep < kSinkSweeps; ++sweep) {
    double change_m = 0;
    for (std::size_t j = 0; j < belt.sinks.size(); ++j) {
      Sink& sink = belt.sinks[j];
      if (sink.most_m <= 0) continue;
      const std::size_t k = sink.point;
      // The belt's push into the tissue falls as the point sinks (its spans shorten and turn
      // less), the tissue's resistance rises: their difference falls with the deflection. Leaves
      // the belt solved at deflection d (m); each d is solved once (the bracket hands its ends'
      // values to the root's search), and again at the root only if the search did not end there.
      double solved_at = NAN;
      const auto unbalance = [&](double d) {
        g.deflect(j, k, d);
        solve(belt, t_s);
        span_tensions(belt, dt_s, belt.tension_N);
        solved_at = d;
        const std::vector<double>& T = belt.tension_N;
        // The webbing's normal load on the tissue: its mean tension times its turn at the point
        // (the capstan's integral of T d(theta)); the spans' tension difference is friction,
        // along the body's surface, and does not press the point in. (Their net pull along the
        // sink axis would add that friction's share along it, which flips with the point's
        // stick and slip: halving the step moved Forman's chest 3 ms by 10 %.)
        const double push = 0.5 * (T[k] + T[k - 1]) * (g.e_W[k] - g.e_W[k - 1]).dot(g.sink_W[j]);
        return push - sink.tissue.force_N(d, dt_s);
      };
      // Bracket the root from the last deflection outward (1 mm, doubling), then close it. The
      // tissue's damping alone makes the unbalance fall by at least c / dt per metre of
      // deflection (N/m; the push falls and the elastic resistance rises too): a point where
      // |f| is under c / dt times the tolerance lies within the tolerance of the root, and the
      // search ends there, without closing the bracket and solving the belt again at its middle
      // (where the tissue's force is held at 0, unloading faster than it recovers, that point
      // is balanced within the same force, 3 mN for the chest, if not within 1e-9 m).
      const double falls_N_per_m = dt_s > 0 ? sink.tissue.spec().damping_Ns_per_m / dt_s : 0;
      const DecreasingBracket b = bracket_decreasing(
          unbalance, sink.trial_m, unbalance(sink.trial_m), 1e-3, 0.0, sink.most_m);
      const double d = decreasing_root(unbalance, b.lo, b.hi, b.f_lo, b.f_hi, kSinkRootTolerance_m,
                                       falls_N_per_m * kSinkRootTolerance_m);
      if (d != solved_at) unbalance(d);
      change_m = std::max(change_m, std::abs(d - sink.trial_m));
      sink.trial_m = d;
    }
    if (active == 1 || change_m < kSinkTolerance_m) break;
  }
}

void Belts::place(Live& belt, const engine::BodyState& state) {
  const BeltSpec& b = belt.spec;
  Geometry& g = belt.g;
  for (std::size_t k = 0; k < b.points.size(); ++k) {
    const BeltPoint& p = b.points[k];
    if (p.link < 0) {
      g.p_W[k] = p.p_m;
      g.v_W[k].setZero();
      g.r_W[k].setZero();
      continue;
    }
    const engine::LinkState& ls = state.links[p.link];
    g.r_W[k] = ls.R_WS * track_point_m(p, belt.track_m[k]);
    g.v_W[k] = ls.v_WScm_mps + ls.w_WS_rad_s.cross(g.r_W[k]);
    g.p_W[k] = ls.p_WScm_m + g.r_W[k];
  }
  for (std::size_t j = 0; j < belt.sinks.size(); ++j) {
    Sink& sink = belt.sinks[j];
    const BeltPoint& p = b.points[sink.point];
    const engine::LinkState& ls = state.links[p.link];
    g.cm_W[j] = ls.p_WScm_m;
    g.r0_W[j] = g.r_W[sink.point];
    g.sink_W[j] = ls.R_WS * p.sink_S;
    const double depth = kDeepest * sink.tissue.spec().depth_m;
    // The chest gives anywhere; the abdomen only above the ASIS, over the iliac crest's band.
    sink.most_m =
        p.abdomen
            ? depth * std::clamp((belt.track_m[sink.point] - p.mark_m) / kAbdomenBand_m, 0.0, 1.0)
            : depth;
    sink.trial_m = std::min(sink.trial_m, sink.most_m);
  }
  const BucklePretensioner& bp = b.buckle_pretensioner;
  if (bp.enabled) g.p_W[bp.point] += belt.buckle_stroke_m * bp.direction_W;
  for (std::size_t i = 0; i + 1 < b.points.size(); ++i) g.update_span(i);
}

void Belts::balance(Live& belt, const engine::BodyState& state, double t_s, double dt_s) {
  place(belt, state);
  sink(belt, t_s, dt_s);
}

void Belts::add_loads(const engine::BodyState& state, engine::Loads& loads) {
  const double t = state.time_s;
  if (t < 0) return;
  const double dt = started_ ? t - last_time_s_ : 0;
  const double decel_g = pulse_ != nullptr ? -pulse_->accel_g(t) : 0;
  for (Live& belt : belts_) {
    const BeltSpec& b = belt.spec;
    const std::size_t points = b.points.size();
    Geometry& g = belt.g;
    const BucklePretensioner& bp = b.buckle_pretensioner;
    if (bp.enabled && t >= bp.fire_s) {
      const double due = bp.pull_in_m * std::min(1.0, (t - bp.fire_s) / bp.duration_s);
      const double held_N = belt.tension_N[bp.point - 1] + belt.tension_N[bp.point];
      if (held_N < bp.force_cap_N) belt.buckle_stroke_m = std::max(belt.buckle_stroke_m, due);
    }
    if (!started_) {
      place(belt, state);
      belt.at.free_m = g.l_m;
      belt.at.free_m[0] += b.slack_m;
    }
    if (belt.retractor) belt.retractor->sense(belt.at.spool, t, decel_g);
    belt.balances_used = 0;  // a new step: the balances depend on its start
    for (Sink& sink : belt.sinks) sink.trial_m = sink.tissue.deflection_m();
    balance(belt, state, t, dt);
    if (started_) ride(belt, state, t, dt);
    for (Sink& sink : belt.sinks) sink.tissue.accept(sink.trial_m, dt);
    for (std::size_t k = 1; k + 1 < points; ++k) {
      const BeltPoint& p = b.points[k];
      if (!p.tracked || p.mark.empty()) continue;
      // The belt's line at the point and the track, both in the segment's sagittal (x-z) plane.
      const Eigen::Matrix3d& R_WS = state.links[p.link].R_WS;
      Eigen::Vector3d line_S = R_WS.transpose() * (g.e_W[k] - g.e_W[k - 1]);
      Eigen::Vector3d track_S = p.track_end_m - p.p_m;
      line_S.y() = track_S.y() = 0;
      belt.angle_deg[k] =
          std::atan2(line_S.cross(track_S).norm(), line_S.dot(track_S)) * 180 / std::acos(-1.0);
    }
    Solution& s = belt.trial;
    for (std::size_t k = 1; k + 1 < points; ++k) belt.slid_m[k] += s.through_m[k];
    std::swap(belt.at, s);
    belt.on_body_W_N.setZero();
    for (std::size_t i = 0; i + 1 < points; ++i) {
      // The span pulls each end toward the other.
      const double tension = belt.tension_N[i];
      for (const auto& [k, f_W] :
           {std::pair{i, tension * g.e_W[i]}, std::pair{i + 1, -tension * g.e_W[i]}}) {
        const int link = b.points[k].link;
        if (link < 0) continue;
        belt.on_body_W_N += f_W;
        loads.force_W_N[link] += f_W;
        loads.torque_W_Nm[link] += g.r_W[k].cross(f_W);
      }
    }
  }
  started_ = true;
  last_time_s_ = t;
}

void Belts::drawn_points_W(const engine::BodyState& state,
                           std::vector<Eigen::Vector3d>& out) const {
  for (const Live& belt : belts_) {
    const BeltSpec& b = belt.spec;
    for (std::size_t k = 0; k < b.points.size(); ++k) {
      const BeltPoint& p = b.points[k];
      if (p.link < 0) {
        const BucklePretensioner& bp = b.buckle_pretensioner;
        const bool drawn = bp.enabled && k == bp.point;
        out.push_back(p.p_m + (drawn ? belt.buckle_stroke_m : 0.0) * bp.direction_W);
        continue;
      }
      const engine::LinkState& ls = state.links[p.link];
      out.push_back(ls.p_WScm_m + ls.R_WS * (track_point_m(p, belt.track_m[k]) +
                                             deflection_m_of(belt, k) * p.sink_S));
    }
  }
}

const SoftTissue* Belts::chest() const {
  for (const Live& b : belts_)
    for (const Sink& s : b.sinks)
      if (b.spec.points[s.point].chest) return &s.tissue;
  return nullptr;
}

std::vector<std::string> Belts::channel_names() const {
  std::vector<std::string> names;
  for (const Live& b : belts_) {
    for (const std::string& s : b.spec.span_names) names.push_back("belt_" + s + "_unfiltered_N");
    names.push_back("belt_" + b.spec.name + "_on_body_unfiltered_N");
    if (b.retractor) names.push_back("belt_" + b.spec.name + "_payout_mm");
    if (b.spec.buckle_pretensioner.enabled)
      names.push_back("belt_" + b.spec.name + "_buckle_stroke_mm");
    for (std::size_t k = 1; k + 1 < b.spec.points.size(); ++k)
      if (b.spec.points[k].slides)
        names.push_back("belt_" + b.spec.name + "_slid_" + b.spec.points[k].name + "_mm");
    for (const BeltPoint& p : b.spec.points) {
      if (!p.tracked) continue;
      names.push_back("belt_" + b.spec.name + "_" + p.name + "_track_mm");
      if (p.mark.empty()) continue;
      names.push_back("belt_" + b.spec.name + "_" + p.name + "_above_" + p.mark + "_mm");
      names.push_back("belt_" + b.spec.name + "_" + p.name + "_track_angle_deg");
    }
    for (const Sink& s : b.sinks)
      if (b.spec.points[s.point].abdomen)
        names.push_back("belt_" + b.spec.name + "_" + b.spec.points[s.point].name +
                        "_abdomen_penetration_mm");
  }
  if (chest() != nullptr) {
    names.push_back("chest_deflection_unfiltered_mm");
    names.push_back("chest_compression_unfiltered");
    names.push_back("chest_force_unfiltered_N");
  }
  return names;
}

void Belts::channel_values(std::vector<double>& out) const {
  for (const Live& b : belts_) {
    out.insert(out.end(), b.tension_N.begin(), b.tension_N.end());
    out.push_back(b.on_body_W_N.norm());
    if (b.retractor) out.push_back(1e3 * b.at.spool.payout_m());
    if (b.spec.buckle_pretensioner.enabled) out.push_back(1e3 * b.buckle_stroke_m);
    for (std::size_t k = 1; k + 1 < b.spec.points.size(); ++k)
      if (b.spec.points[k].slides) out.push_back(1e3 * b.slid_m[k]);
    for (std::size_t k = 0; k < b.spec.points.size(); ++k) {
      const BeltPoint& p = b.spec.points[k];
      if (!p.tracked) continue;
      out.push_back(1e3 * b.track_m[k]);
      if (p.mark.empty()) continue;
      out.push_back(1e3 * (b.track_m[k] - p.mark_m));
      out.push_back(b.angle_deg[k]);
    }
    for (const Sink& s : b.sinks)
      if (b.spec.points[s.point].abdomen) out.push_back(1e3 * s.tissue.deflection_m());
  }
  if (const SoftTissue* c = chest(); c != nullptr) {
    // The chest's own deflection, as a dummy's sensor or a chestband reads it: once the belt has
    // lifted off, the tissue coming back to its set, not the belt's point.
    out.push_back(1e3 * c->surface_deflection_m());
    out.push_back(c->surface_deflection_m() / c->spec().depth_m);
    out.push_back(c->last_force_N());
  }
}

}  // namespace occsim::restraints
