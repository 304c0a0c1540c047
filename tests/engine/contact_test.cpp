// Interior contact on a single segment against its law (engine/contact.h): the force-deflection
// curve with hysteresis, damping that ramps in, friction that sticks and slips, contact only
// from the front of a face, long segments over an edge, closed boxes.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>

#include "engine/contact.h"
#include "engine/self_contact.h"
#include "tests/test_support.h"

namespace occsim::engine {
namespace {

constexpr double kDt = 1e-4;

// One free segment of the p50 body (its Hanavan solid, mass and inertia) against surfaces.
struct Rig {
  body::BodyModel model = test::composite_model("p50");
  Articulation a;
  std::vector<ContactSurface> surfaces;
  double t = 0;
  explicit Rig(body::Segment s) : a(single_segment_articulation(model, s)) {}
  // Adds a surface of one face with the characteristic (0, 0.01, 0.02) m -> (0, 100, 400) N,
  // unloading at 50 kN/m, no damping, no friction.
  ContactSurface& add(const ContactFace& f, double depth_m = 0) {
    ContactSurface s;
    s.name = "s" + std::to_string(surfaces.size());
    s.faces = depth_m > 0 ? box_faces(f, depth_m) : std::vector<ContactFace>{f};
    s.characteristic = {{0, 0.01, 0.02}, {0, 100, 400}, 50000, 0, 0.01, 0};
    surfaces.push_back(s);
    return surfaces.back();
  }
  double radius() const {
    return std::get<body::Sphere>(model.segment(body::Segment::r_hand).solid).radius_m;
  }
  // Returns the loads the surfaces exert on the segment with its centre at p (W, N and N m
  // about the centre), one step later than the previous call.
  Loads loads(Contacts& c, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
              const Eigen::Matrix3d& R) {
    BodyState s;
    s.time_s = t;
    t += kDt;
    s.links.push_back({R, p, v, Eigen::Vector3d::Zero()});
    s.joints.resize(1);
    Loads out = Loads::zero(1);
    c.add_loads(s, out);
    return out;
  }
  // Returns the force (W, N) of loads().
  Eigen::Vector3d force(Contacts& c, const Eigen::Vector3d& p,
                        const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                        const Eigen::Matrix3d& R = Eigen::Matrix3d::Identity()) {
    return loads(c, p, v, R).force_W_N[0];
  }
};

// The plane z = 0 facing up (-z), unbounded or a rectangle of half size h centred at x0.
ContactFace floor_face(double h = 0, double x0 = 0) {
  return {Eigen::Vector3d(x0, 0, 0), Eigen::Vector3d(0, 0, -1), Eigen::Vector3d::UnitX(),
          Eigen::Vector2d(h, h)};
}

TEST_CASE("contact loads along the force-deflection curve and unloads along the steeper line") {
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face());
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius();
  CHECK(rig.force(c, {0, 0, -r - 0.001}).norm() == 0);
  // Loading: the curve, pushing the sphere up (-z).
  CHECK(rig.force(c, {0, 0, -r + 0.005}).z() == doctest::Approx(-50));
  CHECK(rig.force(c, {0, 0, -r + 0.015}).z() == doctest::Approx(-250));
  // Unloading from 15 mm at 50 kN/m: 250 - 50000 * 0.002 = 150 N at 13 mm (loading gives 190).
  CHECK(rig.force(c, {0, 0, -r + 0.013}).z() == doctest::Approx(-150));
  // Reloading climbs the same line back to the curve.
  CHECK(rig.force(c, {0, 0, -r + 0.015}).z() == doctest::Approx(-250));
  // Unloaded past the line's zero (10 mm) the surface no longer pushes.
  CHECK(rig.force(c, {0, 0, -r + 0.0095}).norm() == 0);
}

TEST_CASE("contact damping ramps in over the first deflection instead of acting at first touch") {
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face()).characteristic.damping_Ns_per_m = 1000;
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius();
  const Eigen::Vector3d in(0, 0, 7);  // a hand arriving at 7 m/s
  rig.force(c, {0, 0, -r - 0.001}, in);
  // 0.7 mm in (one step's travel): elastic 7 N, damping 1000 * 0.07 * 7 = 490 N, not the 7 kN
  // that full damping from zero penetration would give.
  CHECK(-rig.force(c, {0, 0, -r + 0.0007}, in).z() == doctest::Approx(7 + 490));
  // Beyond the 10 mm ramp the damping is complete: 400 N at 20 mm plus 7 kN.
  CHECK(-rig.force(c, {0, 0, -r + 0.02}, in).z() == doctest::Approx(400 + 7000));
  // Leaving fast: damping would pull, the force is clamped at zero.
  CHECK(rig.force(c, {0, 0, -r + 0.019}, {0, 0, -5}).norm() == 0);
}

