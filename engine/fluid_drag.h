// Fluid drag on a segment (Huston eq. 15.7, after Gallenstein and Huston): a force through the
// segment's centroid, perpendicular to its long axis, of magnitude D = C V^2 sin^2(alpha), where
// V is the fluid's velocity relative to the centroid and alpha its angle to the axis. So
// D = C |V_perp|^2 along V_perp, the part of V perpendicular to the axis.
//
// C = rho Cd A / 2, with A the segment's area projected on a plane perpendicular to V_perp:
// (R + RR) L for a frustum, 2 h L for an elliptical cylinder (h its half-width across the flow),
// pi h c for the ellipsoidal head and pi r^2 for the spherical hand (which has no axis: all of V
// counts).
#pragma once

#include <Eigen/Core>

#include "body/solids.h"

namespace occsim::engine {

struct FluidProperties {
  double density_kg_m3 = 1000;    // fresh water
  double drag_coefficient = 1.2;  // Cd of a circular cylinder in cross flow, subcritical Re
};

// Returns the drag force (N) on a segment, in the frame where R_WS and the velocities are given:
// R_WS the segment's orientation, v_centroid and v_fluid the velocities of its centroid and of
// the fluid (m/s).
Eigen::Vector3d drag_force_N(const body::Solid& solid, const Eigen::Matrix3d& R_WS,
                             const Eigen::Vector3d& v_centroid_mps,
                             const Eigen::Vector3d& v_fluid_mps, const FluidProperties& fluid);

// Returns the area (m^2) of the solid projected along a flow direction perpendicular to its axis
// (unit vector, solid frame, z component zero; ignored for a sphere).
double projected_area_m2(const body::Solid& solid, const Eigen::Vector3d& flow_dir_S);

}  // namespace occsim::engine
