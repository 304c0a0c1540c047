#include "engine/simulation.h"

#include <cmath>
#include <sstream>

#include "engine/whole_body_motion.h"

namespace occsim::engine {
namespace {

// Returns a description of the first runaway in the state, or an empty string.
std::string find_runaway(const Articulation& a, const BodyState& s, const RunawayLimits& limits) {
  for (std::size_t k = 0; k < s.links.size(); ++k) {
    const LinkState& ls = s.links[k];
    const double speed = ls.v_WScm_mps.norm();
    const double spin = ls.w_WS_rad_s.norm();
    std::ostringstream out;
    out << body::name_of(a.links[k].segment) << ": ";
    if (!ls.p_WScm_m.allFinite() || !ls.R_WS.allFinite() || !std::isfinite(speed) ||
        !std::isfinite(spin))
      out << "position or velocity is not a number";
    else if (speed > limits.max_speed_mps)
      out << "speed " << speed << " m/s exceeds the runaway limit " << limits.max_speed_mps
          << " m/s";
    else if (spin > limits.max_angular_speed_rad_s)
      out << "angular speed " << spin << " rad/s exceeds the runaway limit "
          << limits.max_angular_speed_rad_s << " rad/s";
    else
      continue;
    out << " at t = " << s.time_s << " s";
    return out.str();
  }
  return {};
}

class StatisticsGatherer {
 public:
  StatisticsGatherer(const Articulation& a, const BodyState& s) : a_(a) {
    stats_.p_WCm_start_m = whole_body_motion(a, s).p_WCm_m;
    stats_.R_W_base_start = s.links[0].R_WS;
    observe(s);
  }
  void observe(const BodyState& s) {
    const WholeBodyMotion w = whole_body_motion(a_, s);
    stats_.max_angular_momentum_Nms =
        std::max(stats_.max_angular_momentum_Nms, w.angular_momentum_W_Nms.norm());
    stats_.max_segment_angular_momentum_Nms =
        std::max(stats_.max_segment_angular_momentum_Nms, w.segment_angular_momentum_sum_Nms);
    stats_.max_linear_momentum_Ns =
        std::max(stats_.max_linear_momentum_Ns, w.linear_momentum_W_Ns.norm());
    stats_.max_com_displacement_m =
        std::max(stats_.max_com_displacement_m, (w.p_WCm_m - stats_.p_WCm_start_m).norm());
    stats_.p_WCm_end_m = w.p_WCm_m;
    stats_.R_W_base_end = s.links[0].R_WS;
  }
  void sampled(const BodyState& s) {
    stats_.sample_time_s.push_back(s.time_s);
    stats_.p_W_base_sample_m.push_back(s.links[0].p_WScm_m);
  }
  RunStatistics& statistics() { return stats_; }

 private:
  const Articulation& a_;
  RunStatistics stats_;
};

}  // namespace

RunResult simulate(World& world, std::vector<std::unique_ptr<ForceElement>>& elements,
                   const SimulationSettings& settings) {
  const Articulation& a = world.articulation();
  const double dt = world.time_step_s();
  const long steps = std::lround(settings.duration_s / dt);
  Recorder recorder(a, settings.channels);
  StatisticsGatherer gatherer(a, world.state());
  RunResult result;

  Loads loads = Loads::zero(a.links.size());
  std::vector<Eigen::Vector3d> accel(a.links.size(), Eigen::Vector3d::Zero());
  std::vector<Eigen::Vector3d> previous_velocity(a.links.size());
  for (long n = 0; n < steps; ++n) {
    loads.clear();
    for (auto& e : elements) e->add_loads(world.state(), loads);
    if (n % settings.steps_per_sample == 0) {
      recorder.sample(world.state(), accel, loads);
      gatherer.sampled(world.state());
    }
    for (std::size_t k = 0; k < a.links.size(); ++k)
      previous_velocity[k] = world.state().links[k].v_WScm_mps;
    world.step(loads);
    for (std::size_t k = 0; k < a.links.size(); ++k)
      accel[k] = (world.state().links[k].v_WScm_mps - previous_velocity[k]) / dt;
    // The acceleration at t = 0 is the first step's.
    if (n == 0) recorder.set_last_accelerations(accel);
    ++gatherer.statistics().steps;
    result.failure = find_runaway(a, world.state(), settings.limits);
    if (!result.failure.empty()) {
      result.complete = false;
      break;
    }
    gatherer.observe(world.state());
  }
  if (result.complete && steps % settings.steps_per_sample == 0) {
    // The final instant is a sample too; its loads are those that would act next.
    loads.clear();
    for (auto& e : elements) e->add_loads(world.state(), loads);
    recorder.sample(world.state(), accel, loads);
    gatherer.sampled(world.state());
  }
  result.channels = recorder.channels();
  result.statistics = std::move(gatherer.statistics());
  return result;
}

}  // namespace occsim::engine