TEST_CASE("contact damping fades with the elastic force as the surface unloads to its set") {
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face()).characteristic.damping_Ns_per_m = 1000;
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius();
  const Eigen::Vector3d in(0, 0, 0.1);  // pressing in at 0.1 m/s
  rig.force(c, {0, 0, -r - 0.001});
  rig.force(c, {0, 0, -r + 0.02});  // 20 mm: 400 N; its unloading line reaches 0 at 12 mm
  // At 12.5 mm on the unloading line the elastic force is 400 - 50000 * 0.0075 = 25 N, a
  // quarter of the loading force at the 10 mm ramp: a quarter of the damping, 25 N (above the
  // 10 N that is always in full, kRestingDampingN).
  CHECK(-rig.force(c, {0, 0, -r + 0.0125}, in).z() == doctest::Approx(25 + 25));
  // At 12.05 mm, 2.5 N elastic: a fortieth of the damping would be 2.5 N; the 10 N in full holds.
  CHECK(-rig.force(c, {0, 0, -r + 0.01205}, in).z() == doctest::Approx(2.5 + 10));
  // Below the set the surface has not come back: no elastic force, and of the damping only the
  // 10 N always in full while the contact lasts (the damping ramped by the deflection alone,
  // 11.9 mm, would push with 100 N).
  CHECK(-rig.force(c, {0, 0, -r + 0.0119}, in).z() == doctest::Approx(10));
  // Moving out, the damping pulls nothing: the force is 0.
  CHECK(rig.force(c, {0, 0, -r + 0.0118}, -in).norm() == 0);
}

// A hand pressed 0.05 mm into a hard floor (5 kN at 50 mm: 500 N) with friction 0.5, for the
// friction tests: its contacts start with the hand just above the floor.
struct FrictionRig {
  Rig rig{body::Segment::r_hand};
  std::unique_ptr<Contacts> contacts;
  FrictionRig() {
    ContactSurface& s = rig.add(floor_face());
    s.characteristic.friction_coefficient = 0.5;
    s.characteristic.deflection_m = {0, 0.01};
    s.characteristic.force_N = {0, 100000};
    s.characteristic.unloading_stiffness_N_per_m = 5e7;
    contacts = new_contacts();
  }
  // Returns new contacts after a step with the hand 1 mm above the floor.
  std::unique_ptr<Contacts> new_contacts() {
    auto c = std::make_unique<Contacts>(rig.model, rig.a, rig.surfaces, kDt);
    lift(*c);
    return c;
  }
  // Steps with the hand 1 mm above the floor: the contact ends.
  void lift(Contacts& c) { rig.force(c, {0, 0, -rig.radius() - 0.001}); }
  // Returns the force on the hand pressed into the floor, moving at v, one step later.
  Eigen::Vector3d pressed(const Eigen::Vector3d& v = Eigen::Vector3d::Zero(),
                          Contacts* c = nullptr) {
    return rig.force(c ? *c : *contacts, {0, 0, -rig.radius() + 0.00005}, v);
  }
  // The stick spring's stiffness (N/m) for the hand touching the floor r below its centre: its
  // effective mass there along x and y, 1/m_eff = 1/m + r^2/I (a sphere: the same along both),
  // times omega^2 at kStickFrequencyHz.
  double stiffness_N_per_m() const {
    const double m = rig.a.links[0].mass_kg, r = rig.radius();
    const double I = rig.a.links[0].principal_inertia_kg_m2.y();
    const double omega = 2 * M_PI * kStickFrequencyHz;
    return omega * omega / (1 / m + r * r / I);
  }
};

