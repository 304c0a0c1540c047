#include "app/isomme_writer.h"

#include <cmath>
#include <cstdio>

#include "io/output_file.h"

namespace occsim::app {
namespace {

namespace isomme = scenes::isomme;

constexpr std::size_t kNameWidth = 28;
constexpr std::size_t kLineWidth = 80;

// Returns the text with every byte that is not printable ASCII replaced by '?': the format asks
// for plain ASCII, and a byte-order mark or a cp1252 letter read from another tool's file must
// not come out as something a reader takes differently (a BOM opening the file).
std::string ascii(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7E) c = '?';
  return out;
}

void add_line(std::string& text, const std::string& name, const std::string& value) {
  std::string line = ascii(name);
  if (line.size() < kNameWidth) line.resize(kNameWidth, ' ');
  line += ':';
  line += ascii(value);
  if (line.size() > kLineWidth) line.resize(kLineWidth);
  text += line;
  text += "\r\n";
}

std::string fields_text(const std::vector<isomme::Field>& fields) {
  std::string text;
  for (const isomme::Field& f : fields) add_line(text, f.name, f.value);
  return text;
}

}  // namespace

std::string isomme_number(double value) {
  if (std::isnan(value)) return "NOVALUE";
  char buffer[32];
  // Never "-0.000000E+00" (channels.csv never writes -0 either).
  std::snprintf(buffer, sizeof buffer, "%.6E", value == 0 ? 0.0 : value);
  return buffer;
}

std::vector<std::pair<std::string, std::string>> isomme_files(const isomme::DataSet& set) {
  std::vector<std::pair<std::string, std::string>> files;
  const std::string& test = set.test_number;
  files.push_back({test + ".mme", fields_text(set.test)});
  std::string chn = fields_text(set.channel_list);
  add_line(chn, "Number of channels", std::to_string(set.channels.size()));
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    const std::vector<isomme::Field>& h = set.channels[i].header;
    char name[48];
    std::snprintf(name, sizeof name, "Name of channel %03zu", i + 1);
    add_line(chn, name,
             isomme::value_of(h, "Channel code").value_or("NOVALUE") + " / " +
                 isomme::value_of(h, "Name of the channel").value_or("NOVALUE"));
  }
  files.push_back({"Channel/" + test + ".chn", chn});
  for (std::size_t i = 0; i < set.channels.size(); ++i) {
    std::string text = fields_text(set.channels[i].header);
    for (double v : set.channels[i].samples) {
      text += isomme_number(v);
      text += "\r\n";
    }
    char extension[32];
    std::snprintf(extension, sizeof extension, ".%03zu", i + 1);
    files.push_back({"Channel/" + test + extension, std::move(text)});
  }
  return files;
}

void write_isomme(const isomme::DataSet& set, const std::filesystem::path& folder) {
  io::create_folders(folder / "Channel");
  for (const auto& [relative, bytes] : isomme_files(set)) io::write_file(folder / relative, bytes);
}

}  // namespace occsim::app
