#include "scenes/embedded_assets.h"

namespace occsim::scenes {

// Defined in the generated embedded_assets_data.cpp.
extern const EmbeddedFile kEmbeddedAssets[];
extern const std::size_t kEmbeddedAssetCount;

const std::vector<EmbeddedFile>& embedded_assets() {
  static const std::vector<EmbeddedFile> all(kEmbeddedAssets,
                                             kEmbeddedAssets + kEmbeddedAssetCount);
  return all;
}

std::optional<std::string_view> embedded_asset(std::string_view path) {
  for (const EmbeddedFile& f : embedded_assets())
    if (f.path == path) return f.text;
  return std::nullopt;
}

}  // namespace occsim::scenes
