#include "restraints/airbag.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "engine/solid_support.h"

namespace occsim::restraints {
namespace {

// Returns the signed distance estimate (m, + inside) of the point q = D^-1 R^T (p - c) of an
// ellipsoid with semi-axes D: -g / |grad g|.
double depth_inside_m(const Eigen::Vector3d& q, const Eigen::Vector3d& semi_axes_m) {
  const double gradient = 2 * q.cwiseQuotient(semi_axes_m).norm();
  if (gradient < 1e-12) return 1e9;  // the centre
  return (1 - q.squaredNorm()) / gradient;
}

double weight_of_depth(double depth_m) {
  return std::clamp(0.5 + depth_m / kAirbagBandM, 0.0, 1.0);
}

// Returns the share of a patch whose outward normal makes cosine c with the bag's outward normal
// that the fabric covers: 1 facing into the bag (c < -kFacingBand), 0 facing out of it.
double facing_weight(double c) { return std::clamp(0.5 - c / (2 * kFacingBand), 0.0, 1.0); }

}  // namespace

BagOverlap bag_overlap(const AirbagEllipsoid& e, const body::SolidSamples& samples,
                       const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& p_WS_m) {
  // q = A p_S + b: a sample's point in the bag's unit-sphere coordinates; M turns the solid's
  // normals into the bag's frame, where the bag's outward normal at q lies along D^-1 q.
  const Eigen::Vector3d inv_axes = e.semi_axes_m.cwiseInverse();
  const Eigen::Matrix3d M = e.R_WB.transpose() * R_WS;
  const Eigen::Matrix3d A = inv_axes.asDiagonal() * M;
  const Eigen::Vector3d b = inv_axes.asDiagonal() * (e.R_WB.transpose() * (p_WS_m - e.centre_W_m));
  // |D^-1 q| <= |q| / a_min, so a sample with |q|^2 - 1 >= band |q| / a_min lies half a band
  // outside (weight 0) and one with 1 - |q|^2 >= band |q| / a_min half a band inside (weight 1):
  // both decided without the distance's root and division, and compared squared (both sides
  // are positive there), without the root of |q| either.
  const double band_q = kAirbagBandM / e.semi_axes_m.minCoeff();
  const double band_q2 = band_q * band_q;
  const auto weight = [&](const Eigen::Vector3d& q) {
    const double q2 = q.squaredNorm();
    const double off = q2 - 1;  // + outside the unit sphere
    if (off * off >= band_q2 * q2) return off > 0 ? 0.0 : 1.0;
    return weight_of_depth(depth_inside_m(q, e.semi_axes_m));
  };
  // A group of samples within r of its centre q_c lies within r / a_min of it in q: wholly
  // where every weight is 0 (|q| >= q_out, the root of q^2 - 1 = band q) when |q_c| - r / a_min
  // is past q_out, with room for round-off.
  const double q_out = 0.5 * (band_q + std::sqrt(band_q2 + 4)) + 1e-9;
  const double inv_a_min = inv_axes.maxCoeff();
  const auto outside = [&](const body::SampleGroup& g) {
    return (A * g.centre_m + b).norm() - g.radius_m * inv_a_min >= q_out;
  };
  BagOverlap o;
  for (const body::SampleGroup& g : samples.volume_groups) {
    if (outside(g)) continue;
    for (std::size_t i = g.first; i < g.first + g.count; ++i) {
      const body::VolumeCell& c = samples.volume[i];
      o.volume_m3 += weight(A * c.p_m + b) * c.volume_m3;
    }
  }
  Eigen::Vector3d area_S = Eigen::Vector3d::Zero(), moment_S = Eigen::Vector3d::Zero();
  for (const body::SampleGroup& g : samples.surface_groups) {
    if (outside(g)) continue;
    for (std::size_t i = g.first; i < g.first + g.count; ++i) {
      const body::SurfacePatch& p = samples.surface[i];
      const Eigen::Vector3d q = A * p.p_m + b;
      double w = weight(q);
      if (w == 0) continue;
      const Eigen::Vector3d out_B = q.cwiseProduct(inv_axes);
      const double norm = out_B.norm();
      if (norm > 1e-12) w *= facing_weight((M * p.normal).dot(out_B) / norm);
      if (w == 0) continue;
      const Eigen::Vector3d a = w * p.area_m2 * p.normal;
      area_S += a;
      moment_S += p.p_m.cross(a);
    }
  }
  o.area_W_m2 = R_WS * area_S;
  o.moment_W_m3 = R_WS * moment_S;
  return o;
}

Airbags::Airbags(const body::BodyModel& model, const engine::Articulation& a,
                 std::vector<AirbagSpec> bags) {
  for (const engine::Link& l : a.links) {
    const body::Solid& solid = model.segment(l.segment).solid;
    samples_.push_back(body::solid_samples(solid, kAirbagPatchSpacingM, kAirbagCellSpacingM));
    bounding_radius_m_.push_back(engine::bounding_radius_m(solid));
    segment_names_.emplace_back(body::name_of(l.segment));
  }
  for (AirbagSpec& spec : bags) {
    AirbagGas gas(spec.gas);
    AirbagGasState state = gas.initial_state();
    bags_.push_back(Bag{std::move(spec), std::move(gas), state, 0, false, 0,
                        std::vector<Eigen::Vector3d>(a.links.size(), Eigen::Vector3d::Zero())});
  }
}

void Airbags::add_loads(const engine::BodyState& state, engine::Loads& loads) {
  const double t = state.time_s;
  for (Bag& bag : bags_) {
    std::fill(bag.force_W_N.begin(), bag.force_W_N.end(), Eigen::Vector3d::Zero());
    const AirbagShapeSpec& shape = bag.spec.shape;
    if (t < shape.fire_s) continue;
    const double dt = bag.fired ? t - bag.last_time_s : 0;
    bag.fired = true;
    bag.last_time_s = t;
    const AirbagEllipsoid e = airbag_ellipsoid(shape, t);
    bag.unfolded = unfolded_fraction(shape, t);
    double penetration_m3 = 0;
    overlaps_.assign(state.links.size(), BagOverlap{});
    const Eigen::Matrix3d R_BW = e.R_WB.transpose();
    for (std::size_t k = 0; k < state.links.size(); ++k) {
      const engine::LinkState& ls = state.links[k];
      // Skip a segment whose bounding sphere cannot reach the bag (the ellipsoid grown by its
      // radius and the band contains the ellipsoid's parallel body).
      const Eigen::Vector3d grown =
          e.semi_axes_m + Eigen::Vector3d::Constant(bounding_radius_m_[k] + kAirbagBandM);
      if ((R_BW * (ls.p_WScm_m - e.centre_W_m)).cwiseQuotient(grown).squaredNorm() > 1) continue;
      overlaps_[k] = bag_overlap(e, samples_[k], ls.R_WS, ls.p_WScm_m);
      penetration_m3 += overlaps_[k].volume_m3;
    }
    const double full_m3 = full_volume_m3(shape);
    const double room_m3 = std::max({e.volume_m3() - penetration_m3, kMinVolumeFraction * full_m3,
                                     bag.gas.spec().initial_volume_m3});
    if (dt > 0) bag.gas.step(bag.state, t - dt - shape.fire_s, dt, room_m3);
    const double gauge_Pa =
        std::max(0.0, bag.gas.pressure_Pa(bag.state) - bag.gas.spec().ambient_pressure_Pa);
    for (std::size_t k = 0; k < state.links.size(); ++k) {
      if (overlaps_[k].area_W_m2.isZero()) continue;
      bag.force_W_N[k] = -gauge_Pa * overlaps_[k].area_W_m2;
      loads.force_W_N[k] += bag.force_W_N[k];
      loads.torque_W_Nm[k] += -gauge_Pa * overlaps_[k].moment_W_m3;
    }
  }
}

std::vector<std::string> Airbags::channel_names() const {
  std::vector<std::string> names;
  for (const Bag& bag : bags_) {
    const std::string p = "airbag_" + bag.spec.name + "_";
    for (const char* n : {"pressure_kPa", "volume_L", "gas_mass_g", "temperature_K",
                          "inflow_g_per_s", "vent_flow_g_per_s", "leak_flow_g_per_s", "unfolded"})
      names.push_back(p + n);
    for (const std::string& s : segment_names_) names.push_back(p + s + "_N");
  }
  return names;
}

void Airbags::channel_values(std::vector<double>& out) const {
  for (const Bag& bag : bags_) {
    const AirbagGasState& s = bag.state;
    const double gauge_Pa = bag.gas.pressure_Pa(s) - bag.gas.spec().ambient_pressure_Pa;
    out.insert(out.end(), {gauge_Pa / 1000, s.volume_m3 * 1000, s.mass_kg * 1000,
                           bag.gas.temperature_K(s), s.inflow_kg_per_s * 1000,
                           s.vent_flow_kg_per_s * 1000, s.leak_flow_kg_per_s * 1000, bag.unfolded});
    for (const Eigen::Vector3d& f : bag.force_W_N) out.push_back(f.norm());
  }
}

}  // namespace occsim::restraints
