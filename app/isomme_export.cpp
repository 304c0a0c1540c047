#include "app/isomme_export.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "app/isomme_writer.h"
#include "engine/pulse.h"

namespace occsim::app {
namespace {

namespace isomme = scenes::isomme;

constexpr const char* kNoValue = "NOVALUE";
constexpr const char* kHumanModelCode = "00";  // characters 11-12: no dummy type

// One coded channel: occsim's filtered channel (its unfiltered twin is derived), the code's
// characters 3-12 but the dummy code, and the rest.
struct Coded {
  const char* channel;
  const char* unfiltered;  // occsim's unfiltered channel, "" if none
  const char* location;    // characters 3-10
  const char* site;        // characters 11-12 ("" for the dummy code)
  const char* dimension;   // characters 13-14
  char direction;
  char filter_class;
  const char* unit;
  // -1 where J211's polarity is the opposite of occsim's channel: the samples are negated and
  // the channel is named "-<occsim name>", so that no reader pairs it with the occsim channel.
  int polarity = 1;  // +1 or -1
};

const Coded kChannels[] = {
    {"vehicle_ax_g", "vehicle_ax_unfiltered_g", "VEHC0000", "00", "AC", 'X', 'D', "g"},
    {"head_ax_g", "head_ax_unfiltered_g", "HEAD0000", "", "AC", 'X', 'A', "g"},
    {"head_ay_g", "head_ay_unfiltered_g", "HEAD0000", "", "AC", 'Y', 'A', "g"},
    {"head_az_g", "head_az_unfiltered_g", "HEAD0000", "", "AC", 'Z', 'A', "g"},
    {"head_ar_g", "", "HEAD0000", "", "AC", 'R', 'A', "g"},
    {"chest_ax_g", "chest_ax_unfiltered_g", "CHST0000", "", "AC", 'X', 'C', "g"},
    {"chest_ay_g", "chest_ay_unfiltered_g", "CHST0000", "", "AC", 'Y', 'C', "g"},
    {"chest_az_g", "chest_az_unfiltered_g", "CHST0000", "", "AC", 'Z', 'C', "g"},
    {"chest_ar_g", "", "CHST0000", "", "AC", 'R', 'C', "g"},
    // The sternum's displacement relative to the spine along x, CFC 180 as the regulations filter
    // it: J211 has compression (the sternum moving rearward) negative, occsim's deflection is
    // positive in compression.
    {"chest_deflection_mm", "chest_deflection_unfiltered_mm", "CHST0000", "", "DS", 'X', 'C', "mm",
     -1},
    // Thoracic spine, fine location 1 the vertebra: T8.
    {"t8_ax_g", "t8_ax_unfiltered_g", "THSP0800", "", "AC", 'X', 'C', "g"},
    {"t8_ay_g", "t8_ay_unfiltered_g", "THSP0800", "", "AC", 'Y', 'C', "g"},
    {"t8_az_g", "t8_az_unfiltered_g", "THSP0800", "", "AC", 'Z', 'C', "g"},
    {"t8_ar_g", "", "THSP0800", "", "AC", 'R', 'C', "g"},
    {"pelvis_ax_g", "pelvis_ax_unfiltered_g", "PELV0000", "", "AC", 'X', 'A', "g"},
    {"pelvis_ay_g", "pelvis_ay_unfiltered_g", "PELV0000", "", "AC", 'Y', 'A', "g"},
    {"pelvis_az_g", "pelvis_az_unfiltered_g", "PELV0000", "", "AC", 'Z', 'A', "g"},
    {"pelvis_ar_g", "", "PELV0000", "", "AC", 'R', 'A', "g"},
    {"neck_fx_N", "upper_neck_fx_unfiltered_N", "NECKUP00", "", "FO", 'X', 'A', "N"},
    {"neck_fz_N", "upper_neck_fz_unfiltered_N", "NECKUP00", "", "FO", 'Z', 'A', "N"},
    {"neck_my_Nm", "upper_neck_my_unfiltered_Nm", "NECKUP00", "", "MO", 'Y', 'B', "Nm"},
    {"lumbar_fx_N", "lumbar_fx_unfiltered_N", "LUSP0000", "", "FO", 'X', 'A', "N"},
    {"lumbar_fz_N", "lumbar_fz_unfiltered_N", "LUSP0000", "", "FO", 'Z', 'A', "N"},
    {"lumbar_my_Nm", "lumbar_my_unfiltered_Nm", "LUSP0000", "", "MO", 'Y', 'B', "Nm"},
    {"r_femur_fz_N", "r_femur_fz_unfiltered_N", "FEMRRI00", "", "FO", 'Z', 'B', "N"},
    {"l_femur_fz_N", "l_femur_fz_unfiltered_N", "FEMRLE00", "", "FO", 'Z', 'B', "N"},
    {"belt_retractor_N", "belt_retractor_unfiltered_N", "SEBE0000", "B1", "FO", '0', 'D', "N"},
    {"belt_shoulder_upper_N", "belt_shoulder_upper_unfiltered_N", "SEBE0000", "B3", "FO", '0', 'D',
     "N"},
    {"belt_shoulder_lower_N", "belt_shoulder_lower_unfiltered_N", "SEBE0000", "B4", "FO", '0', 'D',
     "N"},
    {"belt_lap_inboard_N", "belt_lap_inboard_unfiltered_N", "SEBE0000", "B5", "FO", '0', 'D', "N"},
    {"belt_lap_outboard_N", "belt_lap_outboard_unfiltered_N", "SEBE0000", "B6", "FO", '0', 'D',
     "N"},
    {"belt_shoulder_chest_N", "belt_shoulder_chest_unfiltered_N", "SEBE0000", "00", "FO", '0', 'D',
     "N"},
    {"belt_lap_front_N", "belt_lap_front_unfiltered_N", "SEBE0000", "00", "FO", '0', 'D', "N"},
};

// The criteria: summary key, code characters 3-10, dimension, direction, unit.
struct Criterion {
  const char* key;
  const char* location;
  const char* dimension;
  char direction;
  const char* unit;
};

const Criterion kCriteria[] = {
    {"hic15", "HICR0015", "AC", 'R', "1"},
    {"hic36", "HICR0036", "AC", 'R', "1"},
    {"head_3ms_g", "HEAD003C", "AC", 'R', "g"},
    {"chest_3ms_g", "CHST003C", "AC", 'R', "g"},
    {"t8_3ms_g", "THSP083C", "AC", 'R', "g"},
    {"nij", "NIJC0000", "00", '0', "1"},
    {"viscous_criterion_max_mps", "VCCR0000", "VE", '0', "m/s"},
};

char position_code(const std::string& seat) {
  const char* const seats[] = {"undefined", "front_left",  "front_middle", "front_right",
                               "rear_left", "rear_middle", "rear_right"};
  for (int i = 0; i < 7; ++i)
    if (seat == seats[i]) return static_cast<char>('0' + i);
  return '0';
}

// Returns a time as the shortest text that reads back as the same double.
std::string exact(double value) {
  char buffer[32];
  return std::string(
      buffer,
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::scientific).ptr);
}

// Returns the J211 -3 dB frequency of a CFC in Hz as text.
std::string cut_off_hz(char filter_class) {
  switch (filter_class) {
    case 'A':
      return "1650";
    case 'B':
      return "1000";
    case 'C':
      return "300";
    case 'D':
      return "100";
    default:
      return kNoValue;
  }
}

isomme::Channel channel(const std::string& code, const std::string& name, const char* unit,
                        const char* source, double t0_s, std::optional<double> dt_s,
                        std::vector<double> samples) {
  std::size_t max_i = 0, min_i = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (samples[i] > samples[max_i]) max_i = i;
    if (samples[i] < samples[min_i]) min_i = i;
  }
  const auto time_of = [&](std::size_t i) {
    return isomme_number(t0_s + static_cast<double>(i) * dt_s.value_or(0));
  };
  const auto extreme = [&](std::size_t i) {
    return samples.empty() ? std::string(kNoValue) : isomme_number(samples[i]);
  };
  const auto extreme_time = [&](std::size_t i) {
    return samples.empty() ? std::string(kNoValue) : time_of(i);
  };
  const std::optional<int> cfc = isomme::cfc_of_filter_class(code[15]);
  isomme::Channel c;
  c.header = {{"Channel code", code},
              {"Laboratory channel code", kNoValue},
              {"Customer channel code", kNoValue},
              {"Reference channel", "implicit"},
              {"Reference channel name", kNoValue},
              {"Data source", source},
              {"Test object number", "1"},
              {"Name of the channel", name},
              {"Location", code.substr(2, 4)},
              {"Direction", code.substr(14, 1)},
              {"Pre-filter type", kNoValue},
              {"Channel frequency class", cfc ? std::to_string(*cfc) : kNoValue},
              {"Cut off frequency", cut_off_hz(code[15])},
              {"Reference system", "SAE J211: x forward, y right, z down"},
              {"Transducer type", kNoValue},
              {"Transducer id", kNoValue},
              {"Transducer natural frequency", kNoValue},
              {"Transducer damping ratio", kNoValue},
              {"Offset post test", kNoValue},
              {"Channel amplitude class", kNoValue},
              {"Sampling interval", dt_s ? exact(*dt_s) : kNoValue},
              {"Unit", unit},
              {"Time of first sample", exact(t0_s)},
              {"Number of samples", std::to_string(samples.size())},
              {"First global maximum value", extreme(max_i)},
              {"Time of maximum value", extreme_time(max_i)},
              {"First global minimum value", extreme(min_i)},
              {"Time of minimum value", extreme_time(min_i)},
              {"Dimension", code.substr(12, 2)},
              {"Bit resolution", kNoValue},
              {"Start offset interval", kNoValue},
              {"End offset interval", kNoValue},
              {"Data status", "ok"}};
  c.samples = std::move(samples);
  return c;
}

}  // namespace

