// Huston's erect stance for his weight lift (Principles of Biomechanics, 15.3, figures 15.5 and
// 15.8-15.10): "a person keeps his body erect and vertical" with his feet on the ground, and the
// ground's reaction on him is reported as one force.
//
// The lower torso and both feet are held at their poses where the run starts (settling included)
// by stiff, critically damped spring-damper holds on their centres of mass and orientations
// (engine/link_drive.h with no motion: 300 Hz against each segment's own mass and inertia). The
// feet alone would not do: the joint servos that hold the posture (engine/joint_drive.h) are
// tuned to each segment's own inertia and leave the whole body rocking on its ankles, nearly
// undamped, at 2-3 Hz. Held at the pelvis too, the body is erect and rigid but for what moves,
// and the holds' summed force F_i (at each centre of mass p_i) and torque tau_i are the one force
// the ground exerts on such a body. Huston's representation of it, one force F = (H, V) through
// a point on the ground a distance d ahead of the shoulder axis:
//   H = sum F_x (W x, forward),  V = -sum F_z (up: W z points down),
//   M = sum (p_i - O) x F_i + tau_i about O, the point of the soles' plane below the shoulders'
//   midpoint; a force through O + (d, y, 0) has M_y = -d F_z = d V, so d = M_y / V.
// The soles' plane is the feet's lowest point where they are held (each foot's centre of mass
// plus its heel radius, Hanavan's foot). d runs off while V crosses zero (Huston's figure 15.10:
// hundreds of inches on the Moon).
#pragma once

#include <utility>
#include <vector>

#include "body/body_model.h"
#include "channels/channels.h"
#include "channels/summary_value.h"
#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/link_drive.h"

namespace occsim::engine {

class ErectStance : public ForceElement {
 public:
  // Holds the body's lower torso and feet from the start of the run.
  ErectStance(const body::BodyModel& model, const Articulation& a);
  // Adds each hold's force and torque; keeps the reaction for the channels.
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels: reaction_horizontal_N (H), reaction_vertical_N (V), reaction_line_m (d, m ahead of
  // the shoulder axis), each of the last add_loads.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // The holds' anchors (13 words each: engine/link_drive.h).
  std::string state_kind() const override { return "erect_stance"; }
  std::vector<double> state_words() const override;
  bool restore_state_words(const std::vector<double>& words) override;

 private:
  std::vector<LinkDrive> holds_;       // lower torso, right foot, left foot
  std::vector<int> links_;             // their links
  std::vector<double> heel_radius_m_;  // the feet's lowest points below their centres of mass
  std::vector<std::pair<int, Eigen::Vector3d>> shoulders_;  // upper-arm link, joint in its frame
  double h_N_ = 0, v_N_ = 0, d_m_ = 0;
};

// Returns the lift's summary values from the reaction channels (none if the run has none):
// reaction_horizontal_peak_N (the largest |H|), reaction_vertical_min_N, reaction_vertical_max_N,
// reaction_line_max_m (the largest d ahead) and foot_length_m (the model's foot).
std::vector<SummaryValue> reaction_summary(const Channels& channels, const body::BodyModel& model);

}  // namespace occsim::engine
