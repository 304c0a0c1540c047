#include "body/thoracic_spine.h"

#include <variant>

namespace occsim::body {

Eigen::Vector3d t8_in_upper_torso_m(const BodyModel& model) {
  const auto& chest = std::get<EllipticalCylinder>(model.segment(Segment::upper_torso).solid);
  // The upper torso's lowest vertebra: T9 (hanavan15) or T12 (huston17); its top is T1.
  const double bottom_vertebra = model.kind == ModelKind::huston17 ? 12 : 9;
  const double from_top = (8.0 - 1.0) / (bottom_vertebra - 1.0);
  return {-0.5 * chest.semi_axis_x_m, 0.0, (from_top - 0.5) * chest.length_m};
}

}  // namespace occsim::body
