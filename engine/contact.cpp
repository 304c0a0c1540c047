#include "engine/contact.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>

namespace occsim::engine {
namespace {

// A probe sliding into a face's bounds joins its contact when it is no deeper than the contact's
// deflection plus this: the same indentation continued, not a segment come round the edge.
constexpr double kJoinToleranceM = 1e-3;
// Room for one step's motion (1 cm at the runaway limit of 100 m/s and 1e-4 s) when a segment is
// judged wholly beside a face's rectangle.
constexpr double kBesideMarginM = 0.02;

// In-plane coordinates of a point relative to a face's centre, along u and v_W = normal x u.
Eigen::Vector2d in_plane(const ContactFace& f, const Eigen::Vector3d& v_W,
                         const Eigen::Vector3d& p_W) {
  const Eigen::Vector3d d = p_W - f.point_W_m;
  return {d.dot(f.u_W), d.dot(v_W)};
}

// In-plane coordinates of a point relative to a face's centre.
Eigen::Vector2d in_plane(const ContactFace& f, const Eigen::Vector3d& p_W) {
  return in_plane(f, f.normal_W.cross(f.u_W), p_W);
}

bool bounded(const ContactFace& f) { return f.half_size_m.x() > 0; }

// In-plane coordinates of the points of a segment relative to a face's centre: q(r_S) = q_c +
// P r_S for r_S from the segment's centre of mass in its frame, P's rows u and v_W = n x u taken
// into that frame (two dot products a point instead of a rotation into W and two).
struct SegmentInPlane {
  Eigen::Vector2d q_c;            // the centre of mass's
  Eigen::Matrix<double, 2, 3> P;  // from the segment frame
  Eigen::Vector2d operator()(const Eigen::Vector3d& r_S) const { return q_c + P * r_S; }
};

// Returns the edge fade w of a point of a face's plane (in-plane coordinates q): 1 inside the
// edge band, falling to 0 at the edges, negative outside.
double edge_weight(const ContactFace& f, const Eigen::Vector2d& q) {
  if (!bounded(f)) return 1;
  const double inside =
      std::min(f.half_size_m.x() - std::abs(q.x()), f.half_size_m.y() - std::abs(q.y()));
  return std::min(1.0, inside / kEdgeBandM);
}

// Returns true where edge_weight is positive (within the face's bounds), without dividing.
bool within_bounds(const ContactFace& f, const Eigen::Vector2d& q) {
  return !bounded(f) || std::min(f.half_size_m.x() - std::abs(q.x()),
                                 f.half_size_m.y() - std::abs(q.y())) > 0;
}

// Clips the segment a + t (b - a), t in [0, 1], to the rectangle |x| <= h.x, |y| <= h.y
// (Liang-Barsky); returns false if it misses, else the parameters where it enters and leaves.
bool clip_segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& h,
                  double t[2]) {
  if (h.x() <= 0 || h.y() <= 0) return false;
  const Eigen::Vector2d e = b - a;
  t[0] = 0;
  t[1] = 1;
  const double p[4] = {-e.x(), e.x(), -e.y(), e.y()};
  const double r[4] = {a.x() + h.x(), h.x() - a.x(), a.y() + h.y(), h.y() - a.y()};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (r[i] < 0) return false;
      continue;
    }
    const double ratio = r[i] / p[i];
    if (p[i] < 0)
      t[0] = std::max(t[0], ratio);
    else
      t[1] = std::min(t[1], ratio);
  }
  return t[0] <= t[1];
}

}  // namespace

std::vector<ContactFace> box_faces(const ContactFace& front, double depth_m) {
  const Eigen::Vector3d n = front.normal_W;
  const Eigen::Vector3d u = front.u_W;
  const Eigen::Vector3d v = n.cross(u);
  const double hu = front.half_size_m.x();
  const double hv = front.half_size_m.y();
  const double hd = depth_m / 2;
  const Eigen::Vector3d centre = front.point_W_m - hd * n;
  std::vector<ContactFace> faces = {front};
  faces.push_back({centre - hd * n, -n, u, {hu, hv}});
  faces.push_back({centre + hu * u, u, v, {hv, hd}});
  faces.push_back({centre - hu * u, -u, v, {hv, hd}});
  faces.push_back({centre + hv * v, v, n, {hd, hu}});
  faces.push_back({centre - hv * v, -v, n, {hd, hu}});
  return faces;
}

double loading_force_N(const ContactCharacteristic& c, double delta_m) {
  const std::vector<double>& x = c.deflection_m;
  const std::vector<double>& f = c.force_N;
  std::size_t i = 1;
  while (i + 1 < x.size() && x[i] < delta_m) ++i;
  return f[i - 1] + (f[i] - f[i - 1]) * (delta_m - x[i - 1]) / (x[i] - x[i - 1]);
}