std::string isomme_test_number(const scenes::Scene& scene) {
  std::string t;
  for (char ch : scene.name)
    t += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ? ch : '_';
  return t.empty() ? "occsim" : t;
}

std::optional<CodedChannel> coded_channel(std::string_view code) {
  const std::optional<isomme::ChannelCode> c = isomme::decode_channel_code(code);
  if (!c) return std::nullopt;
  std::optional<CodedChannel> found;
  int matches = 0;
  for (const Coded& k : kChannels)
    for (bool filtered : {true, false}) {
      const char* name = filtered ? k.channel : k.unfiltered;
      const std::string location = k.location;
      if (!*name || c->main_location + c->fine_location_1 + c->fine_location_2 != location ||
          (*k.site && c->fine_location_3 != k.site) || c->dimension != k.dimension ||
          c->direction != k.direction || c->filter_class != (filtered ? k.filter_class : '0'))
        continue;
      ++matches;
      found = CodedChannel{name, k.unit, k.polarity};
    }
  return matches == 1 ? found : std::nullopt;
}

isomme::DataSet isomme_data_set(const scenes::Scene& scene, const Channels& channels,
                                const std::vector<SummaryValue>& summary) {
  isomme::DataSet set;
  set.test_number = isomme_test_number(scene);
  const engine::Pulse pulse(scene.pulse.spec);
  set.test = {{"Data format edition number", "1.6"},
              {"Laboratory name", "occsim"},
              {"Laboratory test ref. number", scene.name},
              {"Title", scene.description.empty() ? scene.name : scene.description},
              {"Timestamp", kNoValue},
              {"Type of the test", kNoValue},
              {"Subtype of the test", kNoValue},
              {"Regulation", kNoValue},
              {"Date of the test", kNoValue},
              {"Number of test objects", "1"},
              {"Name of test object 1", scene.name},
              {"Velocity test object 1", isomme_number(pulse.delta_v_mps())},
              {"Mass test object 1", kNoValue},
              {"Driver position object 1", kNoValue},
              {"Impact side test object 1", kNoValue},
              {"Type of test object 1", kNoValue},
              // Values fit the 51 characters a line leaves them.
              {"Comments", "Simulation by occsim: a human body model"},
              {"Comments", "Dummy code 00 in channel codes: no dummy"},
              {"Comments", "Axes: SAE J211 (x forward, y right, z down)"}};
  set.channel_list = {{"Instrumentation standard", "SAEJ211"}};
  const std::vector<double> time = channels.column_values("time_s");
  const double t0 = time.empty() ? 0 : time.front();
  // The recorder samples at sim.sample_rate_hz from the first sample on.
  const std::optional<double> dt = 1.0 / scene.sim.sample_rate_hz;
  const char position = position_code(scene.occupant.seat_position);
  const auto code_of = [&](const char* location, const char* site, const char* dimension,
                           char direction, char filter_class) {
    const bool vehicle = std::string(location).rfind("VEHC", 0) == 0;
    return std::string{'1', vehicle ? '0' : position} + location +
           (*site ? site : kHumanModelCode) + dimension + direction + filter_class;
  };
  for (const Coded& c : kChannels) {
    for (bool filtered : {true, false}) {
      const char* name = filtered ? c.channel : c.unfiltered;
      if (!*name) continue;
      std::vector<double> v = channels.column_values(name);
      if (v.empty()) continue;
      if (c.polarity < 0)
        for (double& x : v) x = 0.0 - x;  // not -x: an undeflected chest stays 0, not -0
      set.channels.push_back(channel(
          code_of(c.location, c.site, c.dimension, c.direction, filtered ? c.filter_class : '0'),
          (c.polarity < 0 ? "-" : "") + std::string(name), c.unit, "simulation", t0, dt,
          std::move(v)));
    }
  }
  for (const Criterion& c : kCriteria)
    for (const SummaryValue& s : summary)
      if (s.name == c.key && s.value)
        set.channels.push_back(channel(code_of(c.location, "", c.dimension, c.direction, 'X'),
                                       c.key, c.unit, "calculation", 0, std::nullopt, {*s.value}));
  return set;
}

}  // namespace occsim::app
