// The validation cases occsim ships (docs/validation.md), each a scene in scenes/validation/ run
// as occsim run runs it and judged against human data:
//   - time histories: the run's channels rated against a test's records (app/curve_rating.h,
//     ISO/TS 18571) over the records' trustworthy span: NBDL's seven volunteer tests, the head's
//     six channels against each test's own records over 0-200 ms;
//   - published bands: a summary value against a mean +/- SD (Forman 2009's shoulder belt and
//     mid-spine 3 ms, standard and force-limited belt; Haffner 1996's pendulum force and chest
//     deflection);
//   - published regions: one channel against another at the instant the first peaks (Kent 2004's
//     belt force at the deepest chest deflection), inside the published ranges of both;
//   - trends between two cases: a summary value that the published test saw fall or rise
//     (Forman: the limiter lowers belt force and spine acceleration, turns the torso further).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "app/curve_rating.h"

namespace occsim::app {

struct RecordedChannel {
  std::string channel;  // the run's
  std::string records;  // CSV file (time_s, then one column per test), below the source root
  std::string column;   // the test's column
  double until_s;       // rated up to here
};

struct PublishedBand {
  std::string key;  // summary key
  double mean, sd;  // in the key's unit
};

// A published region of y against x: x_lo..x_hi by y_lo..y_hi, in the channels' units (a range
// of tests, or a mean +/- SD of each). The run is judged at the instant x peaks.
struct PublishedRegion {
  std::string x_channel, y_channel;
  double x_lo, x_hi, y_lo, y_hi;
};

struct ValidationCase {
  std::string name;
  std::string scene;              // below the source root
  std::vector<std::string> sets;  // --set overrides (paths below the source root)
  std::vector<RecordedChannel> curves;
  std::vector<PublishedBand> bands;
  std::vector<PublishedRegion> regions;
};

struct PublishedTrend {
  std::string key;
  std::string lower, higher;  // case names: the key is lower in the first
};

// Returns the shipped cases, with paths below `root` (the source tree).
std::vector<ValidationCase> validation_cases(const std::string& root);
// Returns the published trends between those cases.
std::vector<PublishedTrend> validation_trends();

struct CaseResult {
  std::string name;
  std::vector<std::pair<std::string, RatedCurve>> curves;  // per recorded channel
  std::vector<std::pair<PublishedBand, double>> bands;     // with the run's value
  struct JudgedRegion {
    PublishedRegion region;
    std::vector<double> x, y;  // the run's channels, to the end of the run
    double x_at, y_at;         // at the instant x peaks
  };
  std::vector<JudgedRegion> regions;
  std::vector<std::pair<std::string, double>> summary;     // the run's summary values
};

// Returns a case run and judged; warnings go to `err`. With a `sequence_png` path the run's
// kinematic sequence is drawn there (app/kinematic_sequence.h, kSequenceWidth x kSequenceHeight
// a frame); nothing else is written. Throws scenes::InputError for a scene or records file that
// cannot be read, io::OutputError for a picture that cannot be written.
CaseResult validate_case(const ValidationCase& c, std::ostream& err,
                         const std::string& sequence_png = "");

// Returns the verdict of a distance from a published reference in its half widths (or SDs, or
// tolerances): "inside" within 1, "near" within 2, "outside" beyond, "missing" for NaN.
std::string verdict_of_widths(double off);

// Returns a value's verdict against a published band: "inside" one SD of the mean, "near"
// (within two), "outside", or "missing" for NaN.
std::string band_verdict(const PublishedBand& b, double value);

// Returns a point's verdict against a published region: "inside" it, "near" (inside the region
// doubled about its centre), "outside", or "missing" for NaN.
std::string region_verdict(const PublishedRegion& r, double x, double y);

// Returns the summary value `key` of a case result (NaN if it has none).
double summary_value(const CaseResult& r, const std::string& key);

}  // namespace occsim::app
