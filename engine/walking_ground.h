// The floor under Huston's walker (engine/walk_plan.h). The floor's reaction that inverse
// dynamics plans from the motion acts on the stance feet: each foot's share s_i F at its centre
// of pressure c_i and s_i tau about W z, as a force at the foot's centre of mass p with the
// torque (c_i - p) x s_i F + s_i tau e_z. The lower torso is held along the planned path and at
// its orientation by a stiff drive (engine/link_drive.h: 300 Hz, critically damped, against its
// own mass and inertia); the joint servos make the rest of the motion. Where the engine's
// dynamics and the plan agree, the drive carries nothing but the sideways balance a gait without
// sway lacks; what it carries is recorded (pelvis_hold_* channels): the plan's residual.
#pragma once

#include <string>
#include <vector>

#include "channels/channels.h"
#include "channels/summary_value.h"
#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/gait_cycle.h"
#include "engine/link_drive.h"
#include "engine/walk_plan.h"

namespace occsim::engine {

class WalkingGround : public ForceElement {
 public:
  // Follows the plan; body weights are of weight_N (the whole body's, N).
  WalkingGround(const Articulation& a, WalkPlan plan, double weight_N);
  // Adds the feet's planned reactions and the lower torso's hold.
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels, of the last add_loads: r_foot_vertical_bw, l_foot_vertical_bw (the floor's upward
  // force on each foot), r_foot_forward_bw, l_foot_forward_bw (W x), r_foot_cop_x_m,
  // l_foot_cop_x_m (W), r_foot_gap_mm, l_foot_gap_mm (the lowest point above the floor, planned),
  // pelvis_hold_vertical_bw, pelvis_hold_forward_bw (the hold's force on the lower torso: up, W
  // x), pelvis_hold_roll_Nm, pelvis_hold_pitch_Nm (its torque about W x and y), and the drive's
  // pelvis_hold_error_mm, pelvis_hold_error_deg.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // The hold's anchor (engine/link_drive.h).
  std::string state_kind() const override { return "walking_ground"; }
  std::vector<double> state_words() const override { return hold_.state_words(); }
  bool restore_state_words(const std::vector<double>& words) override {
    return hold_.restore_state_words(words);
  }

 private:
  WalkPlan plan_;
  double weight_N_;
  std::array<int, 2> feet_{};
  int base_ = 0;
  LinkDrive hold_;
  WalkSample now_;
  Eigen::Vector3d hold_force_W_N_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d hold_torque_W_Nm_ = Eigen::Vector3d::Zero();
};

// Adds, for each hip, knee and ankle, <joint>_vertical_bw: the upward component of the force
// that the distal side of the joint carries (what the proximal side pushes down on it with,
// W z down), in body weights (the model's mass under gravity_mps2), from the joint-load and
// segment channels. Returns the walk's summary over the gait's last whole stride (none without
// walking channels): foot_vertical_peak_bw, knee_vertical_peak_bw, hip_vertical_peak_bw (the
// larger of either side), foot_vertical_valley_bw (the right foot's least between its two
// stance peaks), pelvis_hold_peak_bw (the residual's largest vertical part),
// pelvis_hold_pitch_peak_Nm (its largest moment about W y), stride_time_s,
// stride_start_s (that stride's first right heel strike), stride_length_m, walking_speed_mps.
std::vector<SummaryValue> add_walking_channels(Channels& c, const body::BodyModel& model,
                                               const GaitTable& gait, double gravity_mps2);

}  // namespace occsim::engine