Contacts::Contacts(const body::BodyModel& model, const Articulation& a,
                   std::vector<ContactSurface> s, double time_step_s,
                   std::vector<CollapsingColumn> columns)
    : surfaces_(std::move(s)),
      columns_(std::move(columns)),
      column_state_(columns_.size()),
      time_step_s_(time_step_s) {
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    for (std::size_t f = 0; f < surfaces_[i].faces.size(); ++f) face_surface_.push_back(i);
    faces_W_.push_back(surfaces_[i].faces);
    const ContactCharacteristic& c = surfaces_[i].characteristic;
    damping_full_N_.push_back(loading_force_N(c, c.damping_ramp_m));
  }
  for (const Link& l : a.links) {
    const body::Solid& solid = model.segment(l.segment).solid;
    solids_.push_back(solid);
    probes_.push_back(contact_probes(solid));
    bounding_radius_m_.push_back(bounding_radius_m(solid));
    inverse_mass_per_kg_.push_back(1 / l.mass_kg);
    inverse_inertia_per_kg_m2_.push_back(l.principal_inertia_kg_m2.cwiseInverse());
  }
  const std::size_t faces = face_surface_.size();
  for (std::size_t k = 0; k < a.links.size(); ++k)
    for (std::size_t f = 0; f < faces; ++f) {
      pairs_.push_back({probe_state_.size(), 0, Eigen::Vector2d::Zero()});
      probe_state_.resize(probe_state_.size() + probes_[k].size());
    }
  surface_force_.assign(surfaces_.size(), Eigen::Vector3d::Zero());
  odometer_m_.assign(a.links.size(), 0.0);
  idle_until_m_.assign(a.links.size() * faces, -INFINITY);
  surface_idle_until_m_.assign(a.links.size() * surfaces_.size(), -INFINITY);
  for (std::size_t k = 0; k < a.links.size(); ++k)
    for (std::size_t i = 0; i < surfaces_.size(); ++i) meets_.push_back(meets(i, k) ? 1 : 0);
  last_centre_W_m_.resize(a.links.size());
  last_R_WS_.resize(a.links.size());
}

bool Contacts::meets(std::size_t s, std::size_t k) const {
  const ContactSurface& surface = surfaces_[s];
  if (surface.carrier == static_cast<int>(k)) return false;
  return surface.acts_on.empty() || std::find(surface.acts_on.begin(), surface.acts_on.end(),
                                              static_cast<int>(k)) != surface.acts_on.end();
}

ContactFace face_in_world(const ContactSurface& surface, const ContactFace& f,
                          const BodyState& state) {
  if (surface.carrier < 0) return f;
  const LinkState& c = state.links[surface.carrier];
  return {c.p_WScm_m + c.R_WS * f.point_W_m, c.R_WS * f.normal_W, c.R_WS * f.u_W, f.half_size_m};
}

void Contacts::place_faces(const BodyState& state) {
  for (std::size_t s = 0; s < surfaces_.size(); ++s) {
    if (const int c = surfaces_[s].column; c >= 0) {
      const Eigen::Vector3d shift = column_state_[c].stroke_m * columns_[c].axis_W;
      for (std::size_t i = 0; i < surfaces_[s].faces.size(); ++i)
        faces_W_[s][i].point_W_m = surfaces_[s].faces[i].point_W_m + shift;
    }
    if (surfaces_[s].carrier < 0) continue;
    for (std::size_t i = 0; i < surfaces_[s].faces.size(); ++i)
      faces_W_[s][i] = face_in_world(surfaces_[s], surfaces_[s].faces[i], state);
  }
}

double Contacts::inverse_mass(std::size_t k, const LinkState& ls, const Eigen::Vector3d& r_W,
                              const Eigen::Vector3d& t) const {
  const Eigen::Vector3d rt_S = ls.R_WS.transpose() * r_W.cross(t);
  return inverse_mass_per_kg_[k] + rt_S.dot(inverse_inertia_per_kg_m2_[k].cwiseProduct(rt_S));
}

