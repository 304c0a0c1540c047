#include "scenes/builtin_subjects.h"

#include "scenes/builtin_subjects_data.h"

namespace occsim::scenes {

const std::vector<std::string>& builtin_subject_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const EmbeddedFile& f : kBuiltinSubjectFiles) n.emplace_back(f.name);
    return n;
  }();
  return names;
}

std::optional<AnthropometryFile> builtin_subject(std::string_view name) {
  for (const EmbeddedFile& f : kBuiltinSubjectFiles)
    if (f.name == name)
      return parse_anthropometry(f.text, "assets/subjects/" + std::string(f.name) + ".toml");
  return std::nullopt;
}

int percentile_of(std::string_view builtin_name) {
  return std::stoi(std::string(builtin_name.substr(1)));
}

}  // namespace occsim::scenes
