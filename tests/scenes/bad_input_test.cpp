// Every fixture in tests/bad_input/anthropometry/ is rejected with its pinned message.
//
// A fixture's leading comment lines "# expect: MESSAGE" give the expected diagnostics in order;
// "{file}" stands for the fixture's path as passed to the parser.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "scenes/anthropometry_file.h"

using namespace occsim;

namespace {

std::string expected_message(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::string message;
  const std::string marker = "# expect: ";
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(marker, 0) != 0) continue;
    std::string m = line.substr(marker.size());
    for (auto at = m.find("{file}"); at != std::string::npos; at = m.find("{file}"))
      m.replace(at, 6, path);
    message += (message.empty() ? "" : "\n") + m;
  }
  return message;
}

}  // namespace

TEST_CASE("Bad anthropometry files are rejected with their pinned messages") {
  const std::filesystem::path dir =
      std::filesystem::path(OCCSIM_SOURCE_DIR) / "tests/bad_input/anthropometry";
  int fixtures = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string path = "tests/bad_input/anthropometry/" + entry.path().filename().string();
    std::ifstream in(entry.path());
    std::ostringstream text;
    text << in.rdbuf();
    const std::string expected = expected_message(text.str(), path);
    CAPTURE(path);
    REQUIRE_FALSE(expected.empty());
    CHECK_THROWS_WITH_AS(scenes::parse_anthropometry(text.str(), path), expected.c_str(),
                         scenes::InputError);
    ++fixtures;
  }
  CHECK(fixtures >= 15);
}

TEST_CASE("An unreadable anthropometry file is an input error") {
  CHECK_THROWS_WITH_AS(scenes::read_anthropometry_file("/nonexistent/subject.toml"),
                       "/nonexistent/subject.toml: file: cannot be read (allowed: a readable TOML "
                       "file)",
                       scenes::InputError);
}