Eigen::Vector3d Contacts::friction_W_N(std::size_t k, const Hit& h, const BodyState& state) {
  Eigen::Vector2d& s = h.pair->stretch_m;
  const double mu = surfaces_[h.surface].characteristic.friction_coefficient;
  if (mu <= 0 || h.normal_N <= 0) {
    s.setZero();
    return Eigen::Vector3d::Zero();
  }
  const LinkState& ls = state.links[k];
  const Eigen::Vector3d& u = h.u_W;
  const Eigen::Vector3d v = h.normal_W.cross(u);
  // The least effective mass over the face's two axes (the stiffer spring would be less stable).
  double inverse = std::max(inverse_mass(k, ls, h.r_W, u), inverse_mass(k, ls, h.r_W, v));
  if (const int c = surfaces_[h.surface].carrier; c >= 0) {
    const LinkState& cs = state.links[c];
    const Eigen::Vector3d r_c = ls.p_WScm_m + h.r_W - cs.p_WScm_m;
    inverse += std::max(inverse_mass(c, cs, r_c, u), inverse_mass(c, cs, r_c, v));
  }
  const double omega = std::min(2 * M_PI * kStickFrequencyHz, kStickMaxOmegaStep / time_step_s_);
  const double k_N_per_m = omega * omega / inverse;
  const double c_Ns_per_m = 2 * omega / inverse;
  const Eigen::Vector2d v_t(h.v_W.dot(u), h.v_W.dot(v));
  s += v_t * time_step_s_;
  Eigen::Vector2d f = -(k_N_per_m * s + c_Ns_per_m * v_t);
  if (const double limit = mu * h.normal_N; f.norm() > limit) {
    f *= limit / f.norm();
    s = -f / k_N_per_m;  // slipping: the anchor follows, the spring holding mu F
  }
  return f.x() * u + f.y() * v;
}

double Contacts::reach_margin_m(std::size_t k, const ContactFace& f, const Pair& pair,
                                const LinkState& ls) const {
  // Farther from the face's plane, or beyond one of its edges, than the segment reaches (with
  // room for a step's motion), and not in contact: nothing to compute, and no state to keep.
  // No probe can be in contact, nor behind the plane within the bounds; and the segment can come
  // back within reach only through a band just inside these limits, where every probe is still
  // wholly on one side of the plane (set by touch) or outside the bounds (set from its depth
  // alone, whatever it was).
  if (pair.delta_m > 0 || probe_state_[pair.first_probe].state == ProbeState::unknown) return 0;
  const double reach_m = bounding_radius_m_[k] + kBesideMarginM;
  const Eigen::Vector3d d_W = ls.p_WScm_m - f.point_W_m;
  double margin = std::abs(f.normal_W.dot(d_W)) - reach_m;
  if (bounded(f)) {
    const Eigen::Vector2d q(d_W.dot(f.u_W), d_W.dot(f.normal_W.cross(f.u_W)));
    margin = std::max(margin, (q.cwiseAbs() - f.half_size_m).maxCoeff() - reach_m);
  }
  return std::max(margin, 0.0);
}

