// Seat belts as one continuous webbing (Huston 15.7; MADYMO's and LS-DYNA's slip-ring belts): a
// belt runs from its first end (a retractor, restraints/retractor.h, or an anchor) through
// points to its last end (an anchor). A point is a ring fixed in the vehicle (D-ring, buckle
// tongue) or a point on a body segment (shoulder, sternum, pelvis). Each span between two points
// carries the tension of its stretch over its free (unstretched) length u:
//   T = T_e(l / u - 1) + c dl/dt while T_e > 0, else 0   (restraints/webbing_material.h;
//   damping only in tension, so a belt never pushes).
// The webbing is massless and slides through a point whose two tensions would break the capstan
// law T_tight <= T_slack exp(mu beta), beta the wrap angle between the spans, mu the point's
// static friction while it sticks and its dynamic friction while it slides; where it slides the
// law holds with equality. The webbing's free length is conserved except where the retractor
// reels, pulls in or yields it. Each step solves this exactly (to 1e-9 of the tensions) by active
// sets: given which points stick and which slide (and which way), the spans between sticking
// points share one tension scaled by the sliding points' ratios, found from their total free
// length; points whose slide runs backward stick, sticking points whose ratio is broken slide,
// until both hold. The sternum point sinks into the chest (restraints/soft_tissue.h) until the
// belt's push balances the thorax, an outer root on the deflection; a lap-belt point that has
// ridden over the ASIS sinks into the abdomen the same way, as deep as the pelvis lets it: not at
// all at the ASIS, fully kAbdomenBand_m above it (several sinking points: Gauss-Seidel sweeps of
// those roots). Points on tracks (the lap belt on the pelvis) ride across the body to where the
// webbing's pull along the track meets its friction, under the tensions balanced with the point
// there (a root on each point's ride, Gauss-Seidel sweeps over several). Forces act
// at the body points along the spans, with their moments about the segments' centres of mass;
// nothing acts before t = 0, when the belt is snugged.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/force_element.h"
#include "engine/pulse.h"
#include "restraints/retractor.h"
#include "restraints/soft_tissue.h"
#include "restraints/webbing_material.h"

