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

// Appends the build ID note of the main program (the first object dl_iterate_phdr reports).
int find_build_id(dl_phdr_info* info, std::size_t, void* out) {
  std::string& id = *static_cast<std::string*>(out);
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
          id += hex;
        }
        return 1;
      }
      p = desc + ((note->n_descsz + 3) & ~3u);
    }
  }
  return 1;  // only the main program
}

}  // namespace

std::string build_id() {
  std::string id;
  dl_iterate_phdr(find_build_id, &id);
  return id;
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
  s.occupant.seat_position = defaults.occupant.seat_position;
  s.render = defaults.render;
  s.meshes.clear();
  s.occupant.initial_state.clear();
  s.occupant.initial_state_path.clear();
  std::string subject;
  if (!scene.occupant.anthropometry.empty())
    subject = io::read_input_file(scene.occupant.anthropometry_path).bytes.value_or("");
  const std::uint64_t h = io::ContentHash()
                              .add_field(build_id())
                              .add_field(scenes::resolved_scene_toml(s))
                              .add_field(has_pulse ? "pulse" : "no pulse")
                              .add_field(subject)
                              .value();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

}  // namespace occsim::app
