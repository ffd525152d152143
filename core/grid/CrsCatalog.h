#pragma once

#include <QString>

#include <vector>

namespace patrol {

// Common coordinate reference systems for pickers: geographic WGS 84 / NAD83 / ETRS89, Web
// Mercator, every WGS 84 UTM zone and a few national grids, each with its name from the PROJ
// database (through OSR).
struct CrsEntry
{
    int epsg = 0;
    QString name;
    QString label() const { return QStringLiteral("EPSG:%1 — %2").arg(epsg).arg(name); }
};

class CrsCatalog
{
public:
    static const std::vector<CrsEntry> &common();
    // "EPSG:n" from a label, a code or "EPSG:n" text; 0 when none.
    static int epsgOf(const QString &text);
};

} // namespace patrol
