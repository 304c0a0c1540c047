#include "engine/walk_plan.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "engine/initial_pose.h"
#include "engine/so3.h"
#include "engine/solid_support.h"
#include "engine/whole_body_motion.h"

namespace occsim::engine {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

constexpr body::Segment kFeet[2] = {body::Segment::r_foot, body::Segment::l_foot};
// The plan runs on this long after the run's end, so that smoothing its path and taking its
// rates see no end within the run.
constexpr double kBeyondEnd_s = 0.1;

// Returns S(tau) = 6 tau^5 - 15 tau^4 + 10 tau^3 for tau clamped to [0, 1].
double smoother_step(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (tau * (6 * tau - 15) + 10);
}

// Returns the joint angles (rad) at t: the driven joints' targets, the others' initial angles.
std::array<Vector3d, body::kJointCount> angles_at(
    const PrescribedMotion& motion, const std::array<Vector3d, body::kJointCount>& initial_rad,
    double t_s) {
  std::array<Vector3d, body::kJointCount> angles = initial_rad;
  for (body::Joint j : body::all_joints())
    if (motion.drives(j)) angles[body::index_of(j)] = motion.target(j, t_s).angles_rad;
  return angles;
}

// The body at one instant of the plan with its lower torso's centre of mass at the origin.
struct RelativePose {
  std::vector<Vector3d> p_m;           // per link, centre of mass
  std::vector<Matrix3d> R_WS;          // per link
  std::array<Vector3d, 2> lowest_W_m;  // each foot's lowest point
  std::array<Vector3d, 2> lowest_S_m;  // the same point in the foot's frame
  std::array<double, 2> heel_x_m{}, toe_x_m{};  // the sole's ends: its end rims' lowest points
};

// The feet's solids and their contact probes, whose end rims' lowest points end the soles.
struct Feet {
  std::array<const body::Solid*, 2> solid{};
  std::array<std::vector<ContactProbe>, 2> probes;
};

Feet feet_of(const body::BodyModel& model) {
  Feet f;
  for (int i = 0; i < 2; ++i) {
    f.solid[i] = &model.segment(kFeet[i]).solid;
    f.probes[i] = contact_probes(*f.solid[i]);
  }
  return f;
}

RelativePose relative_pose(const Feet& feet, const Articulation& a,
                           const std::array<Vector3d, body::kJointCount>& angles,
                           const Matrix3d& R_W_base) {
  const BodyState s =
      posed_state(a, initial_pose_from_angles(a, angles, R_W_base, Vector3d::Zero()));
  RelativePose r;
  for (const LinkState& ls : s.links) {
    r.p_m.push_back(ls.p_WScm_m);
    r.R_WS.push_back(ls.R_WS);
  }
  for (int i = 0; i < 2; ++i) {
    const LinkState& foot = s.links[static_cast<std::size_t>(a.link_of(kFeet[i]))];
    const body::Solid& solid = *feet.solid[i];
    const std::vector<ContactProbe>& probes = feet.probes[i];
    const Vector3d down_S = foot.R_WS.transpose() * Vector3d::UnitZ();
    r.lowest_S_m[i] = support_point_m(solid, down_S);
    r.lowest_W_m[i] = foot.p_WScm_m + foot.R_WS * r.lowest_S_m[i];
    const auto end_x = [&](const ContactProbe& rim) {
      return (foot.p_WScm_m + foot.R_WS * probe_support_m(solid, rim, down_S)).x();
    };
    r.heel_x_m[i] = std::min(end_x(probes.front()), end_x(probes.back()));
    r.toe_x_m[i] = std::max(end_x(probes.front()), end_x(probes.back()));
  }
  return r;
}

// Returns the path convolved with a Gaussian of standard deviation sigma samples (cut at 4
// sigma, the ends held beyond the path).
std::vector<Vector3d> smoothed_path(const std::vector<Vector3d>& path, double sigma) {
  if (sigma <= 0) return path;
  const int half = static_cast<int>(std::ceil(4 * sigma));
  std::vector<double> w;
  double sum = 0;
  for (int i = -half; i <= half; ++i) {
    w.push_back(std::exp(-0.5 * i * i / (sigma * sigma)));
    sum += w.back();
  }
  const long last = static_cast<long>(path.size()) - 1;
  std::vector<Vector3d> out(path.size(), Vector3d::Zero());
  for (long j = 0; j <= last; ++j)
    for (int i = -half; i <= half; ++i)
      out[static_cast<std::size_t>(j)] +=
          w[static_cast<std::size_t>(i + half)] / sum *
          path[static_cast<std::size_t>(std::clamp(j + i, 0L, last))];
  return out;
}

WalkSample lerp(const WalkSample& a, const WalkSample& b, double w) {
  WalkSample out;
  out.p_base_W_m = a.p_base_W_m + w * (b.p_base_W_m - a.p_base_W_m);
  for (int i = 0; i < 2; ++i) {
    out.share[i] = a.share[i] + w * (b.share[i] - a.share[i]);
    out.force_W_N[i] = a.force_W_N[i] + w * (b.force_W_N[i] - a.force_W_N[i]);
    out.cop_W_m[i] = a.cop_W_m[i] + w * (b.cop_W_m[i] - a.cop_W_m[i]);
    out.free_moment_Nm[i] = a.free_moment_Nm[i] + w * (b.free_moment_Nm[i] - a.free_moment_Nm[i]);
    out.gap_m[i] = a.gap_m[i] + w * (b.gap_m[i] - a.gap_m[i]);
  }
  return out;
}

}  // namespace

