#include "app/settle_cache.h"

#include <cstdlib>
#include <map>
#include <mutex>

#include "io/output_error.h"
#include "io/output_file.h"
#include "scenes/input_error.h"

namespace occsim::app {

std::optional<std::filesystem::path> settle_cache_folder() {
  if (const char* own = std::getenv("OCCSIM_SETTLE_CACHE"); own != nullptr && *own != '\0') {
    if (std::string(own) == "off") return std::nullopt;
    return std::filesystem::path(own);
  }
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
    return std::filesystem::path(xdg) / "occsim" / "settled";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".cache" / "occsim" / "settled";
  return std::nullopt;
}

std::filesystem::path settle_cache_entry(const std::filesystem::path& folder,
                                         const std::string& key) {
  return folder / (key + ".toml");
}

namespace {

// An entry as last read by this process, with the file's size and time then: a sweep's worker
// runs case after case from one entry, and reading it again cost each case half a millisecond.
struct ReadEntry {
  std::uintmax_t size = 0;
  std::filesystem::file_time_type written;
  scenes::SettledStateFile file;
};

}  // namespace

std::optional<scenes::SettledStateFile> cached_settled_state(const std::string& key,
                                                             const engine::Articulation& a) {
  static std::mutex mutex;
  static std::map<std::filesystem::path, ReadEntry> read;
  const std::optional<std::filesystem::path> folder = settle_cache_folder();
  if (!folder) return std::nullopt;
  const std::filesystem::path entry = settle_cache_entry(*folder, key);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(entry, ec)) return std::nullopt;
  const std::uintmax_t size = std::filesystem::file_size(entry, ec);
  const std::filesystem::file_time_type written = std::filesystem::last_write_time(entry, ec);
  if (ec) return std::nullopt;
  const std::lock_guard<std::mutex> lock(mutex);
  if (const auto r = read.find(entry);
      r != read.end() && r->second.size == size && r->second.written == written)
    return r->second.file;
  try {
    scenes::SettledStateFile f = scenes::read_settled_state_file(entry.string(), a);
    if (f.settle_key != key) return std::nullopt;
    if (read.size() >= 16) read.clear();  // a few keys per process; no unbounded growth
    read[entry] = {size, written, f};
    return f;
  } catch (const scenes::InputError&) {
    return std::nullopt;  // damaged or from another format: settle again and replace it
  }
}

std::string store_settled_state(const scenes::SettledStateFile& f, const engine::Articulation& a) {
  const std::optional<std::filesystem::path> folder = settle_cache_folder();
  if (!folder) return "";
  try {
    io::create_folders(*folder);
    io::write_file(settle_cache_entry(*folder, f.settle_key), scenes::settled_state_toml(f, a));
    return "";
  } catch (const io::OutputError& e) {
    return std::string("the settled state was not cached: ") + e.what();
  }
}

}  // namespace occsim::app
