// `occsim body` output: the segment table, joints and whole-body properties of a posed subject.
#pragma once

#include <optional>
#include <ostream>
#include <string>

#include "body/body_model.h"
#include "body/posture.h"
#include "body/table_iv.h"
#include "body/whole_body.h"

namespace occsim::app {

enum class BodyFormat { text, json, csv };

// Everything the report shows, computed before anything is written.
struct BodyReport {
  std::string subject_name;
  body::BodyModel model;
  body::Posture posture;
  body::BodyPose pose;
  body::MassProperties whole_body;
  std::optional<body::TableIvEntry> table_iv;  // when the posture is x-z symmetric
  bool hanavan_units = false;                  // also show inches, pounds and slugs
};

// Returns the report of a subject's model in a posture.
BodyReport make_body_report(std::string subject_name, body::BodyModel model, body::Posture posture,
                            bool hanavan_units);

// Writes the report in the format to `out`.
void write_body_report(const BodyReport& report, BodyFormat format, std::ostream& out);

}  // namespace occsim::app
