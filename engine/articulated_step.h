// One time step of a Bullet btMultiBody on its own (no constraints, contacts or world gravity:
// occsim applies every force itself): what Bullet 3.24's btMultiBodyDynamicsWorld::stepSimulation
// (dt, 0) does to it, less what serves only the world's collision detection (predicted
// transforms, islands, broadphase). Featherstone's articulated-body algorithm gives the
// accelerations a under the forces and torques added since the last step and updates the
// velocities, v += a dt; the positions follow with the new velocities (semi-implicit Euler);
// the added forces are cleared. Bit for bit the world's result (tests/engine/bullet_platform_test).
#pragma once

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace occsim::engine {

// The articulated-body algorithm's work arrays, kept from step to step.
struct ArticulatedStepScratch {
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
};

// Advances mb by dt (s) under the forces and torques added to it since the last step.
void step_articulated_body(btMultiBody& mb, double dt_s, ArticulatedStepScratch& scratch);

}  // namespace occsim::engine