bool Contacts::touch(std::size_t k, std::size_t s, const ContactFace& f, Pair& pair,
                     const LinkState& ls, const LinkState* carrier, double time_s, Hit& hit,
                     double& idle_m) {
  idle_m = 0;
  const Eigen::Vector3d& n = f.normal_W;
  const double depth_of_centre = -n.dot(ls.p_WScm_m - f.point_W_m);
  const std::vector<ContactProbe>& probes = probes_[k];
  Probe* probe = &probe_state_[pair.first_probe];
  const double radius = bounding_radius_m_[k];
  const bool was_in_contact = pair.delta_m > 0;
  const bool idle = !was_in_contact && probe[0].state != ProbeState::unknown;
  const Eigen::Vector3d v_W = f.normal_W.cross(f.u_W);
  SegmentInPlane plane;
  plane.q_c = in_plane(f, v_W, ls.p_WScm_m);
  // Wholly in front of the plane, or wholly behind it and not in contact: nothing to compute.
  if (depth_of_centre < -radius || (depth_of_centre > radius && idle)) {
    const ProbeState all = depth_of_centre < 0 ? ProbeState::in_front : ProbeState::behind;
    std::fill(probe, probe + probes.size(), Probe{all, 0});
    pair.delta_m = 0;
    idle_m = std::abs(depth_of_centre) - radius;
    return false;
  }
  const Eigen::Vector3d n_S = ls.R_WS.transpose() * n;
  // The same judged on the solid itself, tighter than its bounding sphere for a long segment (a
  // thigh along a seat's side face): wholly in front when its deepest point is (every probe
  // goes in front), and, idle with every probe behind, still so when its shallowest point is
  // behind (none can start a contact: that takes a probe coming from the front).
  if (const double deepest = depth_of_centre - n_S.dot(support_point_m(solids_[k], -n_S));
      deepest <= 0) {
    std::fill(probe, probe + probes.size(), Probe{ProbeState::in_front, 0});
    pair.delta_m = 0;
    idle_m = -deepest;
    return false;
  }
  if (idle) {
    const double shallowest = depth_of_centre - n_S.dot(support_point_m(solids_[k], n_S));
    if (shallowest > 0 && std::all_of(probe, probe + probes.size(), [](const Probe& p) {
          return p.state == ProbeState::behind;
        })) {
      idle_m = shallowest;
      return false;
    }
  }
  plane.P.row(0) = (ls.R_WS.transpose() * f.u_W).transpose();
  plane.P.row(1) = (ls.R_WS.transpose() * v_W).transpose();
  const ContactCharacteristic& c = surfaces_[s].characteristic;
  // Each probe's deepest point q_S (segment frame): its depth d and its place q in the face's
  // plane; the edge weight w of those in contact.
  std::array<Eigen::Vector3d, kContactSections> q_S;
  std::array<double, kContactSections> d{}, w{};
  std::array<Eigen::Vector2d, kContactSections> q{};
  // How far the patch in contact was compressed: a probe that joins it shares that memory.
  double patch_memory = 0;
  for (std::size_t i = 0; i < probes.size(); ++i)
    if (probe[i].state == ProbeState::in_contact)
      patch_memory = std::max(patch_memory, probe[i].delta_max_m);
  probe_supports_m(solids_[k], probes, -n_S, q_S.data());
  for (std::size_t i = 0; i < probes.size(); ++i) {
    d[i] = depth_of_centre - n_S.dot(q_S[i]);
    q[i] = plane(q_S[i]);
    Probe& p = probe[i];
    const ProbeState before = p.state;
    if (d[i] <= 0) {
      p = {ProbeState::in_front, 0};
      continue;
    }
    const bool joins = was_in_contact && d[i] <= pair.delta_m + kJoinToleranceM;
    const bool inside = within_bounds(f, q[i]);
    if (before == ProbeState::unknown)
      p.state = inside && d[i] <= kStartToleranceM ? ProbeState::in_contact : ProbeState::behind;
    else if (!inside)
      p.state = before == ProbeState::in_contact || before == ProbeState::slid_off
                    ? ProbeState::slid_off
                    : ProbeState::behind;
    else if (before == ProbeState::in_front)
      p.state = ProbeState::in_contact;
    else if (before != ProbeState::in_contact) {
      p.state = joins ? ProbeState::in_contact : ProbeState::behind;
      if (joins) p.delta_max_m = std::max({p.delta_max_m, patch_memory, d[i]});
    }
    // A probe that slid off an edge keeps its memory: the part of the segment between it and the
    // edge is still the compressed part.
    if (p.state != ProbeState::in_contact && p.state != ProbeState::slid_off) p.delta_max_m = 0;
  }
  // The deflection, the largest w d over the probes in contact and, between a section in contact
  // and its neighbour, over the points where the line of their deepest points (straight: the
  // solid is linear between sections) enters the face's inner edge band: there the deepest point
  // of the part over the face lies when a section is beyond the edge. The elastic force, the
  // mean of those points' forces w f(d) weighted by w d and by each point's share of the line
  // between sections (1 a section; where the line enters the band, the trapezoid rule's, so that
  // the mean does not step as such a point appears at a section or leaves it).
  double delta = 0, elastic_sum = 0, weight_sum = 0;
  // A point pressed d deep with edge weight w carries w f(d), f on its own loading or unloading
  // branch (the material's memory is of how far it was compressed, d, not of w d).
  auto consider = [&](double share, double w_i, double d_i, double delta_max_i) {
    if (d_i <= 0 || w_i <= 0) return;
    delta = std::max(delta, w_i * d_i);
    double f_i = loading_force_N(c, d_i);
    if (d_i < delta_max_i)
      f_i = std::min(f_i, std::max(0.0, loading_force_N(c, delta_max_i) -
                                            c.unloading_stiffness_N_per_m * (delta_max_i - d_i)));
    const double weight = share * w_i * d_i;
    elastic_sum += weight * w_i * f_i;
    weight_sum += weight;
  };
  std::array<double, kContactSections> share;
  share.fill(1);
  if (bounded(f))
    for (std::size_t i = 0; i + 1 < probes.size(); ++i) {
      const ProbeState a = probe[i].state, b = probe[i + 1].state;
      if (a != ProbeState::in_contact && b != ProbeState::in_contact) continue;
      // The part between a probe in contact and its neighbour is the same surface of the
      // segment. Toward a neighbour in contact or slid off an edge it is pressed as they are
      // (interpolated); toward one in front or behind the plane, no deeper than the probe in
      // contact. Its memory of compression is interpolated too, a neighbour in front of the
      // plane remembering none (it comes into contact so: the memory does not change as it
      // does, which had stepped a knee bolster's force by 2 kN in a step), one behind as much as
      // the probe in contact (what came round the edge from behind was not pressed from the
      // front, and joins the patch with its memory).
      auto has_memory = [](ProbeState x) {
        return x == ProbeState::in_contact || x == ProbeState::slid_off;
      };
      if (a == ProbeState::unknown || b == ProbeState::unknown) continue;
      const std::size_t pressed = a == ProbeState::in_contact ? i : i + 1;
      const bool joined = has_memory(a) && has_memory(b);
      double t[2];
      const Eigen::Vector2d inner = f.half_size_m - Eigen::Vector2d::Constant(kEdgeBandM);
      if (!clip_segment(q[i], q[i + 1], inner, t)) continue;
      // The line's nodes: its two sections and the points inside it where it enters the band
      // (t[0] <= t[1]); each inner point takes half the line between its neighbouring nodes,
      // each section half the line to its nearest node instead of half the whole line. Toward
      // a neighbour behind the plane out of contact the line is pressed as the probe in contact
      // but the neighbour carries nothing: there a point entering the band counts in the
      // deflection alone (in the mean it would step as it reached the neighbour).
      const auto within_line = [](double x) { return x > 0 && x < 1; };
      const bool inside[2] = {within_line(t[0]), within_line(t[1])};
      if (!inside[0] && !inside[1]) continue;
      const bool in_mean = a != ProbeState::behind && b != ProbeState::behind;
      const double first = inside[0] ? t[0] : t[1], last = inside[1] ? t[1] : t[0];
      if (in_mean) {
        share[i] -= (1 - first) / 2;
        share[i + 1] -= last / 2;
      }
      for (int e = 0; e < 2; ++e) {
        if (!inside[e]) continue;
        const double ti = t[e];
        const double before = e == 1 && inside[0] ? t[0] : 0,
                     after = e == 0 && inside[1] ? t[1] : 1;
        double d_t = d[i] + ti * (d[i + 1] - d[i]);
        // (A probe in front keeps none: its own memory is 0.)
        const auto memory = [&](std::size_t j) {
          return probe[j].state == ProbeState::behind ? probe[pressed].delta_max_m
                                                      : probe[j].delta_max_m;
        };
        const double memory_t = (1 - ti) * memory(i) + ti * memory(i + 1);
        if (!joined) d_t = std::min(d_t, d[pressed]);
        consider(in_mean ? (after - before) / 2 : 0, 1, d_t, memory_t);
      }
    }
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (probe[i].state != ProbeState::in_contact) continue;
    w[i] = edge_weight(f, q[i]);
    consider(share[i], w[i], d[i], probe[i].delta_max_m);
  }
  const double elastic = weight_sum > 0 ? elastic_sum / weight_sum : 0;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (probe[i].state != ProbeState::in_contact) continue;
    probe[i].delta_max_m = std::max(probe[i].delta_max_m, d[i]);
  }
  pair.delta_m = delta;
  if (delta <= 0) {
    // The contact is over: what slid off the edges is now merely behind the plane.
    for (std::size_t i = 0; i < probes.size(); ++i)
      if (probe[i].state == ProbeState::slid_off) probe[i].state = ProbeState::behind;
    // Out of contact, a probe changes its state only by crossing the plane (one in front comes
    // into contact crossing it within the bounds; one behind, in or beside them, stays behind):
    // nothing changes until the segment has moved as far as its probe nearest the plane.
    idle_m = INFINITY;
    for (std::size_t i = 0; i < probes.size(); ++i) idle_m = std::min(idle_m, std::abs(d[i]));
    return false;
  }
  if (!was_in_contact && delta > deepest_onset_.depth_m)
    deepest_onset_ = {delta, time_s, static_cast<int>(k), static_cast<int>(s)};
  // The contact point: the w d-weighted centre of what penetrates, over the probes in contact.
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double total = 0;
  // The points' w d-weighted second moment, its six distinct entries xx yy zz xy xz yz.
  std::array<double, 6> second{};
  auto add = [&](const Eigen::Vector3d& p_S, double depth, double weight) {
    if (depth <= 0 || weight <= 0) return;
    const double m = weight * depth;
    const Eigen::Vector3d mp = m * p_S;
    weighted += mp;
    second[0] += mp.x() * p_S.x();
    second[1] += mp.y() * p_S.y();
    second[2] += mp.z() * p_S.z();
    second[3] += mp.x() * p_S.y();
    second[4] += mp.x() * p_S.z();
    second[5] += mp.y() * p_S.z();
    total += m;
  };
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (probe[i].state != ProbeState::in_contact) continue;
    const ContactProbe& section = probes[i];
    if (section.rim_m.empty()) {
      add(q_S[i], d[i], w[i]);
      continue;
    }
    // A section wholly within the face's inner band (its centre farther inside the edges than
    // its rim reaches, with room for rounding) has all its rim at edge weight 1.
    const double rim_reach_m = std::max(section.semi_axis_x_m, section.semi_axis_y_m);
    const bool inner =
        !bounded(f) ||
        (f.half_size_m - plane(Eigen::Vector3d(0, 0, section.z_m)).cwiseAbs()).minCoeff() >
            kEdgeBandM + rim_reach_m + 1e-9;
    double deepest_rim = 0;
    for (const Eigen::Vector3d& r : section.rim_m) {
      const double depth = depth_of_centre - n_S.dot(r);
      deepest_rim = std::max(deepest_rim, depth);
      if (depth > 0) add(r, depth, inner ? 1.0 : edge_weight(f, plane(r)));
    }
    // The section's deepest point, between its rim points, by as much as it is deeper than the
    // deepest of them: all of the section's load while none of them touches, none once one is
    // as deep. (At its full depth it jumped across the ellipse as a section lying parallel to
    // the face tilted through it, and the contact point with it: 16 mm under a pitching pelvis
    // in one step, 190 N of the seat's damping.)
    add(q_S[i], d[i] - deepest_rim, w[i]);
  }
  const Eigen::Vector3d r_W = ls.R_WS * (weighted / total);
  Eigen::Vector3d v = ls.v_WScm_mps + ls.w_WS_rad_s.cross(r_W);
  if (carrier) {
    const Eigen::Vector3d p_W = ls.p_WScm_m + r_W;
    v -= carrier->v_WScm_mps + carrier->w_WS_rad_s.cross(p_W - carrier->p_WScm_m);
  }
  if (const int col = surfaces_[s].column; col >= 0)
    v -= column_state_[col].rate_mps * columns_[col].axis_W;
  // The damping ramps in with the elastic force: no force at first touch, nor once the surface
  // has unloaded to its set (the deflection alone would keep it there, as when a segment
  // pressing a face's edge band slides off it: 530 N of damping on 4 N of elastic force at a
  // knee bolster, gone in one step as the contact ended).
  // Damping up to kRestingDampingN is always in full, so that a segment resting on a surface is
  // damped as the surface says however lightly it presses (the ramp had left a foot on a toe pan
  // at 2 % of it, and a p95's feet rocked there at 90 Hz, 0 to 360 N, all through settling).
  const double full_N = damping_full_N_[s];
  const double damping_N = c.damping_Ns_per_m * std::abs(n.dot(v));
  const double ramp = damping_N <= kRestingDampingN || full_N <= 0
                          ? 1.0
                          : std::min(1.0, std::max(elastic / full_N, kRestingDampingN / damping_N));
  const double normal = std::max(0.0, elastic - ramp * c.damping_Ns_per_m * n.dot(v));
  // The damping spread over the points as they are weighted resists the segment's rocking about
  // the contact point: -c [n]x C [n]x^T w, C the points' weighted covariance (W), w the angular
  // velocity relative to the surface; no larger than the normal force at the patch's spread.
  const Eigen::Vector3d centre_S = weighted / total;
  Eigen::Matrix3d second_S;
  second_S << second[0], second[3], second[4], second[3], second[1], second[5], second[4],
      second[5], second[2];
  const Eigen::Matrix3d C_W =
      ls.R_WS * (second_S / total - centre_S * centre_S.transpose()) * ls.R_WS.transpose();
  Eigen::Vector3d w_rel = ls.w_WS_rad_s;
  if (carrier) w_rel -= carrier->w_WS_rad_s;
  // [n]x C [n]x^T w = n x (C (w x n)).
  Eigen::Vector3d rocking = -ramp * c.damping_Ns_per_m * n.cross(C_W * w_rel.cross(n));
  const double most = normal * std::sqrt(std::max(0.0, C_W.trace()));
  if (const double m = rocking.norm(); m > most) rocking *= most / m;
  hit = {s, normal, n, r_W, v, f.u_W, &pair, rocking};
  return true;
}

