// Contact between the segments' Hanavan solids and the vehicle's interior, in the spirit of
// MADYMO's force-deflection contacts, made so that no force can appear out of nowhere.
//
// Surfaces. A contact surface is a set of flat faces in W, each with an outward normal n (toward
// the occupant): an unbounded plane (one face), a panel (one rectangle, open behind) or a closed
// box (six rectangles, for parts that are solid in a car: knee bolster, instrument panel, seat
// pan). The faces of a surface share one characteristic.
//
// Probes. Each segment is probed by cross-sections of its solid (solid_support.h): seven
// ellipses from end to end for elliptical cylinders and frusta, the exact support point for the
// ellipsoid and the sphere. A probe's depth behind a face is d = -n . (p - p_face) at its point
// p deepest along -n.
//
// Contact starts only from the front. Per probe and face the element keeps a state: in front
// (d <= 0), behind (d > 0, not in contact) or in contact. At the first step a probe behind a
// face is in contact only if it lies within kStartToleranceM of the plane and inside the bounds
// (a body placed on a seat touches it); deeper, nothing says it came from the front. A probe comes
// into contact when it crosses the face's plane from the front inside the face's bounds, or when it
// slides into the bounds no deeper than the face's present contact (it joins the pressed-in patch).
// It stays in contact while it is behind the plane and inside the bounds; a probe that crosses the
// plane beside a panel, or comes round an edge behind it, is behind and feels nothing (a closed
// box's other faces meet it there). Between a probe in contact and one that slid off an edge while
// in contact, the part of the segment still over the face keeps pressing it (see below).
//
// Deflection and point. Each probe in contact has an edge weight w in [0, 1], fading from 1 to 0
// over the last kEdgeBandM inside the face's edges (a rounded edge: the force stays continuous
// as a segment slides off); the contact's deflection is delta = max w d.
// The force acts at the w d-weighted centre of the penetrating rim points and support points of
// the probes in contact, so a face or a side lying on the plane is loaded in its middle, not at
// a flipping corner; a section's support point (its deepest, between its rim points) weighs
// only its depth beyond the deepest rim point's, so that it carries a section no rim point
// touches yet and nothing of one lying flat, whose deepest point jumps across it as it tilts.
//
// Normal force, along n:
//   F = max(0, F_e + c r d(delta)/dt),  F_e = sum_i m_i w_i f_e(d_i) / sum_i m_i,
//   m_i = s_i w_i d_i,
//   r = min(1, max(F_e / f(delta_c), F_rest / (c |d(delta)/dt|))),  where
//   F_e is the probes' forces averaged with the weights w d that place the force, and with s_i
//     each probe's share of the segment's line (1; less where the line enters the edge band:
//     below): a flat face pressed evenly d deep, or one point, gives f(d); a segment tilted on
//     the face, for a linear f, the force of the depth under its contact point (two thirds of
//     the deepest probe's for a wedge-shaped patch). The deepest probe's force, max w f(d),
//     which F_e was before, grew with the tilt either way from lying flat (f' L / 2 a radian,
//     L the patch's length) while it acted at the patch's centre: a force field with a curl, from
//     which a foot resting on a toe pan drew energy, rocking in a limit cycle (a p95 seated 10 mm
//     further forward: 35-168 N at 50-65 Hz, for as long as the run lasted). The mean grows with
//     the tilt's square, its curl vanishing as the patch lies flat, and that foot rests
//     (tests/scenes/seating_test.cpp);
//   f_e(d_i) is the loading curve f(d_i), or below the probe's deepest compression d_max,i of
//     this contact the unloading line f(d_max,i) - k_u (d_max,i - d_i) (hysteresis, kept where
//     the surface was pressed and of how far it was pressed, not of the edge's weight: a long
//     segment whose deepest part slides off an edge loads the rest of the face along its own
//     curve, and a segment sliding along an edge does not reload a steep unloading line);
//   d(delta)/dt = -n . v at the contact point, and the damping c ramps in with the elastic
//     force F_e up to the loading force at delta_c: no force at first touch, nor once the
//     surface has unloaded to its set (on the loading curve's first, linear piece, where delta_c
//     lies by default, r = delta / delta_c; ramped by the deflection instead, a segment that slid
//     off a knee bolster's edge band carried 530 N of damping on 4 N of elastic force, gone in
//     one step as the contact ended); but a damping force up to F_rest = kRestingDampingN is
//     always in full while the contact lasts (r = 1 while c |d(delta)/dt| <= F_rest, even where
//     the unloading line is back at zero force), so that a touch at any speed, and the contact's
//     end, step the force by at most F_rest, and a segment at rest is damped as c says however
//     lightly it presses: ramped alone, feet resting on a toe pan (2000 N at 10 mm, 0.2-0.5 mm
//     deep under 40-100 N, on an unloading line 10 times as stiff) had 1-5 % of its damping, and
//     a p95's feet, held on the slope by friction near its limit, rocked and slipped there at
//     90 Hz between 0 and 360 N all through settling (with the F_rest only where F_e > 0, in
//     bursts of 40-50 N in 1 ms as they lifted off its set between rocks).
//   Besides the probes, the points where the line between a probe in contact and its neighbour
//     enters the face's inner edge band count in delta and F_e at weight 1 (the part of a
//     segment over the face when a section is beyond its edge), at the line's depth (no deeper
//     than the probe in contact unless both are in contact or slid off), remembering the two
//     probes' compressions interpolated, a neighbour in front of the face remembering none, one
//     behind as much as the probe in contact (as each comes into contact so: a neighbour in
//     front that took the pressed probe's whole memory had stepped a knee bolster by 2 kN as it
//     touched). In F_e each takes the trapezoid rule's share of the line, half the line between
//     its neighbouring nodes, the line's two sections half the line to their nearest node
//     instead of half the whole, so that F_e does not step as such a point appears at a section
//     or leaves it; toward a neighbour behind the plane out of contact (which carries nothing
//     while the line is pressed up to it) it counts in delta alone.
// Friction: each pair in contact is anchored where it touched by a tangential spring and damper
// (Cundall and Strack's contact model, as in discrete-element codes; the elastic-plastic
// friction of penalty contacts), so that it holds (sticks) under a tangential load below mu F and
// slides at mu F above it. With s the pair's stretch in the face's plane (kept in the face's u,
// n x u coordinates, so that it moves with a carried surface) and v_t the sliding velocity at the
// contact point, each step:
//   s <- s + v_t dt;  F_t = -(k s + c v_t);  if |F_t| > mu F: F_t <- mu F F_t/|F_t|, s <- -F_t/k
// (while it slides the anchor follows, the spring holding mu F). k = m_eff omega^2 and
// c = 2 m_eff omega, critically damped at omega = 2 pi kStickFrequencyHz, with m_eff the
// segment's effective mass at the point, the least along the face's two axes (1/m_eff = 1/m +
// (r x t)^T I_W^-1 (r x t)); for a surface carried by a link, the two links' in series. On such a
// surface velocities are relative to the carrier, and the carrier takes the opposite force at
// the same point; on a collapsing column's surfaces they are relative to the column's stroke.
// The spring stands in for a rigid tangential constraint, as MuJoCo's solref does, and its
// frequency is a numerical choice: at 200 Hz a contact holding a segment against 50 g stretches
// 0.3 mm, less than a seat's foam or the skin shears, and frontal_unbelted_airbag's head
// excursion was the same within 1.5 % at 100 to 800 Hz and at 1e-4 to 2.5e-5 s (measured
// before the rocking moment below; with it, 448, 447 and 446 mm at 1e-4, 5e-5 and 2.5e-5 s).
// The semi-implicit step is stable while n omega dt < 0.83-0.97 for n such contacts on one
// segment (the shipped scenes have at most 3); omega dt is 0.126 at 1e-4 s (7 contacts), and
// longer steps lower omega to kStickMaxOmegaStep / dt. A pair's stretch ends with its contact.
//
// Rocking. The force acts at one point, and its damping on that point's normal velocity, which
// rocking about it leaves near zero; so the damping is also spread over the points as they are
// weighted, as a distributed contact's dampers are, giving a moment about the contact point:
//   M = -c r [n]x C [n]x^T w_rel,
// C the points' w d-weighted covariance about the contact point (W), w_rel the segment's angular
// velocity relative to the surface (dissipative: M . w_rel <= 0), at most F sqrt(tr C) (the
// force's point may not leave the patch). Without it a segment lying on a face rocked nearly
// undamped: the p50's upper torso on its back on a 100 kN/m, 500 N s/m floor, let go pitched
// 1.7 degrees, still rocked at 0.08 rad/s after 2 s without friction and at 0.84 rad/s with
// friction 0.5; with it, under 1e-3 rad/s (tests/engine/contact_friction_test.cpp).
//
// The friction before this was capped at half the force that stops the sliding in one step:
// a segment pushed along a face crept at a speed proportional to dt where Coulomb friction holds
// it, so that frontal_unbelted_airbag's head excursion jumped by 100 mm between 40.0 and
// 40.2 km/h at 1e-4 s and not at 5e-5 s. With the stick state (and the rocking moment) it runs
// 439 to 466 mm from 39.6 to 40.6 km/h, within 1 mm at both steps.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/force_element.h"
#include "engine/solid_support.h"

