#include "scenes/text_file.h"

#include <filesystem>

#include "io/input_file.h"
#include "scenes/input_error.h"

namespace occsim::scenes {

std::string read_input_file(const std::string& path, const std::string& allowed) {
  io::InputFile file = io::read_input_file(path);
  if (!file.bytes) throw InputError({{path, 0, "file", file.problem + " (allowed: " + allowed + ")"}});
  return *std::move(file.bytes);
}

std::string resolve(const std::string& scene_file, const std::string& path) {
  const std::filesystem::path p(path);
  return p.is_absolute() ? p.string()
                         : (std::filesystem::path(scene_file).parent_path() / p).string();
}

std::optional<std::string> table_file(TomlReader& in, const toml::node* node,
                                      const std::string& key, const std::string& name,
                                      const std::string& scene_file, const std::string& allowed,
                                      std::string& path) {
  path = in.override_of(key) ? name : resolve(scene_file, name);
  io::InputFile text = io::read_input_file(path);
  if (!text.bytes)
    in.error(node, key,
             "\"" + name + "\" " + text.problem + " (looked for " + path + "; allowed: " + allowed +
                 ", relative to the scene's folder)");
  return std::move(text.bytes);
}

}  // namespace occsim::scenes
