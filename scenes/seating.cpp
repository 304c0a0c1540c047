#include "scenes/seating.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "engine/initial_pose.h"
#include "engine/joint_angles.h"
#include "engine/solid_support.h"

namespace occsim::scenes {
namespace {

using body::Joint;
using body::Segment;

// Returns the signed distance (m) from a face's plane to a point (negative: behind).
double height_above(const engine::ContactFace& f, const Eigen::Vector3d& p_W) {
  return f.normal_W.dot(p_W - f.point_W_m);
}

// Returns the smallest signed distance (m) from the face's plane to the segments' solids.
double clearance_m(const body::BodyModel& model, const engine::Articulation& a,
                   const engine::BodyState& s, const engine::ContactFace& face,
                   std::initializer_list<Segment> segments) {
  double d = INFINITY;
  for (Segment seg : segments) {
    const engine::LinkState& ls = s.links[a.link_of(seg)];
    const Eigen::Vector3d r =
        ls.R_WS *
        engine::support_point_m(model.segment(seg).solid, -(ls.R_WS.transpose() * face.normal_W));
    d = std::min(d, height_above(face, ls.p_WScm_m + r));
  }
  return d;
}

// Returns the height (m) above the face of the lowest point of a foot's front (true) or rear
// cross-section: its toes or its heel.
double rim_clearance_m(const body::BodyModel& model, const engine::Articulation& a,
                       const engine::BodyState& s, Segment foot, const engine::ContactFace& f,
                       bool front) {
  const body::Solid& solid = model.segment(foot).solid;
  const engine::LinkState& ls = s.links[a.link_of(foot)];
  const std::vector<engine::ContactProbe> probes = engine::contact_probes(solid);
  const engine::ContactProbe& rim = front ? probes.back() : probes.front();
  const Eigen::Vector3d q =
      engine::probe_support_m(solid, rim, -(ls.R_WS.transpose() * f.normal_W));
  return height_above(f, ls.p_WScm_m + ls.R_WS * q);
}

constexpr double kScanStepRad = M_PI / 180;
constexpr int kCoarseSteps = 5;  // the knee's lowest swing is sought on a 5 degree grid first
constexpr int kBisections = 40;  // 1 degree / 2^40: far below a micrometre at the heel
// The toes rest on the sole's face when their gap is within this of rests.gap_m: a nanometre,
// far above the gap's round-off (1e-13 m) and far below any gap that matters.
constexpr double kToeTouchM = 1e-9;

// Returns the angle (rad) on the grid lo + k * kScanStepRad within [lo, hi] where g is smallest,
// and g there: a scan at kCoarseSteps grid steps, then every grid point within kCoarseSteps of
// the coarse minimum (g is one smooth swing here, so this is the whole grid's minimum).
template <class G>
std::pair<double, double> grid_minimum(G g, double lo, double hi) {
  const int last = static_cast<int>(std::floor((hi - lo) / kScanStepRad + 1e-9));
  auto at = [&](int k) { return g(lo + k * kScanStepRad); };
  int best = 0;
  double best_g = INFINITY;
  for (int k = 0; k <= last; k += kCoarseSteps)
    if (const double v = at(k); v < best_g) best = k, best_g = v;
  const int centre = best;
  for (int k = std::max(0, centre - kCoarseSteps + 1);
       k <= std::min(last, centre + kCoarseSteps - 1); ++k)
    if (const double v = at(k); v < best_g || (v == best_g && k < best)) best = k, best_g = v;
  return {lo + best * kScanStepRad, best_g};
}

// Returns the root of g on [lo, hi] (g(lo), g(hi) of opposite signs) by bisection.
template <class G>
double bisect(G g, double lo, double hi) {
  const bool lo_negative = g(lo) < 0;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (lo + hi);
    if ((g(mid) < 0) == lo_negative)
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

Eigen::Vector3d seat_placement_shift_m(const body::BodyModel& model, const engine::Articulation& a,
                                       const engine::BodyState& s,
                                       const engine::ContactFace& cushion,
                                       const engine::ContactFace& back, double gap_m) {
  const double to_cushion =
      gap_m -
      clearance_m(model, a, s, cushion, {Segment::lower_torso, Segment::r_thigh, Segment::l_thigh});
  const double to_back =
      gap_m - clearance_m(model, a, s, back, {Segment::lower_torso, Segment::upper_torso});
  // Solve n_c . t = to_cushion and n_b . t = to_back for t = (tx, 0, tz).
  Eigen::Matrix2d n;
  n << cushion.normal_W.x(), cushion.normal_W.z(), back.normal_W.x(), back.normal_W.z();
  const Eigen::Vector2d t = n.fullPivLu().solve(Eigen::Vector2d(to_cushion, to_back));
  return {t.x(), 0, t.y()};
}

Eigen::Vector3d cushion_placement_shift_m(const body::BodyModel& model,
                                          const engine::Articulation& a, const engine::BodyState& s,
                                          const engine::ContactFace& cushion, double gap_m) {
  return (gap_m - clearance_m(model, a, s, cushion,
                              {Segment::lower_torso, Segment::r_thigh, Segment::l_thigh})) *
         cushion.normal_W;
}

std::array<Eigen::Vector3d, body::kJointCount> rest_feet(
    const body::BodyModel& model, const engine::Articulation& a,
    std::array<Eigen::Vector3d, body::kJointCount> angles, const Eigen::Matrix3d& R_W_base,
    const Eigen::Vector3d& p_W_base_m,
    const std::array<engine::JointResistance, body::kJointCount>& ranges, const FootRests& rests) {
  std::vector<engine::ContactFace> faces;
  if (rests.heel) faces.push_back(*rests.heel);
  if (rests.sole) faces.push_back(*rests.sole);
  const std::pair<Joint, Joint> legs[] = {{Joint::r_knee, Joint::r_ankle},
                                          {Joint::l_knee, Joint::l_ankle}};
  for (const auto& [knee, ankle] : legs) {
    const Segment foot = model.joint(ankle).child;
    // Only the shank and the foot move while this leg's knee and ankle are searched.
    engine::BodyState leg_state =
        engine::posed_state(a, engine::initial_pose_from_angles(a, angles, R_W_base, p_W_base_m));
    auto state = [&, shank = a.link_of(knee), foot_link = a.link_of(ankle)]() -> const auto& {
      engine::repose_links(a, angles, {shank, foot_link}, leg_state);
      return leg_state;
    };
    double& knee_flexion = angles[body::index_of(knee)][engine::kFlexion];
    double& ankle_flexion = angles[body::index_of(ankle)][engine::kFlexion];
    const engine::AxisResistance& kr = ranges[body::index_of(knee)].axes[engine::kFlexion];
    const engine::AxisResistance& ar = ranges[body::index_of(ankle)].axes[engine::kFlexion];
    // The foot's gap to whichever rest it is nearer (a long leg's heel lands on the toe pan).
    auto foot_gap = [&] {
      double gap = INFINITY;
      const engine::BodyState& s = state();
      for (const engine::ContactFace& f : faces)
        gap = std::min(gap, clearance_m(model, a, s, f, {foot}));
      return gap - rests.gap_m;
    };
    // Sets the knee, for the present ankle, so that the foot rests on the nearer rest: the root
    // on the extended side of the shank's lowest swing (feet forward), else on the flexed side,
    // else the lowest swing (the rests are out of reach).
    auto rest_foot = [&] {
      auto gap_at = [&](double flexion) {
        knee_flexion = flexion;
        return foot_gap();
      };
      const auto [lowest, lowest_gap] = grid_minimum(gap_at, kr.min_rad, kr.max_rad);
      double flexion = lowest;
      if (lowest_gap < 0 && gap_at(kr.min_rad) > 0)
        flexion = bisect(gap_at, kr.min_rad, lowest);
      else if (lowest_gap < 0 && gap_at(kr.max_rad) > 0)
        flexion = bisect(gap_at, lowest, kr.max_rad);
      knee_flexion = flexion;
    };
    if (!rests.sole) {
      rest_foot();
      continue;
    }
    // The ankle, with the knee following it, so that the toes rest against the sole's face: the
    // ankle nearest to the posed one among those that keep the foot out of both rests; without
    // one (the face out of reach), the posed ankle.
    const double posed = ankle_flexion;
    auto toe_gap = [&](double flexion) {
      ankle_flexion = flexion;
      rest_foot();
      return rim_clearance_m(model, a, state(), foot, *rests.sole, true) - rests.gap_m;
    };
    auto clear = [&] { return foot_gap() >= -1e-6; };
    // The toes rest on the face where their gap is zero within kToeTouchM: the knee that rests
    // the foot on the nearer rest may rest it on the sole's face itself, by its toes, and then the
    // gap is zero to round-off (1e-13 m) over a whole range of ankles. The ankle taken is the
    // point of that set nearest to the posed one: the posed ankle if its toes rest, else where the
    // gap first comes within kToeTouchM (or changes sign) going away from it. The ankle's range
    // is scanned on a 1 degree grid (the angles stepped as they always were, each from the last),
    // brackets between grid neighbours nearest to the posed ankle first (by the bracket's nearest
    // point), the gap at each grid point found once; the search ends where no bracket left can
    // hold a point nearer than the best clear one.
    std::vector<double> grid = {ar.min_rad};
    for (double f = ar.min_rad + kScanStepRad; f <= ar.max_rad + 1e-12; f += kScanStepRad)
      grid.push_back(f);
    std::vector<double> gap(grid.size(), NAN);
    const auto gap_at = [&](std::size_t k) {
      if (std::isnan(gap[k])) gap[k] = toe_gap(grid[k]);
      return gap[k];
    };
    const auto touching = [](double g) { return std::abs(g) <= kToeTouchM; };
    std::vector<std::pair<double, std::size_t>> brackets;  // (distance from posed, upper index)
    for (std::size_t k = 1; k < grid.size(); ++k)
      brackets.push_back({std::max({0.0, grid[k - 1] - posed, posed - grid[k]}), k});
    std::stable_sort(brackets.begin(), brackets.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    // The first ankle from `from` (toes off the face) toward `to` (toes on it) where they rest.
    const auto first_resting = [&](double from, double to) {
      for (int i = 0; i < kBisections; ++i) {
        const double mid = 0.5 * (from + to);
        (touching(toe_gap(mid)) ? to : from) = mid;
      }
      return to;
    };
    double best = posed, best_distance = INFINITY;
    const double posed_gap = toe_gap(posed);  // and the foot posed there, for clear()
    if (ar.min_rad <= posed && posed <= ar.max_rad && touching(posed_gap) && clear())
      best_distance = 0;
    for (const auto& [distance, k] : brackets) {
      if (distance >= best_distance) break;
      // The bracket's part on the far side of the posed ankle, from its end nearer to it.
      const bool below = posed < grid[k - 1];
      const bool above = posed > grid[k];
      const double near = below ? grid[k - 1] : above ? grid[k] : posed;
      const double g_near = below ? gap_at(k - 1) : above ? gap_at(k) : posed_gap;
      for (const std::size_t far_k : {k - 1, k}) {
        if ((below && far_k == k - 1) || (above && far_k == k)) continue;
        const double far = grid[far_k], g_far = gap_at(far_k);
        double found = NAN;
        if (touching(g_near))
          found = near;
        else if (touching(g_far))
          found = first_resting(near, far);
        else if ((g_near < 0) != (g_far < 0))
          found = bisect(toe_gap, near, far);
        if (std::isnan(found) || std::abs(found - posed) >= best_distance) continue;
        // Taken if the toes rest there and the foot is clear of both rests: not where the gap
        // jumps across zero as the knee's rest changes side.
        if (touching(toe_gap(found)) && clear())
          best = found, best_distance = std::abs(found - posed);
      }
    }
    toe_gap(best);
  }
  return angles;
}

}  // namespace occsim::scenes
