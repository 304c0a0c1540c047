#include "engine/contact.h"

#include <Eigen/Geometry>
#include <cmath>

#include "engine/solid_support.h"

namespace occsim::engine {
namespace {

// Sliding speed below which friction is scaled down (it would chatter at exact rest).
constexpr double kFrictionSmoothingMps = 1e-3;
// Fraction of explicit integration's viscous stability limit (c dt / m < 1 for a free mass
// pressed on a surface) that the smoothed friction may use.
constexpr double kFrictionStabilityFraction = 0.25;

}  // namespace

double loading_force_N(const ContactCharacteristic& c, double delta_m) {
  const std::vector<double>& x = c.deflection_m;
  const std::vector<double>& f = c.force_N;
  std::size_t i = 1;
  while (i + 1 < x.size() && x[i] < delta_m) ++i;
  return f[i - 1] + (f[i] - f[i - 1]) * (delta_m - x[i - 1]) / (x[i] - x[i - 1]);
}

Contacts::Contacts(const body::BodyModel& model, const Articulation& a,
                   std::vector<ContactSurface> s, double time_step_s)
    : surfaces_(std::move(s)),
      time_step_s_(time_step_s),
      max_penetration_(a.links.size() * surfaces_.size(), 0.0),
      surface_force_(surfaces_.size(), Eigen::Vector3d::Zero()) {
  for (const Link& l : a.links) {
    solids_.push_back(model.segment(l.segment).solid);
    rims_.push_back(rim_points_m(model.segment(l.segment).solid));
    // The farthest point from the centre of mass bounds the solid: a support point along the
    // longest axis, or a rim point.
    const body::Solid& solid = model.segment(l.segment).solid;
    double r = 0;
    const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                    Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()};
    for (const Eigen::Vector3d& d : axes) r = std::max(r, support_point_m(solid, d).norm());
    for (const Eigen::Vector3d& q : rims_.back()) r = std::max(r, q.norm());
    bounding_radius_m_.push_back(r);
    mass_kg_.push_back(l.mass_kg);
  }
}

void Contacts::add_loads(const BodyState& state, Loads& loads) {
  for (Eigen::Vector3d& f : surface_force_) f.setZero();
  for (std::size_t k = 0; k < solids_.size(); ++k) {
    const LinkState& ls = state.links[k];
    for (std::size_t s = 0; s < surfaces_.size(); ++s) {
      const ContactSurface& surface = surfaces_[s];
      const Eigen::Vector3d& n = surface.normal_W;
      double& delta_max = max_penetration_[k * surfaces_.size() + s];
      const double depth_of_centre = -n.dot(ls.p_WScm_m - surface.point_W_m);
      // Far from the plane (or far behind it): no contact, without computing the solid's shape.
      if (depth_of_centre < -bounding_radius_m_[k] ||
          depth_of_centre > bounding_radius_m_[k] + surface.thickness_m) {
        delta_max = 0;
        continue;
      }
      const Eigen::Vector3d n_S = ls.R_WS.transpose() * n;
      Eigen::Vector3d r_S = support_point_m(solids_[k], -n_S);
      const double delta = depth_of_centre - n_S.dot(r_S);
      if (delta <= 0 || delta > surface.thickness_m) {
        delta_max = 0;
        continue;
      }
      if (!rims_[k].empty()) {
        Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
        double total = 0;
        for (const Eigen::Vector3d& q : rims_[k]) {
          const double depth = depth_of_centre - n_S.dot(q);
          if (depth <= 0) continue;
          weighted += depth * q;
          total += depth;
        }
        if (total > 0) r_S = weighted / total;
      }
      const Eigen::Vector3d r_W = ls.R_WS * r_S;
      const Eigen::Vector3d p = ls.p_WScm_m + r_W;
      if (surface.half_size_m.x() > 0) {
        const Eigen::Vector3d d = p - surface.point_W_m;
        const Eigen::Vector3d v_axis = n.cross(surface.u_W);
        if (std::abs(d.dot(surface.u_W)) > surface.half_size_m.x() ||
            std::abs(d.dot(v_axis)) > surface.half_size_m.y())
          continue;
      }
      const ContactCharacteristic& c = surface.characteristic;
      double elastic = loading_force_N(c, delta);
      if (delta >= delta_max)
        delta_max = delta;
      else
        elastic = std::min(elastic,
                           std::max(0.0, loading_force_N(c, delta_max) -
                                             c.unloading_stiffness_N_per_m * (delta_max - delta)));
      const Eigen::Vector3d v = ls.v_WScm_mps + ls.w_WS_rad_s.cross(r_W);
      const double normal = std::max(0.0, elastic - c.damping_Ns_per_m * n.dot(v));
      const Eigen::Vector3d v_slide = v - n.dot(v) * n;
      const double slide = v_slide.norm();
      const double smoothing =
          std::max(kFrictionSmoothingMps, c.friction_coefficient * normal * time_step_s_ /
                                              (kFrictionStabilityFraction * mass_kg_[k]));
      const Eigen::Vector3d friction = -c.friction_coefficient * normal * v_slide /
                                       std::sqrt(slide * slide + smoothing * smoothing);
      const Eigen::Vector3d force = normal * n + friction;
      loads.force_W_N[k] += force;
      loads.torque_W_Nm[k] += r_W.cross(force);
      surface_force_[s] += force;
    }
  }
}

std::vector<std::string> Contacts::channel_names() const {
  std::vector<std::string> names;
  for (const ContactSurface& s : surfaces_) names.push_back("contact_" + s.name + "_N");
  return names;
}

void Contacts::channel_values(std::vector<double>& out) const {
  for (const Eigen::Vector3d& f : surface_force_) out.push_back(f.norm());
}

}  // namespace occsim::engine
