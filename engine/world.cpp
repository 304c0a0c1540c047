#include "engine/world.h"

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <array>

#include "engine/articulated_step.h"
#include "engine/collider_shape.h"
#include "engine/joint_angles.h"
#include "engine/so3.h"

namespace occsim::engine {
namespace {

// The swing's axis flips as a limb swings past 180 degrees, and the twist jumps from +pi to -pi
// as it turns past 180: returns the coordinates c continued from the previous state's q, with
// the equivalent swing s - 2 pi s/|s| (the same rotation; the sine of its angle 2 pi - |s|
// changes sign) where it lies nearer and the twist's nearest 2 pi turn, so that joint angles
// (and the stops that act on them) stay continuous beyond.
JointCoordinates continued(JointCoordinates c, const Eigen::Vector3d& previous_q_rad) {
  Eigen::Vector3d& q = c.q_rad;
  const Eigen::Vector2d swing = q.head<2>();
  const double angle = swing.norm();
  if (angle > 0) {
    const Eigen::Vector2d other = swing - (2 * M_PI / angle) * swing;
    if ((other - previous_q_rad.head<2>()).norm() < (swing - previous_q_rad.head<2>()).norm()) {
      q.head<2>() = other;
      c.sin_swing = -c.sin_swing;
    }
  }
  q.z() += 2 * M_PI * std::round((previous_q_rad.z() - q.z()) / (2 * M_PI));
  return c;
}

// Collision groups: body colliders only meet environment objects (issue 4's interior), never
// each other; Bullet's contact is not occsim's contact model.
constexpr int kBodyGroup = 1 << 6;
constexpr int kEnvironmentGroup = 1 << 7;

// A slider carries this fraction of its child's mass and inertia, at the joint centre: Bullet's
// links need mass, and so little leaves the child's motion as it was (section loads count the
// child alone: the slivers' inertial forces, 1e-4 of the child's, are left out).
constexpr double kSliverFraction = 1e-4;

// Bullet clamps generalized velocities (default 100); occsim detects runaways itself, so the
// clamp is lifted far above any physical joint speed.
constexpr double kNoVelocityClampRad_s = 1e6;

btVector3 bt(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion bt_quaternion(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return {q.x(), q.y(), q.z(), q.w()};
}
Eigen::Matrix3d eig(const btQuaternion& q) {
  return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
}

// Bullet's default pools hold 4096 contact manifolds and 4096 collision algorithms: megabytes
// touched page by page at every start, for one body whose 15 colliders make at most 105 pairs.
// 128 of each covers them; beyond, Bullet allocates from the heap (its dynamic allocation is on).
btDefaultCollisionConstructionInfo small_pools() {
  btDefaultCollisionConstructionInfo info;
  info.m_defaultMaxPersistentManifoldPoolSize = 128;
  info.m_defaultMaxCollisionAlgorithmPoolSize = 128;
  return info;
}

}  // namespace

struct World::Bullet {
  btDefaultCollisionConfiguration configuration{small_pools()};
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  // Per link: its Bullet link (-1: the base).
  std::vector<int> link;
  // Every slide: its link, the parent's axis and its Bullet link, in order.
  struct Slide {
    std::size_t link;
    int axis, bullet_link;
  };
  std::vector<Slide> slides;
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  ArticulatedStepScratch scratch;
  std::vector<btVector3> omega, velocity;
};

World::World(const body::BodyModel& model, Articulation a, const InitialPose& pose,
             double time_step_s, bool with_colliders)
    : articulation_(std::move(a)), time_step_s_(time_step_s), bullet_(std::make_unique<Bullet>()) {
  Bullet& b = *bullet_;
  b.world.setGravity(btVector3(0, 0, 0));
  const std::vector<Link>& links = articulation_.links;
  const std::size_t n = links.size();
  // Bullet's links: before each link's own, one per axis its joint slides on.
  b.link.assign(n, -1);
  // Per link: the Bullet links of its joint's slides along the parent's x, y, z (-1: none).
  std::vector<std::array<int, 3>> slider(n, {-1, -1, -1});
  int bullet_links = 0;
  for (std::size_t k = 1; k < n; ++k) {
    for (int i = 0; i < 3; ++i)
      if (links[k].slides[i]) {
        b.slides.push_back({k, i, bullet_links});
        slider[k][i] = bullet_links++;
      }
    b.link[k] = bullet_links++;
  }
  b.body = std::make_unique<btMultiBody>(bullet_links, links[0].mass_kg,
                                         bt(links[0].principal_inertia_kg_m2),
                                         articulation_.fixed_base, /*canSleep=*/false);
  for (std::size_t k = 1; k < n; ++k) {
    const Link& l = links[k];
    // Rest pose: every frame parallel to the parent's (rotParentToThis = identity). A slider
    // carries a sliver of the child's mass at the joint centre.
    int parent = b.link[l.parent];
    btVector3 parent_com_to_pivot = bt(l.pivot_in_parent_m);
    for (int i = 0; i < 3; ++i) {
      if (!l.slides[i]) continue;
      b.body->setupPrismatic(slider[k][i], kSliverFraction * l.mass_kg,
                             bt(kSliverFraction * l.principal_inertia_kg_m2), parent,
                             btQuaternion::getIdentity(), bt(Eigen::Vector3d::Unit(i)),
                             parent_com_to_pivot, btVector3(0, 0, 0),
                             /*disableParentCollision=*/true);
      parent = slider[k][i];
      parent_com_to_pivot = btVector3(0, 0, 0);
    }
    b.body->setupSpherical(b.link[k], l.mass_kg, bt(l.principal_inertia_kg_m2), parent,
                           btQuaternion::getIdentity(), parent_com_to_pivot,
                           bt(-l.pivot_in_child_m), /*disableParentCollision=*/true);
  }
  b.body->finalizeMultiDof();
  b.body->setLinearDamping(0);
  b.body->setAngularDamping(0);
  b.body->setMaxCoordinateVelocity(kNoVelocityClampRad_s);
  b.body->setHasSelfCollision(false);
  b.body->setBaseWorldTransform(btTransform(bt_quaternion(pose.R_W_base), bt(pose.p_W_base_m)));
  for (std::size_t k = 1; k < n; ++k) {
    const btQuaternion q = bt_quaternion(pose.R_PC[k]);
    const double xyzw[4] = {q.x(), q.y(), q.z(), q.w()};
    b.body->setJointPosMultiDof(b.link[k], xyzw);
  }
  b.world.addMultiBody(b.body.get());

  if (with_colliders) {
    for (std::size_t k = 0; k < n; ++k) {
      b.shapes.push_back(collider_shape(model.segment(links[k].segment).solid));
      auto collider = std::make_unique<btMultiBodyLinkCollider>(b.body.get(), b.link[k]);
      collider->setCollisionShape(b.shapes.back().get());
      b.world.addCollisionObject(collider.get(), kBodyGroup, kEnvironmentGroup);
      if (k == 0)
        b.body->setBaseCollider(collider.get());
      else
        b.body->getLink(b.link[k]).m_collider = collider.get();
      b.colliders.push_back(std::move(collider));
    }
  }
  b.omega.resize(bullet_links + 1);
  b.velocity.resize(bullet_links + 1);
  state_.links.resize(n);
  state_.joints.resize(n);
  refresh_state();
}

World::~World() {
  for (auto& c : bullet_->colliders) bullet_->world.removeCollisionObject(c.get());
  bullet_->world.removeMultiBody(bullet_->body.get());
}

void World::step(const Loads& loads) {
  const Bullet& b = *bullet_;
  btMultiBody& mb = *b.body;
  const std::size_t n = articulation_.links.size();
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector3d torque = loads.torque_W_Nm[k];
    if (k > 0) {
      // A joint torque acts on the child and, reversed, on the parent.
      const Eigen::Vector3d t_W = state_.links[k].R_WS * loads.joint_torque_C_Nm[k];
      torque += t_W;
      const int parent = articulation_.links[k].parent;
      if (parent == 0)
        mb.addBaseTorque(bt(-t_W));
      else
        mb.addLinkTorque(b.link[parent], bt(-t_W));
    }
    if (k == 0) {
      mb.addBaseForce(bt(loads.force_W_N[0]));
      mb.addBaseTorque(bt(torque));
    } else {
      mb.addLinkForce(b.link[k], bt(loads.force_W_N[k]));
      mb.addLinkTorque(b.link[k], bt(torque));
    }
  }
  for (const Bullet::Slide& s : b.slides)
    mb.addJointTorque(s.bullet_link, loads.joint_slide_force_P_N[s.link][s.axis]);
  step_articulated_body(mb, time_step_s_, bullet_->scratch);
  ++steps_;
  // Counting steps keeps sample times exact multiples of the step (no summed round-off).
  state_.time_s = time_origin_s_ + static_cast<double>(steps_) * time_step_s_;
  refresh_state();
}

void World::set_time(double t_s) {
  time_origin_s_ = t_s;
  steps_ = 0;
  state_.time_s = t_s;
}

WorldSnapshot World::snapshot() const {
  const btMultiBody& mb = *bullet_->body;
  WorldSnapshot w;
  w.p_W_base_m = eig(mb.getBasePos());
  const btQuaternion& q = mb.getWorldToBaseRot();
  w.q_base_W_xyzw = {q.x(), q.y(), q.z(), q.w()};
  w.w_W_base_rad_s = eig(mb.getBaseOmega());
  w.v_W_base_mps = eig(mb.getBaseVel());
  const std::size_t n = articulation_.links.size();
  w.q_joint_xyzw.assign(n, Eigen::Vector4d(0, 0, 0, 1));
  w.qdot_rad_s.assign(n, Eigen::Vector3d::Zero());
  w.angles_rad.assign(n, Eigen::Vector3d::Zero());
  w.slide_P_m.assign(n, Eigen::Vector3d::Zero());
  w.slide_rate_P_mps.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t k = 1; k < n; ++k) {
    const int i = bullet_->link[k];
    const double* pos = mb.getJointPosMultiDof(i);
    const double* vel = mb.getJointVelMultiDof(i);
    w.q_joint_xyzw[k] = {pos[0], pos[1], pos[2], pos[3]};
    w.qdot_rad_s[k] = {vel[0], vel[1], vel[2]};
    w.angles_rad[k] = state_.joints[k].q_rad;
    w.slide_P_m[k] = state_.joints[k].slide_P_m;
    w.slide_rate_P_mps[k] = state_.joints[k].slide_rate_P_mps;
  }
  return w;
}

