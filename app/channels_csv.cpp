#include "app/channels_csv.h"

#include <charconv>

namespace occsim::app {

std::string channels_csv(const engine::Channels& channels) {
  std::string text;
  for (std::size_t c = 0; c < channels.names.size(); ++c)
    text += (c ? "," : "") + channels.names[c];
  text += '\n';
  text.reserve(text.size() + channels.values.size() * 14);
  char buffer[32];
  for (std::size_t r = 0; r < channels.rows(); ++r) {
    for (std::size_t c = 0; c < channels.names.size(); ++c) {
      if (c) text += ',';
      const double v = channels.at(r, c);
      // Never "-0".
      const double shown = v == 0 ? 0.0 : v;
      const auto result = std::to_chars(buffer, buffer + sizeof buffer, shown);
      text.append(buffer, result.ptr);
    }
    text += '\n';
  }
  return text;
}

}  // namespace occsim::app
