// The build uses Bullet in double precision: the headers and the linked libraries agree; and
// occsim's step of its articulated body is Bullet's multibody world's (engine/articulated_step.h).
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <btBulletDynamicsCommon.h>
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "engine/articulated_step.h"

TEST_CASE("Bullet is built and linked in double precision") {
  static_assert(sizeof(btScalar) == sizeof(double), "BT_USE_DOUBLE_PRECISION must be defined");

  // A free-falling sphere in a world from the linked libraries: with a precision mismatch between
  // headers and libraries the object layouts disagree and the result is garbage or a crash.
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  const double g = 9.81;
  world.setGravity(btVector3(0, 0, -g));
  btSphereShape shape(0.1);
  btDefaultMotionState motion(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 0)));
  btRigidBody body(
      btRigidBody::btRigidBodyConstructionInfo(1.0, &motion, &shape, btVector3(0, 0, 0)));
  world.addRigidBody(&body);

  const double dt = 1e-3;
  const int steps = 1000;
  for (int i = 0; i < steps; ++i) world.stepSimulation(dt, 0);  // 0 substeps: exactly dt
  // Semi-implicit Euler: v_n = -g n dt, z_n = -g dt^2 n (n + 1) / 2.
  const double expected_z = -g * dt * dt * steps * (steps + 1) / 2.0;
  // 1e-12 m: a few ulps of the accumulated position in double precision (float would be ~1e-7).
  CHECK(body.getCenterOfMassPosition().z() == doctest::Approx(expected_z).epsilon(1e-12));
  world.removeRigidBody(&body);
}

namespace {

// A chain of spherical joints as engine/world.cpp builds one: a free base, three links, Bullet's
// damping and velocity clamp off, the joints and the base set moving.
std::unique_ptr<btMultiBody> moving_chain() {
  auto mb = std::make_unique<btMultiBody>(3, 10.0, btVector3(0.3, 0.2, 0.1), false, false);
  for (int i = 0; i < 3; ++i)
    mb->setupSpherical(i, 2.0 - 0.5 * i, btVector3(0.02, 0.03, 0.01), i - 1,
                       btQuaternion::getIdentity(), btVector3(0, 0, 0.2), btVector3(0, 0, 0.15),
                       true);
  mb->finalizeMultiDof();
  mb->setLinearDamping(0);
  mb->setAngularDamping(0);
  mb->setMaxCoordinateVelocity(1e6);
  mb->setHasSelfCollision(false);
  mb->setBaseVel(btVector3(1, 0, 0.5));
  mb->setBaseOmega(btVector3(0, 2, 0));
  for (int i = 0; i < 3; ++i) {
    const double q[4] = {0.1 * i, 0.2, 0.0, 1.0};
    const btQuaternion unit = btQuaternion(q[0], q[1], q[2], q[3]).normalized();
    const double xyzw[4] = {unit.x(), unit.y(), unit.z(), unit.w()};
    mb->setJointPosMultiDof(i, xyzw);
    const double qdot[3] = {1.0 + i, -0.5, 0.3 * i};
    mb->setJointVelMultiDof(i, qdot);
  }
  return mb;
}

// Forces and torques that vary from step to step, on the base and every link.
void push(btMultiBody& mb, int n) {
  const double s = std::sin(0.01 * n);
  mb.addBaseForce(btVector3(100 * s, 0, -98.1));
  mb.addBaseTorque(btVector3(0, 5 * s, 1));
  for (int i = 0; i < 3; ++i) {
    mb.addLinkForce(i, btVector3(0, 20 * s, -19.6));
    mb.addLinkTorque(i, btVector3(2 * s, 0, -1));
  }
}

}  // namespace

TEST_CASE("stepping an articulated body on its own equals the multibody world's step bit for bit") {
  btDefaultCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher(&configuration);
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
  world.setGravity(btVector3(0, 0, 0));
  std::unique_ptr<btMultiBody> in_world = moving_chain();
  std::unique_ptr<btMultiBody> alone = moving_chain();
  world.addMultiBody(in_world.get());
  occsim::engine::ArticulatedStepScratch scratch;
  constexpr double kDt = 1e-4;
  for (int n = 0; n < 2000; ++n) {
    push(*in_world, n);
    push(*alone, n);
    world.stepSimulation(kDt, 0);
    occsim::engine::step_articulated_body(*alone, kDt, scratch);
  }
  // Exactly equal: the same operations in the same order (what the world adds serves collision
  // detection only), so no tolerance.
  for (int c = 0; c < 3; ++c) {
    CHECK(alone->getBasePos()[c] == in_world->getBasePos()[c]);
    CHECK(alone->getBaseVel()[c] == in_world->getBaseVel()[c]);
    CHECK(alone->getBaseOmega()[c] == in_world->getBaseOmega()[c]);
  }
  for (int c = 0; c < 4; ++c)
    CHECK(alone->getWorldToBaseRot()[c] == in_world->getWorldToBaseRot()[c]);
  for (int i = 0; i < 3; ++i) {
    for (int c = 0; c < 4; ++c)
      CHECK(alone->getJointPosMultiDof(i)[c] == in_world->getJointPosMultiDof(i)[c]);
    for (int c = 0; c < 3; ++c)
      CHECK(alone->getJointVelMultiDof(i)[c] == in_world->getJointVelMultiDof(i)[c]);
  }
  // And it moved: the forces did work (not a body left at rest).
  CHECK(alone->getBasePos().length() > 0.1);
  world.removeMultiBody(in_world.get());
}