namespace occsim::engine {

struct ContactCharacteristic {
  std::vector<double> deflection_m;  // increasing, starting at 0
  std::vector<double> force_N;       // loading force at each deflection (extrapolated linearly)
  double unloading_stiffness_N_per_m = 0;  // k_u; must be >= the curve's slopes
  double damping_Ns_per_m = 0;             // c, reached at the loading force at damping_ramp_m
  double damping_ramp_m = 0.01;            // delta_c > 0
  double friction_coefficient = 0;
};

// A flat face of a contact surface, in W.
struct ContactFace {
  Eigen::Vector3d point_W_m;          // the rectangle's centre (a point of an unbounded plane)
  Eigen::Vector3d normal_W;           // unit, out of the surface toward the occupant
  Eigen::Vector3d u_W;                // unit, in the plane: the rectangle's first axis
  Eigen::Vector2d half_size_m{0, 0};  // half extents along u and n x u; 0 0 = unbounded
};

// A steering column that collapses: the vehicle surfaces on it (the wheel's rim and hub) move
// along axis_W (unit, forward along the column, away from the driver) by its stroke s. Massless
// and viscoplastic: with F the push of those surfaces' contacts along the axis,
//   ds/dt = max(0, F - collapse_force_N) / damping_Ns_per_m  while s < max_stroke_m, else 0
// (it holds until the push passes the collapse force, then yields at about that force), judged
// on the last step's push.
struct CollapsingColumn {
  std::string name;  // channels column_<name>_stroke_mm and column_<name>_force_N
  Eigen::Vector3d axis_W{1, 0, 0};
  double collapse_force_N = 6000;
  double damping_Ns_per_m = 2000;
  double max_stroke_m = 0.1;
};

// A surface of the vehicle (faces in W) or of the body itself (faces in the frame of the link
// that carries it, which takes the reaction: the abdomen against the thighs).
struct ContactSurface {
  std::string name;
  std::vector<ContactFace> faces;  // one for a plane or a panel, six for a box
  ContactCharacteristic characteristic;
  int carrier = -1;          // the link carrying the faces; -1: the vehicle (faces in W)
  std::vector<int> acts_on;  // the links it meets; empty: every link but its carrier
  int column = -1;           // a vehicle surface on a collapsing column (index), or -1
};

// Returns the six outward faces of a closed box whose front face is `front`, extending depth_m
// behind it (front, back, and the four sides).
std::vector<ContactFace> box_faces(const ContactFace& front, double depth_m);

// Returns a face of the surface in W for the state (faces of a surface carried by a link are
// given in the link's frame).
ContactFace face_in_world(const ContactSurface& surface, const ContactFace& face,
                          const BodyState& state);

// Returns the loading force (N) of a characteristic at deflection delta (m).
double loading_force_N(const ContactCharacteristic& c, double delta_m);

// Width (m) of the band inside a face's edges over which contact fades out.
inline constexpr double kEdgeBandM = 0.01;
// The damping force (N) that a contact has in full however lightly it presses (F_rest above):
// below the lightest loads segments rest with in the shipped scenes (the two feet on a floor or a
// toe pan, 40-100 N), far below what a crash loads; with c = 400 N s/m, motions under 25 mm/s.
inline constexpr double kRestingDampingN = 10;
// Depth within which a probe found behind a face at the first step is taken as touching it.
inline constexpr double kStartToleranceM = 1e-3;
// Natural frequency (Hz) of the tangential spring that holds a contact that sticks.
inline constexpr double kStickFrequencyHz = 200;
// The largest omega dt the stick spring may take (stable with up to 7 contacts on a segment); a
// longer step than 1.03e-4 s lowers its frequency.
inline constexpr double kStickMaxOmegaStep = 0.13;

class Contacts : public ForceElement {
 public:
  // Contact between every segment of `a` and every surface, integrated with time step dt; the
  // surfaces' `column` indices refer to `columns`.
  Contacts(const body::BodyModel& model, const Articulation& a, std::vector<ContactSurface> s,
           double time_step_s, std::vector<CollapsingColumn> columns = {});
  // Adds the contact forces (at the contact points, with their moments) and advances the
  // probes' contact states.
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels: the resultant force each surface exerts, contact_<surface>_N, and each column's
  // stroke and axial push, column_<name>_stroke_mm and column_<name>_force_N.
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // State: whether it started, the start penetrations, the deepest onset, every pair's
  // deflection and friction stretch, and every probe's contact state and deepest deflection.
  std::string state_kind() const override { return "contacts"; }
  std::vector<double> state_words() const override;
  bool restore_state_words(const std::vector<double>& words) override;
  // Returns the total normal plus friction force each surface applied in the last add_loads, W.
  const std::vector<Eigen::Vector3d>& surface_forces_W_N() const { return surface_force_; }
  // Returns the surfaces.
  const std::vector<ContactSurface>& surfaces() const { return surfaces_; }
  // Returns column c's stroke (m) after the last add_loads.
  double column_stroke_m(std::size_t c) const { return column_state_[c].stroke_m; }

