// The ISO-MME data set of a crash run (scenes/isomme_data_set.h; app/isomme_writer.h writes
// it). Vehicle 1 carries the occupant, whose seat (occupant.seat_position) is the codes' second
// character. Channels, in SAE J211 axes with their filter classes:
//   head, chest, pelvis accelerations (g)      1?HEAD0000..ACxA, 1?CHST0000..ACxC, 1?PELV0000..ACxA
//   T8 acceleration (g)                        1?THSP0800..ACxC
//   chest deflection (mm), J211's polarity:    1?CHST0000..DSXC, named -chest_deflection_mm
//   compression negative, occsim's negated
//   upper neck and lumbar forces, moments      1?NECKUP00..FOxA / MOyB, 1?LUSP0000..FOxA / MOyB
//   femur axial forces                         1?FEMRRI00..FOZB, 1?FEMRLE00..FOZB
//   belt forces at the sites B3 (shoulder, D-ring side), B4 (shoulder, buckle side), B5 (lap,
//   buckle side), B6 (lap, outboard)           1?SEBE0000B3FO0D ...; the spans over the chest
//   and across the pelvis have no site code: 00, and their occsim names
//   the vehicle pulse                          10VEHC000000ACXD
// each also unfiltered (filter class 0, from occsim's *_unfiltered_* channels), Data source
// simulation; and the criteria as one-sample channels with filter class X, Data source
// calculation: HIC15 1?HICR0015..ACRX, HIC36 ..0036.., head and chest 3 ms (cumulative)
// 1?HEAD003C..ACRX, 1?CHST003C..ACRX, T8 3 ms 1?THSP083C..ACRX, Nij 1?NIJC0000..000X, the
// viscous criterion's peak 1?VCCR0000..VE0X. The dummy code (characters 11-12,
// ".." above) is 00: a human body model is no Hybrid III (H3), and no reader should take its
// numbers for one. Channels occsim does not have (a run without belts) are left out.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "channels/channels.h"
#include "channels/summary_value.h"
#include "scenes/isomme_data_set.h"
#include "scenes/scene.h"

namespace occsim::app {

// Returns the data set of a run of `scene` with its crash channels and summary values.
scenes::isomme::DataSet isomme_data_set(const scenes::Scene& scene, const Channels& channels,
                                        const std::vector<SummaryValue>& summary);

// Returns the data set's test number: the scene's name, letters, digits, - and _ only.
std::string isomme_test_number(const scenes::Scene& scene);

// The occsim channel that a channel code records, as the export above codes it.
struct CodedChannel {
  std::string name;  // occsim's channel
  std::string unit;  // its unit: g, N, Nm, mm
  int polarity = 1;  // -1 where the code's J211 values are the channel's negated
};

// Returns the occsim channel of another data set's channel code: the same main and fine
// locations (a belt's site included), dimension, direction and filter class; its test object,
// seat and dummy code are that test's own. Nothing for a code the export does not write, or for
// one it writes for two channels (the belt spans without a site).
std::optional<CodedChannel> coded_channel(std::string_view code);

}  // namespace occsim::app
