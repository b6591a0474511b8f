#include "inkshape/util/allocator_policy.h"

#include <cstdlib>
#include <cstring>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

using inkshape::util::AllocatorPolicy;
using inkshape::util::keep_freed_memory;

constexpr std::size_t kBlock = std::size_t{12} << 20;  // more than a large drawing's factorization

// Runs `body` in a child process, whose allocator settings die with it; gives its exit code.
template <class Body>
int in_child(const Body& body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 255;
}

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)

// Allocates a block, touches it and frees it: 0 when its memory stayed in the process, free for
// the next allocation, 1 when it went back to the kernel, 2 when the settings were refused.
int freed_block_stays(bool policy) {
  if (policy && !keep_freed_memory().has_value()) return 2;
  auto* p = static_cast<char*>(std::malloc(kBlock));
  if (p == nullptr) return 3;
  std::memset(p, 1, kBlock);
  char* volatile kept = p;  // the compiler may not drop the block as unused
  std::free(kept);
  return mallinfo2().fordblks >= kBlock ? 0 : 1;
}

TEST(AllocatorPolicy, TheSettingsAreTaken) { EXPECT_EQ(in_child([] { return keep_freed_memory().has_value() ? 0 : 1; }), 0); }

TEST(AllocatorPolicy, AFreedBlockStaysInTheProcess) {
  EXPECT_EQ(in_child([] { return freed_block_stays(true); }), 0);
}

TEST(AllocatorPolicy, WithoutItAFreedBlockGoesBackToTheKernel) {
  // The control: under glibc's defaults a block this large is a mapping of its own, unmapped when
  // freed, and the next one is fresh pages to fault in again (the test above would pass for
  // nothing otherwise).
  EXPECT_EQ(in_child([] { return freed_block_stays(false); }), 1);
}

TEST(AllocatorPolicy, ABlockUnderTheThresholdIsNotMappedOnItsOwn) {
  EXPECT_EQ(in_child([] {
              if (!keep_freed_memory().has_value()) return 1;
              const std::size_t mapped = mallinfo2().hblks;
              void* p = std::malloc(kBlock);
              const bool own_mapping = mallinfo2().hblks > mapped;
              std::free(p);
              return own_mapping ? 2 : 0;
            }),
            0);
}

#endif

TEST(AllocatorPolicy, ThresholdsAnIntCannotHoldAreRefused) {
  AllocatorPolicy p;
  p.mmap_threshold = std::size_t{1} << 40;
  const auto r = keep_freed_memory(p);
  ASSERT_FALSE(r.has_value());
  EXPECT_NE(r.error().message.find("thresholds"), std::string::npos);
}

}  // namespace