  // The deepest deflection at which a contact started so far: a contact entered from the front
  // starts within one step's travel of the face.
  struct Onset {
    double depth_m = 0;
    double time_s = 0;
    int link = -1;
    int surface = -1;
  };
  // Returns the deepest contact onset of the run so far.
  const Onset& deepest_onset() const { return deepest_onset_; }
  // A segment found inside a vehicle surface when the run started (behind every face of a box,
  // or just behind a panel or plane within its bounds): it is not in contact with it (nothing
  // says it came from the front), which a scene rarely means.
  struct StartPenetration {
    int link = -1;
    int surface = -1;
    double depth_m = 0;
  };
  // Returns the segments that started inside a surface deeper than kStartToleranceM.
  const std::vector<StartPenetration>& start_penetrations() const { return start_penetrations_; }

 private:
  // unknown: before the first step (see add_loads); in_front: d <= 0; behind: d > 0, not in
  // contact (came from beside or behind the face);
  // in_contact; slid_off: behind the plane beyond an edge after being in contact (the part of
  // the segment between it and the edge may still press the face).
  enum class ProbeState : std::uint8_t { unknown, in_front, behind, in_contact, slid_off };
  struct Probe {  // one probe of a segment against one face
    ProbeState state = ProbeState::unknown;
    double delta_max_m = 0;  // deepest deflection while in contact (hysteresis)
  };
  struct Pair {                   // one segment against one face
    std::size_t first_probe = 0;  // into probes_state_
    double delta_m = 0;           // present deflection (0: not in contact)
    Eigen::Vector2d stretch_m{0, 0};  // the friction spring's s, along the face's u and n x u
  };
  struct Hit {  // a contact found this step, before friction
    std::size_t surface;
    double normal_N;
    Eigen::Vector3d normal_W, r_W, v_W;  // v_W relative to the surface
    Eigen::Vector3d u_W;                 // the face's first in-plane axis
    Pair* pair;                          // whose stretch friction advances
    Eigen::Vector3d rocking_W_Nm;        // the damping's moment against rocking, W
  };

