#pragma once

#include <QString>

namespace patrol {

// This machine's physical memory in bytes (0 when it cannot be read). Pre-flight checks compare
// what an input would allocate against it, so that a stray cell or a full observation is refused
// with the size it needs rather than ending in std::bad_alloc.
double physicalMemoryBytes();

// "12.3 GB".
QString gigabytes(double bytes);

} // namespace patrol
