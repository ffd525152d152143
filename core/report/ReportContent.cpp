#include "ReportContent.h"

namespace patrol {

int ReportContent::routeRowCount() const
{
    int n = 0;
    for (const RouteSheet &s : routeSheets)
        n += static_cast<int>(s.rows.size());
    return n;
}

} // namespace patrol