TEST_CASE("friction slides at mu N against a segment sliding fast") {
  FrictionRig f;
  // At 1 m/s the spring's damping alone (2 m_eff omega v: 350 N for the hand, m_eff = m / 3.5)
  // exceeds mu N: Coulomb's mu N against the motion, exactly (the slip clamps the force to it).
  const Eigen::Vector3d fast = f.pressed({1, 0, 0});
  CHECK(-fast.z() == doctest::Approx(500));
  CHECK(fast.x() == doctest::Approx(-250));
  CHECK(fast.y() == doctest::Approx(0));
  // A new contact sliding along x and y at once: mu N against the sliding velocity.
  const std::unique_ptr<Contacts> other = f.new_contacts();
  const Eigen::Vector3d oblique = f.pressed({0.6, 0.8, 0}, other.get());
  CHECK(oblique.head<2>().norm() == doctest::Approx(250));
  CHECK(oblique.x() / oblique.y() == doctest::Approx(0.6 / 0.8));
}

TEST_CASE("a contact that sticks holds with the stick spring and gives back what it stretched") {
  FrictionRig f;
  const double k = f.stiffness_N_per_m();
  // Creeping at 1 mm/s for 10 steps stretches the spring 10 um (s += v dt each step); at rest
  // after that it pulls back with k s, the damping adding nothing.
  for (int i = 0; i < 10; ++i) f.pressed({0.001, 0, 0});
  const Eigen::Vector3d held = f.pressed();
  CHECK(held.x() == doctest::Approx(-k * 10 * 0.001 * kDt).scale(0));
  CHECK(-held.x() < 0.5 * -held.z());  // below mu N: it sticks
  // Back by the same 10 um: the spring is unstretched and the contact holds no tangential force.
  for (int i = 0; i < 10; ++i) f.pressed({-0.001, 0, 0});
  CHECK(std::abs(f.pressed().x()) < 1e-9 * k);
}

TEST_CASE("a contact that slips keeps mu N in its spring and lets go of it when it ends") {
  FrictionRig f;
  const double k = f.stiffness_N_per_m();
  f.pressed({1, 0, 0});  // slipping: the anchor follows with the spring at mu N
  // Stopped: the spring still holds mu N (its stretch is mu N / k).
  CHECK(f.pressed().x() == doctest::Approx(-250));
  // Moved back by a quarter of that stretch over 10 steps (slowly: the damping stays below the
  // spring's pull) and at rest again: the spring holds three quarters of mu N.
  const double quarter_m = 250 / k / 4;
  for (int i = 0; i < 10; ++i) f.pressed({-quarter_m / (10 * kDt), 0, 0});
  CHECK(f.pressed().x() == doctest::Approx(-0.75 * 250));
  // Lifted off and put back: a new contact, anchored where it touches, holds nothing.
  f.lift(*f.contacts);
  CHECK(f.pressed().x() == doctest::Approx(0));
}

TEST_CASE("a segment that comes round a panel's edge from behind is not in contact with it") {
  // The knee bolster case: a shank passing under the panel's lower edge and rising behind it.
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face(0.1));
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  // 30 mm behind the plane and beside the rectangle, sliding in under it in 1 mm steps: the
  // old model found it 30 mm deep at once.
  for (double x = 0.25; x > 0; x -= 0.001) {
    CAPTURE(x);
    REQUIRE(rig.force(c, {x, 0, 0.03}).norm() == 0);
  }
  // Back out in front of the face and pressed in from the front: now it is in contact.
  const double r = rig.radius();
  rig.force(c, {0, 0, -r - 0.002});
  CHECK(rig.force(c, {0, 0, -r + 0.005}).z() == doctest::Approx(-50));
  CHECK(c.deepest_onset().depth_m <= 0.005);
}

TEST_CASE("a segment that crosses a panel's plane beside it feels nothing over the panel") {
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face(0.1));
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius();
  rig.force(c, {0.3, 0, -r - 0.01});
  rig.force(c, {0.3, 0, -r + 0.01});  // through the plane, 0.3 m beside the panel
  for (double x = 0.3; x > -0.05; x -= 0.001) REQUIRE(rig.force(c, {x, 0, -r + 0.01}).norm() == 0);
}