  // Returns how far (m) link k, not in contact with face f (W) and past the first step, is
  // beyond its reach of the face (its distance to the plane, or beyond an edge, less its
  // bounding radius and a step's room); 0 if within it or in contact: touch() has work only then.
  double reach_margin_m(std::size_t k, const ContactFace& f, const Pair& pair,
                        const LinkState& ls) const;
  // Updates the probes of link k against face f (in W) of surface s, within its reach; returns
  // true with the hit if the segment is in contact with the face. `carrier` is the carrying
  // link's state, if any. Sets `idle_m` to how far every point of the segment may move with
  // nothing to update (wholly in front of the plane, or idle wholly behind it: the distance of
  // its nearest point to the plane; out of contact: the distance of its probe nearest the
  // plane), else 0.
  bool touch(std::size_t k, std::size_t s, const ContactFace& f, Pair& pair, const LinkState& ls,
             const LinkState* carrier, double time_s, Hit& hit, double& idle_m);
  // Returns true if surface s meets link k.
  bool meets(std::size_t s, std::size_t k) const;
  // Places the faces of the surfaces carried by links in W for the state.
  void place_faces(const BodyState& state);
  // Returns 1 / the effective mass (1/kg) of link k at r_W (from its centre) along t.
  double inverse_mass(std::size_t k, const LinkState& ls, const Eigen::Vector3d& r_W,
                      const Eigen::Vector3d& t) const;
  // Returns the friction force (N, W) of hit h on link k and advances its pair's stretch.
  Eigen::Vector3d friction_W_N(std::size_t k, const Hit& h, const BodyState& state);
  // Records the segments that start inside a surface: behind every face of a box, or behind a
  // lone face within its bounds and less than the segment's size deep.
  void find_start_penetrations(const BodyState& state);

