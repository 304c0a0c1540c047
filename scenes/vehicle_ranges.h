// The allowed ranges the vehicle-side readers share ([[surface]], [[column]], [[belt]],
// [[airbag]]): a place in the vehicle frame, a direction's component, a firing time, a linear
// damping and a friction coefficient, each checked the same wherever a key takes one.
#pragma once

#include "scenes/toml_reader.h"

namespace occsim::scenes {

inline constexpr Range kPosition{-100, 100, "m"};
inline constexpr Range kUnitComponent{-1, 1, "(direction component)"};
inline constexpr Range kFireTime{0, 10, "s"};
inline constexpr Range kDamping{0, 1e6, "N s/m"};
inline constexpr Range kFriction{0, 2, "(coefficient)"};

}  // namespace occsim::scenes
