#include "app/settle_key.h"

#include <elf.h>
#include <link.h>

#include <cstdint>
#include <cstdio>
#include <string_view>

#include "io/content_hash.h"
#include "io/input_file.h"
#include "scenes/scene_writer.h"

namespace occsim::app {
namespace {

// Returns true if the object dl_iterate_phdr reports holds the address in a loaded segment.
bool holds(const dl_phdr_info* info, std::uintptr_t address) {
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    const std::uintptr_t start = info->dlpi_addr + ph.p_vaddr;
    if (ph.p_type == PT_LOAD && address >= start && address < start + ph.p_memsz) return true;
  }
  return false;
}

struct BuildIdSearch {
  std::uintptr_t code_address;  // an address of occsim's own code
  std::string id;
};

// Sets the build ID of the object that holds occsim's code (the occsim program, or the Python
// module loaded into another program) and stops the iteration there.
int find_build_id(dl_phdr_info* info, std::size_t, void* data) {
  BuildIdSearch& search = *static_cast<BuildIdSearch*>(data);
  if (!holds(info, search.code_address)) return 0;
  for (int i = 0; i < info->dlpi_phnum; ++i) {
    const ElfW(Phdr)& ph = info->dlpi_phdr[i];
    if (ph.p_type != PT_NOTE) continue;
    const char* p = reinterpret_cast<const char*>(info->dlpi_addr + ph.p_vaddr);
    const char* end = p + ph.p_memsz;
    while (p + sizeof(ElfW(Nhdr)) <= end) {
      const auto* note = reinterpret_cast<const ElfW(Nhdr)*>(p);
      const char* name = p + sizeof(ElfW(Nhdr));
      const char* desc = name + ((note->n_namesz + 3) & ~3u);
      if (note->n_type == NT_GNU_BUILD_ID && note->n_namesz == 4 &&
          std::string_view(name, 3) == "GNU") {
        char hex[3];
        for (unsigned j = 0; j < note->n_descsz; ++j) {
          std::snprintf(hex, sizeof hex, "%02x", static_cast<unsigned char>(desc[j]));
          search.id += hex;
        }
        return 1;
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return 1;
}

}  // namespace

std::string build_id() {
  BuildIdSearch search{reinterpret_cast<std::uintptr_t>(&find_build_id), ""};
  dl_iterate_phdr(find_build_id, &search);
  return search.id;
}

std::string settle_key(const scenes::Scene& scene) {
  scenes::Scene s = scene;
  const scenes::Scene defaults;
  const bool has_pulse = scene.pulse.spec.shape != engine::PulseShape::none;
  s.file.clear();
  s.name.clear();
  s.description.clear();
  s.pulse = defaults.pulse;
  s.sim.duration_s = defaults.sim.duration_s;
  s.sim.sample_rate_hz = defaults.sim.sample_rate_hz;
  s.output = defaults.output;
  s.isomme = defaults.isomme;
  s.channels_format = defaults.channels_format;
  s.channels_csv_precision = defaults.channels_csv_precision;
  s.occupant.seat_position = defaults.occupant.seat_position;
  s.render = defaults.render;
  s.meshes.clear();
  s.occupant.initial_state.clear();
  s.occupant.initial_state_path.clear();
  std::string subject;
  if (!scene.occupant.anthropometry.empty())
    subject = io::read_input_file(scene.occupant.anthropometry_path).bytes.value_or("");
  const std::uint64_t scene_hash = scenes::resolved_scene_hash(s);
  const std::uint64_t h = io::ContentHash()
                              .add_field(build_id())
                              .add_bits(scene_hash)
                              .add_field(has_pulse ? "pulse" : "no pulse")
                              .add_field(subject)
                              .value();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace occsim::app
