#include "engine/simulation.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/whole_body_motion.h"

namespace occsim::engine {
namespace {

// Returns a description of the first runaway in the state, or an empty string. Runs every
// step: the message is composed only for a runaway.
std::string find_runaway(const Articulation& a, const BodyState& s, const RunawayLimits& limits) {
  for (std::size_t k = 0; k < s.links.size(); ++k) {
    const LinkState& ls = s.links[k];
    const double speed = ls.v_WScm_mps.norm();
    const double spin = ls.w_WS_rad_s.norm();
    const bool not_a_number = !ls.p_WScm_m.allFinite() || !ls.R_WS.allFinite() ||
                              !std::isfinite(speed) || !std::isfinite(spin);
    if (!not_a_number && speed <= limits.max_speed_mps && spin <= limits.max_angular_speed_rad_s)
      continue;
    std::ostringstream out;
    out << body::name_of(a.links[k].segment) << ": ";
    if (not_a_number)
      out << "position or velocity is not a number";
    else if (speed > limits.max_speed_mps)
      out << "speed " << speed << " m/s exceeds the runaway limit " << limits.max_speed_mps
          << " m/s";
    else
      out << "angular speed " << spin << " rad/s exceeds the runaway limit "
          << limits.max_angular_speed_rad_s << " rad/s";
    out << " at t = " << s.time_s << " s";
    return out.str();
  }
  return {};
}

class StatisticsGatherer {
 public:
  StatisticsGatherer(const Articulation& a, const BodyState& s) {
    const WholeBodyMotion w = whole_body_motion(a, s);
    stats_.p_WCm_start_m = w.p_WCm_m;
    stats_.R_W_base_start = s.links[0].R_WS;
    observe(s, w);
  }
  // Updates the statistics with state s and its whole-body motion w.
  void observe(const BodyState& s, const WholeBodyMotion& w) {
    stats_.max_angular_momentum_Nms =
        std::max(stats_.max_angular_momentum_Nms, w.angular_momentum_W_Nms.norm());
    stats_.max_segment_angular_momentum_Nms =
        std::max(stats_.max_segment_angular_momentum_Nms, w.segment_angular_momentum_sum_Nms);
    stats_.max_linear_momentum_Ns =
        std::max(stats_.max_linear_momentum_Ns, w.linear_momentum_W_Ns.norm());
    stats_.max_com_displacement_m =
        std::max(stats_.max_com_displacement_m, (w.p_WCm_m - stats_.p_WCm_start_m).norm());
    stats_.R_W_base_end = s.links[0].R_WS;
  }
  void sampled(const BodyState& s) {
    stats_.sample_time_s.push_back(s.time_s);
    stats_.p_W_base_sample_m.push_back(s.links[0].p_WScm_m);
  }
  RunStatistics& statistics() { return stats_; }

