#include "engine/self_contact.h"

namespace occsim::engine {
namespace {

// The abdomen's soft tissue against a thigh (starting values): about 20 kN/m over the first
// 50 mm and 3 kN at 90 mm, of the order of PMHS abdomen responses to bar and belt loading (2-4
// kN at 80-120 mm), then 800 kN/m once it is pressed to half of Hanavan's 0.21 m torso depth
// (against the spine); unloading 5x steeper, damping a quarter of critical for a 10 kg thigh on
// 20 kN/m, friction of skin on clothing.
ContactCharacteristic abdomen_characteristic() {
  ContactCharacteristic c;
  c.deflection_m = {0, 0.05, 0.09, 0.11};
  c.force_N = {0, 1000, 3000, 19000};
  c.unloading_stiffness_N_per_m = 5 * (19000.0 - 3000.0) / 0.02;
  c.damping_Ns_per_m = 200;
  c.damping_ramp_m = 0.05;
  c.friction_coefficient = 0.3;
  return c;
}

}  // namespace

std::vector<ContactSurface> self_contact_surfaces(const body::BodyModel& model,
                                                  const Articulation& a) {
  const int lower = a.link_of(body::Segment::lower_torso);
  const int r_thigh = a.link_of(body::Segment::r_thigh);
  const int l_thigh = a.link_of(body::Segment::l_thigh);
  if (lower < 0 || r_thigh < 0 || l_thigh < 0) return {};
  const auto& c =
      std::get<body::EllipticalCylinder>(model.segment(body::Segment::lower_torso).solid);
  // The front face of the cylinder (x forward, z down its axis), as wide as the torso is.
  ContactSurface abdomen;
  abdomen.name = "abdomen";
  abdomen.faces = {{Eigen::Vector3d(c.semi_axis_x_m, 0, 0), Eigen::Vector3d::UnitX(),
                    Eigen::Vector3d::UnitZ(), Eigen::Vector2d(c.length_m / 2, c.semi_axis_y_m)}};
  abdomen.characteristic = abdomen_characteristic();
  abdomen.carrier = lower;
  abdomen.acts_on = {r_thigh, l_thigh};
  return {abdomen};
}

}  // namespace occsim::engine
