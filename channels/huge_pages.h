// Large tables that fill once from start to end (a run's channels: 8 MB at 10 kHz) are faulted
// in page by page as they fill. On a virtual machine each 4 KiB page fault costs microseconds
// (about 5 us measured on this project's machines: a fifth of frontal_belted's event as a
// process); transparent huge pages (2 MiB) make 512 times fewer faults where the kernel grants
// them on request (/sys/kernel/mm/transparent_hugepage/enabled: madvise or always). Elsewhere
// the advice is ignored: the memory and its contents are the same either way.
#pragma once

#include <cstddef>

namespace occsim {

// Asks for huge pages under the whole 2 MiB pages within [data, data + bytes) (nothing to do on
// systems without madvise, or for less than two such pages).
void advise_huge_pages(const void* data, std::size_t bytes);

}  // namespace occsim
