#include "app/validation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/channels_csv.h"
#include "app/kinematic_sequence.h"
#include "app/simulated_scene.h"
#include "scenes/scene_file.h"
#include "scenes/text_file.h"

namespace occsim::app {
namespace {

// NBDL: the seven volunteer tests and the head channels their records hold; the records
// diverge between tests after about 200 ms (assets/validation/nbdl/README.md).
const char* const kNbdlTests[] = {"1635", "1636", "1637", "1638", "1639", "1641", "1644"};
const char* const kNbdlChannels[] = {
    "head_x_accel_g", "head_z_accel_g", "head_y_angular_accel_rad_s2",
    "head_x_disp_mm", "head_z_disp_mm", "head_y_rotation_deg"};
constexpr double kNbdlUntil_s = 0.2;

}  // namespace

std::vector<ValidationCase> validation_cases(const std::string& root) {
  std::vector<ValidationCase> cases;
  const std::string nbdl = root + "/assets/validation/nbdl/";
  for (const char* test : kNbdlTests) {
    ValidationCase c;
    c.name = std::string("nbdl_") + test;
    c.scene = root + "/scenes/validation/nbdl_15g_frontal.toml";
    c.sets = {"t1_motion.table=" + nbdl + "t1_motion_" + test + ".csv",
              "pulse.table=" + nbdl + "sled_pulse_" + test + ".csv"};
    for (const char* channel : kNbdlChannels)
      c.curves.push_back(
          {channel, nbdl + channel + ".csv", std::string("test_") + test, kNbdlUntil_s});
    cases.push_back(std::move(c));
  }
  // Forman et al. 2009 (the note's biofidelity-and-restraints.md): peak shoulder belt and
  // mid-spine (T8) 3 ms resultant, mean +/- SD of the PMHS; occsim's T8 accelerometer
  // (body/thoracic_spine.h), not the upper torso's centre of mass (chest_3ms_g).
  cases.push_back({"forman2009_standard_belt",
                   root + "/scenes/validation/forman2009_standard_belt.toml",
                   {},
                   {},
                   {{"shoulder_belt_upper_peak_kN", 7.8, 0.6}, {"t8_3ms_g", 44, 1.4}},
                   {}});
  cases.push_back({"forman2009_limited_belt",
                   root + "/scenes/validation/forman2009_limited_belt.toml",
                   {},
                   {},
                   {{"shoulder_belt_upper_peak_kN", 4.4, 0.13}, {"t8_3ms_g", 34, 3.8}},
                   {}});
  // Kent, Lessley and Sherwood 2004: the diagonal belt's force on the thorax against its
  // deflection, the range of the PMHS tests (crash-reference.md).
  cases.push_back({"kent2004_diagonal_belt",
                   root + "/scenes/validation/kent2004_diagonal_belt.toml",
                   {},
                   {},
                   {},
                   {{"chest_deflection_mm", "belt_kent_on_body_N", 19, 58, 700, 2400}}});
  // Haffner 1996's lower-thorax pendulum (the note's biofidelity-and-restraints.md): the
  // impactor's peak force and the chest's peak deflection under it, mean +/- SD of the PMHS;
  // and, as the note pairs them ("2.29 kN at 59 mm"), the force at the deepest deflection in the
  // region of both (each mean +/- SD), drawn as the force-deflection curve.
  cases.push_back(
      {"haffner1996_pendulum",
       root + "/scenes/validation/haffner1996_pendulum.toml",
       {},
       {},
       {{"impactor_force_peak_kN", 2.29, 0.38}, {"impactor_deflection_peak_mm", 59, 18}},
       {{"impactor_deflection_mm", "impactor_force_N", 59 - 18, 59 + 18, 2290 - 380, 2290 + 380}}});
  return cases;
}

std::vector<PublishedTrend> validation_trends() {
  return {
      {"shoulder_belt_upper_peak_kN", "forman2009_limited_belt", "forman2009_standard_belt"},
      {"t8_3ms_g", "forman2009_limited_belt", "forman2009_standard_belt"},
      {"torso_forward_rotation_peak_deg", "forman2009_standard_belt", "forman2009_limited_belt"}};
}

CaseResult validate_case(const ValidationCase& c, std::ostream& err,
                         const std::string& sequence_png) {
  SimulatedScene s = simulate_scene(
      scenes::read_scene_file(c.scene, c.sets), [] { return false; }, err);
  if (!sequence_png.empty())
    write_kinematic_sequence(s, sequence_png, kSequenceWidth, kSequenceHeight);
  CaseResult r;
  r.name = c.name;
  for (const SummaryValue& v : s.values)
    if (v.value) r.summary.emplace_back(v.name, *v.value);
  const Channels& channels = s.run.channels;
  const std::vector<double> t = channels.column_values("time_s");
  for (const RecordedChannel& rc : c.curves) {
    const Channels records = read_channels_csv(
        scenes::read_input_file(rc.records, "a CSV of records (time_s, then one per test)"),
        rc.records);
    const Curve simulated{t, channels.column_values(rc.channel)};
    const Curve recorded{records.column_values("time_s"), records.column_values(rc.column)};
    if (simulated.y.empty() || recorded.y.empty())
      throw scenes::InputError({{rc.records, 0, rc.column,
                                 "or the run's " + rc.channel +
                                     " is missing (allowed: a records column and a run "
                                     "channel of these names)"}});
    r.curves.emplace_back(
        rc.channel, rate_curve(simulated, recorded, rc.records, rc.column, rc.channel, rc.until_s));
  }
  for (const PublishedBand& b : c.bands) r.bands.emplace_back(b, summary_value(r, b.key));
  for (const PublishedRegion& region : c.regions) {
    CaseResult::JudgedRegion j{
        region, channels.column_values(region.x_channel), channels.column_values(region.y_channel),
        std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
    if (j.x.empty() || j.y.empty())
      throw scenes::InputError({{c.scene, 0, region.x_channel + ", " + region.y_channel,
                                 "a channel is missing from the run (allowed: channels the "
                                 "scene records)"}});
    const auto peak = std::max_element(j.x.begin(), j.x.end());
    j.x_at = *peak;
    j.y_at = j.y[static_cast<std::size_t>(peak - j.x.begin())];
    r.regions.push_back(std::move(j));
  }
  return r;
}

std::string region_verdict(const PublishedRegion& r, double x, double y) {
  if (std::isnan(x) || std::isnan(y)) return "missing";  // std::max would drop a NaN y
  // Distance from the centre in half-widths, the larger of the two axes.
  return verdict_of_widths(
      std::max(std::abs(x - 0.5 * (r.x_lo + r.x_hi)) / (0.5 * (r.x_hi - r.x_lo)),
               std::abs(y - 0.5 * (r.y_lo + r.y_hi)) / (0.5 * (r.y_hi - r.y_lo))));
}

std::string verdict_of_widths(double off) {
  if (std::isnan(off)) return "missing";
  return off <= 1 ? "inside" : off <= 2 ? "near" : "outside";
}

std::string band_verdict(const PublishedBand& b, double value) {
  return verdict_of_widths(std::abs(value - b.mean) / b.sd);
}

double summary_value(const CaseResult& r, const std::string& key) {
  for (const auto& [name, value] : r.summary)
    if (name == key) return value;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace occsim::app
