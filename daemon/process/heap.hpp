// The heap of a process that runs for months. glibc raises its mmap threshold each time a large block is
// freed, so after a whole-map recovery search (tens of MB of temporaries) later blocks of that size come
// from the arenas and stay in the resident set when freed; the localization thread's scans then ratchet RSS
// up by fragmentation although nothing leaks. Pinning the threshold sends large buffers (images, particle
// sets, grids) to mmap, returned at free; trimming after each scan returns what the arenas hold free.
// Thread context: configure_heap() in main before any thread starts; release_free_heap() from any thread.
#pragma once

#include <cstddef>

namespace lineloc::daemon {

// Fixes glibc's mmap threshold at `mmap_threshold` bytes (no dynamic raise). False when refused.
bool configure_heap(std::size_t mmap_threshold = 256 * 1024);

// Returns the arenas' free memory to the kernel (malloc_trim). Costs about a millisecond; call it where a
// millisecond does not matter (after a scan correction, not on the odometry path).
void release_free_heap();

}  // namespace lineloc::daemon
