// The Google Benchmarks' main: the allocator policy the programs set first (docs/architecture.md,
// "Memory"), so that a figure is what inkshaped and inkshape take; `--allocator=system` measures
// under the C library's defaults instead, as an embedder that sets nothing gets.
#include <cstdio>
#include <cstring>

#include <benchmark/benchmark.h>

#include "inkshape/util/allocator_policy.h"

int main(int argc, char** argv) {
  bool system = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--allocator=system") == 0) {
      system = true;
      continue;
    }
    if (std::strcmp(argv[i], "--help") == 0)
      std::printf("          [--allocator=system]  (glibc's defaults instead of the programs' policy)\n");
    argv[kept++] = argv[i];
  }
  argc = kept;
  if (!system)
    if (auto policy = inkshape::util::keep_freed_memory(); !policy)
      std::fprintf(stderr, "bench: %s; measuring under the defaults\n", policy.error().message.c_str());
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
