// Every fixture in tests/bad_input/anthropometry/ and tests/bad_input/scenes/ is rejected with
// its pinned message.
//
// A fixture's comment lines "# expect: MESSAGE" give the expected diagnostics in order; "{file}"
// stands for the fixture's path as passed to the parser. A scene fixture's "# set: KEY=VALUE"
// lines are --set overrides applied to it.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenes/anthropometry_file.h"
#include "scenes/scene_file.h"

using namespace occsim;

namespace {

// Returns the text after `marker` on every line that starts with it.
std::vector<std::string> marked_lines(const std::string& text, const std::string& marker) {
  std::istringstream in(text);
  std::vector<std::string> found;
  for (std::string line; std::getline(in, line);)
    if (line.rfind(marker, 0) == 0) found.push_back(line.substr(marker.size()));
  return found;
}

std::string expected_message(const std::string& text, const std::string& path) {
  std::string message;
  for (std::string m : marked_lines(text, "# expect: ")) {
    for (auto at = m.find("{file}"); at != std::string::npos; at = m.find("{file}"))
      m.replace(at, 6, path);
    message += (message.empty() ? "" : "\n") + m;
  }
  return message;
}

struct Fixture {
  std::string path;  // relative to the source tree, as the parser sees it
  std::string text;
};

// Returns the fixtures of tests/bad_input/<kind>/.
std::vector<Fixture> fixtures(const std::string& kind) {
  std::vector<Fixture> found;
  const std::filesystem::path dir =
      std::filesystem::path(OCCSIM_SOURCE_DIR) / "tests/bad_input" / kind;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    found.push_back(
        {"tests/bad_input/" + kind + "/" + entry.path().filename().string(), text.str()});
  }
  return found;
}

}  // namespace

TEST_CASE("Bad anthropometry files are rejected with their pinned messages") {
  const std::vector<Fixture> all = fixtures("anthropometry");
  for (const Fixture& f : all) {
    const std::string expected = expected_message(f.text, f.path);
    CAPTURE(f.path);
    REQUIRE_FALSE(expected.empty());
    CHECK_THROWS_WITH_AS(scenes::parse_anthropometry(f.text, f.path), expected.c_str(),
                         scenes::InputError);
  }
  CHECK(all.size() >= 15);
}

TEST_CASE("Bad scene files and --set overrides are rejected with their pinned messages") {
  // Scene fixtures name files relative to the source tree, as a user in its root would.
  const std::filesystem::path cwd = std::filesystem::current_path();
  std::filesystem::current_path(OCCSIM_SOURCE_DIR);
  const std::vector<Fixture> all = fixtures("scenes");
  for (const Fixture& f : all) {
    const std::string expected = expected_message(f.text, f.path);
    CAPTURE(f.path);
    REQUIRE_FALSE(expected.empty());
    CHECK_THROWS_WITH_AS(scenes::parse_scene(f.text, f.path, marked_lines(f.text, "# set: ")),
                         expected.c_str(), scenes::InputError);
  }
  std::filesystem::current_path(cwd);
  CHECK(all.size() >= 30);
}

TEST_CASE("An unreadable anthropometry file is an input error") {
  CHECK_THROWS_WITH_AS(scenes::read_anthropometry_file("/nonexistent/subject.toml"),
                       "/nonexistent/subject.toml: file: does not exist (allowed: a readable TOML "
                       "file)",
                       scenes::InputError);
}
