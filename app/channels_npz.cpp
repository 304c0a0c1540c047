#include "app/channels_npz.h"

#include <libdeflate.h>

#include <algorithm>
#include <array>
#include <cstring>

#include "scenes/input_error.h"

namespace occsim::app {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the entries hold '<f8' as in memory");

constexpr std::uint32_t kLocalHeader = 0x04034b50;
constexpr std::uint32_t kCentralHeader = 0x02014b50;
constexpr std::uint32_t kEndOfDirectory = 0x06054b50;
constexpr std::uint16_t kVersion = 20;         // ZIP 2.0: what a stored entry needs
constexpr std::uint16_t kDate1980_01_01 = 33;  // MS-DOS date: (1980 - 1980) << 9 | 1 << 5 | 1
constexpr std::size_t kLocalHeaderBytes = 30;  // before the name
// A local header's CRC-32 follows its signature, version, flags, method, time and date.
constexpr std::size_t kCrcInLocalHeader = 14;
constexpr std::size_t kCentralHeaderBytes = 46;
constexpr std::size_t kEndBytes = 22;
constexpr std::size_t kNpyAlignment = 64;  // NumPy pads its headers to this

void put16(std::string& out, std::uint32_t v) {
  out += static_cast<char>(v & 0xff);
  out += static_cast<char>((v >> 8) & 0xff);
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xffff);
  put16(out, v >> 16);
}
std::uint32_t get16(std::string_view s, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(s[at])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + 1])) << 8;
}
std::uint32_t get32(std::string_view s, std::size_t at) {
  return get16(s, at) | get16(s, at + 2) << 16;
}

// Returns the .npy header of a float64 column of `rows` values.
std::string npy_header(std::size_t rows) {
  std::string dict =
      "{'descr': '<f8', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ",), }";
  const std::size_t total =
      (10 + dict.size() + 1 + kNpyAlignment - 1) / kNpyAlignment * kNpyAlignment;
  dict.append(total - 10 - dict.size() - 1, ' ');
  dict += '\n';
  std::string header("\x93NUMPY\x01\x00", 8);
  put16(header, static_cast<std::uint32_t>(dict.size()));
  return header + dict;
}

// The fields both headers of an entry share: version needed, flags, method (stored), time, date,
// CRC-32, sizes, name length.
void put_entry_fields(std::string& out, std::uint32_t crc, std::uint32_t size,
                      const std::string& name) {
  put16(out, kVersion);
  put16(out, 0);  // flags
  put16(out, 0);  // stored
  put16(out, 0);  // 00:00:00
  put16(out, kDate1980_01_01);
  put32(out, crc);
  put32(out, size);
  put32(out, size);
  put16(out, static_cast<std::uint32_t>(name.size()));
}

[[noreturn]] void refuse(const std::string& source, const std::string& key,
                         const std::string& problem) {
  throw scenes::InputError({{source, 0, key, problem}});
}

}  // namespace

ChannelsNpzPieces::ChannelsNpzPieces(const Channels& channels)
    : channels_(channels), npy_header_(npy_header(channels.rows())) {}

std::string_view ChannelsNpzPieces::next() {
  const std::size_t columns = channels_.names.size(), rows = channels_.rows();
  if (next_column_ < columns) {
    // The next kBlockColumns entries, each column's values put straight into its entry: the
    // piece is the one copy of them (a piece this large is written as it is, not gathered).
    const std::size_t first = next_column_, width = std::min(kBlockColumns, columns - first);
    next_column_ += width;
    std::array<std::string, kBlockColumns> name;  // each entry's
    for (std::size_t w = 0; w < width; ++w) name[w] = channels_.names[first + w] + ".npy";
    const std::size_t npy_bytes = npy_header_.size() + rows * sizeof(double);
    std::array<std::size_t, kBlockColumns> header_at{}, npy_at{};  // in the piece
    std::size_t at = 0;
    for (std::size_t w = 0; w < width; ++w) {
      header_at[w] = at;
      npy_at[w] = at + kLocalHeaderBytes + name[w].size();
      at = npy_at[w] + npy_bytes;
    }
    buffer_.resize(at);
    for (std::size_t w = 0; w < width; ++w) {
      std::string header;
      put32(header, kLocalHeader);
      put_entry_fields(header, 0, static_cast<std::uint32_t>(npy_bytes), name[w]);
      put16(header, 0);  // extra field length
      header += name[w];
      header += npy_header_;
      std::memcpy(&buffer_[header_at[w]], header.data(), header.size());
    }
    // Each row's run of the block's columns read at once (a column at a time would touch every
    // row's cache line and page per column).
    const std::size_t values_at = npy_header_.size();
    for (std::size_t r = 0; r < rows; ++r) {
      const double* row = channels_.values.data() + r * columns + first;
      for (std::size_t w = 0; w < width; ++w)
        std::memcpy(&buffer_[npy_at[w] + values_at + r * sizeof(double)], &row[w], sizeof(double));
    }
    for (std::size_t w = 0; w < width; ++w) {
      const std::uint32_t crc = libdeflate_crc32(0, &buffer_[npy_at[w]], npy_bytes);
      std::string crc_bytes;
      put32(crc_bytes, crc);
      std::memcpy(&buffer_[header_at[w] + kCrcInLocalHeader], crc_bytes.data(), 4);
      put32(directory_, kCentralHeader);
      put16(directory_, kVersion);  // made by
      put_entry_fields(directory_, crc, static_cast<std::uint32_t>(npy_bytes), name[w]);
      for (int i = 0; i < 4; ++i) put16(directory_, 0);  // extra, comment, disk, internal attrs
      put32(directory_, 0);                              // external attributes
      put32(directory_, offset_ + static_cast<std::uint32_t>(header_at[w]));
      directory_ += name[w];
    }
    offset_ += static_cast<std::uint32_t>(buffer_.size());
    return buffer_;
  }
  if (directory_given_) return {};
  directory_given_ = true;
  buffer_ = directory_;
  put32(buffer_, kEndOfDirectory);
  put16(buffer_, 0);  // this disk
  put16(buffer_, 0);  // the directory's disk
  put16(buffer_, static_cast<std::uint32_t>(columns));
  put16(buffer_, static_cast<std::uint32_t>(columns));
  put32(buffer_, static_cast<std::uint32_t>(directory_.size()));
  put32(buffer_, offset_);
  put16(buffer_, 0);  // comment length
  return buffer_;
}

