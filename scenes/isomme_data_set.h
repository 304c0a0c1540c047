// An ISO-MME data set (ISO/TS 13499, edition 1.6: the crash-test exchange format of DIAdem,
// d3VIEW, pyisomme), as written and read: TEST.mme (test information), Channel/TEST.chn (the
// channel list) and Channel/TEST.NNN (one channel each: a header of "name :value" lines, then
// one sample per line). Field names may repeat (Comments), so fields are ordered lists, not
// maps. Times are implicit (t_i = t0 + i dt) or explicit (another channel's samples).
//
// The 16-character channel code: 1 test object (1-9 vehicle, S sled, D dummy, B barrier, 0),
// 2 seat position (1-3 front left/middle/right, 4-6 second row, 0), 3-6 main location (HEAD,
// NECK, CHST, PELV, FEMR, SEBE, VEHC, HICR, ...), 7-8, 9-10 and 11-12 fine locations (11-12 the
// dummy type or a belt site B1-B6), 13-14 physical dimension (AC, FO, MO, ...), 15 direction
// (X, Y, Z, R, 0), 16 filter class (0 unfiltered, A CFC 1000, B 600, C 180, D 60, X constant).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace occsim::scenes::isomme {

// A header line's name and value ("NOVALUE" when the value is missing).
struct Field {
  std::string name;
  std::string value;
};

// Returns the value of the first field called `name`, if any.
std::optional<std::string> value_of(const std::vector<Field>& fields, std::string_view name);

struct Channel {
  std::vector<Field> header;    // in file order: Channel code, ..., Data status
  std::vector<double> samples;  // NaN where the file says NOVALUE (a dropout)
};

struct DataSet {
  std::string test_number;          // the .mme file's stem, also the channel files' stem
  std::vector<Field> test;          // the .mme
  std::vector<Field> channel_list;  // the .chn but Number of channels and Name of channel NNN
  std::vector<Channel> channels;    // channel 001 first
};

// The parts of a channel code.
struct ChannelCode {
  char test_object = '0';
  char position = '0';
  std::string main_location;  // 4 characters
  std::string fine_location_1, fine_location_2, fine_location_3;  // 2 each
  std::string dimension;      // 2
  char direction = '0';
  char filter_class = '0';
};

// Returns the parts of a 16-character code (nothing for another length).
std::optional<ChannelCode> decode_channel_code(std::string_view code);

// Returns the CFC of a filter class letter (A 1000, B 600, C 180, D 60), nothing for others.
std::optional<int> cfc_of_filter_class(char filter_class);

}  // namespace occsim::scenes::isomme