TEST_CASE("a segment that goes round a panel's corner far away and under it is not in contact") {
  // Beyond the panel's reach the contact is not computed at all (engine/contact.cpp): what the
  // segment does out there must not let it touch the panel from behind when it comes back.
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face(0.1));
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius(), far = 0.1 + r + 0.05;
  rig.force(c, {0, 0, -r - 0.002});  // in front, over the panel
  for (double x = 0; x < far; x += 0.001) REQUIRE(rig.force(c, {x, 0, -r - 0.002}).norm() == 0);
  // Down beside it, through its plane, to behind it; back under it, then up to its plane.
  for (double z = -r - 0.002; z < 0.8 * r; z += 0.001)
    REQUIRE(rig.force(c, {far, 0, z}).norm() == 0);
  for (double x = far; x > 0; x -= 0.001) REQUIRE(rig.force(c, {x, 0, 0.8 * r}).norm() == 0);
  for (double z = 0.8 * r; z > -r + 0.005; z -= 0.001)
    REQUIRE(rig.force(c, {0, 0, z}).norm() == 0);
  // Out in front and pressed in from the front: in contact as ever.
  rig.force(c, {0, 0, -r - 0.002});
  CHECK(rig.force(c, {0, 0, -r + 0.005}).z() == doctest::Approx(-50));
}

TEST_CASE("a contact starts within one step's travel of the face") {
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face(0.2));
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius();
  const double speed = 10;
  for (double z = -r - 0.01; z < -r + 0.01; z += speed * kDt)
    rig.force(c, {0, 0, z}, {0, 0, speed});
  CHECK(c.deepest_onset().depth_m > 0);
  CHECK(c.deepest_onset().depth_m <= speed * kDt);
}

TEST_CASE("a segment coming from far beyond a face's reach meets it as one that started near") {
  // Faces beyond a segment's reach are judged again only once it has moved as far as its margin
  // (Contacts::reach_margin_m): one falling from 1 m above a box and one placed 5 mm above it
  // must start the contact at the same depth, within a step's travel, and press alike.
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face(0.2), 0.1);
  Contacts far(rig.model, rig.a, rig.surfaces, kDt);
  Contacts near(rig.model, rig.a, rig.surfaces, kDt);
  const double r = rig.radius();
  const double speed = 10;  // 1 mm a step
  std::vector<double> far_N, near_N;
  for (double z = -r - 1.0; z < -r + 0.01; z += speed * kDt) {
    const double f = rig.force(far, {0, 0, z}, {0, 0, speed}).z();
    if (z > -r - 0.005) {
      far_N.push_back(f);
      near_N.push_back(rig.force(near, {0, 0, z}, {0, 0, speed}).z());
    }
  }
  CHECK(far.deepest_onset().depth_m > 0);
  CHECK(far.deepest_onset().depth_m == near.deepest_onset().depth_m);
  CHECK(far_N == near_N);
  CHECK(far_N.back() < -90);  // pressed 9-10 mm deep: 90-100 N on the curve (100 N at 10 mm)
}

TEST_CASE("a segment across a face's plane, idle out of contact, meets it as one placed near") {
  // A shank tilted 30 degrees across the plane of a panel (z = 0, 0.4 m square), its upper part
  // in front of it and its lower part behind, beside the panel: out of contact, so the pair
  // idles until the shank has moved as far as its probe nearest the plane (Contacts::touch).
  // Slid over the panel in 1 mm steps (what came round the edge behind it stays behind), then
  // lowered at 1 mm a step: its upper part comes into contact within a step's travel of the
  // plane, as it does for a shank placed over the panel just before.
  constexpr double kTilt = 30 * M_PI / 180;
  Rig rig(body::Segment::r_shank);
  rig.add(floor_face(0.2));
  Contacts far(rig.model, rig.a, rig.surfaces, kDt);
  Contacts near(rig.model, rig.a, rig.surfaces, kDt);
  // Shank axis z_S along +x tilted down toward +x (behind the plane there), x_S up and back.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-kTilt, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                            (Eigen::Matrix3d() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished();
  for (double y = 0.35; y > 0; y -= 0.001)
    REQUIRE(rig.force(far, {0, y, 0}, Eigen::Vector3d::Zero(), R).norm() == 0);
  const double speed = 10;  // 1 mm a step
  std::vector<double> far_N, near_N;
  for (double z = 0; z < 0.05; z += speed * kDt) {
    far_N.push_back(rig.force(far, {0, 0, z}, {0, 0, speed}, R).z());
    near_N.push_back(rig.force(near, {0, 0, z}, {0, 0, speed}, R).z());
  }
  CHECK(far.deepest_onset().depth_m > 0);
  CHECK(far.deepest_onset().depth_m <= speed * kDt);
  CHECK(far.deepest_onset().depth_m == near.deepest_onset().depth_m);
  CHECK(far_N == near_N);
  CHECK(far_N.back() < -100);  // pressed in 10 mm or more: 100 N or more on the curve
}

