#include "engine/belt.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace occsim::engine {
namespace {

struct SpanGeometry {
  Eigen::Vector3d a_W, b_W;    // end points
  Eigen::Vector3d va_W, vb_W;  // their velocities
  Eigen::Vector3d ra_W, rb_W;  // from the carrying segments' centres of mass
};

Eigen::Vector3d point_W(const BeltPoint& p, const BodyState& s, Eigen::Vector3d& r_W,
                        Eigen::Vector3d& v_W) {
  if (p.link < 0) {
    r_W.setZero();
    v_W.setZero();
    return p.p_m;
  }
  const LinkState& ls = s.links[p.link];
  r_W = ls.R_WS * p.p_m;
  v_W = ls.v_WScm_mps + ls.w_WS_rad_s.cross(r_W);
  return ls.p_WScm_m + r_W;
}

SpanGeometry span(const BeltSpec& b, std::size_t i, const BodyState& s) {
  SpanGeometry g;
  g.a_W = point_W(b.points[i], s, g.ra_W, g.va_W);
  g.b_W = point_W(b.points[i + 1], s, g.rb_W, g.vb_W);
  return g;
}

void apply(const BeltPoint& p, const Eigen::Vector3d& f_W, const Eigen::Vector3d& r_W,
           Loads& loads) {
  if (p.link < 0) return;
  loads.force_W_N[p.link] += f_W;
  loads.torque_W_Nm[p.link] += r_W.cross(f_W);
}

}  // namespace

Belts::Belts(std::vector<BeltSpec> belts) {
  for (BeltSpec& b : belts) {
    Live live;
    live.tension_N.assign(b.points.size() - 1, 0.0);
    live.spec = std::move(b);
    belts_.push_back(std::move(live));
  }
}

void Belts::add_loads(const BodyState& state, Loads& loads) {
  for (Live& belt : belts_) {
    std::fill(belt.tension_N.begin(), belt.tension_N.end(), 0.0);
    if (state.time_s < 0) continue;
    const BeltSpec& b = belt.spec;
    const std::size_t spans = b.points.size() - 1;
    if (!belt.snug) {
      for (std::size_t i = 0; i < spans; ++i) {
        const SpanGeometry g = span(b, i, state);
        belt.free_length_m.push_back((g.b_W - g.a_W).norm() +
                                     (static_cast<int>(i) == b.retractor_span ? b.slack_m : 0));
      }
      belt.snug = true;
    }
    const double EA = b.stiffness_N_per_strain;
    for (std::size_t i = 0; i < spans; ++i) {
      const SpanGeometry g = span(b, i, state);
      const Eigen::Vector3d d = g.b_W - g.a_W;
      const double l = d.norm();
      const Eigen::Vector3d u = d / l;  // from a to b
      const double rate = u.dot(g.vb_W - g.va_W);
      double l0 = belt.free_length_m[i];
      if (static_cast<int>(i) == b.retractor_span && state.time_s < b.lock_s) {
        belt.free_length_m[i] = l + belt.pulled_in_m - belt.paid_out_m;
        continue;
      }
      if (static_cast<int>(i) == b.retractor_span) {
        const Pretensioner& pt = b.pretensioner;
        if (pt.enabled && state.time_s >= pt.fire_s) {
          const double target =
              pt.pull_in_m * std::min(1.0, (state.time_s - pt.fire_s) / pt.duration_s);
          // The pull-in that would make the span tension exactly the cap: l0 = l / (1 + cap/EA).
          const double at_cap =
              belt.free_length_m[i] + belt.paid_out_m - l / (1 + pt.force_cap_N / EA);
          belt.pulled_in_m = std::max(belt.pulled_in_m, std::min(target, at_cap));
        }
        l0 = belt.free_length_m[i] - belt.pulled_in_m + belt.paid_out_m;
        if (b.load_limiter.enabled) {
          const double l0_at_limit = l / (1 + b.load_limiter.force_N / EA);
          if (l0 < l0_at_limit) {
            belt.paid_out_m += l0_at_limit - l0;
            l0 = l0_at_limit;
          }
        }
      }
      if (l <= l0) continue;
      double tension = std::max(0.0, EA * (l - l0) / l0 + b.damping_Ns_per_m * rate);
      if (static_cast<int>(i) == b.retractor_span && b.load_limiter.enabled)
        tension = std::min(tension, b.load_limiter.force_N);
      belt.tension_N[i] = tension;
      // The span pulls each end toward the other.
      apply(b.points[i], tension * u, g.ra_W, loads);
      apply(b.points[i + 1], -tension * u, g.rb_W, loads);
    }
  }
}

std::vector<std::string> Belts::channel_names() const {
  std::vector<std::string> names;
  for (const Live& b : belts_)
    for (const std::string& s : b.spec.span_names) names.push_back("belt_" + s + "_unfiltered_N");
  return names;
}

void Belts::channel_values(std::vector<double>& out) const {
  for (const Live& b : belts_) out.insert(out.end(), b.tension_N.begin(), b.tension_N.end());
}

}  // namespace occsim::engine
