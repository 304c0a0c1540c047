#include "engine/recorder.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <string_view>

#include "channels/huge_pages.h"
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
// Each name is recorded at the first of its joints the body has: huston17's upper_neck joint is
// at the occipital condyles and its neck joint at C7/T1; hanavan15's neck joint (T1) carries the
// head and neck together and gives the upper-neck load once moved to the condyles.
constexpr std::pair<const char*, std::array<body::Joint, 2>> kSections[] = {
    {"upper_neck", {body::Joint::upper_neck, body::Joint::neck}},
    {"lower_neck", {body::Joint::neck, body::Joint::neck}},
    {"lumbar", {body::Joint::lumbar, body::Joint::lumbar}}};

// Returns true for hanavan15's neck joint, whose child is the head (with the neck in it).
bool head_on_t1(const Articulation& a, int k) {
  return a.links[k].segment == body::Segment::head && *a.links[k].joint == body::Joint::neck;
}

// Hanavan's head ellipsoid takes in the neck; the upper-neck load is taken about the occipital
// condyles, placed as in the Hybrid III 50th male: about 2 cm behind and 5 cm below the head's
// centre of mass (head frame: x forward, z down).
const Eigen::Vector3d kOccipitalCondyleInHead_m(-0.02, 0.0, 0.05);

void add_xyz(std::vector<std::string>& names, const std::string& stem, const std::string& unit) {
  for (const char* axis : {"x", "y", "z"}) names.push_back(stem + axis + "_" + unit);
}

// Returns room for n more values at the end of v, which grows by n (one growth for a group of
// channels instead of one per value: a tenth of the recorder's instructions went to inserting).
double* grow(std::vector<double>& v, std::size_t n) {
  const std::size_t at = v.size();
  v.resize(at + n);
  return v.data() + at;
}

// Writes x's components at p; returns the place after them.
double* put(double* p, const Eigen::Vector3d& x) {
  p[0] = x.x();
  p[1] = x.y();
  p[2] = x.z();
  return p + 3;
}

}  // namespace

Recorder::Recorder(const Articulation& a, ChannelGroups groups,
                   const std::vector<std::unique_ptr<ForceElement>>& elements,
                   std::function<Eigen::Vector3d(double)> frame_accel_W_mps2, CrashSensors sensors)
    : articulation_(a),
      groups_(groups),
      elements_(elements),
      frame_accel_W_mps2_(std::move(frame_accel_W_mps2)),
      sensors_(std::move(sensors)) {
  anatomical_axes_.assign(a.links.size(), Eigen::Matrix3d::Identity());
  for (std::size_t k = 1; k < a.links.size(); ++k)
    anatomical_axes_[k] = anatomical_from_joint_coordinates(*a.links[k].joint);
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
    // Joint loads on the distal body, in the child segment's frame (x forward, y right, z along
    // the segment away from the torso, standing), moments about the joint centre.
    for (std::size_t k = 1; k < a.links.size(); ++k) {
      const std::string joint(body::name_of(*a.links[k].joint));
      for (const char* c : {"_Fx_N", "_Fy_N", "_Fz_N", "_Mx_Nm", "_My_Nm", "_Mz_Nm"})
        n.push_back(joint + c);
    }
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
        accelerometers_.push_back({k, Eigen::Vector3d::Zero()});
        add_xyz(n, std::string(name) + "_a", "unfiltered_g");
      }
    }
    const int chest = a.link_of(body::Segment::upper_torso);
    if (sensors_.t8_in_upper_torso_m && chest >= 0) {
      accelerometers_.push_back({chest, *sensors_.t8_in_upper_torso_m});
      add_xyz(n, "t8_a", "unfiltered_g");
    }
    for (const auto& [name, joints] : kSections) {
      const int k = a.link_of(joints[0]) >= 0 ? a.link_of(joints[0]) : a.link_of(joints[1]);
      // hanavan15 has no lower neck: its neck joint is the upper neck's.
      if (k >= 0 && !(std::string_view(name) == "lower_neck" && head_on_t1(a, k))) {
        section_links_.push_back(k);
        add_xyz(n, std::string(name) + "_f", "unfiltered_N");
        add_xyz(n, std::string(name) + "_m", "unfiltered_Nm");
      }
    }
    // Femur load cells: the axial force, SAE J211 sign (tension positive: the thigh's z axis
    // points to the knee, so tension pulls the part beyond the cut toward the hip, -z).
    for (const MidShaftCut& cut : sensors_.femurs)
      n.push_back(std::string(body::name_of(a.links[cut.link].segment)).substr(0, 2) +
                  "femur_fz_unfiltered_N");
    // Excursions: the knee joint centres; T1 at the neck joint, on top of Hanavan's rigid upper
    // torso; the H-point midway between the hip joint centres.
    using body::Joint;
    const std::pair<const char*, std::vector<Joint>> landmarks[] = {
        {"r_knee", {Joint::r_knee}},
        {"l_knee", {Joint::l_knee}},
        {"t1", {Joint::neck}},
        {"h_point", {Joint::r_hip, Joint::l_hip}}};
    for (const auto& [name, joints] : landmarks) {
      Landmark l;
      for (Joint j : joints)
        if (const int k = a.link_of(j); k >= 0) l.joint_links.push_back(k);
      if (l.joint_links.size() != joints.size()) continue;
      landmarks_.push_back(l);
      add_xyz(n, std::string(name) + "_", "m");
    }
  }
}

