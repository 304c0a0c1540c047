#include "app/run_log.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "app/output_memory.h"
#include "engine/contact.h"
#include "engine/joint_angles.h"
#include "engine/joint_resistance.h"
#include "engine/seated_pose.h"
#include "scenes/scene_file.h"

namespace occsim::app {
namespace {

// Returns "(x, y, z)" in millimetres.
std::string mm(const Eigen::Vector3d& p_m) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(0);
  out << '(' << 1e3 * p_m.x() << ", " << 1e3 * p_m.y() << ", " << 1e3 * p_m.z() << ')';
  return out.str();
}

const engine::Contacts* contacts_of(const scenes::Assembly& a) {
  for (const auto& e : a.elements)
    if (const auto* c = dynamic_cast<const engine::Contacts*>(e.get())) return c;
  return nullptr;
}

void log_seated_pose(std::ostream& log, const scenes::Assembly& a, const engine::RunResult& run,
                     const engine::Contacts& contacts) {
  const engine::SeatedPose pose =
      engine::seated_pose(a.model, a.articulation, run.start_state, contacts.surfaces());
  log << "seated pose at t = 0 (W, mm): H-point " << mm(pose.h_point_W_m) << ", knees "
      << mm(pose.knee_W_m[0]) << ' ' << mm(pose.knee_W_m[1]) << ", heels " << mm(pose.heel_W_m[0])
      << ' ' << mm(pose.heel_W_m[1]) << ", toes " << mm(pose.toe_W_m[0]) << ' '
      << mm(pose.toe_W_m[1]) << '\n';
  log << "nearest segment to each surface at t = 0 (gap in mm, negative: pressed in):";
  for (const engine::SurfaceClearance& c : pose.clearances)
    log << ' ' << c.surface << ' ' << body::name_of(c.nearest) << ' '
        << std::lround(1e3 * c.clearance_m) << ';';
  log << '\n';
}

// Returns " joint axis, ..." for the joint axes whose stops' tissue damping, at its stiffest,
// the scene's time step caps (engine/joint_resistance.h), or "".
std::string capped_stop_damping(const scenes::Scene& scene, const body::BodyModel& model) {
  const auto capped = engine::with_stop_damping_caps(scene.joints, model, scene.sim.time_step_s);
  std::string list;
  for (const body::JointModel& jm : model.joints) {
    const engine::JointResistance& r = capped[static_cast<std::size_t>(body::index_of(jm.joint))];
    for (int axis = 0; axis < 3; ++axis)
      for (const engine::StopEnd& end : r.axes[axis].stop)
        if (engine::stop_damping_Nms_per_rad(end, r.stop_max_moment_Nm, r.stop_damping_time_s,
                                             INFINITY) >
            r.axes[axis].stop_damping_cap_Nms_per_rad) {
          list += (list.empty() ? " " : ", ") + std::string(body::name_of(jm.joint)) + " " +
                  engine::anatomical_axis_name(axis);
          break;
        }
  }
  return list;
}

}  // namespace

std::string run_log(const std::string& scene_path, const std::vector<std::string>& sets,
                    const scenes::Scene& scene, const scenes::AnthropometryFile& subject,
                    const scenes::Assembly& a, const engine::RunResult& run, double wall_s,
                    const std::string& settled_from) {
  std::ostringstream log;
  log << "occsim run " << scene_path;
  for (const std::string& s : sets) log << " --set " << s;
  log << "\nscene: " << scene.name << " (" << scene.file << ")\n"
      << "subject: " << subject.name << ", " << a.model.mass_kg << " kg";
  // huston17 takes a Hanavan subject's stature and mass (docs/huston17.md).
  if (a.model.kind == body::ModelKind::huston17)
    log << " (huston17 of stature " << a.model.anthropometry.stature_m << " m)";
  log << '\n';
  if (const double ratio = scene.joint_resistance_mass_ratio; ratio != 1) {
    const engine::SimilarityScale k = engine::similarity_scale(ratio);
    log << "joint resistance: the defaults scaled to this body's mass, " << ratio
        << " times the p50's " << scenes::default_joint_resistance_mass_kg() << " kg (moments x "
        << k.moment << ", damping x " << k.damping << ", times x " << k.length
        << "; the scene's own [joints] values as given)\n";
  }
  for (const scenes::Diagnostic& w : subject.warnings) log << "warning: " << w.to_string() << '\n';
  if (run.statistics.settle_steps > 0)
    log << "settled: " << run.statistics.settle_steps << " steps, kinetic energy "
        << run.statistics.settle_end_kinetic_energy_J << " J at t = 0"
        << (settled_from.empty() ? "" : " (from " + settled_from + ")") << '\n';
  const engine::Contacts* contacts = contacts_of(a);
  if (contacts && !run.start_state.links.empty()) log_seated_pose(log, a, run, *contacts);
  log << "time step: " << scene.sim.time_step_s << " s, steps: " << run.statistics.steps
      << ", samples: " << run.channels.rows() << " x " << run.channels.names.size() << " channels\n"
      << "wall time: " << wall_s << " s (";
  // A run that started from a settled state stepped only from t = 0.
  const long stepped =
      run.statistics.steps + (settled_from.empty() ? run.statistics.settle_steps : 0);
  log << 1e6 * wall_s / static_cast<double>(std::max(1L, stepped)) << " us per step, "
      << (settled_from.empty() ? "settling included" : "settled state read, not settled")
      << ")\n";
  if (const std::string capped = capped_stop_damping(scene, a.model); !capped.empty())
    log << "stop damping capped where an explicit step would overshoot "
        << "(engine/joint_resistance.h), about:" << capped << '\n';
  log << "outputs in memory: about "
      << bytes_text(estimate_outputs(a, scene.output.crash).bytes) << " (estimated before the run, "
      << "against " << bytes_text(memory_limit_bytes()) << " this process may use)\n";
  if (contacts)
    for (const engine::Contacts::StartPenetration& p : contacts->start_penetrations())
      log << "warning: " << body::name_of(a.articulation.links[p.link].segment) << " started "
          << 1e3 * p.depth_m << " mm inside " << contacts->surfaces()[p.surface].name
          << ": it is not in contact with it\n";
  if (contacts && contacts->deepest_onset().link >= 0) {
    const engine::Contacts::Onset& o = contacts->deepest_onset();
    log << "contacts: the deepest onset was " << 1e3 * o.depth_m << " mm ("
        << body::name_of(a.articulation.links[o.link].segment) << " on "
        << contacts->surfaces()[o.surface].name << " at t = " << o.time_s << " s)\n";
  }
  log << (run.complete ? std::string("complete") : "unstable: " + run.failure) << '\n';
  return log.str();
}

}  // namespace occsim::app