WalkSample WalkPlan::at(double t_s) const {
  const double x = std::max(0.0, t_s / dt_s);
  const std::size_t i = static_cast<std::size_t>(x);
  if (i + 1 >= samples.size()) return samples.back();
  return lerp(samples[i], samples[i + 1], x - static_cast<double>(i));
}

std::array<double, 2> stance_shares(double t_s, double stride_s, double toe_off_fraction) {
  if (t_s <= 0) return {0.5, 0.5};
  const double f = t_s / stride_s;
  const std::array<double, 2> phase = {f - std::floor(f), f + 0.5 - std::floor(f + 0.5)};
  const bool right_on = phase[0] < toe_off_fraction, left_on = phase[1] < toe_off_fraction;
  if (right_on != left_on) return right_on ? std::array{1.0, 0.0} : std::array{0.0, 1.0};
  // Double support (toe_off > 1/2: some foot is always on the floor): the foot whose stance
  // began first trails.
  const int trail = phase[0] > phase[1] ? 0 : 1;
  const double since_strike = phase[static_cast<std::size_t>(trail)] - 0.5;
  const double s0 = t_s - since_strike * stride_s < 1e-9 ? 0.5 : 1.0;
  const double s_trail = s0 * (1 - smoother_step(since_strike / (toe_off_fraction - 0.5)));
  return trail == 0 ? std::array{s_trail, 1 - s_trail} : std::array{1 - s_trail, s_trail};
}

