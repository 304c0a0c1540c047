#include "app/channels_csv_stream.h"

#include <cstring>

namespace occsim::app {
namespace {

// Rows handed over at a time: about 130 kB of frontal_belted's numbers.
constexpr std::size_t kRowsPerBatch = 32;

}  // namespace

ChannelsCsvStream::ChannelsCsvStream() : thread_([this] { run(); }) {}

ChannelsCsvStream::~ChannelsCsvStream() { finish(); }

void ChannelsCsvStream::sampled(const double* row, std::size_t columns) {
  if (columns_ != columns) {
    // Another table: what was taken cannot be the start of it (fits() will say so).
    hand_over();
    columns_ = columns;
  }
  gathering_.insert(gathering_.end(), row, row + columns);
  if (gathering_.size() >= kRowsPerBatch * columns) hand_over();
}

void ChannelsCsvStream::hand_over() {
  if (gathering_.empty()) return;
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    batches_.push_back(Batch{columns_, std::move(gathering_), {}, {}});
  }
  wake_.notify_one();
  gathering_ = {};
  gathering_.reserve(kRowsPerBatch * columns_);
}

void ChannelsCsvStream::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return finishing_ || formatted_ < batches_.size(); });
    if (formatted_ == batches_.size()) return;  // finishing, all formatted
    Batch& b = batches_[formatted_];
    const std::size_t columns = b.columns;
    lock.unlock();
    const std::size_t rows = b.values.size() / columns;
    b.text.resize(b.values.size() * kCsvNumberChars);
    char* const start = b.text.data();
    char* p = start;
    for (std::size_t r = 0; r < rows; ++r) {
      p = format_csv_numbers(&b.values[r * columns], columns, p);
      *p++ = '\n';
      b.row_end.push_back(static_cast<std::size_t>(p - start));
    }
    b.text.resize(static_cast<std::size_t>(p - start));
    lock.lock();
    ++formatted_;
  }
}

void ChannelsCsvStream::finish() {
  if (!thread_.joinable()) return;
  hand_over();
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    finishing_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

bool ChannelsCsvStream::fits(const Channels& channels) const {
  if (batches_.empty()) return false;
  const std::size_t columns = batches_.front().columns;
  std::size_t rows = 0;
  for (const Batch& b : batches_) {
    if (b.columns != columns) return false;
    rows += b.values.size() / columns;
  }
  if (rows != channels.rows() || columns > channels.names.size()) return false;
  // The rows taken must be the table's first columns (columns added after them, not inserted).
  std::size_t r = 0;
  for (const Batch& b : batches_)
    for (std::size_t i = 0; i < b.values.size(); i += columns, ++r)
      if (std::memcmp(&b.values[i], &channels.values[r * channels.names.size()],
                      columns * sizeof(double)) != 0)
        return false;
  return true;
}

std::string_view ChannelsCsvStream::next(const Channels& channels) {
  if (!header_given_) {
    header_given_ = true;
    if (!fits(channels)) {
      whole_ = std::make_unique<ChannelsCsvPieces>(channels);
      return whole_->next();
    }
    header_ = channels_csv_header(channels);
    return header_;
  }
  if (whole_) return whole_->next();
  if (next_batch_ >= batches_.size()) return {};
  const Batch& b = batches_[next_batch_];
  const std::size_t first_row = next_row_;
  ++next_batch_;
  next_row_ += b.row_end.size();
  const std::size_t width = channels.names.size(), added = width - b.columns;
  if (added == 0) return b.text;
  // Each row's text, its '\n' turned into a comma, then the columns added since.
  piece_.resize(b.text.size() + b.row_end.size() * added * kCsvNumberChars);
  char* const start = piece_.data();
  char* p = start;
  std::size_t begin = 0;
  for (std::size_t r = 0; r < b.row_end.size(); ++r) {
    const std::size_t length = b.row_end[r] - begin;
    std::memcpy(p, b.text.data() + begin, length);
    p += length;
    p[-1] = ',';
    p = format_csv_numbers(&channels.values[(first_row + r) * width + b.columns], added, p);
    *p++ = '\n';
    begin = b.row_end[r];
  }
  return {start, static_cast<std::size_t>(p - start)};
}

}  // namespace occsim::app
