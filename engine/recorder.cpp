#include "engine/recorder.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/joint_angles.h"
#include "engine/whole_body_motion.h"

namespace occsim::engine {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;
// Values per link in the segment group: position 3, quaternion 4, velocity 3, angular velocity 3,
// acceleration 3, in that order.
constexpr std::size_t kAccelInSegment = 13;
constexpr std::size_t kPerSegment = 16;

void add_xyz(std::vector<std::string>& names, const std::string& stem, const std::string& unit) {
  for (const char* axis : {"x", "y", "z"}) names.push_back(stem + axis + "_" + unit);
}

void push(std::vector<double>& v, const Eigen::Vector3d& x) {
  v.insert(v.end(), {x.x(), x.y(), x.z()});
}

}  // namespace

Recorder::Recorder(const Articulation& a, ChannelGroups groups)
    : articulation_(a), groups_(groups) {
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
}

void Recorder::sample(const BodyState& s, const std::vector<Eigen::Vector3d>& accel_W_mps2,
                      const Loads& loads) {
  std::vector<double>& v = channels_.values;
  v.push_back(s.time_s);
  if (groups_.segments) {
    for (const int k : segment_order_) {
      const LinkState& ls = s.links[k];
      push(v, ls.p_WScm_m);
      const Eigen::Quaterniond q(ls.R_WS);
      v.insert(v.end(), {q.w(), q.x(), q.y(), q.z()});
      push(v, ls.v_WScm_mps);
      push(v, ls.w_WS_rad_s);
      push(v, accel_W_mps2[k]);
    }
  }
  if (groups_.joints) {
    for (std::size_t k = 1; k < s.links.size(); ++k) {
      const Eigen::Matrix3d P = anatomical_from_rotation_vector(*articulation_.links[k].joint);
      push(v, kDegPerRad * (P * s.joints[k].phi_rad));
    }
    for (std::size_t k = 1; k < s.links.size(); ++k) {
      const Eigen::Matrix3d P = anatomical_from_rotation_vector(*articulation_.links[k].joint);
      push(v, P * loads.joint_torque_C_Nm[k]);
    }
  }
  if (groups_.whole_body) {
    const WholeBodyMotion w = whole_body_motion(articulation_, s);
    push(v, w.p_WCm_m);
    push(v, w.linear_momentum_W_Ns);
    push(v, w.angular_momentum_W_Nms);
    v.push_back(w.kinetic_energy_J);
  }
}

void Recorder::set_last_accelerations(const std::vector<Eigen::Vector3d>& accel_W_mps2) {
  if (!groups_.segments || channels_.rows() == 0) return;
  const std::size_t row = (channels_.rows() - 1) * channels_.names.size();
  for (std::size_t n = 0; n < segment_order_.size(); ++n)
    for (int i = 0; i < 3; ++i)
      channels_.values[row + 1 + n * kPerSegment + kAccelInSegment + i] =
          accel_W_mps2[segment_order_[n]][i];
}

}  // namespace occsim::engine
