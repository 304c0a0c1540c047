#include "scenes/text_file.h"

#include <fstream>
#include <sstream>

#include "scenes/input_error.h"

namespace occsim::scenes {

std::optional<std::string> read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string read_input_file(const std::string& path, const std::string& allowed) {
  std::optional<std::string> text = read_text_file(path);
  if (!text) throw InputError({{path, 0, "file", "cannot be read (allowed: " + allowed + ")"}});
  return *std::move(text);
}

}  // namespace occsim::scenes
