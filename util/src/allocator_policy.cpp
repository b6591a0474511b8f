#include "inkshape/util/allocator_policy.h"

#include <climits>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace inkshape::util {

Expected<void> keep_freed_memory(const AllocatorPolicy& policy) {
#if defined(__GLIBC__)
  if (policy.mmap_threshold > static_cast<std::size_t>(INT_MAX) ||
      policy.trim_threshold > static_cast<std::size_t>(INT_MAX))
    return make_error("allocator policy: thresholds over " + std::to_string(INT_MAX) + " bytes");
  // Setting either turns glibc's own adjustment of both off, so both are set.
  const bool mapped = mallopt(M_MMAP_THRESHOLD, static_cast<int>(policy.mmap_threshold)) == 1;
  const bool trimmed = mallopt(M_TRIM_THRESHOLD, static_cast<int>(policy.trim_threshold)) == 1;
  if (!mapped || !trimmed) return make_error("allocator policy: the C library refused it (a sanitizer's allocator?)");
  return Ok{};
#else
  (void)policy;
  return make_error("allocator policy: not glibc, the C library keeps its own");
#endif
}

}  // namespace inkshape::util
