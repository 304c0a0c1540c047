#include "scenes/input_error.h"

#include <algorithm>

namespace occsim::scenes {
namespace {

std::vector<Diagnostic> sorted(std::vector<Diagnostic> d) {
  std::stable_sort(d.begin(), d.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  return d;
}

std::string joined(const std::vector<Diagnostic>& diagnostics) {
  std::string text;
  for (const Diagnostic& d : diagnostics) text += (text.empty() ? "" : "\n") + d.to_string();
  return text;
}

}  // namespace

std::string Diagnostic::to_string() const {
  const std::string where = line > 0 ? file + ":" + std::to_string(line) : file;
  return where + ": " + key + ": " + problem;
}

InputError::InputError(std::vector<Diagnostic> diagnostics)
    : std::runtime_error(joined(sorted(diagnostics))),
      diagnostics_(sorted(std::move(diagnostics))) {}

}  // namespace occsim::scenes
