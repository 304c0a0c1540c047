#include "scenes/builtin_subjects.h"

#include "scenes/embedded_assets.h"

namespace occsim::scenes {
namespace {

constexpr std::string_view kFolder = "subjects/";
constexpr std::string_view kSuffix = ".toml";

}  // namespace

const std::vector<std::string>& builtin_subject_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const EmbeddedFile& f : embedded_assets())
      if (f.path.substr(0, kFolder.size()) == kFolder)
        n.emplace_back(
            f.path.substr(kFolder.size(), f.path.size() - kFolder.size() - kSuffix.size()));
    return n;
  }();
  return names;
}

std::optional<AnthropometryFile> builtin_subject(std::string_view name) {
  const std::string path = std::string(kFolder) + std::string(name) + std::string(kSuffix);
  const std::optional<std::string_view> text = embedded_asset(path);
  if (!text) return std::nullopt;
  return parse_anthropometry(*text, "assets/" + path);
}

int percentile_of(std::string_view builtin_name) {
  return std::stoi(std::string(builtin_name.substr(1)));
}

}  // namespace occsim::scenes
