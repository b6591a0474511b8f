#pragma once

#include <cstddef>

#include "inkshape/util/expected.h"

namespace inkshape::util {

/// How much freed memory a process keeps for its next allocations (docs/architecture.md, "Memory").
struct AllocatorPolicy {
  /// Blocks at least this large are mapped from the kernel on their own and unmapped when freed;
  /// smaller ones come from the heap. glibc starts at 128 KiB and raises it towards 32 MiB as
  /// mapped blocks are freed; a contour surface's factorizations are a few MiB each.
  std::size_t mmap_threshold = std::size_t{16} << 20;
  /// Free memory at the top of a heap beyond this is handed back to the kernel.
  std::size_t trim_threshold = std::size_t{32} << 20;
};

/// Makes freed memory stay in the process for the next stroke's mesh instead of going back to
/// the kernel and coming back as fresh pages, each one a page fault on its first touch: on the
/// 2-core machine a third of a blob's or a contour surface's time was faults. Process-wide, so
/// only programs' `main` functions call it (an embedder may set GLIBC_TUNABLES instead).
/// An error where the C library has no such control (not glibc, or a sanitizer's allocator) or
/// refuses the thresholds: only speed depends on it, so callers go on either way.
Expected<void> keep_freed_memory(const AllocatorPolicy& policy = {});

}  // namespace inkshape::util
