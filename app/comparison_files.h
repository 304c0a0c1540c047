// The files of one comparison of channels with references (ISO/TS 18571, app/curve_rating.h),
// as occsim compare writes them and occsim validate writes them per case:
//   DIR/compare.csv: per channel its reference, span, samples, phase shift (ms), the four scores,
//     the rating, the grade and the corridors' half widths (the reference's unit);
//   DIR/compare_curves.csv: channel, time_s, reference, simulation on the rated samples;
// from which make_plots("compare", DIR) draws an overlay plot per channel.
#pragma once

#include <string>
#include <vector>

#include "app/curve_rating.h"

namespace occsim::app {

struct ComparedChannel {
  std::string name;       // the run's channel
  std::string reference;  // the reference's channel
  RatedCurve rated;
};

// Writes DIR/compare.csv and DIR/compare_curves.csv (creating DIR); returns the table as printed
// for a reader: one line per channel with the shift (ms), the scores, the rating and the grade.
std::string write_comparison(const std::string& dir, const std::vector<ComparedChannel>& pairs);

}  // namespace occsim::app
