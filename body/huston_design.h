// Huston's 17-segment body (Principles of Biomechanics, 2009, figure 15.1 and the appendix) as a
// body model: his segment masses (Table A.2) and joint centres (Table A.3, the segment origins)
// with solids in Hanavan's way, since the seed has no mass-centre or inertia tables (A.4, A.5).
//
// Standing reference posture, heights above the soles (A stature):
//   ankle centre at 0.039 A and foot length 0.152 A (Winter, Biomechanics and Motor Control of
//   Human Movement, 2009, figure 4.1, for the foot Huston's tables do not dimension); every other
//   joint from the pelvis origin by Huston's origins; the vertex at A.
// Solids (B frame: x forward, y right, z down; each with Hanavan's density for that segment in
// the `proportions` subject, i.e. his Barter mass over his solid's volume):
//   lower torso  elliptical cylinder from the lumbar joint down to the seat plane, F (sitting
//                height) below the vertex; half breadth: the hip joint's offset plus the
//                thigh's proximal radius (Hanavan's hip socket sits that far inside the side);
//   middle torso elliptical cylinder between lumbar and thoracolumbar joints; half breadth:
//                Hanavan's half waist breadth (WAISB);
//   upper torso  elliptical cylinder between thoracolumbar and lower-neck (C7/T1) joints; half
//                breadth: the shoulder joints' offset (it carries the shoulder girdle);
//   each torso's depth is what makes its volume carry its mass: a = m / (rho pi b L);
//   neck         circular cylinder between C7/T1 and the occipital condyles, radius from mass;
//   head         ellipsoid of revolution, vertical semi-axis 0.065 A (half the head height,
//                chin to vertex, 0.130 A: Drillis and Contini 1966), top at the vertex;
//                horizontal semi-axes from mass;
//   arm, forearm, thigh, shank  frusta joint to joint, with Hanavan's radius ratio RR/R for the
//                segment and R from mass;
//   hand         sphere from mass, hanging from the wrist (Hanavan's);
//   foot         Hanavan's frustum (heel radius half the ankle height, centroid at .429 of the
//                foot length), its centre of mass below the ankle as Hanavan places it.
// Joint pivots in each segment's frame are the joint centres less the centres of mass.
#pragma once

#include <array>
#include <string>

#include <Eigen/Core>

#include "body/anthropometry.h"
#include "body/body_model.h"
#include "body/huston_tables.h"

namespace occsim::body {

// One subject for Huston's model, SI.
struct HustonSubject {
  std::string name;
  bool female = false;
  double stature_m = 0;                                       // A
  double sitting_height_m = 0;                                // F
  std::array<double, kHustonSegmentCount> segment_mass_kg{};  // Huston's numbering
  // Segment origins (joint centres) in the adjacent lower-numbered segment's frame (Huston's
  // axes: x forward, y left, z up), m.
  std::array<Eigen::Vector3d, kHustonSegmentCount> origin_m;

  // Returns the sum of the segment masses (kg).
  double mass_kg() const;
};

// Returns the subject of one of Huston's tables (units converted in body/units.h).
HustonSubject huston_subject(const HustonSubjectTable& table);

// Returns a subject of this stature (m) and mass (kg) from Huston's three composites of that
// sex: segment origins, sitting height and mass fractions interpolated linearly in stature
// between the two that bracket it (the nearest end outside 5th-95th), then origins and sitting
// height scaled by stature / the proportions' stature and the masses by the requested mass.
// The request must have no stature_mass_problems.
HustonSubject huston_subject_from_stature_mass(double stature_m, double mass_kg, bool female);

// Returns Huston's 17-segment model of the subject; `proportions` (a Hanavan subject of the same
// stature and mass, body/stature_mass_subject.h) gives the segment densities, the limbs' taper and
// the waist breadth. Throws BodyModelError if the result fails check_body_model or a joint falls
// outside its solids' layout (a seat plane above the hips, say).
BodyModel design_huston_body(const HustonSubject& subject, const Anthropometry& proportions);

}  // namespace occsim::body
