#include "restraints/impactor.h"

#include <algorithm>
#include <utility>

namespace occsim::restraints {

Impactor::Impactor(ImpactorSpec spec) : spec_(std::move(spec)), tissue_(spec_.tissue) {}

Eigen::Vector3d Impactor::struck_point_W(const engine::BodyState& state) const {
  const engine::LinkState& s = state.links[static_cast<std::size_t>(spec_.link)];
  return s.p_WScm_m + s.R_WS * spec_.p_S_m;
}

void Impactor::add_loads(const engine::BodyState& state, engine::Loads& loads) {
  if (state.time_s < 0) return;  // settling: it waits clear of the body
  const Eigen::Vector3d p_P_W = struck_point_W(state);
  if (!started_) {
    started_ = true;
    p_face0_W_m_ = p_P_W;
    v_mps_ = spec_.speed_mps;
  } else {
    // Over the step just taken, under the force the body took with it.
    v_mps_ -= tissue_.last_force_N() / spec_.mass_kg * spec_.time_step_s;
    s_m_ += v_mps_ * spec_.time_step_s;
  }
  const Eigen::Vector3d& n = spec_.axis_W;
  tissue_.accept(std::max(0.0, (p_face0_W_m_ + s_m_ * n - p_P_W).dot(n)), spec_.time_step_s);
  const double f = tissue_.last_force_N();
  const std::size_t k = static_cast<std::size_t>(spec_.link);
  loads.force_W_N[k] += f * n;
  loads.torque_W_Nm[k] += (p_P_W - state.links[k].p_WScm_m).cross(f * n);
}

std::vector<std::string> Impactor::channel_names() const {
  return {"impactor_force_unfiltered_N", "impactor_deflection_unfiltered_mm", "impactor_speed_mps",
          "impactor_travel_mm"};
}

void Impactor::channel_values(std::vector<double>& out) const {
  out.insert(out.end(),
             {tissue_.last_force_N(), 1000 * tissue_.deflection_m(), v_mps_, 1000 * s_m_});
}

void Impactor::drawn_points_W(const engine::BodyState& state,
                              std::vector<Eigen::Vector3d>& out) const {
  // Before t = 0 the impactor stands where it will strike from.
  const Eigen::Vector3d face =
      started_ ? Eigen::Vector3d(p_face0_W_m_ + s_m_ * spec_.axis_W) : struck_point_W(state);
  out.push_back(face);
  out.push_back(face - kImpactorDrawnLength * spec_.face_diameter_m * spec_.axis_W);
}

}  // namespace occsim::restraints
