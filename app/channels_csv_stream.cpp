#include "app/channels_csv_stream.h"

#include <algorithm>
#include <cstring>
#include <new>

#include "channels/huge_pages.h"

namespace occsim::app {
namespace {

// Rows handed over at a time: about 130 kB of frontal_belted's numbers.
constexpr std::size_t kRowsPerBatch = 32;

// Returns a hash of n values' bit patterns, in order (a multiply-xor chain: any changed value
// or order changes it but with odds of 2^-64).
std::uint64_t values_hash(const double* v, std::size_t n) {
  std::uint64_t h = 0x9e3779b97f4a7c15ull;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, &v[i], sizeof bits);
    h = (h ^ bits) * 0xff51afd7ed558ccdull;
    h ^= h >> 32;
  }
  return h;
}

}  // namespace

ChannelsCsvStream::ChannelsCsvStream(CsvPrecision precision)
    : precision_(precision), thread_([this] { run(); }) {}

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
    batches_.push_back(Batch{columns_, std::move(gathering_), 0, 0, nullptr, 0, {}});
    gathering_ = {};
    if (!spare_.empty()) {
      gathering_ = std::move(spare_.back());
      spare_.pop_back();
      gathering_.clear();
    }
  }
  wake_.notify_one();
  gathering_.reserve(kRowsPerBatch * columns_);
}

void ChannelsCsvStream::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock,
               [this] { return finishing_ || begun_in_front_ + begun_behind_ < batches_.size(); });
    if (begun_in_front_ + begun_behind_ == batches_.size()) return;  // finishing, all begun
    Batch& b = batches_[begun_in_front_++];
    lock.unlock();
    format(b, thread_text_);
    lock.lock();
  }
}

void ChannelsCsvStream::format(Batch& b, TextArena& arena) {
  const std::size_t columns = b.columns;
  const std::size_t rows = b.values.size() / columns;
  char* const start = arena.room(b.values.size() * kCsvNumberChars);
  char* p = start;
  for (std::size_t r = 0; r < rows; ++r) {
    p = format_csv_row(&b.values[r * columns], columns, precision_, p);
    *p++ = '\n';
    b.row_end.push_back(static_cast<std::size_t>(p - start));
  }
  arena.keep(p);
  b.text = start;
  b.text_size = static_cast<std::size_t>(p - start);
  b.rows = rows;
  b.hash = values_hash(b.values.data(), b.values.size());
  const std::lock_guard<std::mutex> lock(mutex_);
  spare_.push_back(std::move(b.values));
  b.values = {};
}

char* ChannelsCsvStream::TextArena::room(std::size_t bytes) {
  if (static_cast<std::size_t>(chunk_end_ - end_) < bytes) {
    constexpr std::size_t kHugePage = std::size_t{1} << 21;
    const std::size_t size = (std::max(bytes, 8 * kHugePage) + kHugePage - 1) & ~(kHugePage - 1);
    chunks_.emplace_back(static_cast<char*>(std::aligned_alloc(kHugePage, size)));
    if (!chunks_.back()) throw std::bad_alloc();
    advise_huge_pages(chunks_.back().get(), size);
    end_ = chunks_.back().get();
    chunk_end_ = end_ + size;
  }
  return end_;
}

void ChannelsCsvStream::finish() {
  if (!thread_.joinable()) return;
  hand_over();
  std::unique_lock<std::mutex> lock(mutex_);
  finishing_ = true;
  wake_.notify_one();
  // Batches are no longer handed over: they stay where they are while both format them.
  while (begun_in_front_ + begun_behind_ < batches_.size()) {
    Batch& b = batches_[batches_.size() - 1 - begun_behind_++];
    lock.unlock();
    format(b, helper_text_);
    lock.lock();
  }
  lock.unlock();
  thread_.join();
}

bool ChannelsCsvStream::fits(const Channels& channels) const {
  if (batches_.empty()) return false;
  const std::size_t columns = batches_.front().columns;
  std::size_t rows = 0;
  for (const Batch& b : batches_) {
    if (b.columns != columns) return false;
    rows += b.rows;
  }
  if (rows != channels.rows() || columns > channels.names.size()) return false;
  // The rows taken must be the table's first columns (columns added after them, not inserted).
  const std::size_t width = channels.names.size();
  std::vector<double> taken(kRowsPerBatch * columns);
  std::size_t r = 0;
  for (const Batch& b : batches_) {
    taken.resize(b.rows * columns);
    for (std::size_t i = 0; i < b.rows; ++i, ++r)
      std::memcpy(&taken[i * columns], &channels.values[r * width], columns * sizeof(double));
    if (values_hash(taken.data(), taken.size()) != b.hash) return false;
  }
  return true;
}

std::string_view ChannelsCsvStream::next(const Channels& channels) {
  if (!header_given_) {
    header_given_ = true;
    if (!fits(channels)) {
      whole_ = std::make_unique<ChannelsCsvPieces>(channels, precision_);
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
  if (added == 0) return {b.text, b.text_size};
  // Each row's text, its '\n' turned into a comma, then the columns added since.
  piece_.resize(b.text_size + b.row_end.size() * added * kCsvNumberChars);
  char* const start = piece_.data();
  char* p = start;
  std::size_t begin = 0;
  for (std::size_t r = 0; r < b.row_end.size(); ++r) {
    const std::size_t length = b.row_end[r] - begin;
    std::memcpy(p, b.text + begin, length);
    p += length;
    p[-1] = ',';
    p = format_csv_numbers(&channels.values[(first_row + r) * width + b.columns], added, precision_,
                           p);
    *p++ = '\n';
    begin = b.row_end[r];
  }
  return {start, static_cast<std::size_t>(p - start)};
}

}  // namespace occsim::app
