#include "body/table_iv.h"

#include <cmath>
#include <stdexcept>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/units.h"

namespace occsim::body {

bool is_symmetric_about_xz_plane(const MassProperties& mp) {
  const Eigen::Matrix3d& i = mp.I_BCm_B_kg_m2;
  // Relative 1e-9 of the trace: in a symmetric posture the products are sums of mirrored terms
  // that cancel exactly in exact arithmetic, leaving only rounding.
  const double tolerance = 1e-9 * i.trace();
  return std::abs(i(0, 1)) <= tolerance && std::abs(i(1, 2)) <= tolerance;
}

TableIvEntry table_iv_entry(const BodyModel& model, const MassProperties& mp) {
  if (!is_symmetric_about_xz_plane(mp))
    throw std::invalid_argument("Table IV needs a posture symmetric about the x-z plane");
  const Eigen::Matrix3d& i = mp.I_BCm_B_kg_m2;

  // The principal axis closest to y carries piyy; the other two lie in the x-z plane.
  Eigen::Index y_axis = 0;
  mp.principal_axes_B.row(1).cwiseAbs().maxCoeff(&y_axis);
  Eigen::Index larger = -1;
  Eigen::Index smaller = -1;
  for (Eigen::Index k = 0; k < 3; ++k) {
    if (k == y_axis) continue;
    if (larger < 0 || mp.principal_moments_kg_m2(k) > mp.principal_moments_kg_m2(larger)) {
      smaller = larger;
      larger = k;
    } else {
      smaller = k;
    }
  }
  const Eigen::Vector3d axis = mp.principal_axes_B.col(larger);
  double theta_deg = units::degrees_from_radians(std::atan2(-axis.z(), axis.x()));
  while (theta_deg <= -45.0) theta_deg += 180.0;
  while (theta_deg > 135.0) theta_deg -= 180.0;

  using units::slug_ft2_from_kg_m2;
  TableIvEntry e;
  e.x_in = units::inches_from_metres(model.back_plane_to_body_axis_m + mp.p_BCm_m.x());
  e.z_in = units::inches_from_metres(mp.p_BCm_m.z());
  e.ixx_slug_ft2 = slug_ft2_from_kg_m2(i(0, 0));
  e.iyy_slug_ft2 = slug_ft2_from_kg_m2(i(1, 1));
  e.izz_slug_ft2 = slug_ft2_from_kg_m2(i(2, 2));
  e.ixz_slug_ft2 = slug_ft2_from_kg_m2(i(0, 2));
  e.theta_deg = theta_deg;
  e.pixx_slug_ft2 = slug_ft2_from_kg_m2(mp.principal_moments_kg_m2(larger));
  e.piyy_slug_ft2 = slug_ft2_from_kg_m2(mp.principal_moments_kg_m2(y_axis));
  e.pizz_slug_ft2 = slug_ft2_from_kg_m2(mp.principal_moments_kg_m2(smaller));
  return e;
}

std::vector<GuideRow> design_guide(const std::vector<GuideSubject>& subjects) {
  std::vector<BodyModel> models;
  models.reserve(subjects.size());
  for (const GuideSubject& s : subjects) models.push_back(design_body(s.anthropometry));

  std::vector<GuideRow> rows;
  rows.reserve(kGuidePositionCount * subjects.size());
  for (int position = 1; position <= kGuidePositionCount; ++position) {
    const Posture posture = guide_posture(position);
    for (std::size_t k = 0; k < subjects.size(); ++k) {
      const MassProperties mp =
          whole_body_mass_properties(models[k], hanavan_pose(models[k], posture));
      rows.push_back({position, subjects[k].percentile, table_iv_entry(models[k], mp)});
    }
  }
  return rows;
}

}  // namespace occsim::body
