#include "restraints/belt.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "restraints/scalar_root.h"

namespace occsim::restraints {

void Belts::Geometry::update_span(std::size_t i) {
  const Eigen::Vector3d d = p_W[i + 1] - p_W[i];
  l_m[i] = d.norm();
  e_W[i] = d / l_m[i];
}

void Belts::Geometry::deflect(double d) {
  r_W[chest] = chest_r0_W + d * sink_W;
  p_W[chest] = chest_cm_W + r_W[chest];
  update_span(chest - 1);
  update_span(chest);
}

namespace {

// Tolerances of the balance: tension (N) of a span group, and a capstan ratio's relative slack
// before a sticking point counts as broken (far below what any channel resolves).
constexpr double kTensionTolerance_N = 1e-6;
constexpr double kRatioTolerance = 1e-9;
// Free length (m) below which a slide counts as none (a run backward makes a point stick).
constexpr double kSlideTolerance_m = 1e-12;

// Returns a body point's place in its segment frame after riding `along_m` along its track.
Eigen::Vector3d track_point_m(const BeltPoint& p, double along_m) {
  if (!p.tracked) return p.p_m;
  const Eigen::Vector3d d = p.track_end_m - p.p_m;
  return p.p_m + along_m / d.norm() * d;
}

}  // namespace

Belts::Belts(std::vector<BeltSpec> belts, const engine::Pulse* pulse, ThoraxSpec thorax)
    : pulse_(pulse), thorax_(std::move(thorax)) {
  for (BeltSpec& b : belts) {
    Live live;
    const std::size_t points = b.points.size();
    live.tension_N.assign(points - 1, 0.0);
    live.slid_m.assign(points, 0.0);
    live.at.slip.assign(points, Slip::stick);
    live.ratio.assign(points, 1.0);
    live.scale.assign(points - 1, 1.0);
    live.track_m.assign(points, 0.0);
    for (const BeltPoint& p : b.points)
      has_chest_ = has_chest_ || (p.chest && thorax_.spec().enabled);
    if (b.retractor.enabled) live.retractor.emplace(b.retractor, b.pretensioner, b.load_limiter);
    Geometry& g = live.g;
    for (auto* v : {&g.p_W, &g.v_W, &g.r_W}) v->resize(points);
    g.l_m.resize(points - 1);
    g.e_W.resize(points - 1);
    live.spec = std::move(b);
    belts_.push_back(std::move(live));
  }
}

double Belts::payout_m(std::size_t b) const { return belts_[b].at.spool.payout_m(); }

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
  // Capstan ratio at each point: dynamic friction where it slid in the last step.
  for (std::size_t k = 1; k < spans; ++k) {
    const BeltPoint& p = b.points[k];
    const double beta = std::acos(std::clamp(g.e_W[k - 1].dot(g.e_W[k]), -1.0, 1.0));
    const double mu = at.slip[k] != Slip::stick ? p.friction_dynamic : p.friction_static;
    ratio[k] = std::exp(mu * beta);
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
      // The group's free length when its first span carries tension T.
      const auto material = [&](double T) {
        if (std::isinf(T)) return 0.0;
        double sum = 0;
        for (std::size_t i = first; i <= last; ++i)
          sum += g.l_m[i] / (1 + m.strain_at(scale[i] * T));
        return sum;
      };
      double U = 0;
      for (std::size_t i = first; i <= last; ++i) U += s.free_m[i];
      if (first == 0 && belt.retractor) U = belt.retractor->take_up(s.spool, material, U, t_s);
      const double slack_length = material(0);
      double T = 0;
      if (U < slack_length) {
        double hi = 1e3;
        while (material(hi) > U && hi < 1e9) hi *= 2;
        T = decreasing_root([&](double x) { return material(x) - U; }, 0, hi, kTensionTolerance_N);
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

void Belts::ride(Live& belt, const engine::BodyState& state) {
  const BeltSpec& b = belt.spec;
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
    const Eigen::Vector3d before_W = neighbour_W(k - 1), after_W = neighbour_W(k + 1);
    const double ta = belt.tension_N[k - 1], tb = belt.tension_N[k];
    // The webbing's pull on the point at `along` on the track: its part along the track less
    // the friction its part across the track can hold, in the direction of the pull.
    const auto excess = [&](double along, double sign) {
      const Eigen::Vector3d x_W = ls.p_WScm_m + ls.R_WS * track_point_m(p, along);
      const Eigen::Vector3d f_W =
          ta * (before_W - x_W).normalized() + tb * (after_W - x_W).normalized();
      const double along_N = f_W.dot(tau_W);
      return sign * along_N - p.track_friction * (f_W - along_N * tau_W).norm();
    };
    double& s = belt.track_m[k];
    // Moving with the pull turns the spans toward the track's normal: the excess falls.
    if (excess(s, 1) > 0)
      s = decreasing_root([&](double x) { return excess(x, 1); }, s, length, 1e-7);
    else if (excess(s, -1) > 0)
      s = -decreasing_root([&](double x) { return excess(-x, -1); }, -s, 0, 1e-7);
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

void Belts::add_loads(const engine::BodyState& state, engine::Loads& loads) {
  const double t = state.time_s;
  if (t < 0) return;
  const double dt = started_ ? t - last_time_s_ : 0;
  const double decel_g = pulse_ != nullptr ? -pulse_->accel_g(t) : 0;
  for (Live& belt : belts_) {
    const BeltSpec& b = belt.spec;
    const std::size_t points = b.points.size();
    Geometry& g = belt.g;
    g.chest = -1;
    for (std::size_t k = 0; k < points; ++k) {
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
      if (p.chest && thorax_.spec().enabled) {
        g.chest = static_cast<int>(k);
        g.chest_cm_W = ls.p_WScm_m;
        g.chest_r0_W = g.r_W[k];
        g.sink_W = ls.R_WS * p.sink_S;
      }
    }
    if (started_) ride(belt, state);
    const BucklePretensioner& bp = b.buckle_pretensioner;
    if (bp.enabled && t >= bp.fire_s) {
      const double due = bp.pull_in_m * std::min(1.0, (t - bp.fire_s) / bp.duration_s);
      const double held_N = belt.tension_N[bp.point - 1] + belt.tension_N[bp.point];
      if (held_N < bp.force_cap_N) belt.buckle_stroke_m = std::max(belt.buckle_stroke_m, due);
      g.p_W[bp.point] += belt.buckle_stroke_m * bp.direction_W;
    }
    for (std::size_t i = 0; i + 1 < points; ++i) g.update_span(i);
    if (!started_) {
      belt.at.free_m = g.l_m;
      if (belt.retractor) belt.at.free_m[0] += b.slack_m;
    }
    if (belt.retractor) belt.retractor->sense(belt.at.spool, t, decel_g);
    if (g.chest >= 0) {
      // The belt's push into the chest falls as the sternum sinks (its spans shorten and turn
      // less), the thorax's resistance rises: their difference falls with the deflection.
      const std::size_t k = static_cast<std::size_t>(g.chest);
      const auto unbalance = [&](double d) {
        g.deflect(d);
        solve(belt, t);
        span_tensions(belt, dt, belt.tension_N);
        const std::vector<double>& T = belt.tension_N;
        // The webbing's normal load on the chest: its mean tension times its turn at the point
        // (the capstan's integral of T d(theta)); the spans' tension difference is friction,
        // along the chest's surface, and does not press the sternum in.
        const double push = 0.5 * (T[k] + T[k - 1]) * (g.e_W[k] - g.e_W[k - 1]).dot(g.sink_W);
        return push - thorax_.force_N(d, dt);
      };
      // Bracket the root from the last deflection outward (1 mm, doubling), then close it.
      const double most = 0.8 * thorax_.spec().depth_m;
      double lo = thorax_.deflection_m(), hi = lo;
      double step = 1e-3;
      if (unbalance(lo) > 0) {
        do {
          lo = hi;
          hi = std::min(most, hi + step);
          step *= 2;
        } while (hi < most && unbalance(hi) > 0);
      } else {
        do {
          hi = lo;
          lo = std::max(0.0, lo - step);
          step *= 2;
        } while (lo > 0 && unbalance(lo) <= 0);
      }
      const double d = decreasing_root(unbalance, lo, hi, 1e-9);
      unbalance(d);
      thorax_.accept(d);
    } else {
      solve(belt, t);
      span_tensions(belt, dt, belt.tension_N);
    }
    Solution& s = belt.trial;
    for (std::size_t k = 1; k + 1 < points; ++k) belt.slid_m[k] += s.through_m[k];
    std::swap(belt.at, s);
    for (std::size_t i = 0; i + 1 < points; ++i) {
      // The span pulls each end toward the other.
      const double tension = belt.tension_N[i];
      for (const auto& [k, f_W] :
           {std::pair{i, tension * g.e_W[i]}, std::pair{i + 1, -tension * g.e_W[i]}}) {
        const int link = b.points[k].link;
        if (link < 0) continue;
        loads.force_W_N[link] += f_W;
        loads.torque_W_Nm[link] += g.r_W[k].cross(f_W);
      }
    }
  }
  started_ = true;
  last_time_s_ = t;
}

std::vector<std::string> Belts::channel_names() const {
  std::vector<std::string> names;
  for (const Live& b : belts_) {
    for (const std::string& s : b.spec.span_names) names.push_back("belt_" + s + "_unfiltered_N");
    if (b.retractor) names.push_back("belt_" + b.spec.name + "_payout_mm");
    if (b.spec.buckle_pretensioner.enabled)
      names.push_back("belt_" + b.spec.name + "_buckle_stroke_mm");
    for (std::size_t k = 1; k + 1 < b.spec.points.size(); ++k)
      if (b.spec.points[k].slides)
        names.push_back("belt_" + b.spec.name + "_slid_" + b.spec.points[k].name + "_mm");
    for (const BeltPoint& p : b.spec.points) {
      if (!p.tracked) continue;
      names.push_back("belt_" + b.spec.name + "_" + p.name + "_track_mm");
      if (!p.mark.empty())
        names.push_back("belt_" + b.spec.name + "_" + p.name + "_above_" + p.mark + "_mm");
    }
  }
  if (has_chest_) {
    names.push_back("chest_deflection_unfiltered_mm");
    names.push_back("chest_compression_unfiltered");
  }
  return names;
}

void Belts::channel_values(std::vector<double>& out) const {
  for (const Live& b : belts_) {
    out.insert(out.end(), b.tension_N.begin(), b.tension_N.end());
    if (b.retractor) out.push_back(1e3 * b.at.spool.payout_m());
    if (b.spec.buckle_pretensioner.enabled) out.push_back(1e3 * b.buckle_stroke_m);
    for (std::size_t k = 1; k + 1 < b.spec.points.size(); ++k)
      if (b.spec.points[k].slides) out.push_back(1e3 * b.slid_m[k]);
    for (std::size_t k = 0; k < b.spec.points.size(); ++k) {
      const BeltPoint& p = b.spec.points[k];
      if (!p.tracked) continue;
      out.push_back(1e3 * b.track_m[k]);
      if (!p.mark.empty()) out.push_back(1e3 * (b.track_m[k] - p.mark_m));
    }
  }
  if (has_chest_) {
    out.push_back(1e3 * thorax_.deflection_m());
    out.push_back(thorax_.deflection_m() / thorax_.spec().depth_m);
  }
}

}  // namespace occsim::restraints
