#include "restraints/webbing_material.h"

#include <algorithm>

namespace occsim::restraints {

double WebbingMaterial::tension_N(double e) const {
  return e <= 0 ? 0 : origin_curve(strain, force_N, e);
}

double WebbingMaterial::strain_at(double f) const {
  return f <= 0 ? 0 : origin_curve(force_N, strain, f);
}

OriginCurvePoint WebbingMaterial::strain_and_compliance_at(double f) const {
  const OriginCurvePoint p = origin_curve_point(force_N, strain, std::max(f, 0.0));
  return {f <= 0 ? 0 : p.y, p.slope};
}

}  // namespace occsim::restraints
