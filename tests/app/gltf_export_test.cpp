// glTF export of a run (occsim export RUN): the file shows what the frames show (the segments,
// the drawn interior faces, the webbing of every belt, each in its colour), and its keys put
// every part where the run had it: the segments at their recorded poses, each webbing span
// between the belt's two points. Read back through assimp's glTF importer, an independent
// reader of the file.
#include <doctest/doctest.h>

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <Eigen/Geometry>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>
#include <set>

#include "app/exit_codes.h"
#include "app/states_file.h"
#include "body/hanavan_design.h"
#include "engine/articulation.h"
#include "scenes/assembly.h"
#include "scenes/scene_file.h"
#include "scenes/text_file.h"
#include "tests/app/cli_runner.h"

namespace occsim {
namespace {

namespace fs = std::filesystem;

// A 40 ms frontal_belted run (poses every 2 ms) exported as RUN/run.glb, once for these tests.
const fs::path& exported_run() {
  static const fs::path run = [] {
    const fs::path dir =
        test::frontal_belted_run("gltf_run", {"sim.duration_s=0.04", "render.fps=500"});
    REQUIRE(test::occsim_cli({"export", dir.string()}).code == app::kExitOk);
    return dir;
  }();
  return run;
}

// The run as the engine saw it: resolved scene, body, articulation and recorded poses.
struct Recorded {
  scenes::Scene scene;
  body::BodyModel model;
  engine::Articulation articulation;
  std::vector<engine::PoseFrame> poses;
};

const Recorded& recorded() {
  static const Recorded r = [] {
    Recorded x;
    x.scene = scenes::read_scene_file((exported_run() / "scene.resolved.toml").string(), {});
    x.model = body::design_body(
        scenes::occupant_anthropometry(x.scene.occupant, x.scene.file).anthropometry);
    x.articulation = engine::full_body_articulation(x.model);
    const std::string states = (exported_run() / "states.csv").string();
    x.poses = app::read_states_csv(test::read_text(states), states, x.articulation,
                                   app::drawn_point_count(x.scene));
    return x;
  }();
  return r;
}

struct Imported {
  Assimp::Importer importer;
  const aiScene* scene = nullptr;
};

const aiScene& imported() {
  static Imported i;
  if (i.scene == nullptr) {
    i.scene = i.importer.ReadFile((exported_run() / "run.glb").string(), 0);
    REQUIRE_MESSAGE(i.scene != nullptr, i.importer.GetErrorString());
  }
  return *i.scene;
}

std::map<std::string, const aiNode*> nodes_by_name() {
  std::map<std::string, const aiNode*> nodes;
  const aiNode* root = imported().mRootNode;
  for (unsigned i = 0; i < root->mNumChildren; ++i)
    nodes[root->mChildren[i]->mName.C_Str()] = root->mChildren[i];
  return nodes;
}

const aiNodeAnim& channel_of(const std::string& node) {
  const aiAnimation& a = *imported().mAnimations[0];
  for (unsigned c = 0; c < a.mNumChannels; ++c)
    if (node == a.mChannels[c]->mNodeName.C_Str()) return *a.mChannels[c];
  FAIL("no animation channel for " << node);
  throw;
}

Eigen::Vector3f base_colour(const aiNode& node) {
  const aiMesh& mesh = *imported().mMeshes[node.mMeshes[0]];
  aiColor4D c;
  REQUIRE(imported().mMaterials[mesh.mMaterialIndex]->Get(AI_MATKEY_BASE_COLOR, c) ==
          aiReturn_SUCCESS);
  return {c.r, c.g, c.b};
}

Eigen::Vector3d belt_point_W(const restraints::BeltPoint& p, const engine::PoseFrame& pose) {
  return p.link < 0 ? p.p_m : Eigen::Vector3d(pose.p_WScm_m[p.link] + pose.q_WS[p.link] * p.p_m);
}

TEST_CASE("a run's glb holds its segments, drawn interior faces and webbing, in their colours") {
  const auto nodes = nodes_by_name();
  const Recorded& r = recorded();
  std::set<Eigen::Vector3f, bool (*)(const Eigen::Vector3f&, const Eigen::Vector3f&)> body(
      [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
        return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
      });
  for (const engine::Link& l : r.articulation.links) {
    const std::string name(body::name_of(l.segment));
    REQUIRE_MESSAGE(nodes.count(name) == 1, name);
    body.insert(base_colour(*nodes.at(name)));
  }
  CHECK(body.size() == 1);  // one skin colour, as in the frames
  // Every drawn surface of the scene has its faces in the file, none of the undrawn ones.
  for (const scenes::SurfaceSpec& s : r.scene.surfaces) {
    const bool present = nodes.count(s.name + "_0") == 1;
    CHECK_MESSAGE(present == s.drawn, s.name);
  }
  CHECK(base_colour(*nodes.at("seat_cushion_0")) != base_colour(*nodes.at("dashboard_0")));
  // One node per span of every belt, in the webbing's colour, seen from both sides.
  std::size_t spans = 0;
  for (const restraints::BeltSpec& b : scenes::belt_specs(r.scene, r.model, r.articulation))
    for (const std::string& span : b.span_names) {
      REQUIRE_MESSAGE(nodes.count("webbing_" + span) == 1, span);
      const aiNode& node = *nodes.at("webbing_" + span);
      CHECK(base_colour(node) != *body.begin());
      int two_sided = 0;
      imported().mMaterials[imported().mMeshes[node.mMeshes[0]]->mMaterialIndex]->Get(
          AI_MATKEY_TWOSIDED, two_sided);
      CHECK(two_sided == 1);
      ++spans;
    }
  CHECK(spans == 8);  // frontal_belted: one webbing, retractor to anchor, of 8 spans
  CHECK(imported().mNumMeshes == nodes.size());
}

TEST_CASE("the glb's root turns SAE axes (z down) to glTF's y up") {
  const aiMatrix4x4& m = imported().mRootNode->mTransformation;
  const aiVector3D down = m * aiVector3D(0, 0, 1);
  CHECK(down.y == doctest::Approx(-1));
  const aiVector3D forward = m * aiVector3D(1, 0, 0);
  CHECK(forward.x == doctest::Approx(1));
}

// Keys are stored as 32-bit floats: positions of about 1 m keep 1e-7 relative, so 1e-5 m is
// two orders above the storage error and three below any visible offset.
constexpr double kKeyToleranceM = 1e-5;

TEST_CASE("segment keys are the recorded poses at the recorded times") {
  const Recorded& r = recorded();
  REQUIRE(r.poses.size() == 21);  // 0..40 ms every 2 ms
  const aiAnimation& a = *imported().mAnimations[0];
  const double ticks_per_s = a.mTicksPerSecond > 0 ? a.mTicksPerSecond : 1.0;
  for (std::size_t k = 0; k < r.articulation.links.size(); ++k) {
    const aiNodeAnim& c = channel_of(std::string(body::name_of(r.articulation.links[k].segment)));
    REQUIRE(c.mNumPositionKeys == r.poses.size());
    REQUIRE(c.mNumRotationKeys == r.poses.size());
    for (std::size_t i = 0; i < r.poses.size(); i += 5) {
      CHECK(c.mPositionKeys[i].mTime / ticks_per_s == doctest::Approx(r.poses[i].time_s));
      const aiVector3D& p = c.mPositionKeys[i].mValue;
      CHECK((Eigen::Vector3d(p.x, p.y, p.z) - r.poses[i].p_WScm_m[k]).norm() < kKeyToleranceM);
      const aiQuaternion& q = c.mRotationKeys[i].mValue;
      // q and -q are one rotation.
      CHECK(std::abs(Eigen::Quaterniond(q.w, q.x, q.y, q.z).dot(r.poses[i].q_WS[k])) ==
            doctest::Approx(1).epsilon(1e-6));
    }
  }
}

TEST_CASE("each webbing span's keys stretch its unit ribbon between the belt's two points") {
  const Recorded& r = recorded();
  const std::vector<restraints::BeltSpec> belts =
      scenes::belt_specs(r.scene, r.model, r.articulation);
  REQUIRE(belts.size() == 1);  // frontal_belted: its points are the first drawn points
  for (const restraints::BeltSpec& b : belts)
    for (std::size_t s = 0; s < b.span_names.size(); ++s) {
      const aiNodeAnim& c = channel_of("webbing_" + b.span_names[s]);
      REQUIRE(c.mNumScalingKeys == r.poses.size());
      for (std::size_t i = 0; i < r.poses.size(); ++i) {
        const aiVector3D& t = c.mPositionKeys[i].mValue;
        const aiQuaternion& q = c.mRotationKeys[i].mValue;
        const aiVector3D& scale = c.mScalingKeys[i].mValue;
        // The unit ribbon's centre line runs from (0, 0, 0) to (1, 0, 0) of its frame.
        const Eigen::Vector3d start(t.x, t.y, t.z);
        const Eigen::Vector3d end =
            start + Eigen::Quaterniond(q.w, q.x, q.y, q.z) * Eigen::Vector3d(scale.x, 0, 0);
        // Where the run put the points (states.csv), ...
        const std::vector<Eigen::Vector3d>& drawn_W = r.poses[i].drawn_points_W;
        REQUIRE(drawn_W.size() == b.points.size());
        CHECK((start - drawn_W[s]).norm() < kKeyToleranceM);
        CHECK((end - drawn_W[s + 1]).norm() < kKeyToleranceM);
        // ... within what riding (10 mm at the shoulder) and the chest's deflection (under
        // 30 mm in 40 ms) move them from the routing on the posed segments.
        for (std::size_t k : {s, s + 1})
          CHECK((drawn_W[k] - belt_point_W(b.points[k], r.poses[i])).norm() < 0.04);
        CHECK(scale.y == doctest::Approx(1));  // the width is the webbing's
      }
    }
}

}  // namespace
}  // namespace occsim
