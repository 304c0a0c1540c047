#include "engine/articulated_step.h"

namespace occsim::engine {

void step_articulated_body(btMultiBody& mb, double dt_s, ArticulatedStepScratch& scratch) {
  // btMultiBodyDynamicsWorld::solveExternalForces, solveInternalConstraints and
  // integrateMultiBodyTransforms, in their order, for a body with nothing to solve.
  mb.clearConstraintForces();
  mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(dt_s, scratch.r, scratch.v, scratch.m,
                                                          /*isConstraintPass=*/false,
                                                          /*jointFeedbackInWorldSpace=*/false,
                                                          /*jointFeedbackInJointFrame=*/false);
  mb.processDeltaVeeMultiDof2();
  mb.addSplitV();
  mb.stepPositionsMultiDof(dt_s);
  mb.substractSplitV();
  // btMultiBodyDynamicsWorld::clearForces.
  mb.clearForcesAndTorques();
}

}  // namespace occsim::engine
