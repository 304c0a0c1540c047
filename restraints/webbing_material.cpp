#include "restraints/webbing_material.h"

#include "restraints/origin_curve.h"

namespace occsim::restraints {

double WebbingMaterial::tension_N(double e) const {
  return e <= 0 ? 0 : origin_curve(strain, force_N, e);
}

double WebbingMaterial::strain_at(double f) const {
  return f <= 0 ? 0 : origin_curve(force_N, strain, f);
}

}  // namespace occsim::restraints