std::string channels_npz(const Channels& channels) {
  ChannelsNpzPieces pieces(channels);
  std::string all;
  for (std::string_view p = pieces.next(); !p.empty(); p = pieces.next()) all += p;
  return all;
}

Channels read_channels_npz(std::string_view bytes, const std::string& source) {
  if (bytes.size() < kEndBytes || get32(bytes, bytes.size() - kEndBytes) != kEndOfDirectory)
    refuse(source, "archive",
           "has no ZIP end record where occsim writes it (allowed: a channels.npz or states.npz "
           "of occsim)");
  const std::size_t end = bytes.size() - kEndBytes;
  const std::size_t entries = get16(bytes, end + 10);
  std::size_t at = get32(bytes, end + 16);
  Channels c;
  std::vector<std::string_view> columns;
  for (std::size_t e = 0; e < entries; ++e) {
    if (at + kCentralHeaderBytes > end || get32(bytes, at) != kCentralHeader)
      refuse(source, "directory", "entry " + std::to_string(e + 1) + " is malformed");
    const std::size_t method = get16(bytes, at + 10), size = get32(bytes, at + 20);
    const std::size_t name_length = get16(bytes, at + 28);
    const std::size_t skip = get16(bytes, at + 30) + get16(bytes, at + 32);
    const std::size_t local = get32(bytes, at + 42);
    const std::string_view name = bytes.substr(at + kCentralHeaderBytes, name_length);
    at += kCentralHeaderBytes + name_length + skip;
    if (method != 0 || name.size() < 5 || name.substr(name.size() - 4) != ".npy")
      refuse(source, std::string(name),
             "is not a stored .npy entry (allowed: the uncompressed entries occsim writes)");
    if (local + kLocalHeaderBytes > end || get32(bytes, local) != kLocalHeader)
      refuse(source, std::string(name), "has no local header at its offset");
    const std::size_t data =
        local + kLocalHeaderBytes + get16(bytes, local + 26) + get16(bytes, local + 28);
    if (data + size > end) refuse(source, std::string(name), "runs past the archive");
    const std::string_view npy = bytes.substr(data, size);
    if (npy.size() < 10 || npy.substr(0, 6) != "\x93NUMPY" || npy[6] != 1)
      refuse(source, std::string(name), "is not a .npy of format version 1.0");
    const std::size_t header = 10 + get16(npy, 8);
    const std::string_view dict = npy.substr(10, header - 10);
    if (header > npy.size() || dict.find("'descr': '<f8'") == std::string_view::npos ||
        dict.find("'fortran_order': False") == std::string_view::npos)
      refuse(source, std::string(name), "is not a float64 column (allowed: '<f8', C order)");
    c.names.emplace_back(name.substr(0, name.size() - 4));
    columns.push_back(npy.substr(header));
  }
  if (c.names.empty() || c.names.front() != "time_s")
    refuse(source, "time_s",
           "is not the first entry (allowed: occsim's channels or states, time_s first)");
  const std::size_t rows = columns.front().size() / sizeof(double);
  c.values.resize(rows * columns.size());
  for (std::size_t k = 0; k < columns.size(); ++k) {
    if (columns[k].size() != rows * sizeof(double))
      refuse(source, c.names[k],
             std::to_string(columns[k].size() / sizeof(double)) +
                 " values (allowed: as many as time_s, " + std::to_string(rows) + ")");
    for (std::size_t r = 0; r < rows; ++r)
      std::memcpy(&c.values[r * columns.size() + k], columns[k].data() + r * sizeof(double),
                  sizeof(double));
  }
  return c;
}

}  // namespace occsim::app
