// Airbags as force elements: each bag is a uniform-pressure control volume
// (restraints/airbag_gas.h) in an unfolding ellipsoid fixed to the vehicle
// (restraints/airbag_shape.h). The body's solids are sampled (body/solid_samples.h) and each
// sample counts inside the bag with a weight w that ramps from 0 to 1 across a band of
// kAirbagBandM about the bag's surface (so loads never jump as a sample crosses it):
//   gas volume  V = max(V_free(t) - sum_cells w v, kMinVolumeFraction V_full)   (penetration),
//     but no more than the gas held fills at ambient pressure (fabric holds no suction: a bag
//     unfolds only as fast as gas arrives, and one the occupant leaves hangs slack);
//   force on a segment  F = -(P - P_ambient)+ sum_patches w f A n   (n the body's outward normal),
// with its moment about the segment's centre of mass: the gauge pressure over the part of the
// segment's surface inside the bag that faces into it, where the fabric wraps the body. The
// facing weight f ramps from 1 to 0 as the cosine between n and the bag's outward normal there
// goes from -kFacingBand to +kFacingBand: fabric pressed in by a segment leaves it at its
// silhouette, so a segment's side turned away from the bag is not loaded, and a segment pushed
// deep into the bag is pushed back out by the pressure over its front (never swallowed).
// Friction of the fabric on the body and the fabric's mass are not modelled; the vehicle takes
// the reaction. Nothing happens before the bag fires.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/solid_samples.h"
#include "engine/articulation.h"
#include "engine/force_element.h"
#include "restraints/airbag_gas.h"
#include "restraints/airbag_shape.h"

namespace occsim::restraints {

struct AirbagSpec {
  std::string name;                // channels airbag_<name>_...
  std::string kind = "passenger";  // passenger, driver or knee: where its defaults came from
  AirbagShapeSpec shape;
  AirbagGasSpec gas;
};

// Width (m) of the band across the bag's surface over which a sample's weight ramps in.
inline constexpr double kAirbagBandM = 0.02;
// Half-width of the cosine band over which a patch's facing weight ramps (about 6 degrees).
inline constexpr double kFacingBand = 0.1;
// Spacing (m) of the body's surface patches (they carry the force) and of its volume cells (they
// only take volume from the gas: a 4 cm cell is 5e-4 of a 120 L bag).
inline constexpr double kAirbagPatchSpacingM = 0.02;
inline constexpr double kAirbagCellSpacingM = 0.04;
// Least gas volume, as a fraction of the bag's full volume (a body cannot empty the bag).
inline constexpr double kMinVolumeFraction = 0.05;

// The part of a solid inside a bag: its weighted volume (m^3), the vector area of its surface
// the fabric covers (m^2, W, along the body's outward normals) and that area's moment about the
// solid's centroid (m^3, W).
struct BagOverlap {
  double volume_m3 = 0;
  Eigen::Vector3d area_W_m2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_W_m3 = Eigen::Vector3d::Zero();
};

// Returns the overlap with ellipsoid e of a solid's samples (its frame S) placed at R_WS, p_WS_m.
BagOverlap bag_overlap(const AirbagEllipsoid& e, const body::SolidSamples& samples,
                       const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& p_WS_m);

class Airbags : public engine::ForceElement {
 public:
  // The bags, acting on every segment of the articulation.
  Airbags(const body::BodyModel& model, const engine::Articulation& a,
          std::vector<AirbagSpec> bags);
  // Advances every fired bag's gas to this state's time and adds its pressure loads.
  void add_loads(const engine::BodyState& state, engine::Loads& loads) override;
  // Channels per bag: airbag_<name>_pressure_kPa (gauge), _volume_L, _gas_mass_g,
  // _temperature_K, _inflow_g_per_s, _vent_flow_g_per_s, _leak_flow_g_per_s, _unfolded (0-1),
  // and _<segment>_N (the magnitude of the bag's force on each segment).
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;

 private:
  struct Bag {
    AirbagSpec spec;
    AirbagGas gas;
    AirbagGasState state;
    double unfolded = 0;
    bool fired = false;
    double last_time_s = 0;
    std::vector<Eigen::Vector3d> force_W_N;  // per link
  };
  std::vector<body::SolidSamples> samples_;  // per link, segment frame
  std::vector<double> bounding_radius_m_;    // per link
  std::vector<std::string> segment_names_;   // per link
  std::vector<Bag> bags_;
  std::vector<BagOverlap> overlaps_;  // per link, of the bag being stepped (kept to reuse memory)
};

}  // namespace occsim::restraints
