#include "engine/channels.h"

namespace occsim::engine {

int Channels::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

}  // namespace occsim::engine
