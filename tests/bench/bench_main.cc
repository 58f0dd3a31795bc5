// The main() of ninatune_bench: Google Benchmark's, after the allocator policy that the
// ninatune executable sets at its start (src/core/memory_policy.h), so that the benchmarks
// measure simulations the way the command line runs them.
#include <benchmark/benchmark.h>

#include "src/core/memory_policy.h"

int main(int argc, char** argv) {
  ninatune::core::KeepFreedMemoryForReuse();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