  std::vector<ContactSurface> surfaces_;
  std::vector<CollapsingColumn> columns_;
  struct ColumnState {
    double stroke_m = 0;
    double rate_mps = 0;
    double push_N = 0;
  };
  std::vector<ColumnState> column_state_;
  std::vector<std::vector<ContactFace>> faces_W_;  // per surface, in W (placed each step)
  std::vector<body::Solid> solids_;                // per link
  std::vector<std::vector<ContactProbe>> probes_;  // per link
  std::vector<double> bounding_radius_m_;          // per link
  std::vector<double> inverse_mass_per_kg_;        // per link
  std::vector<Eigen::Vector3d> inverse_inertia_per_kg_m2_;  // per link, principal, segment frame
  double time_step_s_;
  // Per surface: the loading force (N) at its damping_ramp_m, from which its damping is in full.
  std::vector<double> damping_full_N_;
  std::vector<std::size_t> face_surface_;  // per face (all surfaces' faces in order): surface
  std::vector<Pair> pairs_;                // [link * faces + face]
  std::vector<Probe> probe_state_;
  std::vector<Eigen::Vector3d> surface_force_;
  std::vector<Hit> hits_;  // scratch
  // Per link: how far its points have moved at most, summed over the steps (m): each step adds
  // its centre's move plus its rotation's at the bounding radius.
  std::vector<double> odometer_m_;
  // [link * faces + face]: for a face of a surface fixed in the vehicle (no carrier, no column),
  // the link's odometer reading up to which the face needs no judging: when it was last judged,
  // the reading plus how far every point of the link could move with nothing to compute (its
  // reach margin, or touch's idle distance); -infinity for other surfaces (judged every step).
  std::vector<double> idle_until_m_;
  // [link * surfaces + surface]: the least of its faces' readings, to pass a surface at once.
  std::vector<double> surface_idle_until_m_;
  std::vector<char> meets_;                       // [link * surfaces + surface]: meets(s, k)
  std::vector<Eigen::Vector3d> last_centre_W_m_;  // per link, at the last add_loads
  std::vector<Eigen::Matrix3d> last_R_WS_;        // per link, at the last add_loads
  bool has_last_centres_ = false;
  Onset deepest_onset_;
  std::vector<StartPenetration> start_penetrations_;
  bool started_ = false;
};

}  // namespace occsim::engine
