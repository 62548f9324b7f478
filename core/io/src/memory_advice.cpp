#include "radbias/io/memory_advice.h"

#include <sys/mman.h>

#include <cstdint>

namespace radbias::io {
namespace {

constexpr std::uintptr_t kPage = 4096;

#if defined(__linux__)
// Linux 5.14 and later; older kernels refuse it (EINVAL), which is harmless.
#ifndef MADV_POPULATE_WRITE
#define MADV_POPULATE_WRITE 23
#endif
#endif

}  // namespace

void prefault_pages(void* data, std::size_t bytes) {
#if defined(__linux__)
  if (data == nullptr || bytes == 0) return;
  // From the start of data's page: madvise takes a page-aligned address.
  const std::uintptr_t into_page = reinterpret_cast<std::uintptr_t>(data) & (kPage - 1);
  madvise(static_cast<char*>(data) - into_page, bytes + into_page, MADV_POPULATE_WRITE);
#else
  (void)data;
  (void)bytes;
#endif
}

void advise_huge_pages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(data);
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (data != nullptr && last > first) {
    madvise(static_cast<char*>(data) + (first - begin), last - first, MADV_HUGEPAGE);
    // The head before the first huge page fills first: its small pages in
    // one call rather than a fault each.
    prefault_pages(data, first - begin);
  }
#else
  (void)data;
  (void)bytes;
#endif
}

}  // namespace radbias::io
