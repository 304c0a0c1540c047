// Huston's anthropometric tables (Principles of Biomechanics, 2009, appendix) as printed: Table
// A.1.1 (dimensions, in), A.2.1-A.2.6 (segment weights, lb) and A.3.1-A.3.4 (segment origins, ft
// and m), for the 5th, 50th and 95th percentile man and woman, in Huston's segment numbering
// (1 lower torso, 2 middle torso, 3 upper torso, 4-6 left upper arm, lower arm, hand, 7 neck,
// 8 head, 9-11 right arm, 12-14 right upper leg, lower leg, foot, 15-17 left leg).
//
// The seed copy is OCR text. Readings used here, and why (docs/huston17.md lists them too):
// - Weights come from the pound columns: the slug and kg columns of A.2.2, A.2.3 and A.2.6 are
//   scrambled (shifted rows); the pound columns sum to each table's total.
// - Dimensions come from the inch table A.1.1: the female columns of the metre table A.1.3 are
//   scrambled. The feet table A.1.2 agrees with A.1.1 (checked in a test).
// - Origins come from the feet tables A.3.xa. The metre tables A.3.xb agree with them within
//   their rounding except for the misreadings in kOriginMisreadings (a stray "1." before the
//   lower leg's and foot's z), which the feet tables and the other side's entries correct.
// - The seed has no origin tables for the 50th and 95th percentile woman (A.3.5, A.3.6): their
//   origins are the 5th percentile woman's scaled entry by entry as the men's tables scale from
//   the 5th to the 50th and 95th percentile (Huston's tables scale uniformly: 1.060 and 1.123 on
//   every entry to within rounding; the women's tables are the men's times 0.905).
// Origins are in the frame of the adjacent lower-numbered segment: x forward, y to the left,
// z up, origin at the segment's joint with that segment.
#pragma once

#include <array>
#include <optional>
#include <string_view>
#include <vector>

namespace occsim::body {

inline constexpr int kHustonSegmentCount = 17;
using HustonTriple = std::array<double, 3>;  // x, y, z

struct HustonSubjectTable {
  std::string_view name;  // "m5", "m50", "m95", "f5", "f50", "f95"
  bool female = false;
  int percentile = 50;
  // Table A.1.1 (in): A stature, B eye height, C mid-shoulder height, D waist height, E buttocks
  // height, F sitting height, G eye height sitting, H upper arm length, I lower arm and hand
  // length, J upper leg length, K lower leg length.
  std::array<double, 11> dimensions_in{};
  std::array<double, 11> dimensions_ft{};               // Table A.1.2, as printed
  std::array<double, kHustonSegmentCount> weight_lb{};  // Table A.2.x, Huston's order
  double total_weight_lb = 0;                           // the table's total
  std::optional<std::array<HustonTriple, kHustonSegmentCount>> origin_ft;  // Table A.3.xa
  // Table A.3.xb as printed (misreadings included), for the cross-check with origin_ft.
  std::optional<std::array<HustonTriple, kHustonSegmentCount>> origin_m_printed;
};

// A metre-table entry the OCR misread, with the reading that the feet table supports.
struct HustonMisreading {
  std::string_view subject;  // "m5" ...
  int segment = 0;           // Huston's number 1..17
  int axis = 2;              // 0 x, 1 y, 2 z
  double printed_m = 0;
  double corrected_m = 0;
};

// Returns the six tables in the order m5, m50, m95, f5, f50, f95.
const std::vector<HustonSubjectTable>& huston_tables();
// Returns the table of this subject, or nothing.
const HustonSubjectTable* huston_table(std::string_view name);
// Returns every misread metre-table entry.
const std::vector<HustonMisreading>& huston_origin_misreadings();
// Returns the parent (adjacent lower-numbered segment) of Huston's segment 2..17 (0 for 1).
int huston_parent(int segment);

// Returns the subject's segment origins in metres (Huston's frames as above): the feet table
// converted, or for f50 and f95 the f5 table scaled entry by entry as the men's tables scale.
std::array<HustonTriple, kHustonSegmentCount> huston_origins_m(const HustonSubjectTable& t);

}  // namespace occsim::body
