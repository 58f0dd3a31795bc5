// How the process's allocator treats the memory it frees. Every simulation records its trace
// into a few dozen series of one double per output (28 series of 160 KB for the rig's 20 s
// run at 1 ms), and the tuner runs thousands of simulations. glibc's allocator, left at its
// defaults, maps blocks of that size afresh and gives them back to the system when they are
// freed (and trims its heap above 128 KB of free space), so each simulation took its trace's
// pages from the system again: one page fault per 4 KiB written, about half of the rig's
// simulation time on a virtual machine (reports/simulation_benchmark/README.md).
// Thread safety: call once, at the start of main(), before any other thread exists.
#pragma once

namespace ninatune::core {

// Keeps freed memory in the process for its next allocations instead of returning it: blocks
// below 32 MiB come from the heap, and the heap is trimmed only above 256 MiB of free space.
// The peak footprint is unchanged; what is kept is what an earlier simulation used. Returns
// false where the allocator is not glibc's (or refuses the settings): nothing is changed then.
bool KeepFreedMemoryForReuse();

}  // namespace ninatune::core