void Contacts::find_start_penetrations(const BodyState& state) {
  for (std::size_t k = 0; k < solids_.size(); ++k) {
    const LinkState& ls = state.links[k];
    for (std::size_t s = 0; s < surfaces_.size(); ++s) {
      double deepest = 0;
      // The body's own surfaces overlap their neighbours at the joints by design.
      if (!meets(s, k) || surfaces_[s].carrier >= 0) continue;
      for (const ContactProbe& probe : probes_[k]) {
        // Inside the surface's solid: behind every face (within its bounds), by the least depth.
        double inside = INFINITY;
        for (const ContactFace& f : faces_W_[s]) {
          const Eigen::Vector3d n_S = ls.R_WS.transpose() * f.normal_W;
          const Eigen::Vector3d p_W =
              ls.p_WScm_m + ls.R_WS * probe_support_m(solids_[k], probe, -n_S);
          double d = -f.normal_W.dot(p_W - f.point_W_m);
          if (surfaces_[s].faces.size() == 1 && edge_weight(f, in_plane(f, p_W)) <= 0) d = 0;
          inside = std::min(inside, d);
        }
        deepest = std::max(deepest, inside);
      }
      // Far behind a lone face (beyond the segment's own size) is merely on its other side.
      if (deepest > kStartToleranceM && deepest < 2 * bounding_radius_m_[k])
        start_penetrations_.push_back({static_cast<int>(k), static_cast<int>(s), deepest});
    }
  }
}

