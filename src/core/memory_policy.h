// How the process's allocator treats the memory it frees. Every simulation records its trace
// into a few dozen series of one double per output (28 series of 160 KB for the rig's 20 s
// run at 1 ms), and the tuner runs thousands of simulations. glibc's allocator, left at its
// defaults, gives a heap's free top back to the system once it exceeds the trim threshold
// (128 KB, raised to twice the largest block it has mapped and freed), and a trace freed
// at the end of a simulation is such a top: the next simulation took the same pages from the
// system again, one page fault per 4 KiB written, about 1,100 a rig run and half of its wall
// time on a virtual machine (reports/simulation_benchmark/README.md, "The trace's pages").
// Thread safety: call once, at the start of main(), before any other thread exists.
#pragma once

namespace ninatune::core {

// Keeps freed memory in the process for its next allocations instead of returning it: blocks
// below 32 MiB come from the heaps (a longer run's series included), and a heap is trimmed
// only above 256 MiB of free space. The price: each heap (the main one and one per worker
// thread that allocates) keeps what it held at its peak, up to 256 MiB free, for the life of
// the process. Returns false where the allocator is not glibc's (or refuses the settings):
// nothing is changed then.
bool KeepFreedMemoryForReuse();

}  // namespace ninatune::core