TEST_CASE("a long segment keeps its contact while any part of it presses the face") {
  // A shank lying along x, tilted 5 degrees so that its distal end is deepest, over a support
  // whose edge passes under it: it slides out along +x in 1 mm steps.
  constexpr double kTilt = 5 * M_PI / 180;
  Rig rig(body::Segment::r_shank);
  rig.add(floor_face(0.3, -0.3));  // the support ends at x = 0
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const body::Frustum& f = std::get<body::Frustum>(rig.model.segment(body::Segment::r_shank).solid);
  // Shank axis z_S along +x, tilted down toward +x; x_S up.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(-kTilt, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                            (Eigen::Matrix3d() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished();
  const double proximal = body::centroid_from_proximal_end_m(f);
  // The proximal rim (the larger) touches the plane; the tilt puts the distal rim deeper.
  const double z = -f.proximal_radius_m * std::cos(kTilt) + proximal * std::sin(kTilt) + 0.002;
  double previous = -1, largest_step = 0, peak = 0;
  bool lost = false;
  // Lowered onto the support from 40 mm above it (the tilt puts the distal end 35 mm below the
  // proximal: lowered from 10 mm, the two distal sections started behind the plane and never
  // touched), then slid from the distal end 20 mm inside the edge to the proximal end 20 mm
  // inside it.
  const double x0 = -0.02 - (f.length_m - proximal);
  rig.force(c, {x0, 0, z - 0.04}, Eigen::Vector3d::Zero(), R);
  for (double x = x0; x < proximal - 0.02; x += 0.001) {
    const double F = -rig.force(c, {x, 0, z}, Eigen::Vector3d::Zero(), R).z();
    if (previous >= 0) largest_step = std::max(largest_step, std::abs(F - previous));
    peak = std::max(peak, F);
    lost = lost || F <= 0;
    previous = F;
  }
  MESSAGE("peak " << peak << " N, largest change in one 1 mm step " << largest_step << " N");
  CHECK(!lost);
  CHECK(peak > 0);
  // The edge band fades a probe over 10 mm, the probes lie 60 mm apart: a 1 mm move changes the
  // force by at most a tenth of the deepest probe's part in it, with margin for the tilt.
  CHECK(largest_step < 0.15 * peak);
}

TEST_CASE("a probe coming into contact beside one pressed in a face's edge band steps nothing") {
  // A shank along x, its distal end down (toward +x), the deepest point of its distal section in
  // the support's edge band (10 mm inside the edge at x = 0), pressed 9 mm and eased to 8 mm (on
  // its unloading line), its neighbour section 67 mm inboard still in front of the plane. Tilted
  // back toward level about that point, the neighbour comes down and touches. Between the two,
  // the part of the shank over the face where their line enters the inner band presses with
  // the line's depth and their interpolated memory: the neighbour in front remembers none, as
  // it has none once it touches, so its touching changes nothing at once.
  Rig rig(body::Segment::r_shank);
  rig.add(floor_face(0.3, -0.3));
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const body::Frustum& f = std::get<body::Frustum>(rig.model.segment(body::Segment::r_shank).solid);
  const double distal_m = f.length_m - body::centroid_from_proximal_end_m(f);
  const Eigen::Matrix3d along_x = (Eigen::Matrix3d() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished();
  // Returns the upward force with the shank tilted by theta (rad) and the distal section's centre
  // at x = -2 mm, its deepest point `depth_m` below the plane.
  const auto press = [&](double theta, double depth_m) {
    const Eigen::Matrix3d R =
        Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()).toRotationMatrix() * along_x;
    const Eigen::Vector3d centre(0.005, 0, depth_m - f.distal_radius_m * std::cos(theta));
    return -rig.force(c, centre - distal_m * R.col(2), Eigen::Vector3d::Zero(), R).z();
  };
  const double from = 16 * M_PI / 180, step = 0.02 * M_PI / 180;
  press(from, -0.01);
  press(from, 0.009);
  double previous = press(from, 0.008), largest_step = 0, least = previous;
  for (double theta = from - step; theta > 9 * M_PI / 180; theta -= step) {
    const double F = press(theta, 0.008);
    largest_step = std::max(largest_step, std::abs(F - previous));
    least = std::min(least, F);
    previous = F;
  }
  MESSAGE("least " << least << " N (the pressed section nearing the edge), at 9 degrees "
                   << previous << " N, largest change in a step " << largest_step << " N");
  // The neighbour has come into contact and carries load: alone, the pressed section's force
  // only falls as it nears the edge (to `least`); the neighbour's raises the probes' weighted
  // mean to twice that (2.4 times with the deepest probe's force, as the contact had it once).
  CHECK(previous > 1.5 * least);
  // Each 0.02 degree lowers the neighbour about 0.02 mm: 0.2 N on the 10 N/mm curve, 1 N on the
  // 50 N/mm unloading line. Taking the pressed section's whole memory until it touched, the
  // interpolated point had stepped the force from 6 to 35 N in the step it did.
  CHECK(largest_step < 2);
}

