// Contact of the body with itself: surfaces carried by a segment that other segments press
// (engine/contact.h, ContactSurface::carrier). Hanavan's body gets the abdomen: the front face of
// the lower torso's elliptical cylinder, which the thighs meet when the hips flex far (a folding
// unbelted occupant, a jackknife over a lap belt), instead of passing through the belly.
#pragma once

#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/contact.h"

namespace occsim::engine {

// Returns the body's self-contact surfaces for an articulation of the model.
std::vector<ContactSurface> self_contact_surfaces(const body::BodyModel& model,
                                                  const Articulation& a);

}  // namespace occsim::engine
