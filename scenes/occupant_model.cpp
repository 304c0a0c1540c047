#include "scenes/occupant_model.h"

#include "body/hanavan_design.h"
#include "body/stature_mass_subject.h"
#include "scenes/anthropometry_file.h"
#include "scenes/assembly.h"
#include "scenes/builtin_subjects.h"

namespace occsim::scenes {

std::string builtin_subject_list(body::ModelKind model) {
  std::string names;
  if (model == body::ModelKind::huston17)
    for (const body::HustonSubjectTable& t : body::huston_tables())
      names += (names.empty() ? "" : ", ") + std::string(t.name);
  for (const std::string& n : builtin_subject_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

body::HustonSubject huston_occupant(const OccupantSpec& o, const std::string& scene_file) {
  const bool female = o.sex == "female";
  if (o.stature_m && o.mass_kg) {
    std::vector<Diagnostic> problems;
    for (const body::DimensionProblem& p : body::stature_mass_problems(*o.stature_m, *o.mass_kg)) {
      Diagnostic d = p.symbol == "stature_m" ? o.stature_given_at : o.mass_given_at;
      d.problem = p.message;
      problems.push_back(std::move(d));
    }
    if (!problems.empty()) throw InputError(std::move(problems));
    return body::huston_subject_from_stature_mass(*o.stature_m, *o.mass_kg, female);
  }
  if (!o.anthropometry.empty()) {
    const body::Anthropometry a = read_anthropometry_file(o.anthropometry_path).anthropometry;
    return body::huston_subject_from_stature_mass(a.stature_m, a.body_mass_kg, female);
  }
  if (const body::HustonSubjectTable* t = body::huston_table(o.subject))
    return body::huston_subject(*t);
  if (const std::optional<AnthropometryFile> hanavan = builtin_subject(o.subject))
    return body::huston_subject_from_stature_mass(hanavan->anthropometry.stature_m,
                                                  hanavan->anthropometry.body_mass_kg, false);
  throw InputError({{scene_file, 0, "occupant.subject",
                     "\"" + o.subject + "\" is not a built-in subject of huston17 (allowed: " +
                         builtin_subject_list(body::ModelKind::huston17) +
                         "; p5 ... p95 give a man of that stature and mass)"}});
}

body::BodyModel huston_model(const body::HustonSubject& subject) {
  return body::design_huston_body(
      subject,
      body::subject_from_stature_mass(subject.stature_m, subject.mass_kg(), builtin_composites()));
}

body::BodyModel occupant_model(const OccupantSpec& o, const std::string& scene_file) {
  body::BodyModel model =
      o.model == body::ModelKind::huston17
          ? huston_model(huston_occupant(o, scene_file))
          : body::design_body(occupant_anthropometry(o, scene_file).anthropometry);
  for (body::Segment hand : {body::Segment::r_hand, body::Segment::l_hand})
    if (o.hand_load_kg > 0) body::add_segment_load(model, hand, 0.5 * o.hand_load_kg);
  if (o.tray_kg > 0) body::add_segment_load(model, body::Segment::r_hand, o.tray_kg);
  return model;
}

}  // namespace occsim::scenes
