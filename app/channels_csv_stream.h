// channels.csv of a run formatted while the run goes on. Each row the recorder samples is copied
// and formatted on a thread of the stream's own (the second core, while the first simulates:
// formatting frontal_belted's million numbers takes about 30 ms as floats' digits, 40 as
// doubles', half to all of its simulation); the columns post-processing adds at the table's end
// after the run are formatted as the text is written. The text is, byte for byte, what
// ChannelsCsvPieces makes of the final channels.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "app/channels_csv.h"
#include "channels/channels.h"

namespace occsim::app {

class ChannelsCsvStream {
 public:
  // Starts the formatting thread, which writes the numbers with `precision`.
  explicit ChannelsCsvStream(CsvPrecision precision);
  // Stops it (a run that ended by an exception may have left it waiting).
  ~ChannelsCsvStream();
  ChannelsCsvStream(const ChannelsCsvStream&) = delete;
  ChannelsCsvStream& operator=(const ChannelsCsvStream&) = delete;
  // Takes a copy of the row just sampled, `columns` values (engine::SimulationSettings::sampled;
  // on the simulating thread).
  void sampled(const double* row, std::size_t columns);
  // Formats the rows taken that the thread has not begun, from the last batch back, while the
  // thread goes on from the front (at the end of a run the thread may be several batches
  // behind: 4-14 ms of frontal_belted's, on these machines); then stops the thread.
  void finish();
  // After finish(): returns the next piece of channels.csv of `channels`, the header first, empty
  // after the last; valid until the next call. `channels` are the rows taken, with columns
  // perhaps added at their end since; other channels are formatted whole.
  std::string_view next(const Channels& channels);

 private:
  // Rows taken together, and their text once formatted (each row ending in '\n'). Once
  // formatted, the values go back to be filled again (fresh memory for every batch cost the
  // simulating thread a page fault every 4 kB: a fifth of frontal_belted's run) and only their
  // hash stays, to check the final channels against.
  struct Batch {
    std::size_t columns = 0;
    std::vector<double> values;  // until formatted
    std::size_t rows = 0;
    std::uint64_t hash = 0;  // values_hash of the values
    const char* text = nullptr;  // in text_chunks_
    std::size_t text_size = 0;
    std::vector<std::size_t> row_end;  // offset in text just after each row's '\n'
  };
  // Formatted text, batch after batch, in chunks of 16 MiB or more on 2 MiB boundaries: left
  // uninitialised (zeroing the room a row could take, four times what it does take, cost a
  // tenth of a frontal_belted run in memset and page faults), and on huge pages where the
  // kernel grants them (frontal_belted's 20 MB of text at float64, faulted in 4 KiB pages, cost
  // the thread 15 ms; at float32 it is 11 MB). One for the thread, one for finish()'s help.
  class TextArena {
   public:
    // Returns room for `bytes` of text after the text kept so far.
    char* room(std::size_t bytes);
    // Keeps the text up to `end` (within the last room given).
    void keep(char* end) { end_ = end; }

   private:
    struct Free {
      void operator()(char* p) const { std::free(p); }
    };
    std::vector<std::unique_ptr<char[], Free>> chunks_;
    char* end_ = nullptr;        // just after the last text kept
    char* chunk_end_ = nullptr;  // of the last chunk
  };
  // The thread's loop: formats handed-over batches from the front until finish().
  void run();
  // Formats batch b's rows into `arena`, hands its values back to be filled again (locking).
  void format(Batch& b, TextArena& arena);
  // Hands the rows being gathered over to the thread.
  void hand_over();
  // Returns true if `channels` start with the rows taken, column for column.
  bool fits(const Channels& channels) const;

  CsvPrecision precision_;
  std::size_t columns_ = 0;        // of the rows being gathered (the simulating thread's)
  std::vector<double> gathering_;  // rows taken, not yet handed over
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Batch> batches_;  // handed over (guarded by mutex_; elements stay where they are)
  std::vector<std::vector<double>> spare_;  // formatted batches' values, to fill again (guarded)
  // Batches begun by the thread (the first ones) and by finish() (the last ones; guarded).
  std::size_t begun_in_front_ = 0, begun_behind_ = 0;
  bool finishing_ = false;  // guarded
  TextArena thread_text_, helper_text_;
  std::thread thread_;
  // Writing.
  bool header_given_ = false;
  std::string header_;
  std::size_t next_batch_ = 0, next_row_ = 0;
  std::string piece_;
  std::unique_ptr<ChannelsCsvPieces> whole_;  // for channels that are not the rows taken
};

}  // namespace occsim::app
