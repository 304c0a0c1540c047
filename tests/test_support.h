// Helpers shared by the test suites: the composite subjects' models, file access and a
// pendulum's zero crossings.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "body/hanavan_design.h"
#include "body/named_postures.h"
#include "body/whole_body.h"
#include "engine/articulation.h"
#include "scenes/builtin_subjects.h"
#include "scenes/occupant_model.h"

namespace occsim::test {

// Returns the body model of a built-in composite subject ("p5" ... "p95").
inline body::BodyModel composite_model(const std::string& name) {
  return body::design_body(scenes::builtin_subject(name)->anthropometry);
}

// Returns Huston's model of one of his tabulated subjects ("m5" ... "f95").
inline body::BodyModel huston_model(const std::string& name) {
  return scenes::huston_model(body::huston_subject(*body::huston_table(name)));
}

// Returns every joint centre of the model standing (guide_1), in B (m).
inline std::map<body::Joint, Eigen::Vector3d> standing_joint_centres_B(const body::BodyModel& m) {
  const body::BodyPose pose = body::hanavan_pose(m, body::guide_posture(1));
  std::map<body::Joint, Eigen::Vector3d> p;
  for (const body::JointModel& j : m.joints) {
    const body::SegmentPose& parent = pose[body::index_of(j.parent)];
    p[j.joint] = parent.p_BScm_m + parent.R_BS * j.pivot_in_parent_m;
  }
  return p;
}

// Returns the articulation of the p50 subject's body (built once).
inline const engine::Articulation& p50_articulation() {
  static const engine::Articulation a = engine::full_body_articulation(composite_model("p50"));
  return a;
}

// Returns the text of a file below the source tree.
inline std::string read_source_file(const std::string& relative_path) {
  std::ifstream in(std::string(OCCSIM_SOURCE_DIR) + "/" + relative_path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Returns the scene files (*.toml) of a folder of the source tree (e.g. "scenes"), by name, each
// as the folder's path followed by the file's name (relative to the source tree).
inline std::vector<std::string> source_scene_files(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(OCCSIM_SOURCE_DIR) + "/" + folder))
    if (e.path().extension() == ".toml")
      files.push_back(folder + "/" + e.path().filename().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Gathers the times at which a sampled angle crosses zero upward, interpolated between samples
// dt_s apart (s).
struct UpwardCrossings {
  double dt_s;
  std::vector<double> times{};
  double previous = 0;
  bool started = false;
  void operator()(double t_s, double angle) {
    if (started && previous < 0 && angle >= 0)
      times.push_back(t_s - dt_s * angle / (angle - previous));
    previous = angle;
    started = true;
  }
};

}  // namespace occsim::test
