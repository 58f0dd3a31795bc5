#include "src/core/memory_policy.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace ninatune::core {
namespace {

// (Unused in the sanitizer builds, which skip the test below.)
[[maybe_unused]] long MinorPageFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Allocates `bytes`, writes every byte (the way a trace is filled) and frees it; returns the
// page faults the writing took.
[[maybe_unused]] long FaultsToFill(std::size_t bytes) {
  char* block = static_cast<char*>(std::malloc(bytes));
  EXPECT_NE(block, nullptr);
  const long before = MinorPageFaults();
  std::memset(block, 1, bytes);
  const long faults = MinorPageFaults() - before;
  // The block is read back so that the writes cannot be dropped.
  EXPECT_EQ(block[bytes - 1], 1);
  std::free(block);
  return faults;
}

// A trace-sized block freed and allocated again is written without taking its pages from the
// system again: that is the whole point of the policy (with glibc's defaults the second fill
// faults in every page, about 1,100 for this size).
#if defined(__has_feature)  // clang's way to tell a sanitizer build (gcc defines the macros below)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define NINATUNE_SANITIZED_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define NINATUNE_SANITIZED_ALLOCATOR 1
#endif

TEST(MemoryPolicyTest, AFreedTraceSizedBlockIsReusedWithoutPageFaults) {
#if defined(NINATUNE_SANITIZED_ALLOCATOR)
  GTEST_SKIP() << "the sanitizers replace the allocator";
#else
  ASSERT_TRUE(KeepFreedMemoryForReuse());
  // The rig's 20 s trace at 1 ms: 28 series of 20,001 doubles.
  constexpr std::size_t kTraceBytes = 28 * 20001 * sizeof(double);
  const long pages = static_cast<long>(kTraceBytes / static_cast<std::size_t>(sysconf(_SC_PAGESIZE)));
  FaultsToFill(kTraceBytes);  // the first fill takes its pages from the system
  EXPECT_LT(FaultsToFill(kTraceBytes), pages / 20);
  // ... and so does a block of one series, which glibc would map on its own.
  constexpr std::size_t kSeriesBytes = 20001 * sizeof(double);
  FaultsToFill(kSeriesBytes);
  EXPECT_LT(FaultsToFill(kSeriesBytes), 4);
#endif
}

}  // namespace
}  // namespace ninatune::core