void World::restore(const WorldSnapshot& w, double t_s) {
  btMultiBody& mb = *bullet_->body;
  mb.setBasePos(bt(w.p_W_base_m));
  mb.setWorldToBaseRot(
      btQuaternion(w.q_base_W_xyzw.x(), w.q_base_W_xyzw.y(), w.q_base_W_xyzw.z(),
                   w.q_base_W_xyzw.w()));
  mb.setBaseOmega(bt(w.w_W_base_rad_s));
  mb.setBaseVel(bt(w.v_W_base_mps));
  const std::size_t n = articulation_.links.size();
  for (std::size_t k = 1; k < n; ++k) {
    const int i = bullet_->link[k];
    const double pos[4] = {w.q_joint_xyzw[k].x(), w.q_joint_xyzw[k].y(), w.q_joint_xyzw[k].z(),
                           w.q_joint_xyzw[k].w()};
    const double vel[3] = {w.qdot_rad_s[k].x(), w.qdot_rad_s[k].y(), w.qdot_rad_s[k].z()};
    mb.setJointPosMultiDof(i, pos);
    mb.setJointVelMultiDof(i, vel);
  }
  for (const Bullet::Slide& s : bullet_->slides) {
    mb.setJointPos(s.bullet_link, w.slide_P_m[s.link][s.axis]);
    mb.setJointVel(s.bullet_link, w.slide_rate_P_mps[s.link][s.axis]);
  }
  set_time(t_s);
  // The branch of each joint angle is the one the snapshot's run had reached: the state
  // continues from it (the angles come out as the snapshot has them, with their rates' map).
  for (std::size_t k = 1; k < n; ++k) state_.joints[k].q_rad = w.angles_rad[k];
  has_state_ = true;
  refresh_state();
}

