// The force-strain law of belt webbing: tension T(e) through the points of a table of strain e
// (elongation per unit free length) and force, piecewise linear from (0, 0), continued past the
// last point with the last slope; T = 0 for e <= 0 (webbing never pushes). FMVSS 209 bounds the
// elongation at 11.1 kN (20 % lap, 30-40 % torso webbing); typical webbing stretches about 10 %
// at 10 kN (../docs/restraints.md).
#pragma once

#include <vector>

#include "restraints/origin_curve.h"

namespace occsim::restraints {

struct WebbingMaterial {
  // Table points, strain increasing from > 0, force increasing (N); default: 10 % at 10 kN.
  std::vector<double> strain{0.10};
  std::vector<double> force_N{10e3};

  // Returns the tension (N) at strain e.
  double tension_N(double strain) const;
  // Returns the strain at which the tension is force_N (>= 0): the inverse of tension_N.
  double strain_at(double force_N) const;
  // Returns that strain and the compliance de/dT (1/N) there (0 and the first piece's at and
  // below 0 N).
  OriginCurvePoint strain_and_compliance_at(double force_N) const;
};

}  // namespace occsim::restraints
