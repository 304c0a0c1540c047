#include "app/subject_loader.h"

#include "scenes/builtin_subjects.h"

namespace occsim::app {

scenes::AnthropometryFile load_subject(const std::string& builtin_name,
                                       const std::string& anthropometry_path) {
  if (!anthropometry_path.empty()) return scenes::read_anthropometry_file(anthropometry_path);
  if (auto subject = scenes::builtin_subject(builtin_name)) return *subject;
  std::string names;
  for (const std::string& n : scenes::builtin_subject_names())
    names += (names.empty() ? "" : ", ") + n;
  throw scenes::InputError(
      {{"command line", 0, "--subject",
        "\"" + builtin_name + "\" is not a built-in subject (allowed: " + names + ")"}});
}

}  // namespace occsim::app
