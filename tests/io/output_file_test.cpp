// Output files written piece by piece: the file holds the pieces in order whatever their sizes
// (short ones are gathered before they are written, long ones go as they are), and appears under
// its name only once whole.
#include "io/output_file.h"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("a file written in pieces of any size holds them in order") {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "occsim_output_file";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // Sizes around the gathering's bounds (64 KiB pieces go as they are, gathering stops at
  // 128 KiB), each piece filled with its own letter so that order and lengths both show.
  const std::vector<std::size_t> sizes = {1,          16384,      65535,  65536, 30000, 100000,
                                          131072 - 1, 131072 + 1, 700000, 3,     16384, 16384};
  std::vector<std::string> pieces;
  std::string expected;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    pieces.emplace_back(sizes[i], static_cast<char>('a' + i));
    expected += pieces.back();
  }
  std::size_t next = 0;
  const std::filesystem::path file = dir / "pieces.bin";
  occsim::io::write_file(file, [&]() -> std::string_view {
    CHECK_FALSE(std::filesystem::exists(file));  // only the partial file while writing
    return next < pieces.size() ? std::string_view(pieces[next++]) : std::string_view();
  });
  CHECK(read(file) == expected);
  std::filesystem::remove_all(dir);
}