void Contacts::add_loads(const BodyState& state, Loads& loads) {
  place_faces(state);
  if (!started_) find_start_penetrations(state);
  started_ = true;
  for (Eigen::Vector3d& f : surface_force_) f.setZero();
  const std::size_t faces = face_surface_.size();
  for (std::size_t k = 0; k < solids_.size(); ++k) {
    const LinkState& ls = state.links[k];
    // The most any point of the segment moved since the last step: its centre's move plus its
    // rotation's, |(R - R_last) r| <= |R - R_last|_F |r| for r within the bounding radius. A
    // face's reach margin and idle distance shrink by no more.
    const bool judge_all = !has_last_centres_;
    if (!judge_all)
      odometer_m_[k] += (ls.p_WScm_m - last_centre_W_m_[k]).norm() +
                        (ls.R_WS - last_R_WS_[k]).norm() * bounding_radius_m_[k];
    const double odometer = odometer_m_[k];
    last_centre_W_m_[k] = ls.p_WScm_m;
    last_R_WS_[k] = ls.R_WS;
    hits_.clear();
    std::size_t face = 0;
    for (std::size_t s = 0; s < surfaces_.size(); ++s) {
      const std::size_t first_face = face;
      face += faces_W_[s].size();
      if (!meets_[k * surfaces_.size() + s]) continue;
      // A face that the segment was farther from than it has moved since it was judged (by its
      // reach, or wholly on one side of its plane with nothing to update) would be judged so
      // again, with the same state: passed, and a surface with only such faces at once.
      double& surface_until = surface_idle_until_m_[k * surfaces_.size() + s];
      if (!judge_all && odometer < surface_until) continue;
      const int c = surfaces_[s].carrier;
      const bool fixed = c < 0 && surfaces_[s].column < 0;
      const LinkState* carrier = c >= 0 ? &state.links[c] : nullptr;
      double least = INFINITY;
      for (std::size_t i = 0; i < faces_W_[s].size(); ++i) {
        double& until = idle_until_m_[k * faces + first_face + i];
        if (judge_all || odometer >= until) {
          const ContactFace& f = faces_W_[s][i];
          Pair& pair = pairs_[k * faces + first_face + i];
          double idle_m = reach_margin_m(k, f, pair, ls);
          Hit hit;
          if (idle_m <= 0 && touch(k, s, f, pair, ls, carrier, state.time_s, hit, idle_m))
            hits_.push_back(hit);
          else
            pair.stretch_m.setZero();
          until = fixed ? odometer + idle_m : -INFINITY;
        }
        least = std::min(least, until);
      }
      surface_until = least;
    }
    if (hits_.empty()) continue;
    for (const Hit& h : hits_) {
      const Eigen::Vector3d force = h.normal_N * h.normal_W + friction_W_N(k, h, state);
      loads.force_W_N[k] += force;
      loads.torque_W_Nm[k] += h.r_W.cross(force) + h.rocking_W_Nm;
      surface_force_[h.surface] += force;
      if (const int c = surfaces_[h.surface].carrier; c >= 0) {
        const Eigen::Vector3d r_c = ls.p_WScm_m + h.r_W - state.links[c].p_WScm_m;
        loads.force_W_N[c] -= force;
        loads.torque_W_Nm[c] -= r_c.cross(force) + h.rocking_W_Nm;
      }
    }
  }
  has_last_centres_ = true;
  // The columns yield to the push their surfaces took this step (the reaction of the forces on
  // the body, along the axis).
  for (ColumnState& c : column_state_) c.push_N = 0;
  for (std::size_t s = 0; s < surfaces_.size(); ++s)
    if (const int c = surfaces_[s].column; c >= 0)
      column_state_[c].push_N -= columns_[c].axis_W.dot(surface_force_[s]);
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    ColumnState& st = column_state_[c];
    const CollapsingColumn& col = columns_[c];
    st.rate_mps = st.stroke_m < col.max_stroke_m
                      ? std::max(0.0, st.push_N - col.collapse_force_N) / col.damping_Ns_per_m
                      : 0.0;
    st.stroke_m = std::min(col.max_stroke_m, st.stroke_m + st.rate_mps * time_step_s_);
  }
}