GaitTable swaying_gait(GaitTable gait, const body::BodyModel& model, const Articulation& a,
                       const std::array<Vector3d, body::kJointCount>& standing_angles_rad,
                       const Matrix3d& R_W_base, const WalkPlanSpec& spec, std::size_t samples) {
  const RelativePose standing = relative_pose(feet_of(model), a, standing_angles_rad, R_W_base);
  const BodyState s =
      posed_state(a, initial_pose_from_angles(a, standing_angles_rad, R_W_base, Vector3d::Zero()));
  const Vector3d com = whole_body_motion(a, s).p_WCm_m;
  const double sole_z = std::max(standing.lowest_W_m[0].z(), standing.lowest_W_m[1].z());
  const double h = sole_z - com.z();  // W z points down
  gait.leg_length_m = sole_z - joint_centre_W_m(a, s, a.link_of(body::Joint::r_hip)).z();
  // p over the stride, in its periodic regime (the third stride), and its Fourier series.
  const std::size_t n = samples;
  std::vector<double> p(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = spec.stride_s * (2 + static_cast<double>(k) / static_cast<double>(n));
    const std::array<double, 2> share = stance_shares(t, spec.stride_s, spec.toe_off_fraction);
    p[k] = share[0] * (standing.lowest_W_m[0].y() - com.y()) +
           share[1] * (standing.lowest_W_m[1].y() - com.y());
  }
  const double g = spec.gravity_W_mps2.norm();
  gait.sway_m.assign(n, 0);
  for (std::size_t m = 0; m <= n / 2; ++m) {
    // P_m by the discrete Fourier transform; the harmonic's share of u, both signs of m.
    double re = 0, im = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const double phase = 2 * M_PI * static_cast<double>(m * k) / static_cast<double>(n);
      re += p[k] * std::cos(phase);
      im -= p[k] * std::sin(phase);
    }
    const double w = 2 * M_PI * static_cast<double>(m) / spec.stride_s;
    const double gain = 1 / (1 + h / g * w * w);
    const double weight = (m == 0 || 2 * m == n ? 1.0 : 2.0) / static_cast<double>(n);
    for (std::size_t k = 0; k < n; ++k) {
      const double phase = 2 * M_PI * static_cast<double>(m * k) / static_cast<double>(n);
      gait.sway_m[k] += weight * gain * (re * std::cos(phase) - im * std::sin(phase));
    }
  }
  return gait;
}

