// Contact between the segments' Hanavan solids and the vehicle's interior surfaces, in the spirit
// of MADYMO's contact characteristics.
//
// A surface is a plane (optionally bounded to a rectangle) in W with an outward normal n. A
// solid penetrates it by delta = the depth of its deepest point (its support point along -n).
// The force acts at that point for the smooth head and hands; for solids with flat ends and
// straight sides it acts at the depth-weighted centre of the penetrating rim points, so that a
// face or a side lying on the plane is loaded at its middle instead of at a corner that would
// flip from step to step. The normal force is
//   loading:   F = f(delta), a piecewise-linear force-deflection curve;
//   unloading: F = max(0, f(delta_max) - k_u (delta_max - delta)), with delta_max the deepest
//              penetration so far (hysteresis: reloading climbs the same line back to f);
// plus damping c * d(delta)/dt, and the total never pulls. Friction opposes the sliding velocity
// at the point: mu F_n v / sqrt(v^2 + v_s^2). Below the smoothing speed v_s friction acts as a
// viscous force of coefficient mu F_n / v_s; explicit integration needs that coefficient times
// dt below the segment's mass, so v_s = max(1 mm/s, 4 mu F_n dt / m) (a quarter of the limit).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/force_element.h"

namespace occsim::engine {

struct ContactCharacteristic {
  std::vector<double> deflection_m;  // increasing, starting at 0
  std::vector<double> force_N;       // loading force at each deflection (extrapolated linearly)
  double unloading_stiffness_N_per_m = 0;  // k_u; must be >= the curve's slopes
  double damping_Ns_per_m = 0;
  double friction_coefficient = 0;
};

// Contact is only felt within a surface's thickness: a segment deeper than that is behind the
// surface (it came round the edge of a bounded panel, or under the seat), not in it.
struct ContactSurface {
  std::string name;
  Eigen::Vector3d point_W_m;          // a point of the plane (the rectangle's centre)
  Eigen::Vector3d normal_W;           // unit, pointing out of the surface toward the occupant
  Eigen::Vector3d u_W;                // unit, in the plane: the rectangle's first axis
  Eigen::Vector2d half_size_m{0, 0};  // half extents along u and n x u; 0 = unbounded
  double thickness_m = 0.2;           // deepest penetration that still counts as contact
  ContactCharacteristic characteristic;
};

// Returns the loading force (N) of a characteristic at deflection delta (m).
double loading_force_N(const ContactCharacteristic& c, double delta_m);

class Contacts : public ForceElement {
 public:
  // Contact between every segment of `a` and every surface, integrated with time step dt.
  Contacts(const body::BodyModel& model, const Articulation& a, std::vector<ContactSurface> s,
           double time_step_s);
  // Adds the contact forces (at the contact points, with their moments).
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels: the resultant force each surface exerts, contact_<surface>_N.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // Returns the total normal plus friction force each surface applied in the last add_loads, W.
  const std::vector<Eigen::Vector3d>& surface_forces_W_N() const { return surface_force_; }

 private:
  std::vector<ContactSurface> surfaces_;
  std::vector<body::Solid> solids_;                 // per link
  std::vector<std::vector<Eigen::Vector3d>> rims_;  // per link, solid frame
  std::vector<double> bounding_radius_m_;           // per link: no point of the solid is farther
  std::vector<double> mass_kg_;                     // per link
  double time_step_s_;
  std::vector<double> max_penetration_;  // per (link, surface): hysteresis memory
  std::vector<Eigen::Vector3d> surface_force_;
};

}  // namespace occsim::engine
