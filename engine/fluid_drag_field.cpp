#include "engine/fluid_drag_field.h"

namespace occsim::engine {

FluidDragField::FluidDragField(const body::BodyModel& model, const Articulation& a,
                               const FluidProperties& f,
                               const std::array<bool, body::kSegmentCount>& immersed)
    : fluid_(f) {
  for (std::size_t k = 0; k < a.links.size(); ++k)
    if (immersed[body::index_of(a.links[k].segment)])
      segments_.push_back({static_cast<int>(k), model.segment(a.links[k].segment).solid});
}

void FluidDragField::add_loads(const BodyState& state, Loads& loads) {
  for (const Immersed& s : segments_) {
    const LinkState& ls = state.links[s.link];
    loads.force_W_N[s.link] +=
        drag_force_N(s.solid, ls.R_WS, ls.v_WScm_mps, Eigen::Vector3d::Zero(), fluid_);
  }
}

}  // namespace occsim::engine