TEST_CASE("a section lying flat on a face moves its contact point smoothly as it tilts through") {
  // The lower torso upright on a floor, its bottom section 10 mm into it and parallel to it,
  // pitched from -0.5 to +0.5 degrees in 0.01 degree steps. Its deepest point jumps from the
  // back of the ellipse to the front as it passes level; the rim points around it hold the
  // load there, so the force's point, and its moment about the centre, must move smoothly.
  Rig rig(body::Segment::lower_torso);
  rig.add(floor_face());
  Contacts c(rig.model, rig.a, rig.surfaces, kDt);
  const auto& cyl =
      std::get<body::EllipticalCylinder>(rig.model.segment(body::Segment::lower_torso).solid);
  const auto pitched = [&](double theta) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
    // The bottom end (+z of the segment) 10 mm below the plane at its middle.
    return rig.loads(c, {0, 0, 0.01 - cyl.length_m / 2 * std::cos(theta)}, Eigen::Vector3d::Zero(),
                     R);
  };
  rig.force(c, {0, 0, -cyl.length_m});  // from above: contact from the front
  double previous = NAN, largest_step = 0, largest = 0;
  for (int i = -50; i <= 50; ++i) {
    const Loads l = pitched(i * 0.01 * M_PI / 180);
    const double My = l.torque_W_Nm[0].y();
    if (!std::isnan(previous)) largest_step = std::max(largest_step, std::abs(My - previous));
    largest = std::max(largest, std::abs(My));
    previous = My;
  }
  MESSAGE("pitching moment up to " << largest << " N m, largest change in a step " << largest_step
                                   << " N m");
  // 0.01 degree tilts the ellipse's ends (0.16 m) by 0.03 mm, a few tenths of a percent of the
  // rim points' 10 mm: the moment moves by 3 % of its largest a step. Counted at its full depth,
  // the deepest point's jump across the ellipse had moved it by 0.68 of its 1.48 N m at once.
  CHECK(largest_step < 0.1 * largest);
}

TEST_CASE("a closed box pushes a segment out through the face it entered") {
  // A knee bolster: the front face looks back (-x), 0.1 m deep, 0.3 m high, 0.4 m wide.
  Rig rig(body::Segment::r_hand);
  rig.add({Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d::UnitZ(),
           Eigen::Vector2d(0.15, 0.2)},
          0.1);
  const std::vector<ContactFace>& faces = rig.surfaces[0].faces;
  REQUIRE(faces.size() == 6);
  for (const ContactFace& f : faces) {
    // Every face looks away from the box's centre at (0.05, 0, 0).
    CHECK(f.normal_W.dot(f.point_W_m - Eigen::Vector3d(0.05, 0, 0)) > 0);
  }
  const double r = rig.radius();
  SUBCASE("from the front") {
    Contacts c(rig.model, rig.a, rig.surfaces, kDt);
    rig.force(c, {-r - 0.001, 0, 0});
    const Eigen::Vector3d f = rig.force(c, {-r + 0.005, 0, 0});
    CHECK(f.x() == doctest::Approx(-50));
    CHECK(std::abs(f.z()) < 1e-9);
  }
  SUBCASE("from below") {
    Contacts c(rig.model, rig.a, rig.surfaces, kDt);
    rig.force(c, {0.05, 0, 0.15 + r + 0.001});
    const Eigen::Vector3d f = rig.force(c, {0.05, 0, 0.15 + r - 0.005});
    CHECK(f.z() == doctest::Approx(50));
    CHECK(std::abs(f.x()) < 1e-9);
  }
}

