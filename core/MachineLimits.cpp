#include "MachineLimits.h"

#include <unistd.h>

namespace patrol {

double physicalMemoryBytes()
{
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long size = sysconf(_SC_PAGE_SIZE);
    return pages > 0 && size > 0 ? static_cast<double>(pages) * size : 0.0;
}

QString gigabytes(double bytes)
{
    return QStringLiteral("%1 GB").arg(bytes / 1e9, 0, 'f', 1);
}

} // namespace patrol
