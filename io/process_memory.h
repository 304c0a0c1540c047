// Large buffers are allocated and freed again and again: a frame's 3.7 MB of pixels (drawn,
// smoothed, encoded on another thread), a run's tables of channels. glibc maps each block above
// its mmap threshold afresh and gives freed memory back to the system beyond its trim threshold,
// so that every reuse faults its pages in anew; on this project's virtual machines a 4 KiB page
// fault costs about 5 us: 18 ms a frame, half of drawing a run's frames (43 frames/s, 82 with
// the memory kept). Raising both thresholds keeps freed memory in the heap, its pages already
// faulted in, for the next block. Elsewhere (no glibc, a sanitizer's allocator) nothing changes.
#pragma once

namespace occsim::io {

// Makes the process keep freed large blocks for reuse (first thing in main, before threads).
void keep_freed_memory_for_reuse();

}  // namespace occsim::io
