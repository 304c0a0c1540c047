#include "app/channels_csv.h"

#include <algorithm>
#include <charconv>

namespace occsim::app {
namespace {

// The longest shortest-round-trip double: sign, 17 digits, point, "e-308".
constexpr std::size_t kMaxNumberChars = 24;
constexpr std::size_t kPieceBytes = 256 * 1024;

}  // namespace

ChannelsCsvPieces::ChannelsCsvPieces(const engine::Channels& channels)
    : channels_(channels),
      rows_per_piece_(std::max<std::size_t>(
          1, kPieceBytes / ((kMaxNumberChars + 1) * std::max<std::size_t>(1, columns())))) {
  for (std::size_t c = 0; c < columns(); ++c) header_ += (c ? "," : "") + channels.names[c];
  header_ += '\n';
  buffer_.resize(rows_per_piece_ * columns() * (kMaxNumberChars + 1));
}

std::string_view ChannelsCsvPieces::next() {
  if (!header_given_) {
    header_given_ = true;
    return header_;
  }
  const std::size_t end_row = std::min(channels_.rows(), next_row_ + rows_per_piece_);
  char* const start = buffer_.data();
  char* const end = start + buffer_.size();
  char* p = start;
  for (std::size_t i = next_row_ * columns(); i < end_row * columns(); ++i) {
    const double v = channels_.values[i];
    p = std::to_chars(p, end, v == 0 ? 0.0 : v).ptr;
    *p++ = (i + 1) % columns() == 0 ? '\n' : ',';
  }
  next_row_ = end_row;
  return {start, static_cast<std::size_t>(p - start)};
}

std::string channels_csv(const engine::Channels& channels) {
  std::string text;
  ChannelsCsvPieces pieces(channels);
  for (std::string_view piece = pieces.next(); !piece.empty(); piece = pieces.next())
    text += piece;
  return text;
}

}  // namespace occsim::app
