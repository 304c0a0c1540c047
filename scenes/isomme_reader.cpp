#include "scenes/isomme_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include "scenes/input_error.h"
#include "scenes/text_file.h"

namespace occsim::scenes::isomme {
namespace {

namespace fs = std::filesystem;

constexpr const char* kNoValue = "NOVALUE";

std::string trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return std::string(s);
}

// The text's lines without their ends and without a leading byte-order mark.
std::vector<std::string> lines_of(const std::string& text) {
  std::string_view rest(text);
  if (rest.substr(0, 3) == "\xEF\xBB\xBF") rest.remove_prefix(3);
  std::vector<std::string> lines;
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.emplace_back(line);
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return lines;
}

// Returns the number a value spells (a leading + allowed), or nothing.
std::optional<double> number(const std::string& text) {
  std::string_view s(text);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double v = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (error != std::errc() || end != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& key,
                       const std::string& problem) {
  throw InputError({{file, line, key, problem}});
}

// Returns the one entry of `folder` whose name, ignoring case, is `name`.
std::optional<fs::path> entry_ignoring_case(const fs::path& folder, const std::string& name) {
  std::error_code ignored;
  for (const fs::directory_entry& e : fs::directory_iterator(folder, ignored))
    if (lower(e.path().filename().string()) == lower(name)) return e.path();
  return std::nullopt;
}

}  // namespace

std::vector<Field> parse_fields(const std::string& text, const std::string& file) {
  std::vector<Field> fields;
  const std::vector<std::string> lines = lines_of(text);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string line = trimmed(lines[i]);
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos)
      fail(file, static_cast<int>(i + 1), "line",
           "\"" + line.substr(0, 40) + "\" has no colon (allowed: name :value lines)");
    fields.push_back({trimmed(std::string_view(line).substr(0, colon)),
                      trimmed(std::string_view(line).substr(colon + 1))});
  }
  return fields;
}

Channel parse_channel(const std::string& text, const std::string& file) {
  Channel c;
  const std::vector<std::string> lines = lines_of(text);
  std::size_t i = 0;
  for (; i < lines.size(); ++i) {
    const std::string line = trimmed(lines[i]);
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) break;
    c.header.push_back({trimmed(std::string_view(line).substr(0, colon)),
                        trimmed(std::string_view(line).substr(colon + 1))});
  }
  std::size_t first_sample_line = i;
  for (; i < lines.size(); ++i) {
    const std::string sample = trimmed(lines[i]);
    if (sample.empty()) continue;
    if (sample == kNoValue) {
      c.samples.push_back(NAN);
      continue;
    }
    const std::optional<double> v = number(sample);
    if (!v)
      fail(file, static_cast<int>(i + 1), "sample",
           "\"" + sample.substr(0, 40) + "\" is not a number (allowed: a number or NOVALUE)");
    c.samples.push_back(*v);
  }
  // Header numbers a reader relies on.
  const auto line_of = [&](const std::string& name) {
    for (std::size_t k = 0; k < first_sample_line; ++k)
      if (lines[k].find(':') != std::string::npos &&
          trimmed(std::string_view(lines[k]).substr(0, lines[k].find(':'))) == name)
        return static_cast<int>(k + 1);
    return 0;
  };
  if (const auto n = value_of(c.header, "Number of samples"); n && *n != kNoValue) {
    const std::optional<double> count = number(*n);
    if (!count || *count < 0 || *count != std::floor(*count))
      fail(file, line_of("Number of samples"), "Number of samples",
           "\"" + *n + "\" is not a count (allowed: a whole number >= 0)");
    // Compared as numbers: a count beyond any size_t (isomme_fuzzer found 1e30) is no cast.
    if (*count != static_cast<double>(c.samples.size()))
      fail(file, line_of("Number of samples"), "Number of samples",
           *n + " but the file holds " + std::to_string(c.samples.size()) +
               " samples (allowed: the number of sample lines)");
  }
  if (const auto dt = value_of(c.header, "Sampling interval"); dt && *dt != kNoValue) {
    const std::optional<double> v = number(*dt);
    if (!v || !(*v > 0) || !std::isfinite(*v))
      fail(file, line_of("Sampling interval"), "Sampling interval",
           "\"" + *dt + "\" is not a positive number (allowed: > 0, s)");
  }
  if (const auto t0 = value_of(c.header, "Time of first sample"); t0 && *t0 != kNoValue) {
    const std::optional<double> v = number(*t0);
    if (!v || !std::isfinite(*v))
      fail(file, line_of("Time of first sample"), "Time of first sample",
           "\"" + *t0 + "\" is not a number (allowed: a finite number, s)");
  }
  return c;
}