void World::refresh_state() {
  Bullet& b = *bullet_;
  b.body->forwardKinematics(b.world_to_local, b.local_origin);
  b.body->compTreeLinkVelocities(b.omega.data(), b.velocity.data());
  const std::size_t n = articulation_.links.size();
  for (std::size_t k = 0; k < n; ++k) {
    // Bullet's arrays: the base first, then its links.
    const int i = b.link[k] + 1;
    LinkState& s = state_.links[k];
    s.R_WS = eig(b.world_to_local[i]).transpose();
    s.p_WScm_m = eig(b.local_origin[i]);
    s.v_WScm_mps = s.R_WS * eig(b.velocity[static_cast<std::size_t>(i)]);
    s.w_WS_rad_s = s.R_WS * eig(b.omega[static_cast<std::size_t>(i)]);
  }
  for (std::size_t k = 1; k < n; ++k) {
    const Link& l = articulation_.links[k];
    const LinkState& parent = state_.links[l.parent];
    const LinkState& child = state_.links[k];
    JointState& j = state_.joints[k];
    j.R_PC = parent.R_WS.transpose() * child.R_WS;
    JointCoordinates c = joint_coordinates(zero_rotation(*l.joint).transpose() * j.R_PC);
    if (has_state_) c = continued(c, j.q_rad);
    j.q_rad = c.q_rad;
    j.q_rate_from_w = joint_velocity_map(c).inverse();
    j.w_PC_in_child_rad_s = child.R_WS.transpose() * (child.w_WS_rad_s - parent.w_WS_rad_s);
  }
  for (const Bullet::Slide& s : b.slides) {
    state_.joints[s.link].slide_P_m[s.axis] = b.body->getJointPos(s.bullet_link);
    state_.joints[s.link].slide_rate_P_mps[s.axis] = b.body->getJointVel(s.bullet_link);
  }
  has_state_ = true;
  if (b.colliders.empty()) return;
  b.body->updateCollisionObjectWorldTransforms(b.world_to_local, b.local_origin);
}

}  // namespace occsim::engine
