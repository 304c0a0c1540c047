// The segmentations occsim builds and which segments and joints each has: Hanavan's 15 segments
// and 14 joints (1964, with occsim's neck and lumbar joints) and Huston's 17 segments and 16
// joints (Principles of Biomechanics, 2009, figure 15.1 and the appendix tables).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/segment.h"

namespace occsim::body {

enum class ModelKind { hanavan15, huston17 };

// Returns the model's name as in scenes and on the command line ("hanavan15", "huston17").
std::string_view name_of(ModelKind kind);
// Returns the model with this name, or nothing.
std::optional<ModelKind> model_named(std::string_view name);
// Returns the names of every model, comma separated (for error messages).
std::string_view model_names();

// Returns the model's segments in enum order.
const std::vector<Segment>& segments_of(ModelKind kind);
// Returns the model's joints, parents before children.
const std::vector<Joint>& joints_of(ModelKind kind);
// Returns the model's joints' names, comma separated (for error messages).
std::string joint_names_of(ModelKind kind);

}  // namespace occsim::body