std::vector<std::string> Contacts::channel_names() const {
  std::vector<std::string> names;
  for (const ContactSurface& s : surfaces_) names.push_back("contact_" + s.name + "_N");
  for (const CollapsingColumn& c : columns_) {
    names.push_back("column_" + c.name + "_stroke_mm");
    names.push_back("column_" + c.name + "_force_N");
  }
  return names;
}

void Contacts::channel_values(std::vector<double>& out) const {
  for (const Eigen::Vector3d& f : surface_force_) out.push_back(f.norm());
  for (const ColumnState& c : column_state_) {
    out.push_back(1e3 * c.stroke_m);
    out.push_back(c.push_N);
  }
}

std::vector<double> Contacts::state_words() const {
  std::vector<double> w{started_ ? 1.0 : 0.0, static_cast<double>(start_penetrations_.size())};
  for (const StartPenetration& p : start_penetrations_)
    w.insert(w.end(), {static_cast<double>(p.link), static_cast<double>(p.surface), p.depth_m});
  w.insert(w.end(), {deepest_onset_.depth_m, deepest_onset_.time_s,
                     static_cast<double>(deepest_onset_.link),
                     static_cast<double>(deepest_onset_.surface)});
  for (const Pair& p : pairs_) w.insert(w.end(), {p.delta_m, p.stretch_m.x(), p.stretch_m.y()});
  for (const Probe& p : probe_state_)
    w.insert(w.end(), {static_cast<double>(p.state), p.delta_max_m});
  for (const ColumnState& c : column_state_) w.insert(w.end(), {c.stroke_m, c.rate_mps, c.push_N});
  return w;
}

