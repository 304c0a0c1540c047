#include "scenes/text_file.h"

#include "io/input_file.h"
#include "scenes/input_error.h"

namespace occsim::scenes {

std::string read_input_file(const std::string& path, const std::string& allowed) {
  io::InputFile file = io::read_input_file(path);
  if (!file.bytes) throw InputError({{path, 0, "file", file.problem + " (allowed: " + allowed + ")"}});
  return *std::move(file.bytes);
}

}  // namespace occsim::scenes
