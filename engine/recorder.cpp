#include "engine/recorder.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/joint_angles.h"
#include "engine/pulse.h"
#include "engine/section_load.h"
#include "engine/whole_body_motion.h"

namespace occsim::engine {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// Accelerometer locations and their channel names (J211 practice: chest = upper torso,
// pelvis = lower torso), and the joints whose section loads are recorded.
constexpr std::pair<body::Segment, const char*> kAccelerometers[] = {
    {body::Segment::head, "head"},
    {body::Segment::upper_torso, "chest"},
    {body::Segment::lower_torso, "pelvis"}};
constexpr std::pair<body::Joint, const char*> kSections[] = {{body::Joint::neck, "upper_neck"},
                                                             {body::Joint::lumbar, "lumbar"}};

// Hanavan's head ellipsoid takes in the neck; the upper-neck load is taken about the occipital
// condyles, placed as in the Hybrid III 50th male: about 2 cm behind and 5 cm below the head's
// centre of mass (head frame: x forward, z down).
const Eigen::Vector3d kOccipitalCondyleInHead_m(-0.02, 0.0, 0.05);

void add_xyz(std::vector<std::string>& names, const std::string& stem, const std::string& unit) {
  for (const char* axis : {"x", "y", "z"}) names.push_back(stem + axis + "_" + unit);
}

void push(std::vector<double>& v, const Eigen::Vector3d& x) {
  v.insert(v.end(), {x.x(), x.y(), x.z()});
}

}  // namespace

Recorder::Recorder(const Articulation& a, ChannelGroups groups,
                   const std::vector<std::unique_ptr<ForceElement>>& elements,
                   std::function<Eigen::Vector3d(double)> frame_accel_W_mps2)
    : articulation_(a),
      groups_(groups),
      elements_(elements),
      frame_accel_W_mps2_(std::move(frame_accel_W_mps2)) {
  anatomical_axes_.assign(a.links.size(), Eigen::Matrix3d::Identity());
  for (std::size_t k = 1; k < a.links.size(); ++k)
    anatomical_axes_[k] = anatomical_from_rotation_vector(*a.links[k].joint);
  // Segment channels in Hanavan's order (head first), whatever the link order.
  for (body::Segment seg : body::all_segments())
    if (const int k = a.link_of(seg); k >= 0) segment_order_.push_back(k);
  std::vector<std::string>& n = channels_.names;
  n.push_back("time_s");
  if (groups.segments) {
    for (const int k : segment_order_) {
      const std::string s(body::name_of(a.links[k].segment));
      add_xyz(n, s + "_", "m");
      for (const char* c : {"qw", "qx", "qy", "qz"}) n.push_back(s + "_" + c);
      add_xyz(n, s + "_v", "mps");
      add_xyz(n, s + "_w", "rad_s");
      add_xyz(n, s + "_a", "mps2");
    }
  }
  if (groups.joints) {
    for (std::size_t k = 1; k < a.links.size(); ++k)
      for (int axis = 0; axis < 3; ++axis)
        n.push_back(std::string(body::name_of(*a.links[k].joint)) + "_" +
                    anatomical_axis_name(axis) + "_deg");
    for (std::size_t k = 1; k < a.links.size(); ++k)
      for (int axis = 0; axis < 3; ++axis)
        n.push_back(std::string(body::name_of(*a.links[k].joint)) + "_" +
                    anatomical_axis_name(axis) + "_torque_Nm");
  }
  if (groups.whole_body) {
    add_xyz(n, "com_", "m");
    add_xyz(n, "momentum_", "Ns");
    add_xyz(n, "angular_momentum_", "Nms");
    n.push_back("kinetic_energy_J");
  }
  for (const auto& e : elements)
    for (const std::string& name : e->channel_names()) n.push_back(name);
  if (groups.crash) {
    n.push_back("vehicle_ax_unfiltered_g");
    for (const auto& [segment, name] : kAccelerometers) {
      if (const int k = a.link_of(segment); k >= 0) {
        accelerometer_links_.push_back(k);
        add_xyz(n, std::string(name) + "_a", "unfiltered_g");
      }
    }
    for (const auto& [joint, name] : kSections) {
      if (const int k = a.link_of(joint); k >= 0) {
        section_links_.push_back(k);
        add_xyz(n, std::string(name) + "_f", "unfiltered_N");
        add_xyz(n, std::string(name) + "_m", "unfiltered_Nm");
      }
    }
    for (body::Joint knee : {body::Joint::r_knee, body::Joint::l_knee}) {
      if (const int k = a.link_of(knee); k >= 0) {
        knee_links_.push_back(k);
        add_xyz(n, std::string(body::name_of(knee)) + "_", "m");
      }
    }
  }
}

Eigen::Vector3d Recorder::joint_centre_W(const BodyState& s, int k) const {
  return s.links[k].p_WScm_m + s.links[k].R_WS * articulation_.links[k].pivot_in_child_m;
}

void Recorder::sample(const BodyState& s, const StepRecord& step) {
  if (p_start_W_m_.empty()) {
    for (const LinkState& ls : s.links) p_start_W_m_.push_back(ls.p_WScm_m);
    for (const int k : knee_links_) knee_start_W_m_.push_back(joint_centre_W(s, k));
  }
  std::vector<double>& v = channels_.values;
  v.push_back(s.time_s);
  if (groups_.segments) {
    for (const int k : segment_order_) {
      const LinkState& ls = s.links[k];
      push(v, ls.p_WScm_m - p_start_W_m_[k]);
      const Eigen::Quaterniond q(ls.R_WS);
      v.insert(v.end(), {q.w(), q.x(), q.y(), q.z()});
      push(v, ls.v_WScm_mps);
      push(v, ls.w_WS_rad_s);
      push(v, step.accel_W_mps2[k]);
    }
  }
  if (groups_.joints) {
    for (std::size_t k = 1; k < s.links.size(); ++k)
      push(v, kDegPerRad * (anatomical_axes_[k] * s.joints[k].phi_rad));
    for (std::size_t k = 1; k < s.links.size(); ++k)
      push(v, anatomical_axes_[k] * step.loads.joint_torque_C_Nm[k]);
  }
  if (groups_.whole_body) {
    const WholeBodyMotion w = whole_body_motion(articulation_, s);
    push(v, w.p_WCm_m);
    push(v, w.linear_momentum_W_Ns);
    push(v, w.angular_momentum_W_Nms);
    v.push_back(w.kinetic_energy_J);
  }
  for (const auto& e : elements_) e->channel_values(v);
  if (groups_.crash) {
    // The step's accelerations belong to the step's start time, like its loads.
    const Eigen::Vector3d frame_accel = frame_accel_W_mps2_(step.before.time_s);
    v.push_back(frame_accel.x() / kStandardGravity);
    for (const int k : accelerometer_links_)
      push(v,
           s.links[k].R_WS.transpose() * (step.accel_W_mps2[k] + frame_accel) / kStandardGravity);
    for (const int k : section_links_) {
      const bool head = articulation_.links[k].segment == body::Segment::head;
      const SectionLoad load = section_load(
          articulation_, k, step.before, step.loads, step.accel_W_mps2, step.alpha_W_rad_s2,
          head ? std::optional<Eigen::Vector3d>(kOccipitalCondyleInHead_m) : std::nullopt);
      push(v, load.force_N);
      push(v, load.moment_Nm);
    }
    for (std::size_t i = 0; i < knee_links_.size(); ++i)
      push(v, joint_centre_W(s, knee_links_[i]) - knee_start_W_m_[i]);
  }
}

}  // namespace occsim::engine