TEST_CASE("a surface carried by a segment pushes the segment pressing it and itself back equally") {
  // The abdomen (the lower torso's front face) against a thigh: two free links, the thigh's
  // solid 5 mm into the face and sliding along it at 1 m/s.
  body::BodyModel model = test::composite_model("p50");
  Articulation a = full_body_articulation(model);
  std::vector<ContactSurface> surfaces = self_contact_surfaces(model, a);
  REQUIRE(surfaces.size() == 1);
  const int torso = a.link_of(body::Segment::lower_torso);
  const int thigh = a.link_of(body::Segment::r_thigh);
  BodyState s;
  s.links.assign(a.links.size(), {Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 0, -5),
                                  Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  s.joints.resize(a.links.size());
  // The thigh lies across in front of the torso (its axis along y), its lowest point 5 mm behind
  // the face x = a of the torso at the origin.
  const auto& torso_solid =
      std::get<body::EllipticalCylinder>(model.segment(body::Segment::lower_torso).solid);
  const auto& thigh_solid = std::get<body::Frustum>(model.segment(body::Segment::r_thigh).solid);
  s.links[torso].p_WScm_m.setZero();
  s.links[thigh].R_WS = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const double r = 0.5 * (thigh_solid.proximal_radius_m + thigh_solid.distal_radius_m);
  s.links[thigh].p_WScm_m = Eigen::Vector3d(torso_solid.semi_axis_x_m + r + 0.02, 0, 0);
  s.links[thigh].v_WScm_mps = Eigen::Vector3d(0, 0, 1);
  Contacts c(model, a, surfaces, kDt);
  Loads loads = Loads::zero(a.links.size());
  c.add_loads(s, loads);  // in front: no force
  CHECK(loads.force_W_N[thigh].norm() == 0);
  s.links[thigh].p_WScm_m.x() -= 0.025 + (thigh_solid.proximal_radius_m - r);
  loads = Loads::zero(a.links.size());
  c.add_loads(s, loads);
  // Pushed out along the face's normal (+x), dragged against its sliding; the carrier takes the
  // opposite force and moment: the pair is internal, it changes no momentum of the body.
  CHECK(loads.force_W_N[thigh].x() > 0);
  CHECK(loads.force_W_N[thigh].z() < 0);
  CHECK((loads.force_W_N[thigh] + loads.force_W_N[torso]).norm() < 1e-9);
  const Eigen::Vector3d moment =
      loads.torque_W_Nm[thigh] + s.links[thigh].p_WScm_m.cross(loads.force_W_N[thigh]) +
      loads.torque_W_Nm[torso] + s.links[torso].p_WScm_m.cross(loads.force_W_N[torso]);
  CHECK(moment.norm() < 1e-9);
}

TEST_CASE("a collapsing column holds until its push passes the collapse force, then yields at it") {
  // The floor on a column along +z (away from the body above it): collapse at 200 N, viscous
  // 200 N s/m. A segment pressed down at v = 0.1 m/s loads the floor along its curve while the
  // column holds; past 200 N the column strokes and, once it keeps pace with the segment,
  // carries F_c + c v = 220 N.
  Rig rig(body::Segment::r_hand);
  rig.add(floor_face()).column = 0;
  Contacts c(rig.model, rig.a, rig.surfaces, kDt, {{"column", {0, 0, 1}, 200, 200, 0.5}});
  const double r = rig.radius(), v = 0.1;
  double z = -r - 0.001;
  for (int i = 0; i < 4000; ++i) {  // 0.4 s: 40 mm of travel
    z += v * kDt;
    const double f = -rig.force(c, {0, 0, z}, {0, 0, v}).z();
    const double travel = z + r;
    if (travel < 0.013) {  // below 200 N on the curve: 100 N at 10 mm, 400 N at 20 mm
      CAPTURE(travel);
      CHECK(c.column_stroke_m(0) == 0);
    }
    if (i == 3999) {
      // Steady: the deflection where the curve gives about 220 N, the rest is stroke; the force
      // is F_c + c v to 2 % (the stroke lags the push by one step).
      CHECK(f == doctest::Approx(220).epsilon(0.02));
      CHECK(c.column_stroke_m(0) == doctest::Approx(travel - 0.0140).epsilon(0.02));
    }
  }
}

}  // namespace
}  // namespace occsim::engine
