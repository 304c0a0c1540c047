#include "io/process_memory.h"

#include <cstdlib>  // defines __GLIBC__ where the C library is glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace occsim::io {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  // Blocks up to 32 MiB (glibc's largest threshold on 64-bit systems; a run's channel table is
  // 8 MB, a frame 3.7 MB) come from the heap; the heap keeps up to 1 GiB of freed memory before
  // it gives any back.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

}  // namespace occsim::io
