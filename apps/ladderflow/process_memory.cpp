#include "process_memory.hpp"

#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace ladderflow::cli {

namespace {
constexpr std::size_t kMiB = std::size_t{1} << 20;
constexpr std::uintptr_t kHugePage = 2 * kMiB;
}  // namespace

const char* keep_scan_memory() {
  const char* choice = std::getenv("LADDERFLOW_MALLOC");
  if (choice && std::strcmp(choice, "system") == 0) return "system";
  if (choice && *choice) return nullptr;
  // 32 MiB is the most glibc takes; every cloud of a scan is smaller.
  mallopt(M_MMAP_THRESHOLD, static_cast<int>(32 * kMiB));
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(1024 * kMiB));
  mallopt(M_TOP_PAD, static_cast<int>(128 * kMiB));
  // One block larger than what the heap has free makes it grow now, by the
  // pad; freed, it stays as the heap's free top.
  void* block = std::malloc(4 * kMiB);
  if (!block) return "heap";
  const auto start = reinterpret_cast<std::uintptr_t>(block);
  std::free(block);
  const auto end = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = end & ~(kHugePage - 1);
  // Where the kernel has no transparent huge pages this fails harmlessly.
  if (last > first && madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) == 0)
    return "heap, huge pages";
  return "heap";
}

}  // namespace ladderflow::cli
