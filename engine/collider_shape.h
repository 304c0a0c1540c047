// Bullet collision shapes shaped like Hanavan's solids.
#pragma once

#include <memory>

#include "body/solids.h"

class btCollisionShape;

namespace occsim::engine {

// Hull shapes get this margin (m) instead of Bullet's 0.04 m default, which would inflate a
// wrist-sized frustum by 40 mm; 1 mm is below Hanavan's dimensional resolution.
inline constexpr double kColliderMarginM = 0.001;

// Returns a collision shape for the solid, centred on its centroid in the solid frame: a sphere
// for the hand, convex hulls of rings of points for the ellipsoid, cylinders and frusta.
std::unique_ptr<btCollisionShape> collider_shape(const body::Solid& solid);

}  // namespace occsim::engine
