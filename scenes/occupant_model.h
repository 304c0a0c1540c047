// The occupant's body model, for either segmentation: hanavan15 from the occupant's Hanavan
// subject (built-in, file, or stature and mass); huston17 from one of Huston's tabulated
// subjects (m5 ... f95) or, for any other request, from Huston's composites of the subject's
// sex scaled to its stature and mass (body/huston_design.h). A Hanavan subject or anthropometry
// file under huston17 gives its stature and mass; the cross-sections take Hanavan's proportions
// of that stature and mass (his composites are men: docs/huston17.md).
#pragma once

#include <string>

#include "body/body_model.h"
#include "body/huston_design.h"
#include "scenes/scene.h"

namespace occsim::scenes {

// Returns the huston17 subject the occupant names; throws InputError (naming `scene_file`) for
// an unknown subject or an impossible stature and mass.
body::HustonSubject huston_occupant(const OccupantSpec& o, const std::string& scene_file);

// Returns Huston's model of the subject with the Hanavan proportions of its stature and mass.
body::BodyModel huston_model(const body::HustonSubject& subject);

// Returns the occupant's body model (designed once per run); throws InputError as
// occupant_anthropometry and huston_occupant do, BodyModelError if the design fails.
body::BodyModel occupant_model(const OccupantSpec& o, const std::string& scene_file);

// Returns the built-in subject names of a model, comma separated.
std::string builtin_subject_list(body::ModelKind model);

}  // namespace occsim::scenes