 private:
  RunStatistics stats_;
};

// Time constant of the drag that brings the body to rest while it settles (MADYMO-style
// equilibrium pre-simulation): -m v / tau on every segment, far inside explicit stability
// (dt / tau = 0.002 at dt = 1e-4 s), and absent once the run proper starts.
constexpr double kSettleDragTimeConstantS = 0.05;

// Returns the number of steps in 1 ms of simulated time (at least 1): how often the loops check
// the kinetic energy and the stop request.
long steps_per_ms(const World& world) {
  return std::max(1L, std::lround(1e-3 / world.time_step_s()));
}

// Returns the number of settling steps: steps from t = -settle_max_s until the kinetic energy
// falls below the threshold (checked every 1 ms), then moves the clock to t = 0; sets `stopped`
// if settings.stop_requested() ended it.
long settle(World& world, std::vector<std::unique_ptr<ForceElement>>& elements,
            const SimulationSettings& settings, double& energy_J, bool& stopped) {
  const Articulation& a = world.articulation();
  const long max_steps = std::lround(settings.settle_max_s / world.time_step_s());
  const long check_every = steps_per_ms(world);
  world.set_time(-settings.settle_max_s);
  Loads loads = Loads::zero(a.links.size());
  long n = 0;
  energy_J = whole_body_motion(a, world.state()).kinetic_energy_J;
  for (; n < max_steps; ++n) {
    loads.clear();
    for (auto& e : elements) e->add_loads(world.state(), loads);
    for (std::size_t k = 0; k < a.links.size(); ++k)
      loads.force_W_N[k] -=
          a.links[k].mass_kg * world.state().links[k].v_WScm_mps / kSettleDragTimeConstantS;
    world.step(loads);
    if (n % check_every == check_every - 1) {
      energy_J = whole_body_motion(a, world.state()).kinetic_energy_J;
      if (n > check_every * 10 && energy_J < settings.settle_energy_J) break;
      stopped = settings.stop_requested();
      if (stopped) break;
    }
  }
  world.set_time(0);
  return n;
}

}  // namespace

PoseFrame pose_of(const BodyState& s, const std::vector<std::unique_ptr<ForceElement>>& elements) {
  PoseFrame f;
  f.time_s = s.time_s;
  for (const LinkState& l : s.links) {
    f.p_WScm_m.push_back(l.p_WScm_m);
    f.q_WS.emplace_back(l.R_WS);
  }
  for (const auto& e : elements) e->drawn_points_W(s, f.drawn_points_W);
  return f;
}

RunResult simulate(World& world, std::vector<std::unique_ptr<ForceElement>>& elements,
                   const SimulationSettings& settings) {
  const Articulation& a = world.articulation();
  const double dt = world.time_step_s();
  RunResult result;
  double settle_energy = 0;
  long settle_steps = 0;
  if (settings.start_from != nullptr) {
    const std::string misfit = restore_settled_state(*settings.start_from, world, elements);
    if (!misfit.empty()) throw std::invalid_argument(misfit);
    settle_steps = settings.start_from->settle_steps;
    settle_energy = settings.start_from->kinetic_energy_J;
    result.settled = *settings.start_from;
  } else if (settings.settle_max_s > 0) {
    settle_steps = settle(world, elements, settings, settle_energy, result.stopped);
    if (!result.stopped)
      result.settled = capture_settled_state(world, elements, settle_steps, settle_energy);
  }
  const long steps = result.stopped ? 0 : std::lround(settings.duration_s / dt);
  result.start_state = world.state();
  const long check_every = steps_per_ms(world);
  Recorder recorder(a, settings.channels, elements, settings.frame_accel_W_mps2, settings.sensors);
  recorder.reserve(static_cast<std::size_t>(steps / settings.steps_per_sample + 2));
  StatisticsGatherer gatherer(a, world.state());
  gatherer.statistics().settle_steps = settle_steps;
  gatherer.statistics().settle_end_kinetic_energy_J = settle_energy;

  Loads loads = Loads::zero(a.links.size());
  std::vector<Eigen::Vector3d> accel(a.links.size()), alpha(a.links.size());
  BodyState before;
  const auto sample = [&](const BodyState& s, const StepRecord& step,
                          const WholeBodyMotion* whole_body) {
    recorder.sample(s, step, whole_body);
    gatherer.sampled(s);
    if (settings.sampled) {
      const Channels& c = recorder.channels();
      settings.sampled(c.values.data() + (c.values.size() - c.names.size()), c.names.size());
    }
  };
  if (settings.steps_per_pose > 0) result.poses.push_back(pose_of(world.state(), elements));
  for (long n = 0; n < steps; ++n) {
    loads.clear();
    for (auto& e : elements) e->add_loads(world.state(), loads);
    before = world.state();
    world.step(loads);
    for (std::size_t k = 0; k < a.links.size(); ++k) {
      accel[k] = (world.state().links[k].v_WScm_mps - before.links[k].v_WScm_mps) / dt;
      alpha[k] = (world.state().links[k].w_WS_rad_s - before.links[k].w_WS_rad_s) / dt;
    }
    const StepRecord step{before, loads, accel, alpha};
    // The first row (t = 0) shows the first step's accelerations and loads.
    if (n == 0) sample(before, step, nullptr);
    ++gatherer.statistics().steps;
    result.failure = find_runaway(a, world.state(), settings.limits);
    if (!result.failure.empty()) {
      result.complete = false;
      break;
    }
    // The statistics and the recorder's whole-body channels share one evaluation.
    const WholeBodyMotion whole_body = whole_body_motion(a, world.state());
    gatherer.observe(world.state(), whole_body);
    if (settings.steps_per_pose > 0 && (n + 1) % settings.steps_per_pose == 0)
      result.poses.push_back(pose_of(world.state(), elements));
    if ((n + 1) % settings.steps_per_sample == 0) sample(world.state(), step, &whole_body);
    if ((n + 1) % check_every == 0 && settings.stop_requested()) {
      result.stopped = true;
      break;
    }
  }
  if (result.stopped) result.complete = false;
  result.channels = recorder.take_channels();
  result.statistics = std::move(gatherer.statistics());
  return result;
}

}  // namespace occsim::engine
