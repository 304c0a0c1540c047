// A link driven along a prescribed motion, as a sled test drives a head-neck model's T1 with its
// measured T1 motion: from t = 0 a point P of the link follows
//   p*(t) = p0 + d(t)   and the link's orientation   R*(t) = R_y(pitch(t)) R0,
// p0 and R0 the link's at t = 0 (after settling), d and pitch from a table (linear between its
// rows, held after the last) smoothed by a 5 ms centred moving average (-3 dB near 90 Hz, about
// CFC 60: filmed displacement, differentiated twice by a stiff drive, is otherwise noise), R_y a
// rotation about W's y axis. A stiff spring-damper on the
// error does it, scaled by the link's own mass and inertia to natural frequency f and damping
// ratio zeta, on the centre of mass's target c* = p* - R* r_P (r_P: P from the centre of mass):
//              F = m (w^2 (c* - c) + 2 zeta w (dc*/dt - v)) at the centre of mass,
//              tau = I_W (w^2 phi + 2 zeta w (w* - w)),  phi = rotation vector of R* R^T,
// w = 2 pi f; the targets' rates v*, w* by central differences of the table over 0.1 ms.
// Nothing acts before spec.start_s (t = 0 by default).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/articulation.h"
#include "engine/force_element.h"

namespace occsim::engine {

// A motion relative to the start: rows of time, the point's displacement and the pitch.
struct PrescribedPath {
  std::vector<double> time_s;
  std::vector<double> dx_m, dy_m, dz_m;  // displacement of the point, W
  std::vector<double> pitch_rad;         // rotation about W's y axis
};

struct LinkDriveSpec {
  int link = -1;
  Eigen::Vector3d point_S_m = Eigen::Vector3d::Zero();  // P in the link's frame
  PrescribedPath path;
  std::string name = "drive";  // channels <name>_error_mm, <name>_error_deg
  double frequency_hz = 300;   // stiff against the body it carries: 0.1 mm at 6 kN on 20 kg
  double damping_ratio = 1;
  // The drive acts from this time on, the path's t = 0 at the pose it first meets (-infinity:
  // from the start of settling, a hold).
  double start_s = 0;
};

class LinkDrive : public ForceElement {
 public:
  LinkDrive(const Articulation& a, LinkDriveSpec spec);
  // Adds the drive's force at P and its torque on the link (nothing before t = 0).
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels: <name>_error_mm (|p* - p_P|, P's error) and <name>_error_deg (|phi|) of the last
  // add_loads.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // The pose it holds the path's start at: started, p0 (W, m), R0 row by row (13 words).
  std::string state_kind() const override { return "link_drive"; }
  std::vector<double> state_words() const override;
  bool restore_state_words(const std::vector<double>& words) override;
  // Returns P's position at the path's start (W, m), once started.
  const Eigen::Vector3d& anchor_W_m() const { return p0_W_m_; }

 private:
  // Returns the target displacement (m, W) and pitch (rad) at t.
  Eigen::Vector3d displacement_W_m(double t_s) const;
  double pitch_rad(double t_s) const;
  LinkDriveSpec spec_;
  PrescribedPath smooth_;  // the path resampled every 0.1 ms and smoothed
  double mass_kg_;
  Eigen::Vector3d inertia_S_kg_m2_;
  bool started_ = false;
  Eigen::Vector3d p0_W_m_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R0_WS_ = Eigen::Matrix3d::Identity();
  double error_m_ = 0, error_rad_ = 0;
};

}  // namespace occsim::engine
