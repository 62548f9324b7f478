// The platform's memory hints, for the callers of the core to pass in
// (EstimatorOptions::advise_buffer, core/include/radbias/estimator.h): the
// core itself makes no system calls.
#pragma once

#include <cstddef>

namespace radbias::io {

// Asks the kernel to back the whole 2 MiB pages inside [data, data + bytes)
// with huge pages (transparent huge pages in madvise mode): a buffer of many
// MB filled once then takes a page fault per 2 MiB instead of per 4 KiB. A
// hint only; nothing depends on it being taken. Does nothing off Linux.
void advise_huge_pages(void* data, std::size_t bytes);

}  // namespace radbias::io
