// A test impactor: the striker of a pendulum near the bottom of its swing (or a guided ram), a
// rigid flat face of mass m travelling along a fixed axis n (W, unit), as in the thoracic
// pendulum tests of Kroell and of Haffner. At the start of the event (t = 0) its face touches the
// struck segment's surface point P and moves at v0 along n; before that (settling) it waits clear
// of the body. Its one load is the tissue's reaction to the deflection the face has pushed in,
//   d = max(0, (p_face - p_P) . n)  (m),
// through a soft-tissue law (restraints/soft_tissue.h; the scene gives the chest's, the thorax the
// belts press), F = tissue(d, dd/dt) >= 0, on the segment at P along +n and on the impactor along
// -n, so that the two exchange equal impulses (the pair's momentum is conserved):
//   m dv/dt = -F,  ds/dt = v,  p_face = p_face(0) + s n,
// stepped with the body (semi-implicit Euler, the velocity first, as Bullet steps the body).
// Gravity and the vehicle's pulse do not act on it: the pendulum's arm carries its weight, and
// the test stands still.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/force_element.h"
#include "restraints/soft_tissue.h"

namespace occsim::restraints {

// How far behind its face the impactor's drawn arm reaches, in face diameters (a pendulum's
// striker is a cylinder about twice as long as it is wide).
inline constexpr double kImpactorDrawnLength = 2.0;

struct ImpactorSpec {
  int link = -1;                                       // the struck segment's link
  Eigen::Vector3d p_S_m = Eigen::Vector3d::Zero();     // P on its surface, segment frame
  Eigen::Vector3d axis_W = -Eigen::Vector3d::UnitX();  // n, unit: the direction of travel
  double mass_kg = 23.5;
  double speed_mps = 4.3;          // v0 along n at t = 0
  double face_diameter_m = 0.152;  // drawn only (the face is flat and bears at P)
  double time_step_s = 1e-4;       // the body's step
  SoftTissueSpec tissue{};         // its depth from the struck segment
};

class Impactor : public engine::ForceElement {
 public:
  explicit Impactor(ImpactorSpec spec);
  // From t = 0: first steps the impactor over the step just taken under the force the body took
  // with it (add_loads is called once a step), then adds the tissue's reaction at P on the
  // struck link (W).
  void add_loads(const engine::BodyState& state, engine::Loads& loads) override;
  // Channels: impactor_force_unfiltered_N (F), impactor_deflection_unfiltered_mm (d),
  // impactor_speed_mps (v along n) and impactor_travel_mm (s), as of the last add_loads.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // Appends the face's centre and a point of the arm behind it (W; before t = 0, where it will
  // strike).
  void drawn_points_W(const engine::BodyState& state,
                      std::vector<Eigen::Vector3d>& out) const override;
  // Returns the impactor's velocity along n (m/s).
  double speed_mps() const { return v_mps_; }
  // Returns the last force on the body (N, along n).
  double force_N() const { return tissue_.last_force_N(); }

 private:
  // Returns P in W at the state.
  Eigen::Vector3d struck_point_W(const engine::BodyState& state) const;
  ImpactorSpec spec_;
  SoftTissue tissue_;
  bool started_ = false;
  Eigen::Vector3d p_face0_W_m_ = Eigen::Vector3d::Zero();  // the face's centre at t = 0
  double s_m_ = 0;                                         // its travel along n since t = 0
  double v_mps_ = 0;                                       // its velocity along n (0 until t = 0)
};

}  // namespace occsim::restraints
