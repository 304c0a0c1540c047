#include "app/settle_command.h"

#include "app/exit_codes.h"
#include "app/interrupt.h"
#include "app/settled_start.h"
#include "io/output_file.h"
#include "scenes/assembly.h"
#include "scenes/input_error.h"
#include "scenes/scene_file.h"
#include "scenes/settled_state_file.h"
#include "scenes/toml_reader.h"

namespace occsim::app {

int settle_scene(const SettleOptions& o, std::ostream& out, std::ostream& err) {
  const scenes::Scene scene = scenes::read_scene_file(o.scene_path, o.sets);
  if (scene.settle.max_s <= 0 && scene.occupant.initial_state.empty())
    throw scenes::InputError(
        {{scene.file, 0, "settle.max_s",
          "is 0: the scene does not settle (allowed: more than 0 s, e.g. --set "
          "settle.max_s=1)"}});
  const SettledRun settled = simulate_settled(
      scene,
      [](scenes::Assembly& a) {
        a.settings.duration_s = 0;  // settling only
        a.settings.stop_requested = interrupt_requested;
      },
      err);
  throw_if_interrupted();
  const engine::RunResult& run = settled.run;
  const std::string& settled_from = settled.source;
  const std::string path = o.out_path.empty() ? scene.name + ".settled.toml" : o.out_path;
  io::write_file(path, scenes::settled_state_toml(settled_state_file(scene, *settled.assembly, run),
                                                  settled.assembly->articulation));
  out << path << ": settled in " << run.statistics.settle_steps << " steps to "
      << scenes::number_text(run.statistics.settle_end_kinetic_energy_J) << " J"
      << (settled_from.empty() ? "" : " (from " + settled_from + ")") << '\n';
  return kExitOk;
}

}  // namespace occsim::app
