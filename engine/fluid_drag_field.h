// Fluid drag (fluid_drag.h) on a chosen set of segments, the fluid at rest in W.
#pragma once

#include <array>
#include <vector>

#include "body/body_model.h"
#include "engine/articulation.h"
#include "engine/fluid_drag.h"
#include "engine/force_element.h"

namespace occsim::engine {

class FluidDragField : public ForceElement {
 public:
  // Drag on the segments with `immersed[segment]` true.
  FluidDragField(const body::BodyModel& model, const Articulation& a, const FluidProperties& f,
                 const std::array<bool, body::kSegmentCount>& immersed);
  // Adds the drag force at each immersed segment's centroid.
  void add_loads(const BodyState& state, Loads& loads) override;

 private:
  struct Immersed {
    int link;
    body::Solid solid;
  };
  FluidProperties fluid_;
  std::vector<Immersed> segments_;
};

}  // namespace occsim::engine