WalkPlan plan_walk(const body::BodyModel& model, const Articulation& a,
                   const PrescribedMotion& motion,
                   const std::array<Vector3d, body::kJointCount>& initial_angles_rad,
                   const Matrix3d& R_W_base, const Vector3d& p_W_base_start_m,
                   const WalkPlanSpec& spec) {
  const double dt = spec.dt_s;
  const std::size_t n =
      static_cast<std::size_t>(std::ceil((spec.duration_s + kBeyondEnd_s) / dt)) + 1;
  // Kinematics at t_j = (j - 2) dt, two samples beyond each end for the central differences.
  const std::size_t m = n + 4;
  auto time = [dt](std::size_t j) { return (static_cast<double>(j) - 2) * dt; };
  const Feet feet = feet_of(model);
  std::vector<RelativePose> rel;
  std::vector<std::array<double, 2>> share;
  for (std::size_t j = 0; j < m; ++j) {
    rel.push_back(relative_pose(feet, a, angles_at(motion, initial_angles_rad, time(j)), R_W_base));
    share.push_back(stance_shares(time(j), spec.stride_s, spec.toe_off_fraction));
  }
  // The lower torso's path: z from the stance feet, x from their contact points held.
  std::vector<Vector3d> base(m, p_W_base_start_m);
  std::vector<double> x_rate(m, 0);
  for (std::size_t j = 1; j + 1 < m; ++j)
    for (std::size_t i = 0; i < 2; ++i) {
      const int k = a.link_of(kFeet[i]);
      auto point_at = [&](std::size_t jj) {
        const RelativePose& r = rel[jj];
        return r.p_m[static_cast<std::size_t>(k)] +
               r.R_WS[static_cast<std::size_t>(k)] * rel[j].lowest_S_m[i];
      };
      x_rate[j] -= share[j][i] * (point_at(j + 1) - point_at(j - 1)).x() / (2 * dt);
    }
  x_rate.front() = x_rate[1];
  x_rate.back() = x_rate[m - 2];
  const GaitCycle* gait = motion.gait();
  for (std::size_t j = 0; j < m; ++j) {
    if (gait) base[j].y() = p_W_base_start_m.y() + gait->sway(time(j))[0];
    base[j].z() = spec.floor_z_W_m - share[j][0] * rel[j].lowest_W_m[0].z() -
                  share[j][1] * rel[j].lowest_W_m[1].z();
    // The run starts at t = 0 (j = 2): x is x_0 there.
    if (j > 2) base[j].x() = base[j - 1].x() + 0.5 * dt * (x_rate[j - 1] + x_rate[j]);
  }
  for (std::size_t j = 2; j-- > 0;)
    base[j].x() = base[j + 1].x() - 0.5 * dt * (x_rate[j + 1] + x_rate[j]);
  base = smoothed_path(base, spec.path_smoothing_s / dt);

  // Every segment's motion, the angular momentum about O, and the floor's resultant.
  const std::size_t links = a.links.size();
  auto p_at = [&](std::size_t j, std::size_t k) { return Vector3d(rel[j].p_m[k] + base[j]); };
  auto v_at = [&](std::size_t j, std::size_t k) {
    return Vector3d((p_at(j + 1, k) - p_at(j - 1, k)) / (2 * dt));
  };
  auto w_at = [&](std::size_t j, std::size_t k) {
    return Vector3d(rotation_vector(rel[j + 1].R_WS[k] * rel[j - 1].R_WS[k].transpose()) /
                    (2 * dt));
  };
  auto momentum_at = [&](std::size_t j) {
    Vector3d L = Vector3d::Zero();
    for (std::size_t k = 0; k < links; ++k) {
      const Matrix3d& R = rel[j].R_WS[k];
      const Matrix3d I_W = R * a.links[k].principal_inertia_kg_m2.asDiagonal() * R.transpose();
      L += p_at(j, k).cross(a.links[k].mass_kg * v_at(j, k)) + I_W * w_at(j, k);
    }
    return L;
  };
  const Vector3d& g = spec.gravity_W_mps2;
  const double zf = spec.floor_z_W_m;
  WalkPlan plan;
  plan.dt_s = dt;
  for (std::size_t j = 2; j < n + 2; ++j) {
    Vector3d F = Vector3d::Zero(), M = (momentum_at(j + 1) - momentum_at(j - 1)) / (2 * dt);
    for (std::size_t k = 0; k < links; ++k) {
      const double mk = a.links[k].mass_kg;
      const Vector3d accel = (p_at(j + 1, k) - 2 * p_at(j, k) + p_at(j - 1, k)) / (dt * dt);
      F += mk * (accel - g);
      M -= p_at(j, k).cross(mk * g);
    }
    WalkSample s;
    s.p_base_W_m = base[j];
    s.share = share[j];
    std::array<Vector3d, 2> lowest;
    double x_mean = 0;
    for (std::size_t i = 0; i < 2; ++i) {
      lowest[i] = rel[j].lowest_W_m[i] + base[j];
      x_mean += share[j][i] * lowest[i].x();
      s.gap_m[i] = zf - lowest[i].z();
    }
    // The centre of pressure (F_z < 0: the floor pushes up). A body that the floor does not
    // carry (F_z >= 0) has none: its feet then act at their lowest points.
    double cx = x_mean, cy = 0, tau = 0;
    if (F.z() < 0) {
      cx = (zf * F.x() - M.y()) / F.z();
      cy = (M.x() + zf * F.y()) / F.z();
      tau = M.z() - (cx * F.y() - cy * F.x());
    }
    // Each foot's centre of pressure under its sole: first the whole-body one shifted onto each
    // foot from its lowest point, then what clamping to the soles left over moved onto the feet
    // that have room, the more loaded first.
    std::array<double, 2> x, heel, toe;
    for (std::size_t i = 0; i < 2; ++i) {
      heel[i] = rel[j].heel_x_m[i] + base[j].x();
      toe[i] = rel[j].toe_x_m[i] + base[j].x();
      x[i] = std::clamp(lowest[i].x() + cx - x_mean, heel[i], toe[i]);
    }
    const std::size_t first = share[j][0] >= share[j][1] ? 0 : 1;
    for (std::size_t i : {first, 1 - first}) {
      const double left_over = cx - share[j][0] * x[0] - share[j][1] * x[1];
      if (share[j][i] > 0) x[i] = std::clamp(x[i] + left_over / share[j][i], heel[i], toe[i]);
    }
    for (std::size_t i = 0; i < 2; ++i) {
      s.force_W_N[i] = share[j][i] * F;
      s.free_moment_Nm[i] = share[j][i] * tau;
      s.cop_W_m[i] = Vector3d(x[i], lowest[i].y(), zf);
    }
    plan.samples.push_back(s);
  }
  return plan;
}

}  // namespace occsim::engine