namespace occsim::restraints {

struct BeltPoint {
  int link = -1;        // link carrying the point; -1 for a point fixed in the vehicle
  Eigen::Vector3d p_m;  // vehicle: in W; body point: in the segment frame
  std::string name;     // for channels (the ring's or landmark's name)
  bool slides = false;  // interior points: webbing passes through with friction
  double friction_static = 0;
  double friction_dynamic = 0;
  // The sternum point: sinks by the chest deflection along sink_S (a unit vector, segment frame).
  bool chest = false;
  // A tracked point past its mark (the ASIS) sinks into the abdomen along sink_S.
  bool abdomen = false;
  Eigen::Vector3d sink_S = -Eigen::Vector3d::UnitX();
  // A point that rides across the body: it may move along the straight track from p_m to
  // track_end_m (segment frame) where the webbing's pull along the track exceeds
  // track_friction times its pull across it (Coulomb friction of the webbing on the body).
  bool tracked = false;
  Eigen::Vector3d track_end_m = Eigen::Vector3d::Zero();
  double track_friction = 0;
  // On the track: the distance (m) from p_m of a landmark to report the point against (the ASIS
  // on the pelvis: channel belt_<belt>_<point>_above_<mark>_mm), and its name ("" for none).
  double mark_m = 0;
  std::string mark{};
};

// A buckle pretensioner: from fire_s it draws the ring `point` (the buckle tongue's, an index into
// the belt's points) along direction_W (unit) by up to pull_in_m, linearly over duration_s, and
// stops once the two spans at the ring together carry force_cap_N (judged on the last step).
struct BucklePretensioner {
  bool enabled = false;
  std::size_t point = 0;
  Eigen::Vector3d direction_W{0, 0, 1};  // down (SAE z) by default
  double fire_s = 0.01;
  double pull_in_m = 0.06;
  double duration_s = 0.008;
  double force_cap_N = 4000;
};

struct BeltSpec {
  std::string name;                     // "shoulder", "lap", "three_point", ...
  std::vector<BeltPoint> points;        // first end, points..., last end
  std::vector<std::string> span_names;  // one per span: channel belt_<span>_N
  WebbingMaterial material;
  double damping_Ns_per_m = 200;  // on each span's rate of stretch, in tension only
  double slack_m = 0;             // loose webbing in the first span at t = 0
  RetractorSpec retractor;        // at the first end when enabled
  Pretensioner pretensioner;      // in the retractor
  LoadLimiter load_limiter;       // in the retractor
  BucklePretensioner buckle_pretensioner;
};

class Belts : public engine::ForceElement {
 public:
  // The belts; `pulse` (may be null: no vehicle deceleration) for emergency-locking retractors;
  // the tissue laws under the belts' chest point (at most one in all belts) and abdomen points.
  Belts(std::vector<BeltSpec> belts, const engine::Pulse* pulse, SoftTissueSpec chest,
        SoftTissueSpec abdomen);
  // Adds the span forces at the body points (nothing before t = 0).
  void add_loads(const engine::BodyState& state, engine::Loads& loads) override;
  // Channels: belt_<span>_unfiltered_N (tension of every span; crash_report adds the CFC 60
  // belt_<span>_N), belt_<belt>_on_body_unfiltered_N (the magnitude of the resultant the webbing
  // exerts on the body), belt_<belt>_payout_mm (webbing off the retractor, - pulled in),
  // belt_<belt>_buckle_stroke_mm (with a buckle pretensioner),
  // belt_<belt>_slid_<point>_mm (free length slid through each sliding point toward the last
  // end), for points on tracks belt_<belt>_<point>_track_mm (how far it rode) and, with a mark,
  // belt_<belt>_<point>_above_<mark>_mm and belt_<belt>_<point>_track_angle_deg (the angle in
  // the segment's sagittal plane between the belt's line at the point, the sum of its two span
  // directions, and the track: 0 pulled along it, up the pelvis, 90 square to it, 180 down it),
  // for abdomen points belt_<belt>_<point>_abdomen_penetration_mm, and, with a chest point,
  // chest_deflection_unfiltered_mm (the chest's own: the sternum point's, or, once the belt has
  // lifted off, its tissue coming back to its set), chest_compression_unfiltered (deflection over
  // chest depth) and chest_force_unfiltered_N (the thorax's resistance; crash_report adds them at
  // CFC 180).
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // Appends every belt's points (W) at the body's state, first end to last: rings where they are
  // (a buckle tongue drawn by its pretensioner), body points where they have ridden along their
  // tracks and sunk into the tissue by the last add_loads.
  void drawn_points_W(const engine::BodyState& state,
                      std::vector<Eigen::Vector3d>& out) const override;
  // Returns the tension (N) of span s of belt b in the last add_loads.
  double tension_N(std::size_t b, std::size_t s) const { return belts_[b].tension_N[s]; }
  // Returns the free length (m) slid through point k of belt b toward the last end so far.
  double slid_m(std::size_t b, std::size_t k) const { return belts_[b].slid_m[k]; }
  // Returns the webbing paid out (m, - pulled in) by belt b's retractor (0 without one).
  double payout_m(std::size_t b) const;
  // Returns the webbing's free length (m) of belt b, all spans together.
  double free_length_m(std::size_t b) const;
  // Returns how far (m) point k of belt b has ridden along its track.
  double track_m(std::size_t b, std::size_t k) const { return belts_[b].track_m[k]; }
  // Returns the buckle pretensioner's stroke (m) of belt b so far.
  double buckle_stroke_m(std::size_t b) const { return belts_[b].buckle_stroke_m; }
  // Returns the deflection (m) of point k of belt b into its tissue (0 for other points) at the
  // end of the last add_loads.
  double deflection_m(std::size_t b, std::size_t k) const;

