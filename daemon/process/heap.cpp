#include "daemon/process/heap.hpp"

#include <malloc.h>

namespace lineloc::daemon {

bool configure_heap(std::size_t mmap_threshold) {
  // Setting M_MMAP_THRESHOLD also turns off glibc's dynamic adjustment of it (mallopt(3)).
  return mallopt(M_MMAP_THRESHOLD, static_cast<int>(mmap_threshold)) == 1;
}

void release_free_heap() { malloc_trim(0); }

}  // namespace lineloc::daemon
