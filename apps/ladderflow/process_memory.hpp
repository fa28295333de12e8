// How the ladderflow process asks the C library for memory. A scan's nodes
// allocate and free clouds of a few megabytes each; left to glibc's
// defaults, each is a fresh mmap that the kernel faults in 4 KiB at a time
// and gives back on free, so every node pays again for pages the last one
// freed. On the bundled scan that is about 6,000 page faults, a quarter of
// the process's wall time (docs/results.md, "The process's memory").
//
// LADDERFLOW_MALLOC=system in the environment leaves glibc's defaults;
// unset or empty, the settings below.
#pragma once

namespace ladderflow::cli {

// Large blocks come from the heap and stay there once freed; the heap
// grows in steps of 128 MiB of address space (untouched pages cost
// nothing), and that range is handed to the kernel's transparent huge
// pages where the system allows them on request (`madvise` mode).
// Returns what was done ("system", "heap" or "heap, huge pages"), or null
// when LADDERFLOW_MALLOC holds anything but "system" (a usage error: the
// caller says so and exits 2).
const char* keep_scan_memory();

}  // namespace ladderflow::cli
