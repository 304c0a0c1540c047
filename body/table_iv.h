// Hanavan's report view of whole-body properties (Table IV units) and the design guide.
#pragma once

#include <string>
#include <vector>

#include "body/anthropometry.h"
#include "body/body_model.h"
#include "body/whole_body.h"

namespace occsim::body {

// One Table IV cell group: a posture of a subject, in Hanavan's units.
struct TableIvEntry {
  double x_in = 0;          // centre of gravity, forward of the back plane
  double z_in = 0;          // centre of gravity, below the top of the head
  double ixx_slug_ft2 = 0;  // inertia tensor about the centre of gravity, body axes
  double iyy_slug_ft2 = 0;
  double izz_slug_ft2 = 0;
  double ixz_slug_ft2 = 0;   // tensor element (1,3) = -sum m x z, as printed by GUIDE
  double theta_deg = 0;      // angle from x to the principal axis of pixx, positive nose-up
  double pixx_slug_ft2 = 0;  // the larger principal moment in the x-z plane
  double piyy_slug_ft2 = 0;  // the principal moment about y
  double pizz_slug_ft2 = 0;  // the smaller principal moment in the x-z plane
};

// Returns true when the products Ixy and Iyz vanish (to rounding): the posture is symmetric about
// the x-z plane, as all of Hanavan's named positions are.
bool is_symmetric_about_xz_plane(const MassProperties& mp);

// Returns the Table IV view of a body's mass properties. Hanavan's angle convention: theta is in
// (-45, 135] deg, the axis of pixx being (cos theta, 0, -sin theta) in B. Throws
// std::invalid_argument unless the posture is symmetric about the x-z plane (Ixy = Iyz = 0).
TableIvEntry table_iv_entry(const BodyModel& model, const MassProperties& mp);

// A composite subject of the design guide.
struct GuideSubject {
  int percentile = 0;
  Anthropometry anthropometry;
};

struct GuideRow {
  int position = 0;  // 1..31
  int percentile = 0;
  TableIvEntry entry;
};

// Returns the design guide (program GUIDE): every position 1..31 for every subject, ordered by
// position, then by subject as given.
std::vector<GuideRow> design_guide(const std::vector<GuideSubject>& subjects);

}  // namespace occsim::body