 private:
  enum class Slip : signed char {
    backward = -1,
    stick = 0,
    forward = 1
  };  // forward: to the last end
  // Where the belt's points are this step (W).
  struct Geometry {
    std::vector<Eigen::Vector3d> p_W, v_W, r_W;      // per point: position, velocity, from the CoM
    std::vector<double> l_m;                         // per span: length
    std::vector<Eigen::Vector3d> e_W;                // per span: unit vector from its first point
    // Per sinking point (as Live::sinks): its segment's CoM, undeflected offset, sink (W).
    std::vector<Eigen::Vector3d> cm_W, r0_W, sink_W;
    // Updates span i's length and direction from its points.
    void update_span(std::size_t i);
    // Puts point k (sinking point j) at deflection d (m) and updates its two spans.
    void deflect(std::size_t j, std::size_t k, double d);
  };
  // A point that sinks into soft tissue: its index, its tissue's law and state.
  struct Sink {
    std::size_t point;
    SoftTissue tissue;
    double most_m = 0;   // this step: the deepest the body lets it go (m)
    double trial_m = 0;  // this step: the deflection being balanced (m)
  };
  // A belt's state after a step: what solve() finds and add_loads() keeps.
  struct Solution {
    std::vector<double> free_m, elastic_N, through_m;  // per span, span, point
    std::vector<Slip> slip;                            // per point
    Retractor::State spool;
  };
  // A span group's balance solved this step, with what it depends on besides the step's start
  // (the spans' lengths and tension scales): solve() meets the same group again, unchanged, as
  // a sinking point elsewhere on the belt moves, and takes it from here.
  struct GroupBalance {
    std::size_t first = 0, last = 0;        // the group's spans
    std::vector<double> l_m, scale;         // per span of the group
    std::vector<double> free_m, elastic_N;  // what it gave, per span of the group
    Retractor::State spool;                 // and the spool after it (the first group)
  };
  struct Live {
    BeltSpec spec;
    std::optional<Retractor> retractor;     // the law; its state is in `at`
    Solution at;                            // as of the last step
    std::vector<double> tension_N, slid_m;  // per span, per point
    double buckle_stroke_m = 0;             // the buckle pretensioner's so far
    Eigen::Vector3d on_body_W_N = Eigen::Vector3d::Zero();  // resultant on the body, W
    std::vector<double> track_m;            // per point: how far along its track (m)
    Geometry g;                             // scratch
    Solution trial;                         // scratch
    std::vector<double> ratio, scale;       // scratch: per point, per span
    std::vector<std::pair<double, double>> wrap;  // per point: the cosine and mu of its ratio
    std::vector<GroupBalance> balances;           // scratch: this step's, the first `balances_used`
    std::size_t balances_used = 0;
    std::vector<Sink> sinks;                // chest and abdomen points
    std::vector<double> angle_deg;          // per point with a mark: its track angle
  };
  // Puts belt b's points (W) where the body's state, their tracks and the buckle's stroke put
  // them, its sinking points undeflected (their trial deflections kept, within the most the body
  // lets each sink now), and its spans between them.
  static void place(Live& belt, const engine::BodyState& state);
  // Places belt b and solves it there at t, sinking its points: belt.trial and belt.tension_N.
  void balance(Live& belt, const engine::BodyState& state, double t_s, double dt_s);
  // Moves belt b's tracked points to where the webbing's pull along each track balances its
  // friction under the tensions the belt has with the point there (each place tried balanced
  // again), and leaves the belt balanced at the last.
  void ride(Live& belt, const engine::BodyState& state, double t_s, double dt_s);
  // Finds belt b's balance of spool and sliding on its geometry at t, from its last step, in
  // belt.trial.
  void solve(Live& belt, double t_s);
  // Returns this step's balance of spans [first, last] at belt.g's lengths and the scales, or
  // null if it has not been solved.
  static const GroupBalance* solved_balance(const Live& belt, std::size_t first, std::size_t last);
  // Keeps belt.trial's balance of spans [first, last] as solved this step (up to a bound).
  static void keep_balance(Live& belt, std::size_t first, std::size_t last);
  // Returns the span tensions (N) of belt.trial, with damping (dt: the step).
  void span_tensions(const Live& belt, double dt_s, std::vector<double>& out) const;
  // Sinks belt b's chest and abdomen points until the belt's push on each balances its tissue,
  // solving the belt at those deflections into belt.trial and belt.tension_N (the tissues take
  // the deflections when add_loads accepts them).
  void sink(Live& belt, double t_s, double dt_s);
  // Returns the deflection (m) of the belt's point k into its tissue (0 for other points).
  static double deflection_m_of(const Live& belt, std::size_t k);
  // Returns the chest's tissue under a belt, or null without one.
  const SoftTissue* chest() const;
  std::vector<Live> belts_;
  const engine::Pulse* pulse_;
  bool started_ = false;
  double last_time_s_ = 0;
};

}  // namespace occsim::restraints