bool Contacts::restore_state_words(const std::vector<double>& w) {
  const auto whole = [](double x, double lo, double hi) {
    return x >= lo && x <= hi && x == std::floor(x);
  };
  const double links = static_cast<double>(solids_.size());
  const double surfaces = static_cast<double>(surfaces_.size());
  if (w.size() < 2 || !whole(w[0], 0, 1) || !whole(w[1], 0, links * surfaces)) return false;
  const std::size_t n_pen = static_cast<std::size_t>(w[1]);
  const std::size_t expected =
      2 + 3 * n_pen + 4 + 3 * pairs_.size() + 2 * probe_state_.size() + 3 * column_state_.size();
  if (w.size() != expected) return false;
  std::size_t i = 2;
  std::vector<StartPenetration> penetrations;
  for (std::size_t n = 0; n < n_pen; ++n, i += 3) {
    if (!whole(w[i], 0, links - 1) || !whole(w[i + 1], 0, surfaces - 1)) return false;
    penetrations.push_back({static_cast<int>(w[i]), static_cast<int>(w[i + 1]), w[i + 2]});
  }
  if (!whole(w[i + 2], -1, links - 1) || !whole(w[i + 3], -1, surfaces - 1)) return false;
  const Onset onset{w[i], w[i + 1], static_cast<int>(w[i + 2]), static_cast<int>(w[i + 3])};
  i += 4;
  const std::size_t probes_at = i + 3 * pairs_.size();
  for (std::size_t n = 0; n < probe_state_.size(); ++n)
    if (!whole(w[probes_at + 2 * n], 0, static_cast<double>(ProbeState::slid_off))) return false;
  started_ = w[0] == 1;
  start_penetrations_ = std::move(penetrations);
  deepest_onset_ = onset;
  for (Pair& p : pairs_) {
    p.delta_m = w[i];
    p.stretch_m = {w[i + 1], w[i + 2]};
    i += 3;
  }
  for (Probe& p : probe_state_) {
    p.state = static_cast<ProbeState>(static_cast<int>(w[i]));
    p.delta_max_m = w[i + 1];
    i += 2;
  }
  for (ColumnState& c : column_state_) {
    c = {w[i], w[i + 1], w[i + 2]};
    i += 3;
  }
  has_last_centres_ = false;  // every face judged again at the next step
  return true;
}

}  // namespace occsim::engine
