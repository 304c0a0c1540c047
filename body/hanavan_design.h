// Hanavan's personalized segment design (1964, Chapter II and SUBROUTINE DESIGN).
#pragma once

#include <stdexcept>

#include "body/anthropometry.h"
#include "body/body_model.h"

namespace occsim::body {

// Hanavan's foot: the centre of mass lies .429 of the foot length from the heel (Eq. 10c).
inline constexpr double kHanavanFootCentroidFraction = 0.429;

// Thrown when a body model cannot be built from a dimension set or fails its validity checks.
class BodyModelError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Returns the body model of a subject: Barter's segment masses, Hanavan's solids, centres of mass,
// principal inertias, specific gravities and joint pivots, all SI. Throws BodyModelError if the
// dimensions have errors (see find_problems) or the result fails its validity checks.
BodyModel design_body(const Anthropometry& anthropometry);

// Throws BodyModelError naming the segment and values unless every mass is positive, every value
// finite and every segment's principal moments satisfy the triangle inequality.
void check_body_model(const BodyModel& model);

}  // namespace occsim::body