DataSet read_data_set(const std::string& path) {
  fs::path mme(path);
  std::error_code ignored;
  if (fs::is_directory(mme, ignored)) {
    std::vector<fs::path> found;
    for (const fs::directory_entry& e : fs::directory_iterator(mme, ignored))
      if (lower(e.path().extension().string()) == ".mme") found.push_back(e.path());
    if (found.size() != 1)
      fail(path, 0, "data set",
           found.empty() ? "holds no .mme file (allowed: an ISO-MME data set's folder or .mme)"
                         : "holds " + std::to_string(found.size()) +
                               " .mme files (allowed: one data set per folder)");
    mme = found.front();
  }
  DataSet set;
  set.test_number = mme.stem().string();
  set.test = parse_fields(read_input_file(mme.string(), "an ISO-MME .mme file"), mme.string());
  const std::optional<fs::path> folder = entry_ignoring_case(mme.parent_path(), "Channel");
  if (!folder || !fs::is_directory(*folder, ignored))
    fail(mme.string(), 0, "Channel",
         "no Channel folder beside it (allowed: a data set with Channel/" + set.test_number +
             ".chn)");
  const std::optional<fs::path> chn = entry_ignoring_case(*folder, set.test_number + ".chn");
  if (!chn)
    fail(folder->string(), 0, set.test_number + ".chn",
         "missing (allowed: the channel list named after the .mme)");
  const std::string chn_text = read_input_file(chn->string(), "an ISO-MME .chn file");
  const std::vector<Field> list = parse_fields(chn_text, chn->string());
  std::map<int, std::string> named;  // channel number -> "code / name"
  std::optional<std::string> count_text;
  for (const Field& f : list) {
    if (f.name == "Number of channels") {
      count_text = f.value;
    } else if (f.name.rfind("Name of channel ", 0) == 0) {
      const std::optional<double> n = number(f.name.substr(16));
      if (!n || *n < 1 || *n > 999 || *n != std::floor(*n))
        fail(chn->string(), 0, f.name, "is not a channel number (allowed: 1-999)");
      named[static_cast<int>(*n)] = f.value;
    } else {
      set.channel_list.push_back(f);
    }
  }
  const std::optional<double> count = count_text ? number(*count_text) : std::nullopt;
  if (!count || *count < 0 || *count > 999 || *count != std::floor(*count))
    fail(chn->string(), 0, "Number of channels",
         (count_text ? "\"" + *count_text + "\"" : std::string("missing")) +
             " (allowed: a whole number 0-999)");
  for (int n = 1; n <= static_cast<int>(*count); ++n) {
    char extension[16];
    std::snprintf(extension, sizeof extension, ".%03d", n);
    const std::optional<fs::path> file = entry_ignoring_case(*folder, set.test_number + extension);
    if (!file)
      fail(chn->string(), 0, "Number of channels",
           std::to_string(static_cast<int>(*count)) + " but there is no " + set.test_number +
               extension + " (allowed: one data file per channel)");
    set.channels.push_back(
        parse_channel(read_input_file(file->string(), "an ISO-MME channel file"), file->string()));
  }
  return set;
}

std::vector<double> channel_times_s(const DataSet& set, std::size_t index) {
  return channel_times_s(set.channels.at(index),
                         set.test_number + " channel " + std::to_string(index + 1),
                         set.channels);
}

std::vector<double> channel_times_s(const Channel& c, const std::string& file,
                                    const std::vector<Channel>& time_channels) {
  const std::string reference = value_of(c.header, "Reference channel").value_or("implicit");
  if (lower(reference) == "explicit") {
    const std::string name = value_of(c.header, "Reference channel name").value_or("");
    for (const Channel& t : time_channels)
      if (&t != &c && (value_of(t.header, "Channel code") == name ||
                       value_of(t.header, "Name of the channel") == name)) {
        if (t.samples.size() != c.samples.size())
          fail(file, 0, "Reference channel name",
               "\"" + name + "\" has " + std::to_string(t.samples.size()) +
                   " samples (allowed: a time channel with one per sample)");
        return t.samples;
      }
    fail(file, 0, "Reference channel name",
         "\"" + name + "\" is no channel of the data set (allowed: a time channel's code or name)");
  }
  const std::optional<double> t0 = number(value_of(c.header, "Time of first sample").value_or(""));
  const std::optional<double> dt = number(value_of(c.header, "Sampling interval").value_or(""));
  // A one-sample channel (a criterion's value) has a time but needs no interval.
  if (!dt && c.samples.size() <= 1) return std::vector<double>(c.samples.size(), t0.value_or(0));
  if (!dt)
    fail(file, 0, "Sampling interval", "missing (allowed: > 0, s, for implicit times)");
  std::vector<double> t(c.samples.size());
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = t0.value_or(0) + static_cast<double>(i) * *dt;
  return t;
}

}  // namespace occsim::scenes::isomme
