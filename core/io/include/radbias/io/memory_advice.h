// The platform's memory hints, for the callers of the core to pass in
// (EstimatorOptions::advise_buffer, core/include/radbias/estimator.h): the
// core itself makes no system calls.
#pragma once

#include <cstddef>

namespace radbias::io {

// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes)
// with huge pages (transparent huge pages in madvise mode): a buffer of many
// MB filled once then takes a page fault per 2 MiB instead of per 4 KiB.
// The small pages before the first huge one (up to 2 MiB, which the buffer
// fills first) are prefaulted (prefault_pages). A hint only; nothing depends
// on it being taken. Does nothing off Linux.
void advise_huge_pages(void* data, std::size_t bytes);

// Maps the pages of [data, data + bytes) writable now, in one call
// (MADV_POPULATE_WRITE, Linux 5.14), for memory about to be written whole:
// on virtual machines a page fault costs several microseconds, more than
// the mapping of a page in that one call (docs/performance.md, "Page faults
// and start-up"). A hint only; does nothing off Linux.
void prefault_pages(void* data, std::size_t bytes);

}  // namespace radbias::io
