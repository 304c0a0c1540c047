// channels.npz: a run's channels in NumPy's archive format, one array per channel, so that
//   z = numpy.load("channels.npz"); z["head_x_accel_g"]; z.files
// gives a column by its channels.csv name, and the names in order. The archive is a ZIP file
// (PKWARE APPNOTE 6.3, entries stored uncompressed, no data descriptors, fixed 1980-01-01 dates so
// that a run's bytes repeat); each entry NAME.npy is a NumPy .npy file (format version 1.0): the
// magic, a header dict {'descr': '<f8', 'fortran_order': False, 'shape': (rows,)} padded to 64
// bytes, then the column's little-endian float64 values. Writing copies bytes instead of
// formatting numbers, and reading them back is exact.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "channels/channels.h"

namespace occsim::app {

// The archive a piece at a time (one entry each, then the central directory), for writing a
// run's channels without a second copy of them in memory.
class ChannelsNpzPieces {
 public:
  // Keeps a reference to `channels`, which must outlive it.
  explicit ChannelsNpzPieces(const Channels& channels);
  // Returns the next piece (up to kBlockColumns entries, then the central directory), empty
  // after the last; valid until the next call.
  std::string_view next();

 private:
  // Entries per piece: frontal_belted's 16 columns of 2001 samples make a piece of 256 kB.
  static constexpr std::size_t kBlockColumns = 16;
  const Channels& channels_;
  std::string npy_header_;  // every entry's (they have one length)
  std::size_t next_column_ = 0;
  bool directory_given_ = false;
  std::uint32_t offset_ = 0;  // of the next entry's local header
  std::string buffer_;        // the piece
  std::string directory_;     // central directory entries so far
};

// Returns the whole archive.
std::string channels_npz(const Channels& channels);

// Returns the channels of a channels.npz as occsim writes it (stored float64 entries of one
// length, time_s first); `source` names it in errors. Throws scenes::InputError
// "SOURCE: key: problem" for anything else.
Channels read_channels_npz(std::string_view bytes, const std::string& source);

}  // namespace occsim::app