Eigen::Vector3d Recorder::landmark_W(const BodyState& s, const Landmark& l) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const int k : l.joint_links) sum += joint_centre_W_m(articulation_, s, k);
  return sum / static_cast<double>(l.joint_links.size());
}

void Recorder::reserve(std::size_t samples) {
  // With room for the channels post-processing derives and appends (a crash run's criteria
  // inputs: 6 % more), which then widen the table where it is (Channels::add_columns).
  const std::size_t width = channels_.names.size();
  channels_.values.reserve(samples * (width + width / 8 + 8));
  advise_huge_pages(channels_.values.data(), channels_.values.capacity() * sizeof(double));
}

void Recorder::sample(const BodyState& s, const StepRecord& step,
                      const WholeBodyMotion* whole_body) {
  if (p_start_W_m_.empty()) {
    for (const LinkState& ls : s.links) p_start_W_m_.push_back(ls.p_WScm_m);
    for (Landmark& l : landmarks_) l.start_W_m = landmark_W(s, l);
  }
  std::vector<double>& v = channels_.values;
  v.push_back(s.time_s);
  const std::size_t joints_n = s.links.size() - 1;
  if (groups_.segments) {
    double* p = grow(v, 16 * segment_order_.size());
    for (const int k : segment_order_) {
      const LinkState& ls = s.links[k];
      p = put(p, ls.p_WScm_m - p_start_W_m_[k]);
      const Eigen::Quaterniond q(ls.R_WS);
      *p++ = q.w();
      p = put(p, q.vec());
      p = put(p, ls.v_WScm_mps);
      p = put(p, ls.w_WS_rad_s);
      p = put(p, step.accel_W_mps2[k]);
    }
  }
  if (groups_.joints) {
    double* p = grow(v, 6 * joints_n);
    for (std::size_t k = 1; k < s.links.size(); ++k)
      p = put(p, kDegPerRad * (anatomical_axes_[k] * s.joints[k].q_rad));
    for (std::size_t k = 1; k < s.links.size(); ++k)
      p = put(p, anatomical_axes_[k] * step.loads.joint_torque_C_Nm[k]);
  }
  std::vector<SectionLoad>& joints = joint_loads_;
  if (groups_.joints || groups_.crash)
    joint_loads(articulation_, step.before, step.loads, step.accel_W_mps2, step.alpha_W_rad_s2,
                joints);
  if (groups_.joints) {
    double* p = grow(v, 6 * joints_n);
    for (std::size_t k = 1; k < s.links.size(); ++k) {
      p = put(p, joints[k].force_N);
      p = put(p, joints[k].moment_Nm);
    }
  }
  if (groups_.whole_body) {
    const WholeBodyMotion w = whole_body ? *whole_body : whole_body_motion(articulation_, s);
    double* p = grow(v, 10);
    p = put(p, w.p_WCm_m);
    p = put(p, w.linear_momentum_W_Ns);
    p = put(p, w.angular_momentum_W_Nms);
    *p = w.kinetic_energy_J;
  }
  for (const auto& e : elements_) e->channel_values(v);
  if (groups_.crash) {
    // The step's accelerations belong to the step's start time, like its loads.
    const Eigen::Vector3d frame_accel = frame_accel_W_mps2_(step.before.time_s);
    double* p = grow(v, 1 + 3 * accelerometers_.size() + 6 * section_links_.size() +
                            sensors_.femurs.size() + 3 * landmarks_.size());
    *p++ = frame_accel.x() / kStandardGravity;
    // A point P of a rigid body: a_P = a_cm + alpha x r + w x (w x r), r from the centre of mass.
    for (const Accelerometer& m : accelerometers_) {
      const LinkState& ls = s.links[m.link];
      const Eigen::Vector3d r_W = ls.R_WS * m.p_S_m;
      const Eigen::Vector3d a_W = step.accel_W_mps2[m.link] +
                                  step.alpha_W_rad_s2[m.link].cross(r_W) +
                                  ls.w_WS_rad_s.cross(ls.w_WS_rad_s.cross(r_W));
      p = put(p, ls.R_WS.transpose() * (a_W + frame_accel) / kStandardGravity);
    }
    for (const int k : section_links_) {
      const SectionLoad load = head_on_t1(articulation_, k) ? moved_to(joints[k], articulation_, k,
                                                                       kOccipitalCondyleInHead_m)
                                                            : joints[k];
      p = put(p, load.force_N);
      p = put(p, load.moment_Nm);
    }
    for (const MidShaftCut& cut : sensors_.femurs)
      *p++ = -mid_shaft_force_N(articulation_, cut, step.before, step.loads, step.accel_W_mps2,
                                step.alpha_W_rad_s2, sensors_.gravity_W_mps2 - frame_accel)
                  .z();
    for (const Landmark& l : landmarks_) p = put(p, landmark_W(s, l) - l.start_W_m);
  }
}

}  // namespace occsim::engine
