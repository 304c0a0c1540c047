// The build uses Bullet in double precision: the headers and the linked libraries agree.
#include <btBulletDynamicsCommon.h>
#include <doctest/doctest.h>

#include <memory>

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
