// Seat belts made of tension-only ("one-way") springs (Huston 15.7): a belt is a polyline from a
// vehicle anchor through points fixed on body segments to another anchor; each span between two
// points is a spring of force per unit strain EA:
//   T = max(0, EA (l - l0) / l0 + c dl/dt)   while l > l0, else 0 (damping only in tension),
// so a belt never pushes. The free lengths l0 are the spans' lengths when the crash starts
// (t = 0, after settling: the belt is snug), plus slack on the retractor span. The retractor span
// (webbing from the retractor, e.g. the D-ring span) also takes
//   - a pretensioner: from fire_s it pulls in up to pull_in_m over duration_s, never pulling past
//     force_cap_N of span tension;
//   - a load limiter: when the span tension would exceed force_N the retractor pays out webbing
//     so that it stays at force_N;
//   - a lock: until lock_s the retractor reels webbing in and out freely (the span carries no
//     tension and its free length follows its length); from lock_s it holds.
// Forces act at the body points along the spans, with their moments about the segments' centres.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/articulation.h"
#include "engine/force_element.h"

namespace occsim::engine {

struct BeltPoint {
  int link = -1;        // link carrying the point; -1 for a vehicle anchor
  Eigen::Vector3d p_m;  // anchor: in W; body point: in the segment frame
};

struct Pretensioner {
  bool enabled = false;
  double fire_s = 0.01;
  double pull_in_m = 0.08;
  double duration_s = 0.008;
  double force_cap_N = 2500;
};

struct LoadLimiter {
  bool enabled = false;
  double force_N = 4500;
};

struct BeltSpec {
  std::string name;                       // "shoulder", "lap", ...
  std::vector<BeltPoint> points;          // anchor, body points..., anchor
  std::vector<std::string> span_names;    // one per span: channel belt_<span>_N
  double stiffness_N_per_strain = 150e3;  // EA of the webbing
  double damping_Ns_per_m = 200;          // on each span's rate of elongation, in tension only
  double slack_m = 0;                     // extra webbing on the retractor span at t = 0
  int retractor_span = 0;                 // -1: no retractor
  double lock_s = 0;                      // the retractor locks at this time (vehicle-sensitive)
  Pretensioner pretensioner;
  LoadLimiter load_limiter;
};

class Belts : public ForceElement {
 public:
  explicit Belts(std::vector<BeltSpec> belts);
  // Adds the span forces at the body points (nothing before t = 0, when the belts are snugged).
  void add_loads(const BodyState& state, Loads& loads) override;
  // Channels: belt_<span>_unfiltered_N, the tension of every span (crash_report adds the CFC 60
  // filtered belt_<span>_N).
  std::vector<std::string> channel_names() const override;
  void channel_values(std::vector<double>& out) const override;
  // Returns the tension (N) of span s of belt b in the last add_loads.
  double tension_N(std::size_t b, std::size_t s) const { return belts_[b].tension_N[s]; }

 private:
  struct Live {
    BeltSpec spec;
    std::vector<double> free_length_m;  // l0 per span (without pull-in and payout)
    std::vector<double> tension_N;
    double pulled_in_m = 0;
    double paid_out_m = 0;
    bool snug = false;
  };
  std::vector<Live> belts_;
};

}  // namespace occsim::engine
